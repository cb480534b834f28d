add_library(colmap_dvp_cli STATIC
  dvp_commands.h dvp_commands.cc
  dvp_dense_stereo.h dvp_dense_stereo.cc
  dvp_option_docs.h dvp_option_docs.cc
  dvp_options.h dvp_options.cc
  dvp_patch_match_command.h dvp_patch_match_command.cc
  dvp_prior_extractor_command.h dvp_prior_extractor_command.cc)
target_include_directories(colmap_dvp_cli PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(colmap_dvp_cli PUBLIC colmap_util colmap_controllers colmap_dvp_stereo
  colmap_dvp_priors)

# Prints the README's options table; --update README.md rewrites it.
add_executable(dvp_options_table dvp_options_table.cc)
target_link_libraries(dvp_options_table PRIVATE colmap_dvp_cli)
set_target_properties(dvp_options_table PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

if(DVP_TESTS_ENABLED)
  dvp_add_test(dvp_options_test SRCS dvp_options_test.cc LINK_LIBS colmap_dvp_cli)
  # The README whose options table the test compares with the tables'.
  target_compile_definitions(dvp_options_test PRIVATE
    DVP_README_PATH="${PROJECT_SOURCE_DIR}/README.md")
endif()
