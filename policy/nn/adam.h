// Adam and AdamW (decoupled weight decay, Loshchilov & Hutter), matching torch.optim.Adam /
// AdamW:
//   m = b1 m + (1 - b1) g,  v = b2 v + (1 - b2) g^2,
//   p -= lr * (m / (1 - b1^t)) / (sqrt(v / (1 - b2^t)) + eps),
// with weight decay either added to the gradient (Adam: g += wd p) or applied to the parameter
// before the step (AdamW: p *= 1 - lr wd).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

struct AdamOptions {
  double lr = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double eps = 1e-8;
  double weight_decay = 0.0;
  bool decoupled_weight_decay = false;  // true: AdamW
};

class Adam {
 public:
  // The parameters' value and grad matrices must outlive the optimizer.
  explicit Adam(std::vector<Param> params, const AdamOptions& options = {});
  virtual ~Adam() = default;

  // One update from the current gradients (does not zero them).
  void Step();
  // Zeroes every parameter's gradient.
  void ZeroGrad();

  double learning_rate() const { return options_.lr; }
  void set_learning_rate(double lr) { options_.lr = lr; }
  const AdamOptions& options() const { return options_; }
  // "Adam" or "AdamW".
  std::string Name() const { return options_.decoupled_weight_decay ? "AdamW" : "Adam"; }

  // Number of Steps taken (t in the bias corrections); restored with the state tensors.
  int64_t step_count() const { return step_count_; }
  void set_step_count(int64_t t) { step_count_ = t; }

  // The moment estimates, named "<param>.exp_avg" and "<param>.exp_avg_sq" (PyTorch's names),
  // each shaped like its parameter, for checkpoints (optimizer_io.h).
  std::vector<std::pair<std::string, Matrix*>> StateTensors();
  const std::vector<Param>& params() const { return params_; }

 private:
  std::vector<Param> params_;
  AdamOptions options_;
  int64_t step_count_ = 0;
  std::vector<Matrix> exp_avg_;     // per param, shaped like it
  std::vector<Matrix> exp_avg_sq_;  // per param, shaped like it
};

// AdamW: Adam with decoupled weight decay (options.weight_decay; torch's default is 0.01).
class AdamW : public Adam {
 public:
  explicit AdamW(std::vector<Param> params, AdamOptions options = {.weight_decay = 0.01})
      : Adam(std::move(params), WithDecoupled(options)) {}

 private:
  static AdamOptions WithDecoupled(AdamOptions o) {
    o.decoupled_weight_decay = true;
    return o;
  }
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
