// The ranks of a data-parallel training job, as PPO sees them (rsl_rl's multi-GPU training,
// OpenAI baselines' MPI PPO): every rank collects its own rollout; parameters start equal
// (broadcast from rank 0); gradients, normalizer moments, the KL of the learning-rate schedule,
// advantage moments and episode statistics are summed over the ranks so that every rank takes
// the same step. One process is the trivial job: SingleProcess, whose reductions are no-ops, so
// the single-process path is the same code. rl/mpi/ implements it on MPI; rl/distributed.h has
// PPO's reductions, and any trainer of the network library (the EDS) can use the ones below.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "policy/nn/tensor.h"

namespace hmloco {

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  bool is_root() const { return rank() == 0; }
  bool distributed() const { return size() > 1; }

  // Element-wise sums over the ranks, in place; every rank ends with the same values.
  virtual void Sum(double* data, int count) = 0;
  virtual void Sum(float* data, int count) = 0;
  // Rank 0's values on every rank.
  virtual void Broadcast(double* data, int count) = 0;
  virtual void Broadcast(float* data, int count) = 0;
  // Every rank's value, in rank order.
  virtual std::vector<uint64_t> AllGather(uint64_t value) = 0;
  // Every rank's int vector concatenated in rank order (each rank may give a different length).
  virtual std::vector<int> AllGatherInts(const std::vector<int>& values) = 0;
  // What the job is, for logs ("MPI, 4 ranks").
  virtual std::string Describe() const = 0;

  // Helpers on top of the primitives.
  double SumScalar(double value) {
    Sum(&value, 1);
    return value;
  }
  double Mean(double value) { return SumScalar(value) / size(); }
  // True on every rank when it is true on every rank (a stop on one rank stops the job).
  bool AllTrue(bool value) { return SumScalar(value ? 0.0 : 1.0) == 0.0; }
  // Returns when every rank got here.
  void Barrier() { SumScalar(0.0); }
};

class SingleProcess final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void Sum(double*, int) override {}
  void Sum(float*, int) override {}
  void Broadcast(double*, int) override {}
  void Broadcast(float*, int) override {}
  std::vector<uint64_t> AllGather(uint64_t value) override { return {value}; }
  std::vector<int> AllGatherInts(const std::vector<int>& values) override { return values; }
  std::string Describe() const override { return "one process"; }
};

// The process-wide single-process communicator (the default of everything that takes one).
Communicator& SingleProcessCommunicator();

// Replaces every gradient by its mean over the ranks (one reduction of all gradients packed
// into `scratch`). Ranks hold equal-sized minibatches, so the mean of their mean-loss gradients
// is the gradient of the job's minibatch.
void AverageGradients(Communicator& comm, const std::vector<nn::Param>& params,
                      std::vector<float>* scratch);
// Rank 0's parameter values on every rank.
void BroadcastParameterValues(Communicator& comm, const std::vector<nn::Param>& params);

}  // namespace hmloco
