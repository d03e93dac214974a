#include "rl/rollout_storage.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

#include "rl/gae.h"

namespace hmloco::rl {
namespace {

void CheckShape(const char* what, Eigen::Index rows, Eigen::Index cols, Eigen::Index want_rows,
                Eigen::Index want_cols) {
  if (rows != want_rows || cols != want_cols) {
    throw std::invalid_argument(std::string("RolloutStorage: ") + what + " is " +
                                std::to_string(rows) + "x" + std::to_string(cols) + ", expected " +
                                std::to_string(want_rows) + "x" + std::to_string(want_cols));
  }
}

// out.col(j) = src.col(indices[j]); parallel over columns for large minibatches.
void GatherColumns(const Eigen::MatrixXf& src, const int* indices, int count,
                   Eigen::MatrixXf* out) {
  out->resize(src.rows(), count);
  const Eigen::Index rows = src.rows();
  const float* s = src.data();
  float* o = out->data();
#pragma omp parallel for schedule(static) if (count * rows > 65536)
  for (int j = 0; j < count; ++j) {
    std::copy_n(s + static_cast<Eigen::Index>(indices[j]) * rows, rows, o + j * rows);
  }
}

void GatherScalars(const Eigen::MatrixXf& src, const int* indices, int count,
                   Eigen::MatrixXf* out) {
  out->resize(1, count);
  const float* s = src.data();
  float* o = out->data();
  for (int j = 0; j < count; ++j) o[j] = s[indices[j]];
}

}  // namespace

RolloutStorage::RolloutStorage(int num_envs, int num_steps, int actor_obs_dim, int critic_obs_dim,
                               int action_dim)
    : num_envs_(num_envs), num_steps_(num_steps) {
  if (num_envs <= 0 || num_steps <= 0 || actor_obs_dim <= 0 || critic_obs_dim <= 0 ||
      action_dim <= 0) {
    throw std::invalid_argument("RolloutStorage: every dimension must be positive");
  }
  const Eigen::Index n = static_cast<Eigen::Index>(num_envs) * num_steps;
  actor_obs_.setZero(actor_obs_dim, n);
  critic_obs_.setZero(critic_obs_dim, n);
  actions_.setZero(action_dim, n);
  action_mean_.setZero(action_dim, n);
  for (Eigen::MatrixXf* m :
       {&log_prob_, &values_, &rewards_, &dones_, &time_outs_, &advantages_, &returns_}) {
    m->setZero(num_envs, num_steps);
  }
}

void RolloutStorage::RecordPolicyStep(const Eigen::MatrixXf& actor_obs,
                                      const Eigen::MatrixXf& critic_obs,
                                      const Eigen::MatrixXf& actions,
                                      const Eigen::MatrixXf& action_mean,
                                      const Eigen::MatrixXf& log_prob,
                                      const Eigen::MatrixXf& values) {
  if (full()) throw std::logic_error("RolloutStorage: rollout is full; call Clear()");
  CheckShape("actor_obs", actor_obs.rows(), actor_obs.cols(), actor_obs_.rows(), num_envs_);
  CheckShape("critic_obs", critic_obs.rows(), critic_obs.cols(), critic_obs_.rows(), num_envs_);
  CheckShape("actions", actions.rows(), actions.cols(), actions_.rows(), num_envs_);
  CheckShape("action_mean", action_mean.rows(), action_mean.cols(), actions_.rows(), num_envs_);
  CheckShape("log_prob", log_prob.rows(), log_prob.cols(), 1, num_envs_);
  CheckShape("values", values.rows(), values.cols(), 1, num_envs_);
  const Eigen::Index c0 = static_cast<Eigen::Index>(step_) * num_envs_;
  actor_obs_.middleCols(c0, num_envs_) = actor_obs;
  critic_obs_.middleCols(c0, num_envs_) = critic_obs;
  actions_.middleCols(c0, num_envs_) = actions;
  action_mean_.middleCols(c0, num_envs_) = action_mean;
  log_prob_.col(step_) = log_prob.transpose();
  values_.col(step_) = values.transpose();
}

void RolloutStorage::RecordEnvStep(const Eigen::VectorXf& rewards, const Eigen::VectorXf& dones,
                                   const Eigen::VectorXf& time_outs) {
  if (full()) throw std::logic_error("RolloutStorage: rollout is full; call Clear()");
  CheckShape("rewards", rewards.size(), 1, num_envs_, 1);
  CheckShape("dones", dones.size(), 1, num_envs_, 1);
  CheckShape("time_outs", time_outs.size(), 1, num_envs_, 1);
  rewards_.col(step_) = rewards;
  dones_.col(step_) = dones;
  time_outs_.col(step_) = time_outs;
  ++step_;
}

void RolloutStorage::ComputeReturns(const Eigen::MatrixXf& last_values, float gamma, float lambda,
                                    bool normalize_advantages) {
  if (!full()) throw std::logic_error("RolloutStorage: ComputeReturns before the rollout is full");
  CheckShape("last_values", last_values.rows(), last_values.cols(), 1, num_envs_);
  ComputeGae(rewards_, values_, dones_, time_outs_, last_values.row(0).transpose(), gamma, lambda,
             &advantages_, &returns_);
  if (normalize_advantages) rl::NormalizeAdvantages(&advantages_);
}

void RolloutStorage::NormalizeAdvantages(double mean, double std) {
  rl::NormalizeAdvantages(&advantages_, mean, std);
}

void RolloutStorage::ShuffledIndices(std::mt19937_64& rng, std::vector<int>* perm) const {
  perm->resize(num_samples());
  std::iota(perm->begin(), perm->end(), 0);
  std::shuffle(perm->begin(), perm->end(), rng);
}

void RolloutStorage::Gather(const int* indices, int count, Minibatch* out) const {
  GatherColumns(actor_obs_, indices, count, &out->actor_obs);
  GatherColumns(critic_obs_, indices, count, &out->critic_obs);
  GatherColumns(actions_, indices, count, &out->actions);
  GatherColumns(action_mean_, indices, count, &out->old_action_mean);
  GatherScalars(log_prob_, indices, count, &out->old_log_prob);
  GatherScalars(values_, indices, count, &out->old_values);
  GatherScalars(returns_, indices, count, &out->returns);
  GatherScalars(advantages_, indices, count, &out->advantages);
}

}  // namespace hmloco::rl
