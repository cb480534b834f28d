# The depth-edge aligned prior (CPU). Knows nothing of the kernel; the kernel
# reads its files through prior_io.h.
add_library(colmap_dvp_priors STATIC
  prior_options.h prior_options.inc prior_options.cc
  mono_depth.h mono_depth.cc
  cross_view_alignment.h cross_view_alignment.cc
  edges.h edges.cc
  region_planes.h region_planes.cc
  region_partition.h region_partition.cc
  homogeneous_areas.h homogeneous_areas.cc
  prior_io.h prior_io.cc
  prior_extractor.h prior_extractor.cc)
target_include_directories(colmap_dvp_priors PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(colmap_dvp_priors PUBLIC
  colmap_dvp_workspace colmap_dvp_util colmap_util colmap_math colmap_geometry colmap_sensor colmap_scene colmap_mvs)

if(DVP_TESTS_ENABLED)
  add_library(colmap_dvp_priors_testing STATIC test_scenes.h test_scenes.cc)
  target_link_libraries(colmap_dvp_priors_testing PUBLIC colmap_dvp_priors colmap_dvp_util_testing)
  foreach(name prior_options mono_depth cross_view_alignment edges region_planes region_partition
               homogeneous_areas
               prior_io prior_extractor)
    dvp_add_test(dvp_${name}_test SRCS ${name}_test.cc
                 LINK_LIBS colmap_dvp_priors colmap_dvp_priors_testing)
  endforeach()
endif()
