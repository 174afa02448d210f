#include "renderer/core/progress.h"

#include <unistd.h>

#include <cstdio>

namespace mapray {

bool stderr_is_terminal() {
  return isatty(STDERR_FILENO) == 1;
}

ProgressBar::ProgressBar(std::string label, uint64_t total, bool enabled)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()) {
  if (!enabled_) return;
  drawer_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!stop_signal_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stop_; }))
      draw(false);
  });
}

ProgressBar::~ProgressBar() {
  if (!enabled_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  stop_signal_.notify_one();
  drawer_.join();
  draw(true);
}

void ProgressBar::draw(bool final) const {
  double fraction = total_ > 0 ? static_cast<double>(done_.load()) / total_ : 1.0;
  if (final) fraction = 1.0;
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  constexpr int kWidth = 30;
  int filled = static_cast<int>(fraction * kWidth);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '=' : ' ';
  bar[kWidth] = '\0';
  char eta[32] = "--";
  if (fraction > 0.0)
    std::snprintf(eta, sizeof(eta), "%.1fs", elapsed * (1.0 - fraction) / fraction);
  std::fprintf(stderr, "\r%s [%s] %3d%%  elapsed %.1fs  ETA %s   %s", label_.c_str(), bar,
               static_cast<int>(fraction * 100.0 + 0.5), elapsed, final ? "0.0s" : eta,
               final ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace mapray
