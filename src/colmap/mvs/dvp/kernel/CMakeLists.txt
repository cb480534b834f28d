# The DVP PatchMatch kernel: shared per-pixel code (*.h), the CPU and CUDA
# backends, and the controller over a COLMAP workspace.
set(_kernel_sources
  area_planes.h area_planes.cc
  backend.h backend_cpu.cc
  dvp_patch_match.h dvp_patch_match.cc
  image_pyramid.h image_pyramid.cc
  patch_match_options.h patch_match_options.cc
  problem_config.h problem_config.cc)
if(DVP_CUDA_ENABLED)
  list(APPEND _kernel_sources backend_cuda.cu)
else()
  list(APPEND _kernel_sources backend_no_cuda.cc)
endif()
add_library(colmap_dvp_kernel STATIC ${_kernel_sources})
target_include_directories(colmap_dvp_kernel PUBLIC "${PROJECT_SOURCE_DIR}/src")
# The kernel knows the priors only through their file format (prior_io).
target_link_libraries(colmap_dvp_kernel PUBLIC colmap_mvs colmap_sensor colmap_util colmap_dvp_priors)
find_package(OpenMP REQUIRED)
target_link_libraries(colmap_dvp_kernel PRIVATE OpenMP::OpenMP_CXX)
if(DVP_CUDA_ENABLED)
  find_package(CUDAToolkit REQUIRED)
  target_link_libraries(colmap_dvp_kernel PUBLIC CUDA::cudart)
  set_target_properties(colmap_dvp_kernel PROPERTIES
    CUDA_ARCHITECTURES "${DVP_KERNEL_CUDA_ARCHITECTURES}")
  target_compile_options(colmap_dvp_kernel PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -lineinfo --default-stream per-thread>)
endif()

if(DVP_TESTS_ENABLED)
  dvp_add_test(dvp_kernel_math_test
    SRCS pixel_math_test.cc matching_cost_test.cc epipolar_test.cc anchors_test.cc
         view_selection_test.cc geometry_priors_test.cc area_planes_test.cc
    LINK_LIBS colmap_dvp_kernel)
  dvp_add_test(dvp_kernel_work_queue_test
    SRCS work_queue_test.cc
    LINK_LIBS colmap_dvp_kernel)
  dvp_add_test(dvp_patch_match_test
    SRCS dvp_patch_match_test.cc
    LINK_LIBS colmap_dvp_kernel colmap_scene)
  dvp_add_test(dvp_kernel_backend_test
    SRCS backend_test.cc planar_prior_test.cc occlusion_edge_test.cc
    LINK_LIBS colmap_dvp_kernel)
endif()
