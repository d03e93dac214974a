// The Communicator of a job started by mpirun or srun: one rank per process on MPI_COMM_WORLD.
// Built only when CMake finds an MPI (HMLOCO_WITH_MPI); the rest of hmloco sees the interface.
#pragma once

#include "policy/communicator.h"

namespace hmloco::rl {

// True when this process was started as one rank of an MPI job (mpirun's or the PMI's
// environment variables are set), so a plain `hmloco train` never initialises MPI.
bool LaunchedByMpi();

class MpiCommunicator final : public Communicator {
 public:
  // MPI_Init; MPI_Finalize in the destructor. One per process.
  MpiCommunicator(int* argc, char*** argv);
  ~MpiCommunicator() override;
  MpiCommunicator(const MpiCommunicator&) = delete;
  MpiCommunicator& operator=(const MpiCommunicator&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void Sum(double* data, int count) override;
  void Sum(float* data, int count) override;
  void Broadcast(double* data, int count) override;
  void Broadcast(float* data, int count) override;
  std::vector<uint64_t> AllGather(uint64_t value) override;
  std::vector<int> AllGatherInts(const std::vector<int>& values) override;
  std::string Describe() const override;

  // Ends every rank of the job with `code` (MPI_Abort): a rank that failed must not leave the
  // others waiting in a collective.
  [[noreturn]] void Abort(int code);

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace hmloco::rl
