// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/view_store.h"

#include "colmap/mvs/dvp/stereo/image_pyramid.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// cache_size is shared by image pyramids with the prior's maps and, the
// rest, source depths (a quarter of a pyramid's bytes per image and scale).
constexpr double kViewCacheShare = 0.75;

size_t ViewBytes(const ViewInfo& view) {
  size_t floats = view.labels.data.size() + view.prior_depth.data.size();
  for (const ImageScale& scale : view.scales) floats += scale.gray.data.size();
  return floats * sizeof(float);
}

// The unfiltered depths of planes, as a source depth image.
HostImage DepthImage(const std::vector<Plane>& planes, int width, int height) {
  HostImage depth;
  depth.width = width;
  depth.height = height;
  depth.data.resize(planes.size());
  for (size_t k = 0; k < planes.size(); ++k) depth.data[k] = planes[k].depth;
  return depth;
}

}  // namespace

ViewStore::ViewStore(const DvpWorkspace& workspace, const StereoRun& run,
                     const ResumeState& resume, double cache_size_gb)
    : workspace_(workspace), run_(run), resume_(resume) {
  const size_t num_images = workspace_.GetModel().NumImages();
  problem_of_image_.assign(num_images, -1);
  for (size_t i = 0; i < run_.problems.size(); ++i) {
    problem_of_image_[run_.problems[i].ref_image_idx] = static_cast<int>(i);
  }
  views_.assign(num_images, ViewInfo());
  for (int idx : run_.images) views_[idx] = ReadViewGeometry(workspace_, idx, run_.num_scales);
  const double bytes = cache_size_gb * 1024.0 * 1024.0 * 1024.0;
  view_pixels_ = std::make_unique<ViewCache>(
      static_cast<size_t>(kViewCacheShare * bytes),
      [this](const int& idx) { return LoadViewPixels(idx); }, &ViewBytes);
  source_depths_ = std::make_unique<SourceDepthCache>(
      static_cast<size_t>((1.0 - kViewCacheShare) * bytes),
      [this](const SourceDepthKey& key) { return LoadSourceDepth(key); },
      [](const HostImage& depth) { return depth.data.size() * sizeof(float); });
}

void ViewStore::ForgetSourceDepthsUpTo(int pass) {
  source_depths_->EraseIf([&](const SourceDepthKey& key) { return key.first <= pass; });
}

// An image's pyramid, and the prior's maps when it is a reference and the
// settings read them.
ViewInfo ViewStore::LoadViewPixels(int image_idx) const {
  ViewInfo v = ReadView(workspace_, image_idx, run_.num_scales);
  if (problem_of_image_[image_idx] < 0) return v;
  if (run_.settings.reads_labels) v.labels = workspace_.ReadLabels(image_idx);
  if (run_.settings.reads_prior_depth) v.prior_depth = workspace_.ReadPriorDepth(image_idx);
  return v;
}

HostImage ViewStore::LoadSourceDepth(const SourceDepthKey& key) const {
  const auto [pass_index, image_idx] = key;
  const int problem = problem_of_image_[image_idx];
  if (problem < 0) return HostImage();
  const std::vector<SchedulePass>& schedule = run_.schedule;
  const HostImage& size = views_[image_idx].scales[schedule[pass_index].scale].gray;
  if (resume_.DoneBefore(problem)) {
    return ResampleNearest(workspace_.ReadDepthMap(image_idx, run_.output_type), size.width,
                           size.height);
  }
  if (pass_index == 0) return HostImage();
  const HostImage& before = views_[image_idx].scales[schedule[pass_index - 1].scale].gray;
  const HostImage depth = DepthImage(resume_.PlanesBefore(views_[image_idx], schedule[pass_index]),
                                     before.width, before.height);
  return depth.width == size.width ? depth : ResampleNearest(depth, size.width, size.height);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
