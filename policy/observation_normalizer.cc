#include "policy/observation_normalizer.h"

#include <stdexcept>

namespace hmloco {

ObservationNormalizer::ObservationNormalizer(int dim, double epsilon, double clip)
    : mean_(Eigen::VectorXd::Zero(dim)),
      var_(Eigen::VectorXd::Ones(dim)),
      epsilon_(epsilon),
      clip_(clip) {}

void ObservationNormalizer::Update(const Eigen::MatrixXf& batch) {
  const double n = static_cast<double>(batch.cols());
  if (n == 0) return;
  const Eigen::MatrixXd x = batch.cast<double>();
  const Eigen::VectorXd batch_mean = x.rowwise().mean();
  const Eigen::VectorXd batch_var =
      (x.colwise() - batch_mean).array().square().rowwise().sum() / n;
  const double total = count_ + n;
  const Eigen::VectorXd delta = batch_mean - mean_;
  if (count_ == 0.0) {
    mean_ = batch_mean;
    var_ = batch_var;
  } else {
    mean_ += delta * (n / total);
    var_ = (var_ * count_ + batch_var * n + delta.array().square().matrix() * (count_ * n / total)) /
           total;
  }
  count_ = total;
}

void ObservationNormalizer::Normalize(const Eigen::MatrixXf& x, Eigen::MatrixXf* out) const {
  const Eigen::ArrayXf mean = mean_.cast<float>().array();
  const Eigen::ArrayXf inv_std = (var_.array() + epsilon_).rsqrt().cast<float>();
  const float c = static_cast<float>(clip_);
  out->resize(x.rows(), x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    out->col(j) = ((x.col(j).array() - mean) * inv_std).cwiseMax(-c).cwiseMin(c).matrix();
  }
}

void ObservationNormalizer::SetState(const Eigen::VectorXd& mean, const Eigen::VectorXd& var,
                                     double count) {
  if (mean.size() != var.size()) throw std::invalid_argument("normalizer: mean/var size differ");
  mean_ = mean;
  var_ = var;
  count_ = count;
}

}  // namespace hmloco
