# perception: heightmap sources, sensor processing, the EDS. Uses envs' interfaces and policy/nn.
file(GLOB_RECURSE PERCEPTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
set(PERCEPTION_BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sensor_benchmark.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/eds/eds_benchmark.cc)
list(REMOVE_ITEM PERCEPTION_SOURCES ${PERCEPTION_BENCH_SOURCES})
add_library(hmloco_perception STATIC ${PERCEPTION_SOURCES})
target_link_libraries(hmloco_perception PUBLIC hmloco_envs hmloco_policy hmloco_nn_f32 hmloco_hdf5 PNG::PNG)

# The sensor and EDS benchmarks (hmloco bench sensors / eds) outside the perception library.
add_library(hmloco_perception_bench STATIC ${PERCEPTION_BENCH_SOURCES})
target_link_libraries(hmloco_perception_bench PUBLIC hmloco_perception)
