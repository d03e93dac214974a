// Shared pieces of the two trainers' epoch loops: the OpenMP thread count for the run, and the
// wall clock behind each epoch's seconds / elapsed / ETA (app/format.h prints them).
#pragma once

#include <omp.h>

#include <chrono>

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

}  // namespace hmloco::eds
