// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The images of a run as its passes read them. What each image keeps in
// memory for the whole run is its geometry (name, pose, sizes and
// intrinsics per scale); its pixels (the image pyramid, and the prior's
// maps when it is a reference and the settings read them) and its depths
// as a source come through caches bounded by cache_size, loaded on
// demand. So memory does not grow with the number of images.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "colmap/mvs/dvp/stereo/pass_problem_builder.h"
#include "colmap/mvs/dvp/stereo/resume_state.h"
#include "colmap/mvs/dvp/stereo/stereo_run.h"
#include "colmap/mvs/dvp/stereo/views.h"
#include "colmap/mvs/dvp/stereo/workspace.h"

namespace colmap {
namespace mvs {
namespace dvp {

class ViewStore {
 public:
  // The geometry of every image of the run, read from the model now; the
  // workspace, the run and the resume state outlive the store.
  ViewStore(const DvpWorkspace& workspace, const StereoRun& run, const ResumeState& resume,
            double cache_size_gb);
  // The caches' loaders read this store.
  ViewStore(const ViewStore&) = delete;
  ViewStore& operator=(const ViewStore&) = delete;

  // Per image of the model: the geometry, no pixels (empty for the images
  // of no problem).
  const std::vector<ViewInfo>& Geometries() const { return views_; }
  const ViewInfo& Geometry(int image_idx) const { return views_[image_idx]; }

  ViewCache* Pixels() { return view_pixels_.get(); }
  // An image's depth as pass key.first reads it, at that pass's scale: the
  // final depth of a problem finished before the run, else the unfiltered
  // depth its problem left after the pass before; empty for images that
  // are no problem's reference and in a run's first pass.
  SourceDepthCache* SourceDepths() { return source_depths_.get(); }
  // Once every problem has finished `pass`: nothing reads its depths.
  void ForgetSourceDepthsUpTo(int pass);

  // Image pyramids read: more than the images when the cache is small.
  int NumImageLoads() const { return view_pixels_->NumLoads(); }

 private:
  ViewInfo LoadViewPixels(int image_idx) const;
  HostImage LoadSourceDepth(const SourceDepthKey& key) const;

  const DvpWorkspace& workspace_;
  const StereoRun& run_;
  const ResumeState& resume_;
  std::vector<int> problem_of_image_;  // image -> its problem, -1: none
  std::vector<ViewInfo> views_;
  std::unique_ptr<ViewCache> view_pixels_;
  std::unique_ptr<SourceDepthCache> source_depths_;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
