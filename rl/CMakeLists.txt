# rl: PPO (storage, GAE, update), the runner and checkpoints.
file(GLOB_RECURSE RL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER RL_SOURCES EXCLUDE REGEX "/rl/mpi/")
add_library(hmloco_rl STATIC ${RL_SOURCES})
target_link_libraries(hmloco_rl PUBLIC hmloco_policy hmloco_envs hmloco_hdf5 spdlog::spdlog)

# The MPI Communicator, only with an MPI; HMLOCO_WITH_MPI tells its users it is there.
if(MPI_C_FOUND)
  add_library(hmloco_rl_mpi STATIC ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_communicator.cc)
  target_link_libraries(hmloco_rl_mpi PUBLIC hmloco_rl MPI::MPI_C)
  target_compile_definitions(hmloco_rl_mpi PUBLIC HMLOCO_WITH_MPI
    PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)  # the C API only: no MPI C++ bindings to link
endif()
