#include "core/progress.h"

#include <cstdio>
#include <unistd.h>

namespace regrasp {

namespace {

constexpr std::int64_t kRedrawIntervalNs = 250'000'000;  // four redraws a second at most

std::string seconds_text(double s) {
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%d min %02d s", int(s / 60), int(s) % 60);
  else std::snprintf(buf, sizeof buf, "%d h %02d min", int(s / 3600), int(s / 60) % 60);
  return buf;
}

}  // namespace

Progress::Progress(std::string label, std::uint64_t total, bool quiet)
    : label_(std::move(label)),
      total_(total),
      enabled_(!quiet && ::isatty(STDERR_FILENO) == 1) {}

Progress::~Progress() {
  if (enabled_ && drawn_) std::fprintf(stderr, "\r\033[K");
}

std::string Progress::format(const std::string& label, std::uint64_t done, std::uint64_t total, double seconds) {
  std::string line = label + ": " + std::to_string(done);
  char buf[64];
  if (total > 0) {
    std::snprintf(buf, sizeof buf, "/%llu (%.0f%%)", static_cast<unsigned long long>(total),
                  100.0 * static_cast<double>(done) / static_cast<double>(total));
    line += buf;
  }
  if (seconds > 0 && done > 0) {
    double rate = static_cast<double>(done) / seconds;
    if (rate < 1e3) std::snprintf(buf, sizeof buf, ", %.0f/s", rate);
    else if (rate < 1e6) std::snprintf(buf, sizeof buf, ", %.1fk/s", rate / 1e3);
    else std::snprintf(buf, sizeof buf, ", %.1fM/s", rate / 1e6);
    line += buf;
    if (total > done) line += ", ETA " + seconds_text(static_cast<double>(total - done) / rate);
  }
  return line;
}

void Progress::advance(std::uint64_t count) {
  std::uint64_t done = done_.fetch_add(count, std::memory_order_relaxed) + count;
  if (!enabled_) return;
  const auto now = static_cast<std::int64_t>(start_.seconds() * 1e9);
  std::int64_t due = next_draw_ns_.load(std::memory_order_relaxed);
  // One thread wins the redraw; the others carry on counting.
  if (now < due || !next_draw_ns_.compare_exchange_strong(due, now + kRedrawIntervalNs)) return;
  draw(done);
}

void Progress::restart(std::string label, std::uint64_t total) {
  std::lock_guard lock(draw_mutex_);
  if (enabled_ && drawn_) std::fprintf(stderr, "\r\033[K");
  drawn_ = false;
  label_ = std::move(label);
  total_ = total;
  done_ = 0;
  start_.restart();
  next_draw_ns_ = 500'000'000;
}

void Progress::draw(std::uint64_t done) {
  std::lock_guard lock(draw_mutex_);
  std::fprintf(stderr, "\r\033[K%s", format(label_, done, total_, start_.seconds()).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace regrasp
