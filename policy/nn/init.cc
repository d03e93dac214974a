#include "policy/nn/init.h"

#include <Eigen/QR>

#include "policy/nn/random.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

void FillOrthogonal(Matrix& w, double gain, std::mt19937_64& rng) {
  const Eigen::Index rows = w.rows(), cols = w.cols();
  if (rows == 0 || cols == 0) return;
  // QR of a tall Gaussian matrix (tall x small) in double, whatever the library's Scalar.
  const bool wide = rows < cols;
  const Eigen::Index tall = wide ? cols : rows, small = wide ? rows : cols;
  Eigen::MatrixXd a(rows, cols);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = StandardNormal(rng);
  Eigen::MatrixXd t = wide ? Eigen::MatrixXd(a.transpose()) : a;  // (tall x small)
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(t);
  Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(tall, small);
  const Eigen::MatrixXd r = qr.matrixQR().topRows(small).triangularView<Eigen::Upper>();
  for (Eigen::Index j = 0; j < small; ++j) {
    if (r(j, j) < 0) q.col(j) = -q.col(j);
  }
  q *= gain;
  if (wide) {
    w = q.transpose().cast<Scalar>();
  } else {
    w = q.cast<Scalar>();
  }
}

void InitOrthogonal(Linear& layer, double gain, std::mt19937_64& rng) {
  FillOrthogonal(layer.weight(), gain, rng);
  layer.bias().setZero();
}

void FillUniform(Matrix& m, double bound, std::mt19937_64& rng) {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    m.data()[i] = static_cast<Scalar>(Uniform(-bound, bound, rng));
  }
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
