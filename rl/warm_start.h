// Warm start across observation changes (hmloco train --init-from FILE): a new actor-critic takes
// its weights from a trained policy whose observation groups may differ (a heightmap added, a
// heightmap of another grid, a term removed). Each group's layout comes from the two policies'
// contracts ("obs.<group>.slice_names / slice_offsets / slice_sizes"):
//   - the first layer of actor and critic is copied column by column for every slice present in
//     both with the same name and size; columns of new slices (or of a slice whose size changed)
//     start at zero, so at iteration 0 the new policy acts exactly as the old one on the same
//     state whatever the new inputs hold;
//   - a copied term whose scale differs ("obs.<group>.term_scale") gets its columns times
//     source_scale / target_scale, so the product weight * input stays the same (with a
//     normalizer its mean and variance take the scale, the weights only its epsilon's share);
//   - every other tensor (deeper layers, biases, log_std) is copied when its name and shape
//     match; a hidden size or action size that differs is an error naming both files, unless
//     `widen_hidden` (hmloco train --init-widen) lets hidden layers be wider than the file's:
//     then each tensor's block from the file is copied into its top-left corner, the new units
//     keep the new policy's random incoming weights and biases, and the old units' weights from
//     the new units start at zero (Net2Net-style widening), so the policy still acts and values
//     as the file's at iteration 0 and the new units receive gradients from the first update;
//   - normalizer statistics follow the same column mapping (new columns: mean 0, var 1).
// The joint order (the action) must be the same. Optimizer state and counters are not touched.
// `reset_terms` (hmloco train --init-zero) start at zero even where the file has them: a study
// that varies a term (the heightmap grid) starts every variant without the trained one.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "policy/actor_critic.h"
#include "rl/checkpoint.h"

namespace hmloco::rl {

// What the warm start did, per observation group, for the log and the tests.
struct WarmStartGroupReport {
  std::string group;                // "policy" (the actor) or "critic"
  std::vector<std::string> copied;  // slices whose columns came from the file
  std::vector<std::string> zeroed;  // slices that start at zero (new, resized or reset)
  std::vector<std::pair<std::string, double>> rescaled;  // copied slices, weight factor
};

// How the warm start may change the policy beyond what the contracts map.
struct WarmStartOptions {
  // hmloco train --init-zero: terms that start at zero even where the file has them.
  std::vector<std::string> reset_terms;
  // hmloco train --init-widen: hidden layers may have more units than the file's (not fewer,
  // and not another number of layers).
  bool widen_hidden = false;
};

struct WarmStartReport {
  std::string source;  // the file
  std::vector<WarmStartGroupReport> groups;
  std::vector<std::string> widened;  // e.g. "actor.0.weight (256 x 246) -> (512 x 246)"
  std::string Summary() const;  // one line per group (and one listing the widened tensors)
};

// Initializes `target` (built for `target_contract`, e.g. the env's MakePolicyContract) from the
// policy in `path`. `target_description` names the target in errors (e.g. the config file).
// Throws std::runtime_error naming the file (and the target) and the field on any mismatch
// that cannot be mapped: another joint order or action size, other hidden sizes (narrower or
// deeper even with widen_hidden) or activation, normalization on in one and off in the other, a
// contract without observation slices, a reset term that neither policy has.
WarmStartReport InitFromPolicy(const std::string& path, const CheckpointContract& target_contract,
                               const std::string& target_description, ActorCritic* target,
                               const WarmStartOptions& options = {});

}  // namespace hmloco::rl
