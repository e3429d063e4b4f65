#pragma once
// Outputs are written under a temporary name in the destination folder and renamed into
// place only once complete (rename(2) is atomic within one file system), so a failure or a
// kill never leaves a half-written file: the reader sees the previous complete file or none.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace vst {

// Calls write(tmp_path) and, if it returns normally, renames tmp_path to `path`.
// On an exception the temporary file is removed and the exception propagates.
void write_atomically(const std::filesystem::path& path, const std::function<void(const std::filesystem::path& tmp)>& write);

// Removes the entries of `dir` named prefix + PID or prefix + PID + "." + anything (files, or
// folders with their contents) whose process PID no longer exists: what runs killed mid-write
// left behind. A live process's entries are never touched.
void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& prefix);

// Creates `dir` and its parents; a failure is vst::Error(Io) naming the folder.
void create_folder(const std::filesystem::path& dir);

// Text convenience.
void write_text_atomically(const std::filesystem::path& path, const std::string& text);

// Refuses (vst::Error Io) to let an output path coincide with one of the user's inputs.
void refuse_overwrite_of_inputs(const std::filesystem::path& output, const std::vector<std::filesystem::path>& inputs);

}  // namespace vst
