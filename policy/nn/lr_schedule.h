// Reduce-on-plateau learning-rate schedule, torch.optim.lr_scheduler.ReduceLROnPlateau:
// after each epoch Step(metric):
//   better = metric < best * (1 - threshold)   (mode min, threshold_mode rel)
//            metric < best - threshold         (mode min, threshold_mode abs)
//            (mirrored for mode max: metric > best * (1 + threshold) / best + threshold)
//   if better: best = metric, bad_epochs = 0, else bad_epochs += 1
//   if in cooldown (cooldown_counter > 0): cooldown_counter -= 1, bad_epochs = 0
//   if bad_epochs > patience: lr = max(lr * factor, min_lr) (only when that changes lr by more
//     than eps), cooldown_counter = cooldown, bad_epochs = 0.
// best starts at +inf (min) / -inf (max). The schedule only computes the rate; the caller
// applies it (Adam::set_learning_rate).
#pragma once

#include <string>

#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

struct PlateauOptions {
  std::string mode = "min";  // min | max
  double factor = 0.1;       // 0 < factor < 1
  int patience = 10;
  double threshold = 1e-4;
  std::string threshold_mode = "rel";  // rel | abs
  int cooldown = 0;
  double min_lr = 0.0;
  double eps = 1e-8;
};

class ReduceLrOnPlateau {
 public:
  // Throws std::invalid_argument naming a bad option (mode, factor, patience, ...).
  ReduceLrOnPlateau(double initial_lr, const PlateauOptions& options = {});

  // Records one epoch's metric; returns the learning rate to use from now on.
  double Step(double metric);

  double lr() const { return lr_; }
  double best() const { return best_; }
  int num_bad_epochs() const { return num_bad_epochs_; }
  int cooldown_counter() const { return cooldown_counter_; }
  int num_reductions() const { return num_reductions_; }
  const PlateauOptions& options() const { return options_; }

  // Checkpoint state (everything Step reads besides the options).
  struct State {
    double lr = 0, best = 0;
    int num_bad_epochs = 0, cooldown_counter = 0, num_reductions = 0;
  };
  State state() const;
  void set_state(const State& state);

 private:
  bool IsBetter(double metric) const;

  PlateauOptions options_;
  double lr_;
  double best_;
  int num_bad_epochs_ = 0;
  int cooldown_counter_ = 0;
  int num_reductions_ = 0;
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
