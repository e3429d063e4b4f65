// call_isolated(): fork, run, send the result back through a pipe, wait.
//
// Protocol on the pipe: one status byte (0 = result, 1 = vst::Error, 2 = other exception),
// then a uint64 length and that many bytes: the result, the message, or for a vst::Error
// its category, line and the length-prefixed message, file and key (error_bytes()). The
// parent reads to end of file before waiting, so a large result cannot fill the pipe and
// block the child.
#include "mesh/geometry/isolated_call.h"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <optional>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace vst::mesh {
namespace {

using Clock = std::chrono::steady_clock;

bool write_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= std::size_t(n);
  }
  return true;
}

// Reads fd to end of file. With a deadline, gives up when it passes (returns false).
bool read_all(int fd, std::vector<char>& bytes, const std::optional<Clock::time_point>& deadline) {
  char buffer[1 << 16];
  for (;;) {
    if (deadline) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(*deadline - Clock::now()).count();
      if (left <= 0) return false;
      pollfd p{fd, POLLIN, 0};
      const int r = ::poll(&p, 1, int(std::min<long long>(left, 60'000)));
      if (r < 0 && errno == EINTR) continue;
      if (r == 0) continue;  // re-check the deadline
    }
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
}

void put(std::vector<char>& out, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  out.insert(out.end(), p, p + n);
}
void put_string(std::vector<char>& out, const std::string& s) {
  const std::uint64_t n = s.size();
  put(out, &n, sizeof n);
  put(out, s.data(), s.size());
}

std::vector<char> error_bytes(const Error& e) {
  std::vector<char> out;
  const std::int32_t category = std::int32_t(e.category()), line = e.where().line;
  put(out, &category, sizeof category);
  put(out, &line, sizeof line);
  put_string(out, e.message());
  put_string(out, e.where().file);
  put_string(out, e.where().key);
  return out;
}

[[noreturn]] void rethrow_error(const std::vector<char>& in) {
  std::size_t at = 0;
  auto take = [&](void* out, std::size_t n) {
    if (in.size() - at < n) throw Error(ErrorCategory::Internal, "a child process sent a truncated error");
    std::memcpy(out, in.data() + at, n);
    at += n;
  };
  auto take_string = [&] {
    std::uint64_t n = 0;
    take(&n, sizeof n);
    std::string s(std::size_t(std::min<std::uint64_t>(n, in.size() - at)), '\0');
    take(s.data(), s.size());
    return s;
  };
  std::int32_t category = 0, line = 0;
  take(&category, sizeof category);
  take(&line, sizeof line);
  std::string message = take_string();
  std::string file = take_string();
  std::string key = take_string();
  throw Error(ErrorCategory(category), std::move(message), SourceLocation(std::move(file), line, 0, std::move(key)));
}

[[noreturn]] void child_main(int fd, const std::function<std::vector<char>()>& work) {
  std::uint8_t status = 0;
  std::vector<char> payload;
  try {
    payload = work();
  } catch (const Error& e) {
    status = 1;
    payload = error_bytes(e);
  } catch (const std::exception& e) {
    status = 2;
    payload.assign(e.what(), e.what() + std::strlen(e.what()));
  } catch (...) { status = 2; }
  const std::uint64_t size = payload.size();
  const bool ok =
      write_all(fd, &status, 1) && write_all(fd, &size, sizeof size) && write_all(fd, payload.data(), payload.size());
  std::fflush(nullptr);
  // _exit: no atexit handlers or static destructors of the parent's copy run in the child.
  ::_exit(ok ? 0 : 1);
}

}  // namespace

std::vector<char> call_isolated(const std::function<std::vector<char>()>& work, ErrorCategory crash_category,
                                const std::string& what, double time_limit_s) {
  int fds[2];
  if (::pipe(fds) != 0) return work();
  std::fflush(nullptr);  // buffered output would otherwise be written twice
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return work();
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(fds[1], work);
  }
  ::close(fds[1]);
  std::optional<Clock::time_point> deadline;
  if (time_limit_s > 0)
    deadline = Clock::now() + std::chrono::milliseconds(static_cast<long long>(std::min(time_limit_s, 1e9) * 1000));
  std::vector<char> bytes;
  const bool finished = read_all(fds[0], bytes, deadline);
  ::close(fds[0]);
  int wstatus = 0;
  if (!finished) ::kill(pid, SIGKILL);
  while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {}
  if (!finished) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g s", time_limit_s);
    throw Error(crash_category, what + " did not finish within " + limit + " and was stopped");
  }
  if (WIFSIGNALED(wstatus)) {
    const int sig = WTERMSIG(wstatus);
    throw Error(crash_category,
                what + " crashed (signal " + std::to_string(sig) + (sig == SIGABRT ? ", an internal assertion failed" : "") +
                    "; the library's message, if any, is printed above)");
  }

  // Parse the reply; anything short of a complete one means the child died early.
  std::size_t at = 0;
  auto take = [&](void* out, std::size_t n) {
    if (bytes.size() - at < n) return false;
    std::memcpy(out, bytes.data() + at, n);
    at += n;
    return true;
  };
  std::uint8_t status = 0;
  std::uint64_t size = 0;
  if (!WIFEXITED(wstatus) || WEXITSTATUS(wstatus) != 0 || !take(&status, 1) || !take(&size, sizeof size) ||
      bytes.size() - at != size)
    throw Error(crash_category, what + " ended without a result (exit status " + std::to_string(WEXITSTATUS(wstatus)) + ")");
  std::vector<char> payload(bytes.begin() + std::ptrdiff_t(at), bytes.end());
  if (status == 1) rethrow_error(payload);
  if (status == 2) throw Error(ErrorCategory::Internal, what + " threw: " + std::string(payload.begin(), payload.end()));
  return payload;
}

}  // namespace vst::mesh
