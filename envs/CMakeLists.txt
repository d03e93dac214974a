# envs: MuJoCo only (no neural networks, no YAML).
file(GLOB_RECURSE ENVS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(hmloco_envs STATIC ${ENVS_SOURCES})
target_link_libraries(hmloco_envs PUBLIC mujoco::mujoco Eigen3::Eigen OpenMP::OpenMP_CXX spdlog::spdlog)
