// The data-parallel operations of PPO over a Communicator (policy/communicator.h): what each rank
// sums so that all ranks hold the same parameters and take the same step as one process holding
// every rank's envs would (up to float summation order).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "envs/vec_env_interface.h"
#include "policy/actor_critic.h"
#include "policy/nn/tensor.h"
#include "policy/communicator.h"

namespace hmloco::rl {

// Every rank runs as many envs; rank r's are the job's envs [r * num_envs, (r + 1) * num_envs),
// so env seeds, terrain columns and action-noise streams follow the job index.
inline int FirstEnvIndex(const Communicator& comm, int num_envs) { return comm.rank() * num_envs; }

// Stream ids of MixSeed(seed, stream) draws (envs/terrain/uniform_rng.h).
constexpr uint64_t kActionNoiseStream = 0xAC7100000000ULL;  // + the job env index

// Rank 0's parameters (weights, log-std) and normalizer statistics on every rank.
void BroadcastParameters(Communicator& comm, ActorCritic* ac);

// The job's moments from each rank's: count and mean from sum(n), sum(n * mean); M2 from
// sum(M2_r + n_r (mean_r - mean)^2), which is exact (no cancellation between large sums).
void ReduceMoments(Communicator& comm, BatchMoments* moments);
// The same with a caller-kept buffer (dim + 1), so the per-step path does not allocate.
void ReduceMoments(Communicator& comm, BatchMoments* moments, Eigen::VectorXd* scratch);
// A normalizer reducer bound to `comm` (which must outlive it), with its own scratch buffer.
MomentsReducer MakeMomentsReducer(Communicator& comm);

// Mean and standard deviation (unbiased, as torch.std) of `values` over every rank's values.
struct MeanStd {
  double mean = 0.0;
  double std = 0.0;
};
MeanStd ReduceMeanStd(Communicator& comm, const float* values, int64_t count);

// Sums episode counts and sums over the ranks (then the means are the job's).
void ReduceEpisodeStats(Communicator& comm, EpisodeStats* stats);

// Throws on every rank when a rank's fingerprint (a hash of its resolved config) differs from
// rank 0's, naming the first such rank and `what` (e.g. "resolved configuration").
void RequireSameOnEveryRank(Communicator& comm, uint64_t fingerprint, const std::string& what);

// FNV-1a 64 of a text: a stable fingerprint across processes and machines.
uint64_t Fingerprint(const std::string& text);

}  // namespace hmloco::rl
