cmake_minimum_required(VERSION 3.22)
project(hmloco VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the simulator and the networks are useless at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# -march=x86-64-v3 (AVX2 + FMA, Haswell and later, 2013+) instead of -march=native: the binary
# built here must still run on another x86-64 workstation or CI machine, and v3 keeps the AVX2/FMA
# GEMM kernels Eigen needs for the networks. Override with -DHMLOCO_MARCH=native for a local build.
set(HMLOCO_MARCH "x86-64-v3" CACHE STRING "Value passed to -march")
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-march=${HMLOCO_MARCH} -Wall -Wextra -Wno-unused-parameter)

find_package(mujoco REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(PNG REQUIRED)
# Data-parallel training (mpirun -np K hmloco train) when an MPI is installed; without one the
# build and every command work as before (rl/communicator.h).
option(HMLOCO_WITH_MPI "Build data-parallel training on MPI when an MPI is found" ON)
if(HMLOCO_WITH_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(MPI_C_FOUND)
  message(STATUS "hmloco: MPI found (${MPI_C_LIBRARIES}): data-parallel training on")
else()
  message(STATUS "hmloco: no MPI: data-parallel training off")
endif()

# One HDF5 target so every module links it the same way.
add_library(hmloco_hdf5 INTERFACE)
target_include_directories(hmloco_hdf5 INTERFACE ${HDF5_INCLUDE_DIRS})
target_link_libraries(hmloco_hdf5 INTERFACE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
target_compile_definitions(hmloco_hdf5 INTERFACE ${HDF5_DEFINITIONS})

# Absolute path of the repository, so binaries find assets/ and configs/ from any directory.
add_compile_definitions(HMLOCO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

include_directories(${CMAKE_SOURCE_DIR})

add_subdirectory(policy)
add_subdirectory(envs)
add_subdirectory(perception)
add_subdirectory(rl)
add_subdirectory(app)

option(HMLOCO_BUILD_TESTS "Build the GoogleTest suite" ON)
if(HMLOCO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
