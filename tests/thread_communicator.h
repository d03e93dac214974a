// A Communicator over threads of one process, for testing the data-parallel path without MPI:
// `size` threads, each holding one ThreadCommunicator of a shared ThreadGroup, reduce as MPI
// ranks would. Sums add the ranks' values in rank order, so every rank gets bit-identical
// results (as MPI_Allreduce guarantees).
#pragma once

#include <barrier>
#include <cstdint>
#include <string>
#include <vector>

#include "policy/communicator.h"

namespace hmloco::rl::testing {

class ThreadGroup {
 public:
  explicit ThreadGroup(int size) : size_(size), barrier_(size), slots_(size) {}
  int size() const { return size_; }

  // Each rank publishes a pointer; after the barrier every rank reads all of them.
  template <typename T>
  void Sum(int rank, T* data, int count) {
    slots_[rank] = data;
    barrier_.arrive_and_wait();
    std::vector<T> total(count, T(0));
    for (int r = 0; r < size_; ++r) {
      const T* in = static_cast<const T*>(slots_[r]);
      for (int i = 0; i < count; ++i) total[i] += in[i];
    }
    barrier_.arrive_and_wait();  // every rank has read every input
    for (int i = 0; i < count; ++i) data[i] = total[i];
  }
  template <typename T>
  void Broadcast(int rank, T* data, int count) {
    slots_[rank] = data;
    barrier_.arrive_and_wait();
    if (rank != 0) {
      const T* in = static_cast<const T*>(slots_[0]);
      for (int i = 0; i < count; ++i) data[i] = in[i];
    }
    barrier_.arrive_and_wait();
  }
  template <typename T>
  std::vector<T> Gather(int rank, const std::vector<T>& values) {
    slots_[rank] = &values;
    barrier_.arrive_and_wait();
    std::vector<T> all;
    for (int r = 0; r < size_; ++r) {
      const auto* in = static_cast<const std::vector<T>*>(slots_[r]);
      all.insert(all.end(), in->begin(), in->end());
    }
    barrier_.arrive_and_wait();
    return all;
  }

 private:
  int size_;
  std::barrier<> barrier_;
  std::vector<const void*> slots_;
};

class ThreadCommunicator final : public Communicator {
 public:
  ThreadCommunicator(ThreadGroup* group, int rank) : group_(group), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return group_->size(); }
  void Sum(double* data, int count) override { group_->Sum(rank_, data, count); }
  void Sum(float* data, int count) override { group_->Sum(rank_, data, count); }
  void Broadcast(double* data, int count) override { group_->Broadcast(rank_, data, count); }
  void Broadcast(float* data, int count) override { group_->Broadcast(rank_, data, count); }
  std::vector<uint64_t> AllGather(uint64_t value) override {
    return group_->Gather<uint64_t>(rank_, {value});
  }
  std::vector<int> AllGatherInts(const std::vector<int>& values) override {
    return group_->Gather<int>(rank_, values);
  }
  std::string Describe() const override { return std::to_string(size()) + " threads"; }

 private:
  ThreadGroup* group_;
  int rank_;
};

}  // namespace hmloco::rl::testing
