// Training checkpoints in HDF5, readable with h5py. Layout (format_version 1):
//   /                    attrs: format ("hmloco-checkpoint"), format_version, iteration,
//                        total_env_steps, rng_state (std::mt19937_64 text), config (resolved
//                        config text), code_version
//   /policy              attrs: actor_obs_dim, critic_obs_dim, action_dim, activation,
//                        init_noise_std, orthogonal_init, actor_obs_normalization,
//                        critic_obs_normalization; datasets actor_hidden_dims,
//                        critic_hidden_dims (int32), log_std (action_dim, 1)
//   /actor, /critic      the MLP parameters ("0.weight" (out, in), "0.bias" (out, 1), ...; see
//                        policy/nn/hdf5_io.h)
//   /optimizer           Adam state: "<param>.exp_avg", "<param>.exp_avg_sq", attrs step, lr
//                        (policy/nn/optimizer_io.h); absent in policy-only files
//   /normalizer/actor_obs, /normalizer/critic_obs   (when enabled) datasets mean, var (dim,)
//                        float64; attrs count, epsilon, clip
//   /contract            what the app declares about the policy (joint order, default pose, PD
//                        gains, observation slices, ...): strings and doubles as attributes,
//                        number lists and string lists as 1-D datasets
// Saving is atomic: the file is written to PATH.tmp, flushed to disk and renamed over PATH, so a
// crash during a save leaves the previous checkpoint intact. Loading checks every name and shape
// and throws std::runtime_error messages that start with the file name.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "policy/actor_critic.h"
#include "rl/ppo.h"
#include "rl/runner.h"

namespace hmloco::rl {

inline constexpr int kCheckpointFormatVersion = 1;

// Named values of the `contract` group. Names are non-empty and contain no '/' (use dots:
// "obs.base_ang_vel.scale"). Setting a name again replaces its value.
class CheckpointContract {
 public:
  using Value = std::variant<std::string, double, std::vector<double>, std::vector<std::string>>;

  void SetString(const std::string& name, const std::string& value);
  void SetDouble(const std::string& name, double value);
  void SetVector(const std::string& name, const std::vector<double>& value);
  void SetStrings(const std::string& name, const std::vector<std::string>& value);

  bool Has(const std::string& name) const { return values_.count(name) > 0; }
  // Throw std::runtime_error naming the key when it is absent or of another kind.
  const std::string& GetString(const std::string& name) const;
  double GetDouble(const std::string& name) const;
  const std::vector<double>& GetVector(const std::string& name) const;
  const std::vector<std::string>& GetStrings(const std::string& name) const;

  const std::map<std::string, Value>& values() const { return values_; }
  bool empty() const { return values_.empty(); }

 private:
  std::map<std::string, Value> values_;
};

// Everything but the networks and the optimizer.
struct CheckpointInfo {
  int iteration = 0;
  int64_t total_env_steps = 0;
  std::string rng_state;    // text of a std::mt19937_64 (operator<<); empty: not saved
  std::string config_text;  // the resolved config, as the app prints it
  std::string code_version;
  CheckpointContract contract;
  std::vector<int> curriculum_levels;  // (num_envs) the env's terrain levels; empty: none
};

// The architecture stored under /policy, enough to construct the ActorCritic before loading.
struct PolicySpec {
  int actor_obs_dim = 0;
  int critic_obs_dim = 0;
  int action_dim = 0;
  ActorCriticConfig config;
};

// Writes actor-critic (networks, log-std, normalizers), the optimizer state when `ppo` is not
// null, and `info`. Atomic (PATH.tmp then rename); throws std::runtime_error naming the file.
void SaveCheckpoint(const std::string& path, ActorCritic& actor_critic, Ppo* ppo,
                    const CheckpointInfo& info);

// Reads the /policy architecture (throws naming the file when it is not a checkpoint).
PolicySpec ReadPolicySpec(const std::string& path);
// Reads the root attributes and the contract.
CheckpointInfo ReadCheckpointInfo(const std::string& path);

// Loads into an existing actor-critic (its dims and config must match the file's; a mismatch
// names the file and the field) and, when `ppo` is not null, the optimizer state (lr included).
// Returns the info.
CheckpointInfo LoadCheckpoint(const std::string& path, ActorCritic* actor_critic, Ppo* ppo);

// For eval/render: builds the actor-critic described by the file and loads its weights.
std::unique_ptr<ActorCritic> LoadPolicy(const std::string& path, CheckpointInfo* info = nullptr);

// Runner convenience: saves with the runner's iteration, env steps, rng state and the job's
// curriculum levels. Collective in a data-parallel job: every rank calls it, rank 0 writes.
void SaveRunnerCheckpoint(const std::string& path, OnPolicyRunner& runner,
                          const std::string& config_text, const std::string& code_version,
                          const CheckpointContract& contract);
// For --resume: restores networks, normalizers, optimizer (and lr), iteration, env steps and
// the rng into a runner built with the same config; curriculum levels map onto the job's envs
// (OnPolicyRunner::SetJobCurriculumLevels). Every rank of a job reads the file. Returns the info.
CheckpointInfo LoadRunnerCheckpoint(const std::string& path, OnPolicyRunner* runner);

}  // namespace hmloco::rl
