# The workspace layer of both commands and the benchmark: the layout of a
# dense workspace, the commands' locks, the opening sequence (checks, locks,
# output folders, the sparse model through its one reader) and the images a
# run selects.
add_library(colmap_dvp_workspace STATIC
  workspace_paths.h workspace_paths.cc
  command_locks.h command_locks.cc
  opened_workspace.h opened_workspace.cc
  image_selection.h image_selection.cc)
target_include_directories(colmap_dvp_workspace PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(colmap_dvp_workspace PUBLIC colmap_dvp_util colmap_util)

if(DVP_TESTS_ENABLED)
  dvp_add_test(dvp_workspace_test
    SRCS workspace_paths_test.cc command_locks_test.cc opened_workspace_test.cc
         image_selection_test.cc
    LINK_LIBS colmap_dvp_workspace colmap_dvp_util_testing)
endif()
