// Finite-difference gradient checks for nn modules (double precision, hmloco_nn_f64).
//
// The scalar probed is L = sum(R .* Forward(x)) with a fixed random R, so dL/dy = R is fed to
// Backward. Each gradient (the input's and every parameter's) is compared with central
// differences (L(v + h) - L(v - h)) / 2h as one tensor: rel = ||analytic - numeric|| /
// max(||analytic|| + ||numeric||, 1e-12). With h = 1e-6 in double the truncation error is
// O(h^2 |L'''|) ~ 1e-12 and the rounding error O(eps |L| / h) ~ 1e-10, so smooth ops reach
// rel ~ 1e-9; the tests bound it at 1e-6.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "policy/nn/module.h"
#include "policy/nn/random.h"

namespace hmloco::nn::testing {

struct GradError {
  std::string name;      // "input" or the parameter name
  double rel_error = 0;  // tensor-wise relative error
  double analytic_norm = 0;
};

inline Matrix RandomMatrix(int rows, int cols, std::mt19937_64& rng, double scale = 1.0) {
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = scale * StandardNormal(rng);
  return m;
}

inline double RelError(const Matrix& a, const Matrix& b) {
  return (a - b).norm() / std::max(a.norm() + b.norm(), 1e-12);
}

inline double ProbeLoss(Module& m, const Matrix& x, const Matrix& r) {
  return m.Forward(x).cwiseProduct(r).sum();
}

// Gradient errors of the input and each parameter of m at x.
inline std::vector<GradError> CheckGradients(Module& m, const Matrix& x, uint64_t seed = 7,
                                             double h = 1e-6) {
  std::mt19937_64 rng(seed);
  const Matrix y = m.Forward(x);
  const Matrix r = RandomMatrix(static_cast<int>(y.rows()), static_cast<int>(y.cols()), rng);
  m.ZeroGrad();
  m.Forward(x);
  const Matrix grad_x = m.Backward(r);
  std::vector<GradError> errors;

  Matrix xp = x;
  Matrix num_x(x.rows(), x.cols());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double v = xp.data()[i];
    xp.data()[i] = v + h;
    const double lp = ProbeLoss(m, xp, r);
    xp.data()[i] = v - h;
    const double lm = ProbeLoss(m, xp, r);
    xp.data()[i] = v;
    num_x.data()[i] = (lp - lm) / (2 * h);
  }
  errors.push_back({"input", RelError(grad_x, num_x), grad_x.norm()});

  for (Param& p : m.Parameters()) {
    Matrix num(p.value->rows(), p.value->cols());
    for (Eigen::Index i = 0; i < p.value->size(); ++i) {
      const double v = p.value->data()[i];
      p.value->data()[i] = v + h;
      const double lp = ProbeLoss(m, x, r);
      p.value->data()[i] = v - h;
      const double lm = ProbeLoss(m, x, r);
      p.value->data()[i] = v;
      num.data()[i] = (lp - lm) / (2 * h);
    }
    errors.push_back({p.name, RelError(*p.grad, num), p.grad->norm()});
  }
  return errors;
}

// Asserts every gradient of m at x is within bound and not identically zero.
inline void ExpectGradientsMatch(Module& m, const Matrix& x, double bound) {
  for (const GradError& e : CheckGradients(m, x)) {
    EXPECT_LT(e.rel_error, bound) << m.TypeName() << " gradient of " << e.name;
    EXPECT_GT(e.analytic_norm, 0.0) << m.TypeName() << " gradient of " << e.name << " is zero";
  }
}

}  // namespace hmloco::nn::testing
