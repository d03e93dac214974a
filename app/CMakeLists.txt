# app: the only module that reads YAML. main.cc is the executable; the rest is a library so the
# tests can exercise config loading and the subcommands.
file(GLOB_RECURSE APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
# The code version stored in checkpoints (project version + git commit) lives in one generated
# file, so a new commit recompiles that file only.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE HMLOCO_GIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
set(HMLOCO_CODE_VERSION "${PROJECT_VERSION}-${HMLOCO_GIT}")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.cc.in ${CMAKE_CURRENT_BINARY_DIR}/version.cc)
add_library(hmloco_app STATIC ${APP_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/version.cc)
target_link_libraries(hmloco_app PUBLIC hmloco_rl hmloco_rl_bench hmloco_perception
  hmloco_perception_bench hmloco_render hmloco_envs hmloco_policy
  yaml-cpp spdlog::spdlog CLI11::CLI11 nlohmann_json::nlohmann_json PNG::PNG)
if(TARGET hmloco_rl_mpi)
  target_link_libraries(hmloco_app PUBLIC hmloco_rl_mpi)
endif()
add_executable(hmloco main.cc)
target_link_libraries(hmloco PRIVATE hmloco_app)
set_target_properties(hmloco PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
