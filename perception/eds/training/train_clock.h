// Shared pieces of the two trainers' epoch loops: the OpenMP thread count for the run, and the
// wall clock behind each epoch's seconds / elapsed / ETA, and its formatting.
#pragma once

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "perception/eds/training/epoch_log.h"

namespace hmloco::eds {

// Sets OpenMP's thread count (0 = all cores) for the lifetime of the guard.
class OmpThreads {
 public:
  explicit OmpThreads(int threads) : saved_(omp_get_max_threads()) {
    omp_set_num_threads(threads > 0 ? threads : omp_get_num_procs());
  }
  ~OmpThreads() { omp_set_num_threads(saved_); }
  OmpThreads(const OmpThreads&) = delete;
  OmpThreads& operator=(const OmpThreads&) = delete;

 private:
  int saved_;
};

class TrainClock {
 public:
  using Clock = std::chrono::steady_clock;
  TrainClock() : start_(Clock::now()), epoch_start_(start_) {}
  void StartEpoch() { epoch_start_ = Clock::now(); }
  // Fills seconds, elapsed and eta of epoch `stats.epoch` of `stats.epochs`.
  void Finish(EpochStats* stats) const {
    const Clock::time_point now = Clock::now();
    stats->seconds = std::chrono::duration<double>(now - epoch_start_).count();
    stats->elapsed = std::chrono::duration<double>(now - start_).count();
    stats->eta = stats->elapsed / stats->epoch * (stats->epochs - stats->epoch);
  }

 private:
  Clock::time_point start_, epoch_start_;
};

// "1m05s" / "2h03m"; "--" for a negative or non-finite time.
inline std::string FormatDuration(double s) {
  if (!std::isfinite(s) || s < 0) return "--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ldh%02ldm", t / 3600, (t / 60) % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%ldm%02lds", t / 60, t % 60);
  }
  return buf;
}

}  // namespace hmloco::eds
