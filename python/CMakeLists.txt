# pycolmap_dvp: a Python module next to pycolmap (issue #16). COLMAP 3.10's
# own pycolmap builds against an installed COLMAP with scikit-build and
# compiles all of COLMAP's bindings, far more than CI should pay for; this
# module binds our two commands and our map files only.
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
  message(STATUS "pycolmap_dvp: not built (needs Debian's pybind11-dev and python3-dev)")
  return()
endif()

pybind11_add_module(pycolmap_dvp MODULE pycolmap_dvp.cc)
target_link_libraries(pycolmap_dvp PRIVATE colmap_dvp_cli)
set_target_properties(pycolmap_dvp PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python")

if(DVP_TESTS_ENABLED)
  add_test(NAME pycolmap_dvp_test
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/pycolmap_dvp_test.py"
            "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/pycolmap_dvp_test")
  set_tests_properties(pycolmap_dvp_test PROPERTIES TIMEOUT 900)
endif()
