include(GoogleTest)
# One test executable per *_test.cc file, named <module>_<file>; each links its module's library
# (and the double-precision network library for tests/policy/nn_*).
add_library(hmloco_test_support STATIC ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cc)
target_link_libraries(hmloco_test_support PUBLIC hmloco_envs GTest::gtest)

function(hmloco_add_tests module libs)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    set(target ${module}_${name})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE ${libs} hmloco_test_support GTest::gtest_main)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=passive")
  endforeach()
endfunction()

hmloco_add_tests(nn hmloco_nn_f64)
hmloco_add_tests(policy hmloco_policy)
hmloco_add_tests(envs hmloco_envs)
hmloco_add_tests(rl "hmloco_rl;hmloco_rl_testing;hmloco_rl_bench")
hmloco_add_tests(perception "hmloco_perception;hmloco_perception_bench")
# Only the rendering tests link the renderer (and OSMesa).
foreach(test envs_render_test envs_terrain_window_test)
  target_link_libraries(${test} PRIVATE hmloco_render)
endforeach()
hmloco_add_tests(app hmloco_app)

# The env-info, sweep, kill and full-disk tests also run the real binary.
foreach(test app_env_info_test app_sweep_test app_kill_test app_full_disk_test app_mpi_train_test)
  if(TARGET ${test})
    target_compile_definitions(${test} PRIVATE HMLOCO_BINARY="$<TARGET_FILE:hmloco>")
    add_dependencies(${test} hmloco)
  endif()
endforeach()

# The MPI test launches the binary with the mpirun CMake found.
if(TARGET app_mpi_train_test AND MPIEXEC_EXECUTABLE)
  target_compile_definitions(app_mpi_train_test PRIVATE HMLOCO_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
