#include "app/progress_bar.h"

#include <cstdio>
#include <unistd.h>

namespace vst::app {

ConsoleProgress::ConsoleProgress(bool quiet) : tty_(::isatty(STDERR_FILENO) != 0), quiet_(quiet) {}

void ConsoleProgress::begin(const std::string& step, std::size_t total) {
  step_ = step;
  total_ = total;
  done_ = 0;
  last_decile_ = -1;
  t0_ = std::chrono::steady_clock::now();
  if (quiet_) return;
  if (tty_) std::fprintf(stderr, "%s ...", step_.c_str());
  else std::fprintf(stderr, "[progress] %s: started\n", step_.c_str());
  std::fflush(stderr);
}

void ConsoleProgress::advance(std::size_t done) {
  done_ = done;
  if (quiet_ || total_ == 0) return;
  const double f = double(done_) / double(total_);
  if (tty_) {
    const int width = 30, filled = int(f * width + 0.5);
    std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f %%", step_.c_str(), filled, "##############################", width - filled,
                 "", 100 * f);
  } else {
    const int decile = int(f * 10);
    if (decile == last_decile_) return;
    last_decile_ = decile;
    std::fprintf(stderr, "[progress] %s: %d %%\n", step_.c_str(), decile * 10);
  }
  std::fflush(stderr);
}

void ConsoleProgress::end() {
  if (quiet_) return;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  if (tty_) std::fprintf(stderr, "\r\033[K%s: done in %.2f s\n", step_.c_str(), s);
  else std::fprintf(stderr, "[progress] %s: done in %.2f s\n", step_.c_str(), s);
  std::fflush(stderr);
}

}  // namespace vst::app
