#pragma once

// A one-line progress bar on a terminal stream (stderr), safe to advance from the bench's
// worker threads: the lock lives in the bar.

#include <chrono>
#include <mutex>
#include <ostream>
#include <string>

namespace sceam::sim {

class ProgressBar {
 public:
  ProgressBar(int total, std::ostream& out);

  // One more item done; `label` says which.
  void Advance(const std::string& label);
  void Finish();

 private:
  void Draw(const std::string& label);

  std::mutex mutex_;
  std::ostream& out_;
  int total_;
  int done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace sceam::sim
