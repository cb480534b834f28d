# File helpers shared by the priors, the stereo controller and the benchmark's
# evaluator: atomic writes and the workspace image reader.
add_library(colmap_dvp_util STATIC
  grid.h
  atomic_file.h atomic_file.cc
  gray_image.h gray_image.cc)
target_include_directories(colmap_dvp_util PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(colmap_dvp_util PUBLIC colmap_util colmap_sensor)

if(DVP_TESTS_ENABLED)
  dvp_add_test(dvp_util_test
    SRCS atomic_file_test.cc gray_image_test.cc
    LINK_LIBS colmap_dvp_util)
endif()
