# dvp_make_scene: synthetic indoor scenes with ground truth, written as COLMAP
# dense workspaces (see scene_generator.h for the layout).
find_package(OpenMP)

add_library(dvp_scene_generator STATIC
  camera_path.h camera_path.cc
  gt_point_cloud.h gt_point_cloud.cc
  json_writer.h json_writer.cc
  material.h material.cc
  mono_depth.h mono_depth.cc
  noise.h noise.cc
  primitives.h primitives.cc
  random.h
  renderer.h renderer.cc
  room_layout.h room_layout.cc
  scene.h scene.cc
  scene_generator.h scene_generator.cc
  scene_json.h scene_json.cc
  scene_options.h scene_options.cc
  sparse_model.h sparse_model.cc
  workspace_io.h workspace_io.cc)
target_include_directories(dvp_scene_generator PUBLIC "${PROJECT_SOURCE_DIR}")
# mvs::Mat is header-only, so colmap_mvs (and its CUDA code) is not needed;
# the files are written by colmap_dvp_util's checked writers, where the
# workspace's layout (colmap_dvp_workspace) puts them.
target_link_libraries(dvp_scene_generator PUBLIC
  colmap_dvp_workspace colmap_dvp_util colmap_scene colmap_sensor colmap_util)
if(OpenMP_CXX_FOUND)
  target_link_libraries(dvp_scene_generator PUBLIC OpenMP::OpenMP_CXX)
endif()

add_executable(dvp_make_scene dvp_make_scene.cc)
target_link_libraries(dvp_make_scene PRIVATE dvp_scene_generator)
set_target_properties(dvp_make_scene PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

if(DVP_TESTS_ENABLED)
  dvp_add_test(generator_test
    SRCS generator_test.cc material_test.cc primitives_test.cc
         workspace_io_test.cc
         scene_options_test.cc suite_scenes_test.cc
    LINK_LIBS dvp_scene_generator colmap_dvp_util_testing)
endif()
