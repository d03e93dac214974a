// An add-on to the PPO update, kept outside the core losses (as rsl_rl keeps symmetry and
// distributed training apart from its PPO): it may extend each minibatch before the losses are
// computed and add gradients of its own losses after them, before clipping and the Adam step.
#pragma once

#include "policy/actor_critic.h"
#include "rl/rollout_storage.h"

namespace hmloco::rl {

class PpoExtension {
 public:
  virtual ~PpoExtension() = default;
  // The minibatch the PPO losses see: `batch` itself or an extended copy owned by the extension
  // whose first batch.size() columns are `batch` (the adaptive-lr KL is measured on those).
  virtual const Minibatch& Extend(const Minibatch& batch) { return batch; }
  // After the PPO loss gradients are accumulated from the extended batch (whose actor means on
  // the first batch.size() columns are still in ac.eval_action_mean()): may run its own forward
  // and backward passes, accumulating (+=) into the parameter gradients. Returns its loss.
  virtual double AccumulateGradients(ActorCritic& ac, const Minibatch& batch) {
    (void)ac;
    (void)batch;
    return 0.0;
  }
};

}  // namespace hmloco::rl
