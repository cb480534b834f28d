if(NOT DVP_TESTS_ENABLED)
  return()
endif()

# Regression test for patches/0001: image_undistorter --max_image_size must
# rescale PINHOLE cameras as it rescales their images.
dvp_add_test(undistorter_rescale_test
  SRCS undistorter_rescale_test.cc
  LINK_LIBS colmap_image colmap_scene colmap_controllers)
