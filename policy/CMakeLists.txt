# policy/nn: the neural-network library. Built twice from the same sources: in float for
# training and inference, and in double (HMLOCO_NN_DOUBLE) for the finite-difference tests.
file(GLOB NN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nn/*.cc)
foreach(variant f32 f64)
  add_library(hmloco_nn_${variant} STATIC ${NN_SOURCES})
  target_link_libraries(hmloco_nn_${variant} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX hmloco_hdf5)
endforeach()
target_compile_definitions(hmloco_nn_f64 PUBLIC HMLOCO_NN_DOUBLE)
add_library(hmloco_nn ALIAS hmloco_nn_f32)

# policy: the Gaussian actor-critic and observation normalizer, on the float network library.
file(GLOB POLICY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/onnx/*.cc)
add_library(hmloco_policy STATIC ${POLICY_SOURCES})
target_link_libraries(hmloco_policy PUBLIC hmloco_nn_f32)
