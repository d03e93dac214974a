# policy/nn: the neural-network library. Built twice from the same sources: in float for
# training and inference, and in double (HMLOCO_NN_DOUBLE) for the finite-difference tests.
# The scalar HDF5 attribute helpers do not depend on the scalar type: one library for every file
# format (checkpoints, datasets, EDS models).
add_library(hmloco_hdf5_attributes STATIC ${CMAKE_CURRENT_SOURCE_DIR}/nn/hdf5_attributes.cc)
target_link_libraries(hmloco_hdf5_attributes PUBLIC hmloco_hdf5)
file(GLOB NN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nn/*.cc)
list(REMOVE_ITEM NN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/nn/hdf5_attributes.cc)
foreach(variant f32 f64)
  add_library(hmloco_nn_${variant} STATIC ${NN_SOURCES})
  target_link_libraries(hmloco_nn_${variant} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX hmloco_hdf5
    hmloco_hdf5_attributes)
endforeach()
target_compile_definitions(hmloco_nn_f64 PUBLIC HMLOCO_NN_DOUBLE)
add_library(hmloco_nn ALIAS hmloco_nn_f32)

# policy: the Gaussian actor-critic and observation normalizer, on the float network library.
file(GLOB POLICY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/onnx/*.cc)
add_library(hmloco_policy STATIC ${POLICY_SOURCES})
target_link_libraries(hmloco_policy PUBLIC hmloco_nn_f32)
