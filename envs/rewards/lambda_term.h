// A RewardTerm backed by a callable: most terms are one expression over RobotState plus a few
// constants captured at construction.
#pragma once

#include <memory>
#include <utility>

#include "envs/rewards/reward_term.h"

namespace hmloco {

template <typename F>
class LambdaTerm final : public RewardTerm {
 public:
  explicit LambdaTerm(F f) : f_(std::move(f)) {}
  double Compute(const RobotState& state) const override { return f_(state); }

 private:
  F f_;
};

template <typename F>
std::unique_ptr<RewardTerm> MakeLambdaTerm(F f) {
  return std::make_unique<LambdaTerm<F>>(std::move(f));
}

}  // namespace hmloco
