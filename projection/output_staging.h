#pragma once
// The projection's files go to a hidden staging folder out_dir/.vst-projection.<pid> first and
// move into place together once the whole run has succeeded (projection_stage.h): a run that
// fails leaves the folder as it was.
#include <filesystem>
#include <vector>

namespace vst::projection {

class Staging {
public:
  // A run killed before its commit leaves its staging folder: this clears those of processes
  // that no longer exist.
  explicit Staging(std::filesystem::path out);
  Staging(const Staging&) = delete;
  Staging& operator=(const Staging&) = delete;
  ~Staging();  // removes the staging folder and whatever was not committed

  // Where to write the file that is to end up at out_dir / rel.
  std::filesystem::path path(const std::filesystem::path& rel);
  // The files staged so far, relative to out_dir, in the order they were asked for.
  const std::vector<std::filesystem::path>& staged() const { return rel_; }
  // Moves every staged file into place; returns their final paths. vst::Error(Io) naming the
  // one that cannot be moved.
  std::vector<std::filesystem::path> commit();

private:
  std::filesystem::path out_, dir_;
  std::vector<std::filesystem::path> rel_;
};

}  // namespace vst::projection
