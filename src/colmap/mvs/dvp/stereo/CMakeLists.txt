# The host side of dvp_patch_match_stereo: options, the workspace's files,
# the image pyramid and the controller that schedules the kernel's passes.
add_library(colmap_dvp_stereo STATIC
  patch_match_options.h patch_match_options.inc patch_match_options.cc
  run_settings.h run_settings.cc
  depth_range.h depth_range.cc
  stereo_model.h stereo_model.cc
  problem_config.h problem_config.cc
  problem_order.h problem_order.cc
  workspace.h workspace.cc
  image_pyramid.h image_pyramid.cc
  views.h views.cc
  work_queue.h
  bounded_cache.h
  workers.h workers.cc
  pass_checkpoint.h pass_checkpoint.cc
  # Host-side math on the prior's maps that only a pass's preparation reads:
  # the planar prior's fit and the initial planes from the coarse depth.
  area_planes.h area_planes.cc
  prior_planes.h prior_planes.cc
  schedule.h schedule.cc
  stereo_run.h stereo_run.cc
  # The parts of a run that the controller orchestrates.
  resume_state.h resume_state.cc
  view_store.h view_store.cc
  pass_problem_builder.h pass_problem_builder.cc
  sharded_pass_runner.h sharded_pass_runner.cc
  patch_match_controller.h patch_match_controller.cc)
target_include_directories(colmap_dvp_stereo PUBLIC "${PROJECT_SOURCE_DIR}/src")
# The controller knows the priors only through their file format (prior_io).
target_link_libraries(colmap_dvp_stereo PUBLIC
  colmap_dvp_kernel colmap_dvp_priors colmap_dvp_workspace colmap_dvp_util colmap_mvs colmap_math
  colmap_sensor colmap_util)

if(DVP_TESTS_ENABLED)
  # The three-view workspace of the tests that read a workspace.
  add_library(colmap_dvp_stereo_testing STATIC test_workspace.h test_workspace.cc)
  target_link_libraries(colmap_dvp_stereo_testing PUBLIC
    colmap_dvp_stereo colmap_scene colmap_dvp_util_testing GTest::gtest)
  dvp_add_test(dvp_stereo_work_queue_test
    SRCS work_queue_test.cc bounded_cache_test.cc problem_order_test.cc depth_range_test.cc
         schedule_test.cc stereo_run_test.cc
    LINK_LIBS colmap_dvp_stereo)
  dvp_add_test(dvp_patch_match_options_test
    SRCS patch_match_options_test.cc run_settings_test.cc pass_checkpoint_test.cc
    LINK_LIBS colmap_dvp_stereo)
  dvp_add_test(dvp_stereo_planes_test
    SRCS area_planes_test.cc prior_planes_test.cc
    LINK_LIBS colmap_dvp_stereo)
  dvp_add_test(dvp_stereo_model_test
    SRCS stereo_model_test.cc
    LINK_LIBS colmap_dvp_stereo colmap_scene colmap_dvp_util_testing)
  # The parts of a run, each on the workspace without the kernel.
  dvp_add_test(dvp_stereo_run_parts_test
    SRCS resume_state_test.cc view_store_test.cc sharded_pass_runner_test.cc
    LINK_LIBS colmap_dvp_stereo_testing)
  dvp_add_test(dvp_patch_match_test
    SRCS patch_match_controller_test.cc
    LINK_LIBS colmap_dvp_stereo_testing)
endif()
