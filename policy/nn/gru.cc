#include "policy/nn/gru.h"

#include <cmath>
#include <stdexcept>

#include "policy/nn/init.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {
namespace {

template <typename Derived>
auto Sigmoid(const Eigen::ArrayBase<Derived>& a) {
  return Scalar(1) / (Scalar(1) + (-a).exp());
}

}  // namespace

GruCell::GruCell(int input_dim, int hidden_dim, std::mt19937_64& rng) : hidden_(hidden_dim) {
  if (input_dim <= 0 || hidden_dim <= 0) {
    throw std::invalid_argument(
        "GruCell: dimensions must be positive, got input=" + std::to_string(input_dim) +
        " hidden=" + std::to_string(hidden_dim));
  }
  const int g = 3 * hidden_dim;
  const double bound = 1.0 / std::sqrt(static_cast<double>(hidden_dim));
  weight_ih_.resize(g, input_dim);
  weight_hh_.resize(g, hidden_dim);
  bias_ih_.resize(g, 1);
  bias_hh_.resize(g, 1);
  FillUniform(weight_ih_, bound, rng);
  FillUniform(weight_hh_, bound, rng);
  FillUniform(bias_ih_, bound, rng);
  FillUniform(bias_hh_, bound, rng);
  weight_ih_grad_.setZero(g, input_dim);
  weight_hh_grad_.setZero(g, hidden_dim);
  bias_ih_grad_.setZero(g, 1);
  bias_hh_grad_.setZero(g, 1);
}

void GruCell::Begin(int steps, const ConstMatrixRef& h0) {
  if (steps <= 0 || h0.rows() != hidden_) {
    throw std::invalid_argument(
        "GruCell::Begin: need steps > 0 and h0 with " + std::to_string(hidden_) +
        " rows, got steps=" + std::to_string(steps) + " rows=" + std::to_string(h0.rows()));
  }
  steps_ = steps;
  batch_ = static_cast<int>(h0.cols());
  const Eigen::Index cols = static_cast<Eigen::Index>(steps) * batch_;
  x_.resize(input_dim(), cols);
  h_.resize(hidden_, cols + batch_);
  h_.leftCols(batch_) = h0;
  r_.resize(hidden_, cols);
  z_.resize(hidden_, cols);
  n_.resize(hidden_, cols);
  ghn_.resize(hidden_, cols);
  gh_.resize(3 * hidden_, batch_);
}

void GruCell::Gates(int t, const ConstMatrixRef& gi) {
  const int H = hidden_, B = batch_;
  const Eigen::Index c0 = static_cast<Eigen::Index>(t) * B;
  auto h_prev = h_.middleCols(c0, B);
  gh_.noalias() = weight_hh_ * h_prev;
  gh_.colwise() += bias_hh_.col(0);
  auto r = r_.middleCols(c0, B);
  auto z = z_.middleCols(c0, B);
  auto n = n_.middleCols(c0, B);
  auto ghn = ghn_.middleCols(c0, B);
  r.array() = Sigmoid(gi.topRows(H).array() + gh_.topRows(H).array());
  z.array() = Sigmoid(gi.middleRows(H, H).array() + gh_.middleRows(H, H).array());
  ghn = gh_.bottomRows(H);
  n.array() = (gi.bottomRows(H).array() + r.array() * ghn.array()).tanh();
  h_.middleCols(c0 + B, B).array() = n.array() + z.array() * (h_prev.array() - n.array());
}

Matrix::ConstColsBlockXpr GruCell::ForwardStep(int t, const ConstMatrixRef& x_t) {
  if (t < 0 || t >= steps_ || x_t.rows() != input_dim() || x_t.cols() != batch_) {
    throw std::invalid_argument(
        "GruCell::ForwardStep: step " + std::to_string(t) + " of " + std::to_string(steps_) +
        " with input (" + std::to_string(x_t.rows()) + " x " + std::to_string(x_t.cols()) +
        "), expected (" + std::to_string(input_dim()) + " x " + std::to_string(batch_) + ")");
  }
  const Eigen::Index c0 = static_cast<Eigen::Index>(t) * batch_;
  x_.middleCols(c0, batch_) = x_t;
  gi_.resize(3 * hidden_, batch_);
  gi_.noalias() = weight_ih_ * x_t;
  gi_.colwise() += bias_ih_.col(0);
  Gates(t, gi_);
  return output(t);
}

Matrix::ConstColsBlockXpr GruCell::ForwardSequence(const ConstMatrixRef& x, int steps,
                                                   const ConstMatrixRef& h0) {
  Begin(steps, h0);
  if (x.rows() != input_dim() || x.cols() != x_.cols()) {
    throw std::invalid_argument("GruCell::ForwardSequence: input (" + std::to_string(x.rows()) +
                                " x " + std::to_string(x.cols()) + "), expected (" +
                                std::to_string(input_dim()) + " x " + std::to_string(x_.cols()) +
                                ")");
  }
  x_ = x;
  gi_.resize(3 * hidden_, x_.cols());
  gi_.noalias() = weight_ih_ * x_;
  gi_.colwise() += bias_ih_.col(0);
  for (int t = 0; t < steps; ++t) {
    Gates(t, gi_.middleCols(static_cast<Eigen::Index>(t) * batch_, batch_));
  }
  return outputs();
}

Matrix::ConstColsBlockXpr GruCell::outputs() const {
  return h_.middleCols(batch_, static_cast<Eigen::Index>(steps_) * batch_);
}

Matrix::ConstColsBlockXpr GruCell::output(int t) const {
  return h_.middleCols(static_cast<Eigen::Index>(t + 1) * batch_, batch_);
}

Matrix::ConstColsBlockXpr GruCell::final_state() const {
  return h_.middleCols(static_cast<Eigen::Index>(steps_) * batch_, batch_);
}

const Matrix& GruCell::Backward(const ConstMatrixRef& grad_out, const Matrix* grad_final) {
  const int H = hidden_, B = batch_;
  const Eigen::Index cols = static_cast<Eigen::Index>(steps_) * B;
  if (grad_out.rows() != H || grad_out.cols() != cols) {
    throw std::invalid_argument("GruCell::Backward: gradient (" + std::to_string(grad_out.rows()) +
                                " x " + std::to_string(grad_out.cols()) + "), expected (" +
                                std::to_string(H) + " x " + std::to_string(cols) + ")");
  }
  dgi_.resize(3 * H, cols);
  dgh_.resize(3 * H, cols);
  if (grad_final != nullptr) {
    dh_ = *grad_final;
  } else {
    dh_.setZero(H, B);
  }
  for (int t = steps_ - 1; t >= 0; --t) {
    const Eigen::Index c0 = static_cast<Eigen::Index>(t) * B;
    dh_ += grad_out.middleCols(c0, B);
    const auto r = r_.middleCols(c0, B).array();
    const auto z = z_.middleCols(c0, B).array();
    const auto n = n_.middleCols(c0, B).array();
    const auto ghn = ghn_.middleCols(c0, B).array();
    const auto h_prev = h_.middleCols(c0, B).array();
    const auto dh = dh_.array();
    auto dgi = dgi_.middleCols(c0, B);
    auto dgh = dgh_.middleCols(c0, B);
    // dn = dh (1 - z); pre-activation of n: dn (1 - n^2).
    dgi.bottomRows(H).array() = dh * (Scalar(1) - z) * (Scalar(1) - n * n);
    dgh.bottomRows(H).array() = dgi.bottomRows(H).array() * r;
    dgi.middleRows(H, H).array() = dh * (h_prev - n) * z * (Scalar(1) - z);
    dgi.topRows(H).array() = dgi.bottomRows(H).array() * ghn * r * (Scalar(1) - r);
    dgh.topRows(2 * H) = dgi.topRows(2 * H);
    dh_.array() *= z;
    dh_.noalias() += weight_hh_.transpose() * dgh;
  }
  grad_h0_ = dh_;
  weight_hh_grad_.noalias() += dgh_ * h_.leftCols(cols).transpose();
  bias_hh_grad_ += dgh_.rowwise().sum();
  weight_ih_grad_.noalias() += dgi_ * x_.transpose();
  bias_ih_grad_ += dgi_.rowwise().sum();
  grad_x_.resize(input_dim(), cols);
  grad_x_.noalias() = weight_ih_.transpose() * dgi_;
  return grad_x_;
}

void GruCell::Step(const ConstMatrixRef& x, MatrixRef h) {
  const int H = hidden_;
  step_gi_.resize(3 * H, x.cols());
  step_gh_.resize(3 * H, x.cols());
  step_gi_.noalias() = weight_ih_ * x;
  step_gi_.colwise() += bias_ih_.col(0);
  step_gh_.noalias() = weight_hh_ * h;
  step_gh_.colwise() += bias_hh_.col(0);
  auto r = step_gi_.topRows(H).array();
  auto z = step_gi_.middleRows(H, H).array();
  auto n = step_gi_.bottomRows(H).array();
  r = Sigmoid(r + step_gh_.topRows(H).array());
  z = Sigmoid(z + step_gh_.middleRows(H, H).array());
  n = (n + r * step_gh_.bottomRows(H).array()).tanh();
  h.array() = n + z * (h.array() - n);
}

std::vector<Param> GruCell::Parameters(const std::string& suffix) {
  const int gates = 3 * hidden_;
  return {{"weight_ih" + suffix, &weight_ih_, &weight_ih_grad_},  // (3H, in) as PyTorch's
          {"weight_hh" + suffix, &weight_hh_, &weight_hh_grad_},
          {"bias_ih" + suffix, &bias_ih_, &bias_ih_grad_, {gates}},
          {"bias_hh" + suffix, &bias_hh_, &bias_hh_grad_, {gates}}};
}

void GruCell::ZeroGrad() {
  weight_ih_grad_.setZero();
  weight_hh_grad_.setZero();
  bias_ih_grad_.setZero();
  bias_hh_grad_.setZero();
}

Gru::Gru(int input_dim, int hidden_dim, int num_layers, std::mt19937_64& rng) {
  if (num_layers <= 0) {
    throw std::invalid_argument("Gru: num_layers must be positive, got " +
                                std::to_string(num_layers));
  }
  layers_.reserve(num_layers);
  for (int l = 0; l < num_layers; ++l) {
    layers_.emplace_back(l == 0 ? input_dim : hidden_dim, hidden_dim, rng);
  }
}

void Gru::Begin(int steps, const ConstMatrixRef& h0) {
  const int H = hidden_dim();
  if (h0.rows() != state_dim()) {
    throw std::invalid_argument("Gru::Begin: h0 has " + std::to_string(h0.rows()) +
                                " rows, expected " + std::to_string(state_dim()));
  }
  for (int l = 0; l < num_layers(); ++l) layers_[l].Begin(steps, h0.middleRows(l * H, H));
}

Matrix::ConstColsBlockXpr Gru::ForwardStep(int t, const ConstMatrixRef& x_t) {
  layers_[0].ForwardStep(t, x_t);
  for (int l = 1; l < num_layers(); ++l) layers_[l].ForwardStep(t, layers_[l - 1].output(t));
  return layers_.back().output(t);
}

Matrix::ConstColsBlockXpr Gru::ForwardSequence(const ConstMatrixRef& x, int steps,
                                               const ConstMatrixRef& h0) {
  const int H = hidden_dim();
  if (h0.rows() != state_dim()) {
    throw std::invalid_argument("Gru::ForwardSequence: h0 has " + std::to_string(h0.rows()) +
                                " rows, expected " + std::to_string(state_dim()));
  }
  layers_[0].ForwardSequence(x, steps, h0.topRows(H));
  for (int l = 1; l < num_layers(); ++l) {
    layers_[l].ForwardSequence(layers_[l - 1].outputs(), steps, h0.middleRows(l * H, H));
  }
  return outputs();
}

const Matrix& Gru::final_state() {
  const int H = hidden_dim();
  final_state_.resize(state_dim(), layers_.front().batch());
  for (int l = 0; l < num_layers(); ++l) {
    final_state_.middleRows(l * H, H) = layers_[l].final_state();
  }
  return final_state_;
}

const Matrix& Gru::Backward(const ConstMatrixRef& grad_out, const Matrix* grad_final) {
  const int H = hidden_dim();
  grad_h0_.resize(state_dim(), layers_.front().batch());
  const Matrix* grad = nullptr;
  for (int l = num_layers() - 1; l >= 0; --l) {
    const Matrix* final_l = nullptr;
    if (grad_final != nullptr) {
      grad_final_ = grad_final->middleRows(l * H, H);
      final_l = &grad_final_;
    }
    grad = l == num_layers() - 1 ? &layers_[l].Backward(grad_out, final_l)
                                 : &layers_[l].Backward(*grad, final_l);
    grad_h0_.middleRows(l * H, H) = layers_[l].grad_h0();
  }
  return *grad;
}

Eigen::Block<Matrix> Gru::Step(const ConstMatrixRef& x, Matrix* state) {
  const int H = hidden_dim();
  if (state->rows() != state_dim() || state->cols() != x.cols() || x.rows() != input_dim()) {
    throw std::invalid_argument(
        "Gru::Step: input (" + std::to_string(x.rows()) + " x " + std::to_string(x.cols()) +
        ") and state (" + std::to_string(state->rows()) + " x " + std::to_string(state->cols()) +
        "), expected (" + std::to_string(input_dim()) + " x B) and (" +
        std::to_string(state_dim()) + " x B)");
  }
  layers_[0].Step(x, state->topRows(H));
  for (int l = 1; l < num_layers(); ++l) {
    layers_[l].Step(state->middleRows((l - 1) * H, H), state->middleRows(l * H, H));
  }
  return state->middleRows((num_layers() - 1) * H, H);
}

std::vector<Param> Gru::Parameters() {
  std::vector<Param> params;
  for (int l = 0; l < num_layers(); ++l) {
    for (Param& p : layers_[l].Parameters("_l" + std::to_string(l))) params.push_back(p);
  }
  return params;
}

void Gru::ZeroGrad() {
  for (GruCell& layer : layers_) layer.ZeroGrad();
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
