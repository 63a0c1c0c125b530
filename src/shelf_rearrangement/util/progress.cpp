#include "shelf_rearrangement/util/progress.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <mutex>
#include <sstream>

namespace shelf {

Progress::Progress(std::string label, long total, Sink sink)
    : label_(std::move(label)), total_(total), sink_(std::move(sink)), start_(std::chrono::steady_clock::now()) {}

void Progress::tick(long n) {
  const long done = done_.fetch_add(n) + n;
  if (!sink_) return;
  const long now_ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start_).count();
  long last = last_report_ms_.load();
  const long interval = isatty(2) ? 250 : 5000;
  if (now_ms - last >= interval && last_report_ms_.compare_exchange_strong(last, now_ms)) report(done, false);
}

void Progress::finish() {
  if (sink_) report(done_.load(), true);
}

void Progress::report(long done, bool final) {
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = secs > 0 ? done / secs : 0.0;
  std::ostringstream out;
  out.precision(3);
  out << label_ << ": " << done << "/" << total_ << " (" << (total_ > 0 ? 100 * done / total_ : 100) << "%, " << rate
      << "/s, ";
  if (final)
    out << "done in " << secs << " s)";
  else
    out << "ETA " << (rate > 0 ? (total_ - done) / rate : 0.0) << " s)";
  sink_(out.str() + (final ? "\n" : ""));
}

Progress::Sink Progress::stderrSink() {
  return [](const std::string& line) {
    static std::mutex m;
    std::lock_guard<std::mutex> lock(m);
    if (isatty(2)) {
      std::cerr << "\r" << line << std::flush;
    } else {
      std::cerr << line << (line.empty() || line.back() != '\n' ? "\n" : "") << std::flush;
    }
  };
}

}  // namespace shelf
