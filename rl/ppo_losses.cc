#include "rl/ppo_losses.h"

#include <algorithm>
#include <cmath>

namespace hmloco::rl {
template <typename T>
SurrogateStats ClippedSurrogate(const Mat<T>& log_prob, const Mat<T>& old_log_prob,
                                const Mat<T>& advantages, T clip, Mat<T>* grad_log_prob) {
  const Eigen::Index batch = log_prob.cols();
  grad_log_prob->resize(1, batch);
  SurrogateStats stats;
  if (batch == 0) return stats;
  const T inv_batch = T(1) / static_cast<T>(batch);
  double loss_sum = 0.0;
  Eigen::Index clipped = 0;
  for (Eigen::Index b = 0; b < batch; ++b) {
    const T ratio = std::exp(log_prob(0, b) - old_log_prob(0, b));
    const T adv = advantages(0, b);
    const T unclipped_loss = -adv * ratio;
    const T clipped_loss = -adv * std::clamp(ratio, T(1) - clip, T(1) + clip);
    const bool outside = ratio < T(1) - clip || ratio > T(1) + clip;
    clipped += outside;
    // d ratio / d log_prob = ratio. The clipped term is constant outside the range; inside it
    // equals the unclipped one.
    const bool unclipped_active = !outside || unclipped_loss > clipped_loss;
    loss_sum += std::max(unclipped_loss, clipped_loss);
    (*grad_log_prob)(0, b) = unclipped_active ? -adv * ratio * inv_batch : T(0);
  }
  stats.loss = loss_sum / static_cast<double>(batch);
  stats.clip_fraction = static_cast<double>(clipped) / static_cast<double>(batch);
  return stats;
}

template <typename T>
double ValueLoss(const Mat<T>& values, const Mat<T>& old_values, const Mat<T>& returns, T clip,
                 bool clipped, Mat<T>* grad_values) {
  const Eigen::Index batch = values.cols();
  grad_values->resize(1, batch);
  if (batch == 0) return 0.0;
  const T scale = T(2) / static_cast<T>(batch);
  double loss_sum = 0.0;
  for (Eigen::Index b = 0; b < batch; ++b) {
    const T err = values(0, b) - returns(0, b);
    if (!clipped) {
      loss_sum += err * err;
      (*grad_values)(0, b) = scale * err;
      continue;
    }
    const T change = values(0, b) - old_values(0, b);
    const T clipped_value = old_values(0, b) + std::clamp(change, -clip, clip);
    const T clipped_err = clipped_value - returns(0, b);
    if (err * err >= clipped_err * clipped_err) {
      loss_sum += err * err;
      (*grad_values)(0, b) = scale * err;
    } else {
      loss_sum += clipped_err * clipped_err;
      // v_c depends on v only inside the clip range.
      const bool inside = change > -clip && change < clip;
      (*grad_values)(0, b) = inside ? scale * clipped_err : T(0);
    }
  }
  return loss_sum / static_cast<double>(batch);
}

#define HMLOCO_INSTANTIATE_PPO_LOSSES(T)                                                      \
  template SurrogateStats ClippedSurrogate<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&, T, \
                                              Mat<T>*);                                       \
  template double ValueLoss<T>(const Mat<T>&, const Mat<T>&, const Mat<T>&, T, bool, Mat<T>*);

HMLOCO_INSTANTIATE_PPO_LOSSES(float)
HMLOCO_INSTANTIATE_PPO_LOSSES(double)
#undef HMLOCO_INSTANTIATE_PPO_LOSSES

}  // namespace hmloco::rl
