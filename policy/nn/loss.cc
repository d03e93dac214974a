#include "policy/nn/loss.h"

#include <stdexcept>
#include <string>

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {
namespace {

void CheckShapes(const char* loss, const Matrix& pred, const Matrix& target) {
  if (pred.rows() != target.rows() || pred.cols() != target.cols() || pred.size() == 0) {
    throw std::invalid_argument(std::string(loss) + ": pred (" + std::to_string(pred.rows()) +
                                " x " + std::to_string(pred.cols()) + ") and target (" +
                                std::to_string(target.rows()) + " x " +
                                std::to_string(target.cols()) + ") differ or are empty");
  }
}

}  // namespace

double MseLoss(const Matrix& pred, const Matrix& target, Matrix* grad) {
  CheckShapes("MseLoss", pred, target);
  const Scalar inv_n = Scalar(1) / static_cast<Scalar>(pred.size());
  if (grad != nullptr) {
    grad->resize(pred.rows(), pred.cols());
    grad->array() = (pred.array() - target.array()) * (Scalar(2) * inv_n);
  }
  return static_cast<double>((pred - target).squaredNorm()) / static_cast<double>(pred.size());
}

double L1Loss(const Matrix& pred, const Matrix& target, Matrix* grad) {
  CheckShapes("L1Loss", pred, target);
  const Scalar inv_n = Scalar(1) / static_cast<Scalar>(pred.size());
  if (grad != nullptr) {
    grad->resize(pred.rows(), pred.cols());
    grad->array() = (pred.array() - target.array()).sign() * inv_n;
  }
  return static_cast<double>((pred - target).array().abs().sum()) /
         static_cast<double>(pred.size());
}

double HuberLoss(const Matrix& pred, const Matrix& target, double delta, Matrix* grad) {
  CheckShapes("HuberLoss", pred, target);
  if (!(delta > 0)) throw std::invalid_argument("HuberLoss: delta must be positive");
  const Scalar d = static_cast<Scalar>(delta);
  const Scalar inv_n = Scalar(1) / static_cast<Scalar>(pred.size());
  const auto diff = pred.array() - target.array();
  if (grad != nullptr) {
    grad->resize(pred.rows(), pred.cols());
    grad->array() = diff.cwiseMax(-d).cwiseMin(d) * inv_n;
  }
  const auto abs = diff.abs();
  const auto loss = (abs <= d).select(Scalar(0.5) * diff.square(), d * (abs - Scalar(0.5) * d));
  return static_cast<double>(loss.sum()) / static_cast<double>(pred.size());
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
