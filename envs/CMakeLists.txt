# envs: MuJoCo only (no neural networks, no YAML, no OpenGL).
file(GLOB_RECURSE ENVS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER ENVS_SOURCES EXCLUDE REGEX "/envs/render/")
add_library(hmloco_envs STATIC ${ENVS_SOURCES})
target_link_libraries(hmloco_envs PUBLIC mujoco::mujoco Eigen3::Eigen OpenMP::OpenMP_CXX spdlog::spdlog)

# Offscreen rendering (envs/render), a library of its own so that only its users (hmloco render,
# its tests) link OSMesa. MuJoCo's GL loader finds OSMesa's entry points in the process, so link
# OSMesa and not also libGL/EGL (docs/design.md, Performance facts).
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cc)
add_library(hmloco_render STATIC ${RENDER_SOURCES})
target_include_directories(hmloco_render PUBLIC ${OSMESA_INCLUDE_DIR})
target_link_libraries(hmloco_render PUBLIC hmloco_envs ${OSMESA_LIBRARY})
