# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
# dvp_score_priors: the depth-edge aligned prior against the generator's
# ground-truth segmentation. Benchmark code: the priors library knows
# nothing of it.
add_library(dvp_prior_scoring STATIC prior_scoring.h prior_scoring.cc)
target_include_directories(dvp_prior_scoring PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(dvp_prior_scoring PUBLIC colmap_dvp_priors)

add_executable(dvp_score_priors score_priors_main.cc)
target_link_libraries(dvp_score_priors PRIVATE dvp_prior_scoring)
set_target_properties(dvp_score_priors PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

if(DVP_TESTS_ENABLED)
  dvp_add_test(dvp_prior_scoring_test SRCS prior_scoring_test.cc
               LINK_LIBS dvp_prior_scoring colmap_dvp_priors_testing)
endif()
