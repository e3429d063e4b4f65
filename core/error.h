#pragma once
// The one error type of VST. Every failure the user can cause (bad case file, bad input
// file, impossible geometry, numerical breakdown) is thrown as vst::Error with a category
// and, where one exists, the place in the input: file, line and key, or file and byte
// offset. app/main.cpp catches it and prints "vst: error: ..." and exits with the category's
// exit_code() below.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace vst {

enum class ErrorCategory {
  CaseFile,        // case file syntax, unknown key, wrong type, value out of range
  InputFile,       // a file the case names: missing, malformed, truncated, wrong format
  Geometry,        // open or self-intersecting mesh, empty domain, failed boolean or meshing
  Numerical,       // NaN/Inf, negative radiance, solver breakdown
  Unconverged,     // a solve stopped short of its tolerance or energy balance (its result is written, marked so)
  Io,              // cannot write an output
  Usage,           // command line
  NotImplemented,  // a feature that is not there yet says so
  Internal         // a broken invariant: a bug in VST
};

const char* to_string(ErrorCategory c);

// The exit status of `vst` per class of failure: stable numbers scripts may test, documented
// in README.md ("Exit codes") and the `vst --help` footer (exit_codes_help()).
enum ExitCode : int {
  kExitOk = 0,
  kExitInput = 1,           // the user's input: CaseFile, InputFile, Geometry, Usage (and command-line syntax)
  kExitInternal = 2,        // Internal and any other exception: a bug in VST
  kExitNumerical = 3,       // Numerical: the solver broke down (NaN, Inf, negative radiance)
  kExitUnconverged = 4,     // Unconverged: a solve stopped short (without --allow-unconverged)
  kExitIo = 5,              // Io: an output cannot be written (or would be overwritten)
  kExitNotImplemented = 6,  // NotImplemented: a feature this build or version lacks
};
int exit_code(ErrorCategory c);
// The table above as text, one line per code.
const char* exit_codes_help();

// Where in the user's input an error lies. Every field is optional.
struct SourceLocation {
  SourceLocation() = default;
  SourceLocation(std::string file_, int line_ = 0, int column_ = 0, std::string key_ = {}, std::int64_t byte_offset_ = -1)
      : file(std::move(file_)), line(line_), column(column_), key(std::move(key_)), byte_offset(byte_offset_) {}
  static SourceLocation at_byte(std::string file_, std::int64_t offset) { return {std::move(file_), 0, 0, {}, offset}; }

  std::string file;
  int line = 0;                   // 1-based; 0 = unknown
  int column = 0;                 // 1-based; 0 = unknown
  std::string key;                // dotted case-file key, e.g. "mesh.max_tet_volume"
  std::int64_t byte_offset = -1;  // for binary files
  std::string str() const;        // "file:line:column: key 'k'" or "file: byte 123"
  bool empty() const { return file.empty() && key.empty() && line == 0 && byte_offset < 0; }
};

class Error : public std::runtime_error {
public:
  Error(ErrorCategory category, std::string message, SourceLocation where = {});
  ErrorCategory category() const { return category_; }
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

private:
  ErrorCategory category_;
  std::string message_;
  SourceLocation where_;
};

// Throws CaseFile at `where` (its key replaced by `key`) unless ok: settings checks of the
// models built from case structs (optics, lights).
void check_setting(bool ok, const SourceLocation& where, const std::string& key, const std::string& what);

// Throws Internal when an invariant VST relies on is broken.
void require(bool condition, const char* what);

}  // namespace vst
