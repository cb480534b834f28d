if(NOT DVP_TESTS_ENABLED)
  return()
endif()

# Regression test for patches/0001: image_undistorter --max_image_size must
# rescale PINHOLE cameras as it rescales their images.
dvp_add_test(undistorter_rescale_test
  SRCS undistorter_rescale_test.cc
  LINK_LIBS colmap_image colmap_scene colmap_controllers)

# End-to-end on the tiny benchmark scene, CPU backend: priors, kernel, stock
# fusion, evaluation; F1 floor and the effect of anchors.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME dvp_pipeline_tiny_cpu
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/dvp_pipeline_test.py"
          "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/dvp_pipeline_tiny_cpu")
set_tests_properties(dvp_pipeline_tiny_cpu PROPERTIES TIMEOUT 1800 RUN_SERIAL TRUE)

# automatic_reconstructor with --dense_stereo dvp from photographs alone
# (patches/0003), CPU backend.
add_test(NAME automatic_reconstructor_dvp_cpu
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/automatic_reconstructor_test.py"
          "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/automatic_reconstructor_dvp_cpu")
set_tests_properties(automatic_reconstructor_dvp_cpu PROPERTIES
  TIMEOUT 1800 RUN_SERIAL TRUE SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# project_generator's file drives both commands (patches/0003).
add_test(NAME dvp_project_file
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/project_file_test.py"
          "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/dvp_project_file")
set_tests_properties(dvp_project_file PROPERTIES TIMEOUT 600)

# The fault catalogue of the reliability issue: disk full, read-only
# outputs, damaged outputs on resume, kill -9 and resume (byte for byte),
# inconsistent inputs, bad options, concurrent processes; 64x48, CPU
# backend. Cases that need root (tmpfs) or setpriv say why they skip.
add_test(NAME dvp_fault_catalogue
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/dvp_fault_catalogue_test.py"
          "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/dvp_fault_catalogue")
set_tests_properties(dvp_fault_catalogue PROPERTIES TIMEOUT 900)

# Issue #18: tools/dvp_slurm.py on a one-node SLURM cluster on localhost
# that the test starts and stops (slurm-wlm and munge are installed when
# missing): 3 shards per step, maps equal to a single process's, a killed
# task resubmitted alone. Skips, saying why, where SLURM cannot run.
add_test(NAME dvp_slurm
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/dvp_slurm_test.py"
          "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/dvp_slurm")
set_tests_properties(dvp_slurm PROPERTIES
  TIMEOUT 900 RUN_SERIAL TRUE SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# Issue #29: no function of src/ longer than 60 lines, counted by
# tools/function_lengths.py (whose own test runs beside it).
add_test(NAME dvp_function_lengths
  COMMAND "${Python3_EXECUTABLE}" tools/function_lengths.py --max 60 src
  WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}")
add_test(NAME function_lengths_tool
  COMMAND "${Python3_EXECUTABLE}" -m unittest -v function_lengths_test
  WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}/tools")
