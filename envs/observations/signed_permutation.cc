#include "envs/observations/signed_permutation.h"

#include <stdexcept>
#include <string>

namespace hmloco {

SignedPermutation SignedPermutation::Identity(int n) {
  SignedPermutation p;
  for (int i = 0; i < n; ++i) {
    p.source.push_back(i);
    p.sign.push_back(1.0f);
  }
  return p;
}

SignedPermutation SignedPermutation::Signs(const std::vector<float>& signs) {
  SignedPermutation p = Identity(static_cast<int>(signs.size()));
  p.sign = signs;
  return p;
}

void SignedPermutation::Append(const SignedPermutation& block) {
  const int offset = size();
  for (int i = 0; i < block.size(); ++i) {
    source.push_back(offset + block.source[i]);
    sign.push_back(block.sign[i]);
  }
}

void SignedPermutation::Apply(const Eigen::Ref<const Eigen::MatrixXf>& in,
                              Eigen::Ref<Eigen::MatrixXf> out) const {
  if (in.rows() != size() || out.rows() != size() || out.cols() != in.cols()) {
    throw std::invalid_argument("SignedPermutation: (" + std::to_string(in.rows()) + " x " +
                                std::to_string(in.cols()) + ") input for a mirror of size " +
                                std::to_string(size()));
  }
  for (Eigen::Index j = 0; j < in.cols(); ++j) {
    for (int i = 0; i < size(); ++i) out(i, j) = sign[i] * in(source[i], j);
  }
}

bool SignedPermutation::IsInvolution() const {
  for (int i = 0; i < size(); ++i) {
    const int k = source[i];
    if (k < 0 || k >= size() || source[k] != i || sign[i] * sign[k] != 1.0f) return false;
  }
  return true;
}

}  // namespace hmloco
