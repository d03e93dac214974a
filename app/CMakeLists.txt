# app: the only module that reads YAML. main.cc is the executable; the rest is a library so the
# tests can exercise config loading and the subcommands.
file(GLOB_RECURSE APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(hmloco_app STATIC ${APP_SOURCES})
target_link_libraries(hmloco_app PUBLIC hmloco_rl hmloco_perception hmloco_envs hmloco_policy
  yaml-cpp spdlog::spdlog CLI11::CLI11 nlohmann_json::nlohmann_json PNG::PNG)
add_executable(hmloco main.cc)
target_link_libraries(hmloco PRIVATE hmloco_app)
set_target_properties(hmloco PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
