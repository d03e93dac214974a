#include "rl/mpi/mpi_communicator.h"

#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

namespace hmloco::rl {
namespace {

void Check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string(what) + " failed: " + std::string(text, length));
}

}  // namespace

bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

MpiCommunicator::MpiCommunicator(int* argc, char*** argv) {
  Check(MPI_Init(argc, argv), "MPI_Init");
  // Errors come back as codes (then exceptions naming the call), not as MPI's default abort.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiCommunicator::~MpiCommunicator() { MPI_Finalize(); }

void MpiCommunicator::Sum(double* data, int count) {
  Check(MPI_Allreduce(MPI_IN_PLACE, data, count, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD),
        "MPI_Allreduce");
}

void MpiCommunicator::Sum(float* data, int count) {
  Check(MPI_Allreduce(MPI_IN_PLACE, data, count, MPI_FLOAT, MPI_SUM, MPI_COMM_WORLD),
        "MPI_Allreduce");
}

void MpiCommunicator::Broadcast(double* data, int count) {
  Check(MPI_Bcast(data, count, MPI_DOUBLE, 0, MPI_COMM_WORLD), "MPI_Bcast");
}

void MpiCommunicator::Broadcast(float* data, int count) {
  Check(MPI_Bcast(data, count, MPI_FLOAT, 0, MPI_COMM_WORLD), "MPI_Bcast");
}

std::vector<uint64_t> MpiCommunicator::AllGather(uint64_t value) {
  std::vector<uint64_t> all(size_);
  Check(MPI_Allgather(&value, 1, MPI_UINT64_T, all.data(), 1, MPI_UINT64_T, MPI_COMM_WORLD),
        "MPI_Allgather");
  return all;
}

std::vector<int> MpiCommunicator::AllGatherInts(const std::vector<int>& values) {
  int mine = static_cast<int>(values.size());
  std::vector<int> counts(size_), offsets(size_, 0);
  Check(MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD),
        "MPI_Allgather");
  int total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[r] = total;
    total += counts[r];
  }
  std::vector<int> all(total);
  Check(MPI_Allgatherv(values.data(), mine, MPI_INT, all.data(), counts.data(), offsets.data(),
                       MPI_INT, MPI_COMM_WORLD),
        "MPI_Allgatherv");
  return all;
}

std::string MpiCommunicator::Describe() const {
  return "MPI, " + std::to_string(size_) + (size_ == 1 ? " rank" : " ranks");
}

void MpiCommunicator::Abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; this only satisfies [[noreturn]]
}

}  // namespace hmloco::rl
