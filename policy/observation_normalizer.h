// Empirical observation normalization (running mean and variance over every sample seen,
// merged batch-wise with Chan's parallel update); saved with the policy and applied at inference.
// Statistics are kept in double so that millions of merged samples do not lose precision; the
// float copies used by Normalize are refreshed on every change, so normalizing never allocates.
// In a data-parallel job a MomentsReducer turns each rank's batch moments into the job's, so
// every rank merges the same statistics (rl/distributed.h).
#pragma once

#include <Eigen/Core>
#include <functional>

namespace hmloco {

// Count, mean and sum of squared deviations (M2) of a batch of samples.
struct BatchMoments {
  double count = 0.0;
  Eigen::VectorXd mean, m2;  // (dim)
};

// Replaces a batch's moments by those of the union of the batches of every process that calls it
// at the same point (a collective operation).
using MomentsReducer = std::function<void(BatchMoments*)>;

class ObservationNormalizer {
 public:
  ObservationNormalizer() = default;
  explicit ObservationNormalizer(int dim, double epsilon = 1e-2, double clip = 5.0);

  int dim() const { return static_cast<int>(mean_.size()); }
  // Merges the statistics of a batch (dim x batch), reduced first when a reducer is set (then
  // every process of the job must call it, even with an empty batch). Allocation-free after the
  // first call.
  void Update(const Eigen::Ref<const Eigen::MatrixXf>& batch);
  // Chan's parallel merge of a batch's moments into the statistics.
  void Merge(const BatchMoments& batch);
  void set_moments_reducer(MomentsReducer reducer) { reducer_ = std::move(reducer); }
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
  BatchMoments batch_;  // Update scratch
  MomentsReducer reducer_;
};

// The moments of the columns of `batch` (dim x n): two passes in double for an exact variance.
void ComputeMoments(const Eigen::Ref<const Eigen::MatrixXf>& batch, BatchMoments* out);

}  // namespace hmloco
