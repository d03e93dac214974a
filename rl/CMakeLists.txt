# rl: PPO (storage, GAE, update), the runner and checkpoints.
file(GLOB_RECURSE RL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(hmloco_rl STATIC ${RL_SOURCES})
target_link_libraries(hmloco_rl PUBLIC hmloco_policy hmloco_envs hmloco_hdf5 spdlog::spdlog)
