# envs: MuJoCo only (no neural networks, no YAML).
file(GLOB_RECURSE ENVS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(hmloco_envs STATIC ${ENVS_SOURCES})
target_link_libraries(hmloco_envs PUBLIC mujoco::mujoco Eigen3::Eigen OpenMP::OpenMP_CXX spdlog::spdlog)

# Offscreen rendering (envs/render): MuJoCo's GL loader finds OSMesa's entry points in the
# process, so link OSMesa and not also libGL/EGL (docs/design.md, Performance facts).
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
target_include_directories(hmloco_envs PUBLIC ${OSMESA_INCLUDE_DIR})
target_link_libraries(hmloco_envs PUBLIC ${OSMESA_LIBRARY})
