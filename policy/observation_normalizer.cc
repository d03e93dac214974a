#include "policy/observation_normalizer.h"

#include <stdexcept>
#include <string>

namespace hmloco {

ObservationNormalizer::ObservationNormalizer(int dim, double epsilon, double clip)
    : mean_(Eigen::VectorXd::Zero(dim)),
      var_(Eigen::VectorXd::Ones(dim)),
      epsilon_(epsilon),
      clip_(clip) {
  RefreshFloatStats();
}

void ComputeMoments(const Eigen::Ref<const Eigen::MatrixXf>& batch, BatchMoments* out) {
  const Eigen::Index n_cols = batch.cols();
  out->count = static_cast<double>(n_cols);
  out->mean.setZero(batch.rows());
  out->m2.setZero(batch.rows());
  if (n_cols == 0) return;
  for (Eigen::Index j = 0; j < n_cols; ++j) out->mean += batch.col(j).cast<double>();
  out->mean /= out->count;
  for (Eigen::Index j = 0; j < n_cols; ++j) {
    out->m2.array() += (batch.col(j).cast<double>() - out->mean).array().square();
  }
}

void ObservationNormalizer::Update(const Eigen::Ref<const Eigen::MatrixXf>& batch) {
  if (batch.cols() == 0 && !reducer_) return;
  if (batch.rows() != dim()) {
    throw std::invalid_argument("normalizer: batch has " + std::to_string(batch.rows()) +
                                " rows, expected " + std::to_string(dim()));
  }
  ComputeMoments(batch, &batch_);
  if (reducer_) reducer_(&batch_);
  Merge(batch_);
}

void ObservationNormalizer::Merge(const BatchMoments& batch) {
  const double n = batch.count;
  if (n == 0.0) return;
  if (batch.mean.size() != dim() || batch.m2.size() != dim()) {
    throw std::invalid_argument("normalizer: moments of dim " + std::to_string(batch.mean.size()) +
                                ", expected " + std::to_string(dim()));
  }
  if (count_ == 0.0) {
    mean_ = batch.mean;
    var_ = batch.m2 / n;
  } else {
    // Chan et al.: M2 = M2_a + M2_b + delta^2 * n_a * n_b / n.
    const double total = count_ + n;
    for (Eigen::Index i = 0; i < mean_.size(); ++i) {
      const double delta = batch.mean[i] - mean_[i];
      mean_[i] += delta * (n / total);
      var_[i] = (var_[i] * count_ + batch.m2[i] + delta * delta * (count_ * n / total)) / total;
    }
  }
  count_ += n;
  RefreshFloatStats();
}

void ObservationNormalizer::Normalize(const Eigen::Ref<const Eigen::MatrixXf>& x,
                                      Eigen::MatrixXf* out) const {
  if (x.rows() != dim()) {
    throw std::invalid_argument("normalizer: input has " + std::to_string(x.rows()) +
                                " rows, expected " + std::to_string(dim()));
  }
  const float c = static_cast<float>(clip_);
  // Resizing to the same shape is a no-op, so `out` may alias x.
  out->resize(x.rows(), x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    out->col(j) = ((x.col(j).array() - mean_f_) * inv_std_f_).cwiseMax(-c).cwiseMin(c).matrix();
  }
}

void ObservationNormalizer::SetState(const Eigen::VectorXd& mean, const Eigen::VectorXd& var,
                                     double count) {
  if (mean.size() != var.size()) throw std::invalid_argument("normalizer: mean/var size differ");
  if (mean_.size() != 0 && mean.size() != mean_.size()) {
    throw std::invalid_argument("normalizer: state has dim " + std::to_string(mean.size()) +
                                ", expected " + std::to_string(mean_.size()));
  }
  mean_ = mean;
  var_ = var;
  count_ = count;
  RefreshFloatStats();
}

void ObservationNormalizer::RefreshFloatStats() {
  mean_f_ = mean_.cast<float>().array();
  inv_std_f_ = (var_.array() + epsilon_).rsqrt().cast<float>();
}

}  // namespace hmloco
