#include "core/error.h"

#include <sstream>

namespace vst {

const char* to_string(ErrorCategory c) {
  switch (c) {
    case ErrorCategory::CaseFile: return "case file";
    case ErrorCategory::InputFile: return "input file";
    case ErrorCategory::Geometry: return "geometry";
    case ErrorCategory::Numerical: return "numerical";
    case ErrorCategory::Unconverged: return "not converged";
    case ErrorCategory::Io: return "output";
    case ErrorCategory::Usage: return "usage";
    case ErrorCategory::NotImplemented: return "not implemented";
    case ErrorCategory::Internal: return "internal";
  }
  return "unknown";
}

int exit_code(ErrorCategory c) {
  switch (c) {
    case ErrorCategory::CaseFile:
    case ErrorCategory::InputFile:
    case ErrorCategory::Geometry:
    case ErrorCategory::Usage: return kExitInput;
    case ErrorCategory::Numerical: return kExitNumerical;
    case ErrorCategory::Unconverged: return kExitUnconverged;
    case ErrorCategory::Io: return kExitIo;
    case ErrorCategory::NotImplemented: return kExitNotImplemented;
    case ErrorCategory::Internal: return kExitInternal;
  }
  return kExitInternal;
}

const char* exit_codes_help() {
  return "Exit codes:\n"
         "  0  success\n"
         "  1  input error: case file, input file, geometry, command line\n"
         "  2  internal error (a bug in VST)\n"
         "  3  numerical failure: the solver broke down (NaN, Inf, negative radiance)\n"
         "  4  the solve did not converge: solution.h5 is written and marked unconverged; `vst run`\n"
         "     stops before projection (--allow-unconverged accepts it)\n"
         "  5  output error: cannot write, or would overwrite without --overwrite\n"
         "  6  not implemented in this build or version\n";
}

std::string SourceLocation::str() const {
  std::ostringstream s;
  if (!file.empty()) s << file;
  if (line > 0) {
    s << ':' << line;
    if (column > 0) s << ':' << column;
  }
  if (byte_offset >= 0) s << (file.empty() ? "" : ": ") << "byte " << byte_offset;
  if (!key.empty()) s << (s.tellp() > 0 ? ": " : "") << "key '" << key << "'";
  return s.str();
}

static std::string compose(ErrorCategory c, const std::string& msg, const SourceLocation& w) {
  std::string out;
  if (!w.empty()) out = w.str() + ": ";
  out += std::string(to_string(c)) + " error: " + msg;
  return out;
}

Error::Error(ErrorCategory category, std::string message, SourceLocation where)
    : std::runtime_error(compose(category, message, where)),
      category_(category),
      message_(std::move(message)),
      where_(std::move(where)) {}

void check_setting(bool ok, const SourceLocation& where, const std::string& key, const std::string& what) {
  if (ok) return;
  SourceLocation w = where;
  w.key = key;
  throw Error(ErrorCategory::CaseFile, what, w);
}

void require(bool condition, const char* what) {
  if (!condition) throw Error(ErrorCategory::Internal, std::string("broken invariant: ") + what);
}

}  // namespace vst
