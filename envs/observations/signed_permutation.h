// A signed permutation of a vector's entries: the form of every left-right mirror map
// (envs/observations/observation_mirror.h). Pure data, no MuJoCo.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hmloco {

// out[i] = sign[i] * in[source[i]]. A mirror is an involution: applying it twice is the identity.
struct SignedPermutation {
  std::vector<int> source;
  std::vector<float> sign;

  int size() const { return static_cast<int>(source.size()); }
  static SignedPermutation Identity(int n);
  static SignedPermutation Signs(const std::vector<float>& signs);  // no reordering
  // Appends `block` acting on the next block.size() entries.
  void Append(const SignedPermutation& block);
  // Column-wise: out = P in, both (size x batch); `out` must not alias `in`.
  void Apply(const Eigen::Ref<const Eigen::MatrixXf>& in, Eigen::Ref<Eigen::MatrixXf> out) const;
  bool IsInvolution() const;
};

}  // namespace hmloco
