// A Communicator that times another: seconds and bytes of every reduction, for `bench mpi`'s
// allreduce share of an update. Forwards every call unchanged.
#pragma once

#include <chrono>
#include <cstdint>

#include "policy/communicator.h"

namespace hmloco::rl {

class TimedCommunicator final : public Communicator {
 public:
  explicit TimedCommunicator(Communicator* inner) : inner_(inner) {}

  int rank() const override { return inner_->rank(); }
  int size() const override { return inner_->size(); }
  void Sum(double* data, int count) override { Time(count * 8, [&] { inner_->Sum(data, count); }); }
  void Sum(float* data, int count) override { Time(count * 4, [&] { inner_->Sum(data, count); }); }
  void Broadcast(double* data, int count) override { inner_->Broadcast(data, count); }
  void Broadcast(float* data, int count) override { inner_->Broadcast(data, count); }
  std::vector<uint64_t> AllGather(uint64_t value) override { return inner_->AllGather(value); }
  std::vector<int> AllGatherInts(const std::vector<int>& values) override {
    return inner_->AllGatherInts(values);
  }
  std::string Describe() const override { return inner_->Describe(); }

  // Since the last Clear: reductions, their seconds and bytes, and the same for the largest
  // kind of reduction (the packed gradients: one per minibatch step).
  struct Totals {
    int64_t calls = 0;
    double seconds = 0.0;
    int64_t bytes = 0;
  };
  const Totals& all() const { return all_; }
  const Totals& largest() const { return largest_; }
  void Clear() { all_ = largest_ = {}; largest_bytes_ = 0; }

 private:
  template <typename F>
  void Time(int64_t bytes, F&& call) {
    const auto start = std::chrono::steady_clock::now();
    call();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    all_.calls += 1;
    all_.seconds += s;
    all_.bytes += bytes;
    if (bytes > largest_bytes_) {
      largest_bytes_ = bytes;
      largest_ = {};
    }
    if (bytes == largest_bytes_) {
      largest_.calls += 1;
      largest_.seconds += s;
      largest_.bytes += bytes;
    }
  }

  Communicator* inner_;
  Totals all_, largest_;
  int64_t largest_bytes_ = 0;
};

}  // namespace hmloco::rl
