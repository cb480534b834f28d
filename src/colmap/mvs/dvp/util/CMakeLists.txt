# File helpers shared by the priors, the stereo controller and the benchmark's
# evaluator: checked atomic writes, the Mat, NPY and PNG writers built on them,
# the checks of a depth map's values and of image names, the per-workspace
# process lock, the commands' exit on SIGTERM and SIGINT, the shard
# selection of sharded runs, the checked sparse-model reader (the compact,
# streaming one of both commands; text models through a checked
# Reconstruction) and the workspace image reader.
add_library(colmap_dvp_util STATIC
  grid.h
  option_spec.h shared_options.h shared_options.inc
  atomic_file.h atomic_file.cc
  mat_file.h mat_file.cc
  npy_file.h npy_file.cc
  depth_values.h depth_values.cc
  image_name.h image_name.cc
  interrupt.h interrupt.cc
  png_file.h png_file.cc
  process_lock.h process_lock.cc
  shard_selection.h shard_selection.cc
  sparse_model_errors.h sparse_model_errors.cc
  sparse_model.h sparse_model.cc
  compact_sparse_model.h compact_sparse_model.cc
  gray_image.h gray_image.cc)
target_include_directories(colmap_dvp_util PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(colmap_dvp_util PUBLIC colmap_util colmap_sensor colmap_scene)

if(DVP_TESTS_ENABLED)
  # Test support shared by the tests of every folder.
  add_library(colmap_dvp_util_testing STATIC test_support.h test_support.cc)
  target_include_directories(colmap_dvp_util_testing PUBLIC "${PROJECT_SOURCE_DIR}/src")
  target_link_libraries(colmap_dvp_util_testing PUBLIC GTest::gtest)
  dvp_add_test(dvp_util_test
    SRCS atomic_file_test.cc mat_file_test.cc npy_file_test.cc depth_values_test.cc image_name_test.cc
         interrupt_test.cc process_lock_test.cc sparse_model_test.cc
         compact_sparse_model_test.cc gray_image_test.cc shard_selection_test.cc
         option_spec_test.cc
    LINK_LIBS colmap_dvp_util colmap_dvp_util_testing)
endif()
