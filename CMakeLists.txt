# colmap-dvp: COLMAP 3.10 with the DVP-MVS commands compiled into `colmap`.
cmake_minimum_required(VERSION 3.25)

# CUDA comes from /usr/local/cuda unless the user names another nvcc.
if(NOT DEFINED CMAKE_CUDA_COMPILER AND EXISTS "/usr/local/cuda/bin/nvcc")
  set(CMAKE_CUDA_COMPILER "/usr/local/cuda/bin/nvcc")
endif()

# Current NVIDIA GPUs as machine code (Turing to Blackwell; sm_89 runs the
# sm_86 code), plus PTX of the newest for cards that come later. Narrow it for
# fast local builds, e.g. -DDVP_CUDA_ARCHITECTURES=90. Stock 3.10's empty
# fused clouds on Blackwell (COLMAP #3514, #4090) came from its kernels taking
# GpuMat by value (fixed upstream in #4161; ours take trivially copyable
# structs, asserted in backend_cuda.cu) and an NVCC bug in native sm_100+
# code (#4213), which stock as built here still has; untested on such a card.
set(DVP_CUDA_ARCHITECTURES
    "75-real;80-real;86-real;90-real;100-real;120-real;120-virtual"
    CACHE STRING "CUDA architectures for COLMAP and colmap-dvp")
set(CMAKE_CUDA_ARCHITECTURES "${DVP_CUDA_ARCHITECTURES}" CACHE STRING "" FORCE)
# Developers may narrow this one alone: it never rebuilds COLMAP.
set(DVP_KERNEL_CUDA_ARCHITECTURES "${DVP_CUDA_ARCHITECTURES}" CACHE STRING
    "CUDA architectures of colmap-dvp's own kernels")

project(colmap_dvp LANGUAGES C CXX)

option(DVP_CUDA_ENABLED "Build the CUDA backend (needs nvcc)" ON)
option(DVP_TESTS_ENABLED "Build colmap-dvp's tests" ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

include(CheckLanguage)
if(DVP_CUDA_ENABLED)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    enable_language(CUDA)
  else()
    message(WARNING "nvcc not found: building without CUDA (CPU backend only).")
    set(DVP_CUDA_ENABLED OFF)
  endif()
endif()

# Compiler cache. Paths inside the checkout are hashed relative to it, so a
# fresh clone elsewhere (CI) hits the objects that an earlier build stored.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(_launcher "${CMAKE_COMMAND};-E;env;CCACHE_BASEDIR=${CMAKE_SOURCE_DIR};"
                "CCACHE_NOHASHDIR=1;CCACHE_SLOPPINESS=include_file_ctime,include_file_mtime,time_macros;"
                "${CCACHE_PROGRAM}")
  string(REPLACE ";;" ";" _launcher "${_launcher}")
  set(CMAKE_C_COMPILER_LAUNCHER "${_launcher}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${_launcher}")
  set(CMAKE_CUDA_COMPILER_LAUNCHER "${_launcher}")
  message(STATUS "ccache: ${CCACHE_PROGRAM} (base dir ${CMAKE_SOURCE_DIR})")
endif()

# COLMAP itself, configured as our machines build it (see README).
include(cmake/ColmapSource.cmake)
set(CUDA_ENABLED ${DVP_CUDA_ENABLED} CACHE BOOL "" FORCE)
set(GUI_ENABLED OFF CACHE BOOL "")
set(OPENGL_ENABLED OFF CACHE BOOL "")
set(CGAL_ENABLED OFF CACHE BOOL "")
set(TESTS_ENABLED OFF CACHE BOOL "")
set(IPO_ENABLED OFF CACHE BOOL "")
set(CCACHE_ENABLED OFF CACHE BOOL "" FORCE)  # our launcher above covers it
set(UNINSTALL_ENABLED OFF CACHE BOOL "")
add_subdirectory("${COLMAP_PATCHED_SOURCE_DIR}" colmap EXCLUDE_FROM_ALL)

# COLMAP's headers change with its feature definitions: use the same ones.
get_directory_property(COLMAP_COMPILE_DEFINITIONS
  DIRECTORY "${COLMAP_PATCHED_SOURCE_DIR}" COMPILE_DEFINITIONS)
add_compile_definitions(${COLMAP_COMPILE_DEFINITIONS})
# COLMAP's targets do not export their include root; its thirdparty headers
# (e.g. PoissonRecon, VLFeat) come through it too.
include_directories("${COLMAP_PATCHED_SOURCE_DIR}/src")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CUDA_STANDARD 17)
set(CMAKE_CUDA_STANDARD_REQUIRED ON)

if(DVP_TESTS_ENABLED)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Tests that need a GPU print "[  SKIPPED ]" without one; ctest reports them
# as skipped instead of passed.
function(dvp_add_test name)
  cmake_parse_arguments(ARG "" "" "SRCS;LINK_LIBS" ${ARGN})
  add_executable(${name} ${ARG_SRCS})
  target_link_libraries(${name} PRIVATE ${ARG_LINK_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

# Our static libraries also go into the Python module (COLMAP's are PIC
# already, so setting this here leaves them as they are).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_subdirectory(src/colmap/exe)
add_subdirectory(src/colmap/mvs/dvp)
add_subdirectory(tests)
add_subdirectory(benchmark)
add_subdirectory(python)

# `colmap` is COLMAP's own executable, with our commands linked in.
target_link_libraries(colmap_main colmap_dvp_cli)
set_target_properties(colmap_main PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
add_custom_target(colmap_all ALL DEPENDS colmap_main)

# A self-contained tarball for GPU nodes without development packages.
add_custom_target(bundle
  COMMAND bash "${CMAKE_SOURCE_DIR}/tools/make_bundle.sh" "${CMAKE_BINARY_DIR}"
  DEPENDS colmap_main
  USES_TERMINAL)
