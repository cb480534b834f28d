# benchmark/: ground-truth scene generator, ETH3D-style evaluator, runner.
# These tools use only COLMAP's file formats and commands, never the kernel.
add_subdirectory(generator)
add_subdirectory(evaluator)
