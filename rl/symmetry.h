// Left-right symmetry in the PPO update (rsl_rl's symmetry config), as a PpoExtension:
//   data_augmentation: every minibatch gets its mirrored copy appended (observations and actions
//     mirrored, advantages, returns, old values and old log-probs repeated: the log-density of a
//     mirrored action under the mirrored policy equals the original's), so the losses see both;
//   mirror_loss_coef > 0: adds coef * mean((mu(M_o x) - M_a mu(x))^2) over the minibatch, the
//     target M_a mu(x) held fixed, i.e. the actor is pulled towards acting mirrored on mirrored
//     states.
// The adaptive learning rate keeps measuring the KL on the collected samples. The mirror maps
// come from the env (VecEnv::Mirrors), which refuses terms without a mirror rule.
#pragma once

#include "envs/observations/signed_permutation.h"
#include "rl/ppo_extension.h"

namespace hmloco::rl {

// YAML: symmetry.data_augmentation, symmetry.mirror_loss_coef. Off by default.
struct SymmetryConfig {
  bool data_augmentation = false;
  double mirror_loss_coef = 0.0;
  bool enabled() const { return data_augmentation || mirror_loss_coef > 0.0; }
  // Throws ConfigError("symmetry.<field>", ...).
  void Validate() const;
};

class SymmetryExtension : public PpoExtension {
 public:
  // The maps must fit the actor-critic's dims and be involutions. Observation normalization is
  // refused: the rollout stores normalized inputs, which mirror only when the statistics do.
  SymmetryExtension(const SymmetryConfig& config, SignedPermutation actor_obs,
                    SignedPermutation critic_obs, SignedPermutation actions,
                    const ActorCritic& actor_critic);

  const Minibatch& Extend(const Minibatch& batch) override;
  double AccumulateGradients(ActorCritic& ac, const Minibatch& batch) override;

  // mirror loss and its gradient for given means (public for the tests): means (action_dim x n)
  // on the mirrored observations, targets the same shape; writes dLoss/dmeans.
  static double MirrorLoss(const Eigen::MatrixXf& means, const Eigen::MatrixXf& targets,
                           double coef, Eigen::MatrixXf* grad);

 private:
  SymmetryConfig config_;
  SignedPermutation actor_obs_, critic_obs_, actions_;
  Minibatch augmented_;             // (.. x 2 * minibatch) original then mirrored
  Eigen::MatrixXf mirrored_obs_;    // (actor_obs_dim x minibatch)
  Eigen::MatrixXf targets_;         // (action_dim x minibatch) M_a mu(x)
  Eigen::MatrixXf grad_;            // (action_dim x minibatch)
};

}  // namespace hmloco::rl
