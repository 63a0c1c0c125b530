#pragma once
#include <atomic>
#include <chrono>
#include <functional>
#include <string>

namespace shelf {

// Progress of a long job (roadmap building, benchmark runs) as "done/total, rate, ETA", sent to a
// sink (stderr for the tools, rosconsole for the node) at most a few times per second. Thread
// safe: workers call tick() concurrently.
class Progress {
 public:
  using Sink = std::function<void(const std::string&)>;
  Progress(std::string label, long total, Sink sink);
  void tick(long n = 1);
  void finish();
  static Sink stderrSink();  // a bar redrawn in place when stderr is a terminal, lines otherwise

 private:
  void report(long done, bool final);
  std::string label_;
  long total_;
  Sink sink_;
  std::atomic<long> done_{0};
  std::atomic<long> last_report_ms_{0};
  std::chrono::steady_clock::time_point start_;
};

}  // namespace shelf
