# rl: PPO (storage, GAE, update), the runner and checkpoints.
file(GLOB_RECURSE RL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER RL_SOURCES EXCLUDE REGEX "/rl/(mpi|testing)/|/rl/ppo_benchmark.cc")
add_library(hmloco_rl STATIC ${RL_SOURCES})
target_link_libraries(hmloco_rl PUBLIC hmloco_policy hmloco_envs hmloco_hdf5 spdlog::spdlog)

# Outside the training library: the PPO update benchmark (hmloco bench ppo) and the test double
# (a point-mass VecEnvInterface the learning tests train on).
add_library(hmloco_rl_bench STATIC ${CMAKE_CURRENT_SOURCE_DIR}/ppo_benchmark.cc)
target_link_libraries(hmloco_rl_bench PUBLIC hmloco_rl)
add_library(hmloco_rl_testing STATIC ${CMAKE_CURRENT_SOURCE_DIR}/testing/point_mass_env.cc)
target_link_libraries(hmloco_rl_testing PUBLIC hmloco_rl)

# The MPI Communicator, only with an MPI; HMLOCO_WITH_MPI tells its users it is there.
if(MPI_C_FOUND)
  add_library(hmloco_rl_mpi STATIC ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_communicator.cc)
  target_link_libraries(hmloco_rl_mpi PUBLIC hmloco_rl MPI::MPI_C)
  target_compile_definitions(hmloco_rl_mpi PUBLIC HMLOCO_WITH_MPI
    PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)  # the C API only: no MPI C++ bindings to link
endif()
