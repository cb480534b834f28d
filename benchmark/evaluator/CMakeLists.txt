# dvp_eval: ETH3D-style point-cloud metrics, depth-map metrics against GT,
# GT-free view consistency and PNG previews; dvp_evaluate is its CLI.
# It reads COLMAP's file formats only (benchmark/ never links the kernel);
# colmap/mvs/mat.h is header-only, so colmap_mvs (and CUDA) is not needed.
# Its atomic writes are colmap_dvp_util's and a workspace's layout is
# colmap_dvp_workspace's (file helpers, not the kernel).
add_library(dvp_eval STATIC
  cloud_metrics.h cloud_metrics.cc
  compose.h compose.cc
  depth_metrics.h depth_metrics.cc
  edge_fattening.h edge_fattening.cc
  evaluation.h evaluation.cc
  flags.h flags.cc
  json.h json.cc
  kd_tree.h kd_tree.cc
  parallel.h
  point_cloud.h point_cloud.cc
  previews.h previews.cc
  scene_io.h scene_io.cc
  textureless_points.h textureless_points.cc
  view_consistency.h view_consistency.cc
  workspace_paths.h)
target_include_directories(dvp_eval PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(dvp_eval PUBLIC
  colmap_dvp_workspace colmap_dvp_util colmap_scene colmap_sensor colmap_util
  Threads::Threads)

add_executable(dvp_evaluate dvp_evaluate.cc)
target_link_libraries(dvp_evaluate PRIVATE dvp_eval)
set_target_properties(dvp_evaluate PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

if(DVP_TESTS_ENABLED)
  dvp_add_test(dvp_evaluator_test
    SRCS
      cloud_metrics_test.cc
      depth_metrics_test.cc
      edge_fattening_test.cc
      evaluator_test.cc
      flags_test.cc
      json_test.cc
      kd_tree_test.cc
      point_cloud_test.cc
      previews_test.cc
      test_scene.h
      textureless_points_test.cc
      view_consistency_test.cc
    LINK_LIBS dvp_eval colmap_dvp_util_testing)
endif()
