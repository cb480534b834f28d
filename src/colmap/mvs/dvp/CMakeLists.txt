# The DVP-MVS module: priors/ (CPU) and kernel/ (CUDA and CPU backends).
add_subdirectory(priors)
add_subdirectory(kernel)
