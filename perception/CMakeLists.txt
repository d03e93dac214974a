# perception: heightmap sources, sensor processing, the EDS. Uses envs' interfaces and policy/nn.
file(GLOB_RECURSE PERCEPTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(PERCEPTION_SOURCES)
  add_library(hmloco_perception STATIC ${PERCEPTION_SOURCES})
  target_link_libraries(hmloco_perception PUBLIC hmloco_envs hmloco_policy hmloco_nn_f32 hmloco_hdf5 PNG::PNG)
else()
  # Nothing compiled yet in this checkout: keep the target so dependents configure.
  add_library(hmloco_perception INTERFACE)
  target_link_libraries(hmloco_perception INTERFACE hmloco_envs hmloco_policy hmloco_nn_f32 hmloco_hdf5 PNG::PNG)
endif()
