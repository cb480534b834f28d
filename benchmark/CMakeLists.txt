# benchmark/: ground-truth scene generator, ETH3D-style evaluator, runner.
# These tools use only COLMAP's file formats and commands, never the kernel.
add_subdirectory(generator)
add_subdirectory(evaluator)
add_subdirectory(prior_scoring)

# The Python tools, against fake colmap and dvp_evaluate binaries.
if(DVP_TESTS_ENABLED)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  foreach(script run_benchmark_test run_suite_test stock_baselines_test
                 gpu_call_test import_strecha_test cpu_speed_test)
    add_test(NAME ${script}
      COMMAND "${Python3_EXECUTABLE}" -m unittest -v "${script}"
      WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
endif()
