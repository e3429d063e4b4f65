#pragma once
// What a stage's result was made from, as "key = value" entries, so that a later run can tell
// whether an earlier result still holds (`vst run --resume`, `vst solve --frame`, issue 19):
// the keys the case states (Case::stated: after -D overrides), less the tables the stage never
// reads, plus what the stage adds itself (hashes of the files it reads, the mesh it solved on).
//
// The stated keys, not the case structs, so that a key added to the case format is part of
// every key without anyone remembering to list it: a stage leaves out only what it is known not
// to read. A default value is not stated, so it is not in the key: defaults belong to the VST
// version, whose results a user compares anyway. The key is stored as text (to_text) in the
// result's /provenance, attribute "stage_key", so that a mismatch names what changed.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace vst {

struct Case;

using StageKey = std::map<std::string, std::string>;

// Case::stated less every key at or under one of `left_out` ("camera" drops camera.0.fov,
// "medium.frames" drops that key alone; "*" is any one component: "material.*.reflectance").
StageKey stated_keys(const Case& c, const std::vector<std::string>& left_out);

// One "key = value" line per entry, in key order; parse_stage_key reads it back (a line
// without " = " is taken as a key with an empty value, so a damaged key never compares equal
// by accident: it differs from every real one).
std::string to_text(const StageKey& key);
StageKey parse_stage_key(const std::string& text);

// What differs, for messages: "solver.tolerance (1e-06 before, 1e-08 now), light.0.intensity
// (not set before)"; at most `max` entries, then "and N more"; empty when the keys are equal.
std::string describe_differences(const StageKey& before, const StageKey& now, std::size_t max = 3);

// FNV-1a 64-bit hash of a file's bytes, as 16 hex digits (provenance of inputs, keys);
// vst::Error(InputFile) if it cannot be read.
std::string file_hash(const std::filesystem::path& p);

}  // namespace vst
