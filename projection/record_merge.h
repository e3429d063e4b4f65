#pragma once
// Merging the records of a partial re-projection into those of an earlier run (issue 16:
// `vst project --camera NAME` / `--view`): metrics.json's record arrays and signs.csv's rows.
// A record of the earlier run is replaced, in place, by the record of this run with the same
// key; it is dropped when its group (the camera and frame it was measured in) was rendered
// again but holds no record of that key any more; otherwise it is kept. This run's records
// that replaced nothing follow, in their order.
#include <map>
#include <set>
#include <type_traits>
#include <vector>

namespace vst::projection {

template <class T, class KeyFn, class GroupFn, class Group>
std::vector<T> merge_keyed(const std::vector<T>& earlier, const std::vector<T>& now, KeyFn key, GroupFn group,
                           const std::set<Group>& rendered_groups) {
  std::map<std::decay_t<std::invoke_result_t<KeyFn, const T&>>, std::size_t> index;
  for (std::size_t i = 0; i < now.size(); ++i) index.emplace(key(now[i]), i);
  std::vector<T> out;
  std::vector<bool> placed(now.size(), false);
  for (const T& old : earlier) {
    const auto it = index.find(key(old));
    if (it != index.end()) {
      if (!placed[it->second]) out.push_back(now[it->second]);  // an earlier duplicate is dropped
      placed[it->second] = true;
    } else if (!rendered_groups.count(group(old))) {
      out.push_back(old);
    }
  }
  for (std::size_t i = 0; i < now.size(); ++i)
    if (!placed[i]) out.push_back(now[i]);
  return out;
}

}  // namespace vst::projection
