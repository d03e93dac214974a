// Empirical observation normalization (running mean and variance over every sample seen,
// merged batch-wise with Chan's parallel update); saved with the policy and applied at inference.
#pragma once

#include <Eigen/Core>

namespace hmloco {

class ObservationNormalizer {
 public:
  ObservationNormalizer() = default;
  explicit ObservationNormalizer(int dim, double epsilon = 1e-2, double clip = 5.0);

  int dim() const { return static_cast<int>(mean_.size()); }
  // Merges the statistics of a batch (dim x batch).
  void Update(const Eigen::MatrixXf& batch);
  // out = clip((x - mean) / sqrt(var + eps)), column-wise; x and out may alias.
  void Normalize(const Eigen::MatrixXf& x, Eigen::MatrixXf* out) const;

  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& var() const { return var_; }
  double count() const { return count_; }
  double epsilon() const { return epsilon_; }
  double clip() const { return clip_; }
  // For loading from a checkpoint.
  void SetState(const Eigen::VectorXd& mean, const Eigen::VectorXd& var, double count);

 private:
  Eigen::VectorXd mean_, var_;  // (dim)
  double count_ = 0.0;
  double epsilon_ = 1e-2;
  double clip_ = 5.0;
};

}  // namespace hmloco
