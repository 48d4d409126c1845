#pragma once
// A progress line on stderr for runs longer than a second: "t = 3.2 / 10 s (32%)",
// rewritten in place at most five times a second; nothing for short runs.
#include <chrono>
#include <cstdio>

#include "engine/study/Observer.h"

namespace sinew::cli {

class ProgressObserver final : public Observer {
 public:
  ProgressObserver(double startTime, double finalTime, std::FILE* out)
      : startTime_(startTime), finalTime_(finalTime), out_(out) {}

  void step(const State& s) override {
    const Clock::time_point now = Clock::now();
    if (now - wallStart_ < kSilentPeriod || now - lastPrint_ < kPrintPeriod) return;
    lastPrint_ = now;
    const double span = finalTime_ - startTime_;
    const double fraction = span > 0 ? (s.getTime() - startTime_) / span : 1.0;
    std::fprintf(out_, "\rsimulating: t = %.6g / %.6g s (%3.0f%%)", s.getTime(), finalTime_,
                 100.0 * fraction);
    std::fflush(out_);
    printed_ = true;
  }
  void end(const State&) override {
    if (printed_) std::fprintf(out_, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kSilentPeriod{1000};
  static constexpr std::chrono::milliseconds kPrintPeriod{200};

  double startTime_, finalTime_;
  std::FILE* out_;
  Clock::time_point wallStart_ = Clock::now();
  Clock::time_point lastPrint_{};
  bool printed_ = false;
};

}  // namespace sinew::cli
