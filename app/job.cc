#include "app/job.h"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>

#ifdef HMLOCO_WITH_MPI
#include "rl/mpi/mpi_communicator.h"
#endif

namespace hmloco::app {
namespace {

#ifdef HMLOCO_WITH_MPI
std::unique_ptr<rl::MpiCommunicator> g_mpi;
#endif

}  // namespace

JobScope::JobScope(int* argc, char*** argv) {
#ifdef HMLOCO_WITH_MPI
  if (!rl::LaunchedByMpi()) return;
  g_mpi = std::make_unique<rl::MpiCommunicator>(argc, argv);
  if (g_mpi->distributed()) {
    // Every rank's messages name it; only rank 0 tells progress.
    spdlog::set_pattern("[%Y-%m-%d %H:%M:%S.%e] [hmloco] [rank " + std::to_string(g_mpi->rank()) +
                        "] [%l] %v");
    if (!g_mpi->is_root()) spdlog::set_level(spdlog::level::warn);
  }
#else
  (void)argc;
  (void)argv;
#endif
}

JobScope::~JobScope() {
#ifdef HMLOCO_WITH_MPI
  g_mpi.reset();
#endif
}

Communicator& Job() {
#ifdef HMLOCO_WITH_MPI
  if (g_mpi) return *g_mpi;
#endif
  return SingleProcessCommunicator();
}

EnvConfig RankEnvConfig(const EnvConfig& job, const Communicator& comm) {
  EnvConfig rank = job;
  if (job.num_envs % comm.size() != 0) {
    throw ConfigError("env.num_envs",
                      std::to_string(job.num_envs) + " envs do not split evenly over " +
                          std::to_string(comm.size()) + " ranks (" + comm.Describe() +
                          "): give a multiple of the rank count, or fewer ranks");
  }
  rank.num_envs = job.num_envs / comm.size();
  return rank;
}

int EndJobAfterError(int code) {
#ifdef HMLOCO_WITH_MPI
  if (g_mpi && g_mpi->distributed()) {
    spdlog::error("rank {} of {} failed: ending the job", g_mpi->rank(), g_mpi->size());
    spdlog::shutdown();
    std::fflush(nullptr);
    g_mpi->Abort(code);
  }
#endif
  return code;
}

}  // namespace hmloco::app
