// A progress line on stderr for long runs: "label: done/total (pct) rate/s ETA", redrawn in place at
// most a few times per second; silent when stderr is not a terminal or when the user asked for quiet.
#pragma once

#include "core/stopwatch.h"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

namespace regrasp {

class Progress {
 public:
  // Inputs: label (what is counted, e.g. "sampling"), total (expected count, 0 if unknown),
  // quiet (the --quiet option). Enabled iff !quiet and stderr is a terminal.
  Progress(std::string label, std::uint64_t total, bool quiet);
  ~Progress();  // clears the line
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Thread-safe; cheap when no redraw is due (one atomic add and a clock read).
  void advance(std::uint64_t count);
  // Clears the line and counts afresh under a new label and total (the next phase of a run); not
  // concurrently with advance.
  void restart(std::string label, std::uint64_t total);
  bool enabled() const { return enabled_; }

  // The text of the line for `done` items after `seconds` (exposed for tests).
  static std::string format(const std::string& label, std::uint64_t done, std::uint64_t total, double seconds);

 private:
  void draw(std::uint64_t done);

  std::string label_;
  std::uint64_t total_;
  bool enabled_;
  std::atomic<std::uint64_t> done_{0};
  Stopwatch start_;
  std::atomic<std::int64_t> next_draw_ns_{500'000'000};  // next allowed redraw; short runs draw nothing
  std::mutex draw_mutex_;
  bool drawn_ = false;
};

}  // namespace regrasp
