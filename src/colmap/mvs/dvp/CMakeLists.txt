# The DVP-MVS module: util/ (file helpers), workspace/ (the workspace layer
# of both commands and the benchmark), priors/ (CPU), kernel/ (device code,
# CUDA and CPU backends) and stereo/ (the host side of the kernel).
add_subdirectory(util)
add_subdirectory(workspace)
add_subdirectory(priors)
add_subdirectory(kernel)
add_subdirectory(stereo)
