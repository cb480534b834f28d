# The DVP PatchMatch kernel: shared per-pixel code (*.h, __host__
# __device__) and the CPU and CUDA backends. It includes nothing from
# COLMAP; the host side is in stereo/.
set(_kernel_sources kernel_params.inc area_count_tables.h area_count_tables.cc backend.h backend.cc
                    backend_cpu.cc cpu_isa.h device_memory.h device_memory.cc fitted_normals.h
                    fitted_normals.cc)
if(DVP_CUDA_ENABLED)
  list(APPEND _kernel_sources backend_cuda.cu)
else()
  list(APPEND _kernel_sources backend_no_cuda.cc)
endif()
add_library(colmap_dvp_kernel STATIC ${_kernel_sources})
target_include_directories(colmap_dvp_kernel PUBLIC "${PROJECT_SOURCE_DIR}/src")
# The CPU backend's AVX2 loops hold their own build of the per-pixel code
# only where it is inlined into them (`flatten`, backend_cpu.cc); GCC's
# IPA-SRA clones escape flatten and would stay baseline, out of line.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(backend_cpu.cc PROPERTIES COMPILE_OPTIONS -fno-ipa-sra)
endif()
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
    SRCS pixel_math_test.cc pixel_offsets_test.cc matching_cost_test.cc epipolar_test.cc anchors_test.cc
         view_selection_test.cc pixel_update_test.cc geometry_priors_test.cc device_memory_test.cc fitted_normals_test.cc
         area_count_tables_test.cc anchor_blocks_test.cc
    LINK_LIBS colmap_dvp_kernel)
  dvp_add_test(dvp_kernel_backend_test
    SRCS backend_test.cc planar_prior_test.cc occlusion_edge_test.cc sphere_on_table_test.cc
    LINK_LIBS colmap_dvp_kernel)
endif()
