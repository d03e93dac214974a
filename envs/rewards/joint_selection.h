// Which joints a term reads: all of them, or the ones named by patterns resolved once at
// construction into indices, so the step path only walks an index list.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace hmloco {

// Indices (ascending, unique) of the joints whose names match any of the comma-separated
// patterns. A pattern containing '*', '?' or '[' is a glob matched against the whole name;
// any other pattern matches as a substring ("hip_yaw" matches "left_hip_yaw_joint"). Throws
// ConfigError(path, ...) for an empty list or a pattern that matches no joint.
std::vector<int> SelectJoints(const std::string& patterns,
                              const std::vector<std::string>& joint_names, const std::string& path);

class JointSubset {
 public:
  // Every joint of the vectors it is applied to.
  JointSubset() = default;
  explicit JointSubset(std::vector<int> indices) : all_(false), indices_(std::move(indices)) {}

  bool all() const { return all_; }
  const std::vector<int>& indices() const { return indices_; }

  // sum_i f(i) over the subset; `size` is the joint count of the vectors f reads.
  template <typename F>
  double Sum(Eigen::Index size, F f) const {
    double sum = 0.0;
    if (all_) {
      for (Eigen::Index i = 0; i < size; ++i) sum += f(i);
    } else {
      for (int i : indices_) sum += f(i);
    }
    return sum;
  }
  double SumSquares(const Eigen::VectorXd& v) const {
    if (all_) return v.squaredNorm();
    return Sum(v.size(), [&v](Eigen::Index i) { return v[i] * v[i]; });
  }
  double SumAbs(const Eigen::VectorXd& v) const {
    if (all_) return v.lpNorm<1>();
    return Sum(v.size(), [&v](Eigen::Index i) { return std::abs(v[i]); });
  }

 private:
  bool all_ = true;
  std::vector<int> indices_;
};

}  // namespace hmloco
