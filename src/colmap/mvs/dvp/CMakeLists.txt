# The DVP-MVS module: util/ (file helpers), priors/ (CPU) and kernel/ (CUDA
# and CPU backends).
add_subdirectory(util)
add_subdirectory(priors)
add_subdirectory(kernel)
