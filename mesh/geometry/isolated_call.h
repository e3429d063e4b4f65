#pragma once
// Runs a computation that may abort the process (a third-party library's assert() or a
// segfault) in a forked child process, so that the failure becomes a vst::Error instead of
// killing vst. Used for TetGen: the Debian libtet 1.5.0 is built with its internal
// assertions on, and it aborts on some near-degenerate surfaces (see tetgen_run.cpp).
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"

namespace vst::mesh {

// Calls work() in a child process (fork) and returns the bytes it produced. A vst::Error the
// child throws is rethrown here with its category and message; any other exception becomes
// Error(Internal). If the child dies (signal, or exit without a result) this throws
// Error(crash_category, what + " crashed ..."). The child sees a copy of the parent's memory
// at the time of the call; it must not rely on threads other than its own. Where fork()
// fails, work() runs in this process (and no time limit applies).
// time_limit_s > 0: a child still running after that many seconds (wall clock) is killed and
// this throws Error(crash_category, what + " did not finish within ..."), so a library that
// loops forever cannot hang vst.
std::vector<char> call_isolated(const std::function<std::vector<char>()>& work, ErrorCategory crash_category,
                                const std::string& what, double time_limit_s = 0);

}  // namespace vst::mesh
