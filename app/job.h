// The job this process belongs to: an MPI job of several ranks when started by mpirun or srun
// (in a build with MPI), else one process. Only `train` runs data-parallel; the other commands
// refuse to start as several ranks. Errors on any rank end the whole job (MpiCommunicator::Abort),
// named with the rank.
#pragma once

#include "envs/env_config.h"
#include "policy/communicator.h"

namespace hmloco::app {

// Opens the job for the duration of main (MPI_Init / MPI_Finalize when launched by MPI).
class JobScope {
 public:
  JobScope(int* argc, char*** argv);
  ~JobScope();
  JobScope(const JobScope&) = delete;
  JobScope& operator=(const JobScope&) = delete;
};

// The current job (one process outside a JobScope).
Communicator& Job();

// This rank's share of a job's envs: env.num_envs split evenly over the ranks (a ConfigError on
// env.num_envs when it does not split). The config describes the job, so the same config trains
// the same thing on any number of ranks.
EnvConfig RankEnvConfig(const EnvConfig& job, const Communicator& comm);

// After a failure on this rank: in a job of several ranks, ends every rank with `code`;
// otherwise returns `code`.
int EndJobAfterError(int code);

}  // namespace hmloco::app
