#include "progress_bar.hpp"

#include <cstdio>

namespace sceam::sim {
namespace {

constexpr int kBarWidth = 30;

}  // namespace

ProgressBar::ProgressBar(int total, std::ostream& out)
    : out_(out), total_(total), start_(std::chrono::steady_clock::now()) {
  Draw("");
}

void ProgressBar::Advance(const std::string& label) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  Draw(label);
}

void ProgressBar::Finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  out_ << "\n" << std::flush;
}

void ProgressBar::Draw(const std::string& label) {
  const int filled = total_ > 0 ? kBarWidth * done_ / total_ : kBarWidth;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta = done_ > 0 ? elapsed * (total_ - done_) / done_ : 0.0;
  char times[64];
  std::snprintf(times, sizeof times, " %5.0f s, eta %5.0f s ", elapsed, eta);
  // \r and the clearing escape redraw the same line.
  out_ << "\r\x1b[2K[" << std::string(filled, '#') << std::string(kBarWidth - filled, '.') << "] "
       << done_ << "/" << total_ << times << label << std::flush;
}

}  // namespace sceam::sim
