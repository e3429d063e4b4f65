#pragma once
// Progress of long steps. Stages report through this interface; the CLI draws a bar on a
// terminal and plain lines otherwise. A null sink is allowed everywhere (nothing reported).
#include <cstddef>
#include <string>

namespace vst {

class ProgressSink {
public:
  virtual ~ProgressSink() = default;
  virtual void begin(const std::string& step, std::size_t total) = 0;  // total 0 = unknown
  virtual void advance(std::size_t done) = 0;                          // absolute count
  virtual void end() = 0;
};

// RAII helper: begin on construction, end on destruction; tolerates a null sink.
class ProgressStep {
public:
  ProgressStep(ProgressSink* sink, const std::string& step, std::size_t total = 0) : sink_(sink) {
    if (sink_) sink_->begin(step, total);
  }
  ~ProgressStep() {
    if (sink_) sink_->end();
  }
  void advance(std::size_t done) {
    if (sink_) sink_->advance(done);
  }
  ProgressStep(const ProgressStep&) = delete;
  ProgressStep& operator=(const ProgressStep&) = delete;

private:
  ProgressSink* sink_;
};

}  // namespace vst
