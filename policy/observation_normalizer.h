// Empirical observation normalization (running mean and variance over every sample seen,
// merged batch-wise with Chan's parallel update); saved with the policy and applied at inference.
// Statistics are kept in double so that millions of merged samples do not lose precision; the
// float copies used by Normalize are refreshed on every change, so normalizing never allocates.
#pragma once

#include <Eigen/Core>

namespace hmloco {

class ObservationNormalizer {
 public:
  ObservationNormalizer() = default;
  explicit ObservationNormalizer(int dim, double epsilon = 1e-2, double clip = 5.0);

  int dim() const { return static_cast<int>(mean_.size()); }
  // Merges the statistics of a batch (dim x batch). Allocation-free after the first call.
  void Update(const Eigen::Ref<const Eigen::MatrixXf>& batch);
  // out = clip((x - mean) / sqrt(var + eps), -clip, clip), column-wise; `out` is resized to x's
  // shape (no allocation when it already has it) and may be the same matrix as x.
  void Normalize(const Eigen::Ref<const Eigen::MatrixXf>& x, Eigen::MatrixXf* out) const;

  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& var() const { return var_; }
  double count() const { return count_; }
  double epsilon() const { return epsilon_; }
  double clip() const { return clip_; }
  // For loading from a checkpoint; throws std::invalid_argument on a size mismatch.
  void SetState(const Eigen::VectorXd& mean, const Eigen::VectorXd& var, double count);

 private:
  void RefreshFloatStats();

  Eigen::VectorXd mean_, var_;  // (dim)
  double count_ = 0.0;
  double epsilon_ = 1e-2;
  double clip_ = 5.0;
  Eigen::ArrayXf mean_f_, inv_std_f_;      // (dim) float copies for Normalize
  Eigen::VectorXd batch_mean_, batch_m2_;  // (dim) Update scratch
};

}  // namespace hmloco
