#include "policy/nn/mlp.h"

#include <stdexcept>

#include "policy/nn/activation.h"
#include "policy/nn/init.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

Mlp::Mlp(int in_dim, const std::vector<int>& hidden_dims, int out_dim,
         const std::string& activation, std::mt19937_64& rng)
    : activation_(activation) {
  if (!IsActivationName(activation)) MakeActivation(activation);  // throws, naming it
  std::vector<int> dims;
  dims.push_back(in_dim);
  dims.insert(dims.end(), hidden_dims.begin(), hidden_dims.end());
  dims.push_back(out_dim);
  for (size_t i = 0; i < dims.size(); ++i) {
    if (dims[i] <= 0) {
      throw std::invalid_argument("Mlp: layer size " + std::to_string(i) +
                                  " must be positive, got " + std::to_string(dims[i]));
    }
  }
  for (size_t i = 0; i + 1 < dims.size(); ++i) {
    linears_.push_back(&Emplace<Linear>(dims[i], dims[i + 1], rng));
    if (i + 2 < dims.size()) {
      if (auto act = MakeActivation(activation)) Add(std::move(act));
    }
  }
}

void Mlp::InitOrthogonal(double hidden_gain, double output_gain, std::mt19937_64& rng) {
  for (size_t i = 0; i < linears_.size(); ++i) {
    nn::InitOrthogonal(*linears_[i], i + 1 < linears_.size() ? hidden_gain : output_gain, rng);
  }
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
