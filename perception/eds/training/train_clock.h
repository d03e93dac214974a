// Shared pieces of the two trainers' epoch loops: the OpenMP thread count for the run, the wall
// clock behind each epoch's seconds / elapsed / ETA (app/format.h prints them), what Train
// returns, and the end of a validated epoch.
#pragma once

#include <omp.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <vector>

#include "perception/eds/training/epoch_log.h"
#include "policy/nn/adam.h"
#include "policy/nn/lr_schedule.h"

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

// What both stages' Train return.
struct TrainResult {
  double initial_val_loss = 0;  // before the first update
  double best_val_loss = std::numeric_limits<double>::infinity();
  int best_epoch = 0;
  std::vector<EpochStats> epochs;
  bool interrupted = false;  // *stop was set: the last epoch ended early (and was validated)
};

// The end of an epoch whose stats hold its validation loss: a new best writes the model file
// (save_best) and marks the epoch, the plateau schedule sets the optimizer's next rate, the clock
// fills the times, and the epoch is recorded and reported. Returns true when training stops
// (interrupted during the epoch, or *stop set now).
inline bool FinishEpoch(EpochStats stats, const std::function<void()>& save_best,
                        nn::ReduceLrOnPlateau& plateau, nn::AdamW& optimizer,
                        const TrainClock& clock, const EpochCallback& on_epoch,
                        const std::atomic<bool>* stop, TrainResult* result) {
  if (stats.val_loss < result->best_val_loss) {
    result->best_val_loss = stats.val_loss;
    result->best_epoch = stats.epoch;
    stats.best = true;
    save_best();
  }
  optimizer.set_learning_rate(plateau.Step(stats.val_loss));
  clock.Finish(&stats);
  result->epochs.push_back(stats);
  if (on_epoch) on_epoch(stats);
  if (result->interrupted || (stop != nullptr && stop->load())) result->interrupted = true;
  return result->interrupted;
}

}  // namespace hmloco::eds
