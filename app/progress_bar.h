#pragma once
// Progress display: a redrawn bar on a terminal, plain lines (every 10 %) otherwise, so logs
// of batch runs stay readable.
#include <chrono>
#include <string>

#include "core/progress.h"

namespace vst::app {

class ConsoleProgress : public ProgressSink {
public:
  explicit ConsoleProgress(bool quiet);
  void begin(const std::string& step, std::size_t total) override;
  void advance(std::size_t done) override;
  void end() override;

private:
  bool tty_, quiet_;
  std::string step_;
  std::size_t total_ = 0, done_ = 0;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace vst::app
