// Scalar type and matrix aliases of the network library. Samples are columns: a batch is a
// (dim x batch) column-major matrix, so layers compute W * X.
//
// The library is compiled twice from the same sources: float (hmloco_nn_f32, used by training and
// inference) and double (hmloco_nn_f64, HMLOCO_NN_DOUBLE, used by the finite-difference gradient
// tests). The inline namespace keeps the two builds' symbols apart.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#ifdef HMLOCO_NN_DOUBLE
#define HMLOCO_NN_NAMESPACE f64
#else
#define HMLOCO_NN_NAMESPACE f32
#endif

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

#ifdef HMLOCO_NN_DOUBLE
using Scalar = double;
#else
using Scalar = float;
#endif

using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;  // (dim x batch)
using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

// A trainable tensor: value and gradient of the same shape. Parameters are held as matrices
// (a bias is (out x 1)). `name` is unique within its module ("weight", "bias", ...).
struct Param {
  std::string name;
  Matrix* value = nullptr;
  Matrix* grad = nullptr;
  // The tensor's PyTorch shape, in which files store it: a bias (out,), a convolution weight
  // (C_out, C_in, k, k); the same elements as the matrix read row-major. Empty: (rows, cols).
  std::vector<int> torch_shape = {};
  // Layer settings a file records beside the tensor (integer attributes, e.g. stride) and a
  // load compares with the layer being loaded.
  std::vector<std::pair<std::string, int>> settings = {};
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
