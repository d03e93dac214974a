#include "policy/nn/lr_schedule.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

ReduceLrOnPlateau::ReduceLrOnPlateau(double initial_lr, const PlateauOptions& options)
    : options_(options), lr_(initial_lr) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("ReduceLrOnPlateau: " + what);
  };
  if (options.mode != "min" && options.mode != "max")
    fail("mode must be min or max, got '" + options.mode + "'");
  if (options.threshold_mode != "rel" && options.threshold_mode != "abs") {
    fail("threshold_mode must be rel or abs, got '" + options.threshold_mode + "'");
  }
  if (!(options.factor > 0.0 && options.factor < 1.0)) {
    fail("factor must be in (0, 1), got " + std::to_string(options.factor));
  }
  if (options.patience < 0) fail("patience must be >= 0, got " + std::to_string(options.patience));
  if (options.cooldown < 0) fail("cooldown must be >= 0, got " + std::to_string(options.cooldown));
  if (options.threshold < 0.0)
    fail("threshold must be >= 0, got " + std::to_string(options.threshold));
  if (!(initial_lr > 0.0)) fail("initial lr must be positive, got " + std::to_string(initial_lr));
  if (options.min_lr < 0.0) fail("min_lr must be >= 0, got " + std::to_string(options.min_lr));
  best_ = options.mode == "min" ? std::numeric_limits<double>::infinity()
                                : -std::numeric_limits<double>::infinity();
}

bool ReduceLrOnPlateau::IsBetter(double metric) const {
  const bool rel = options_.threshold_mode == "rel";
  if (options_.mode == "min") {
    return rel ? metric < best_ * (1.0 - options_.threshold) : metric < best_ - options_.threshold;
  }
  return rel ? metric > best_ * (1.0 + options_.threshold) : metric > best_ + options_.threshold;
}

double ReduceLrOnPlateau::Step(double metric) {
  if (IsBetter(metric)) {
    best_ = metric;
    num_bad_epochs_ = 0;
  } else {
    ++num_bad_epochs_;
  }
  if (cooldown_counter_ > 0) {
    --cooldown_counter_;
    num_bad_epochs_ = 0;
  }
  if (num_bad_epochs_ > options_.patience) {
    const double new_lr = std::max(lr_ * options_.factor, options_.min_lr);
    if (lr_ - new_lr > options_.eps) {
      lr_ = new_lr;
      ++num_reductions_;
    }
    cooldown_counter_ = options_.cooldown;
    num_bad_epochs_ = 0;
  }
  return lr_;
}

ReduceLrOnPlateau::State ReduceLrOnPlateau::state() const {
  return {lr_, best_, num_bad_epochs_, cooldown_counter_, num_reductions_};
}

void ReduceLrOnPlateau::set_state(const State& s) {
  lr_ = s.lr;
  best_ = s.best;
  num_bad_epochs_ = s.num_bad_epochs;
  cooldown_counter_ = s.cooldown_counter;
  num_reductions_ = s.num_reductions;
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
