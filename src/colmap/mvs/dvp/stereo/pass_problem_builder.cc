// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/stereo/pass_problem_builder.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "colmap/mvs/dvp/stereo/area_planes.h"
#include "colmap/mvs/dvp/stereo/image_pyramid.h"
#include "colmap/mvs/dvp/stereo/prior_planes.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// 1 / depth where the depth is positive, else 0.
HostImage InverseDepth(HostImage depth) {
  for (float& d : depth.data) d = d > 0 ? 1.0f / d : 0.0f;
  return depth;
}

}  // namespace

PassProblemBuilder::PassProblemBuilder(const RunSettings& settings,
                                       const std::vector<DepthRange>& depth_ranges,
                                       int num_scales, ViewCache* view_pixels,
                                       SourceDepthCache* source_depths,
                                       PlanesBefore planes_before)
    : settings_(settings),
      depth_ranges_(depth_ranges),
      num_scales_(num_scales),
      view_pixels_(view_pixels),
      source_depths_(source_depths),
      planes_before_(std::move(planes_before)) {}

std::unique_ptr<PreparedProblem> PassProblemBuilder::Build(size_t problem_idx,
                                                           const StereoProblem& problem,
                                                           const SchedulePass& pass) const {
  auto out = std::make_unique<PreparedProblem>();
  out->ref = view_pixels_->Get(problem.ref_image_idx);
  const ViewInfo& ref = *out->ref;
  const ImageScale& rs = ref.scales[pass.scale];
  PassProblem& pp = out->problem;
  pp.ref_image = &rs.gray;
  pp.K = rs.K;
  if (!ref.labels.Empty()) {
    out->labels = ResampleNearest(ref.labels, rs.gray.width, rs.gray.height);
    pp.labels = &out->labels;
  }
  AddSources(problem, pass, out.get());
  pp.params = Params(problem, pass, ref);
  AddPriors(ref, pass, out.get());
  out->init_planes = InitialPlanes(problem_idx, pass, ref, &pp.random_init);
  pp.init_planes = &out->init_planes;
  return out;
}

// Each source's image at the pass's scale, its pose relative to the
// reference and its depth of the pass before (none: an empty image).
void PassProblemBuilder::AddSources(const StereoProblem& problem, const SchedulePass& pass,
                                    PreparedProblem* out) const {
  const ViewInfo& ref = *out->ref;
  for (int src : problem.src_image_idxs) {
    out->src_pixels.push_back(view_pixels_->Get(src));
    out->src_depths.push_back(source_depths_->Get({pass.index, src}));
    const ViewInfo& sv = *out->src_pixels.back();
    PassSource ps;
    ps.image = &sv.scales[pass.scale].gray;
    ps.K = sv.scales[pass.scale].K;
    ps.src_from_ref = SourceFromReference(sv, ref);
    ps.ref_from_src = Inverse(ps.src_from_ref);
    if (!out->src_depths.back()->Empty()) ps.depth = out->src_depths.back().get();
    out->problem.sources.push_back(ps);
  }
}

// The prior's coarse depth at this scale feeds the area planes (with the
// labels, for the planar prior) and the prior-depth patches; it is
// resampled only when one of them reads it.
void PassProblemBuilder::AddPriors(const ViewInfo& ref, const SchedulePass& pass,
                                   PreparedProblem* out) const {
  PassProblem& pp = out->problem;
  const ImageScale& rs = ref.scales[pass.scale];
  const bool wants_area_planes = pp.params.planar_prior_weight > 0 && !out->labels.Empty();
  HostImage prior_depth;
  if ((wants_area_planes || pp.params.prior_depth_patches) && !ref.prior_depth.Empty()) {
    prior_depth = ResampleNearest(ref.prior_depth, rs.gray.width, rs.gray.height);
  }
  if (wants_area_planes && !prior_depth.Empty()) {
    out->area_planes = AreaPriorPlanes(out->labels, prior_depth, rs.K, AreaPlaneOptions());
    pp.area_planes = &out->area_planes;
  }
  if (pp.params.prior_depth_patches && !prior_depth.Empty()) {
    out->prior_inverse_depth = InverseDepth(std::move(prior_depth));
    pp.prior_inverse_depth = &out->prior_inverse_depth;
  }
}

// The options' parameters with this problem's depth range and this
// scale's anchor radius.
KernelParams PassProblemBuilder::Params(const StereoProblem& problem, const SchedulePass& pass,
                                        const ViewInfo& ref) const {
  KernelParams params = settings_.kernel;
  params.pass_index = pass.index;
  params.geometric = pass.geometric;
  DepthRange range = depth_ranges_[problem.ref_image_idx];
  if (params.depth_range_from_prior && !ref.prior_depth.Empty()) {
    range = UnionOfRanges(range, DepthMapRange(ref.prior_depth));
  }
  params.depth_min = params.depth_min > 0 ? params.depth_min : range.first;
  params.depth_max = params.depth_max > 0 ? params.depth_max : range.second;
  if (!(params.depth_min > 0 && params.depth_max > params.depth_min)) {
    throw std::runtime_error("Image " + ref.name +
                             " sees no sparse points, so its depth range is unknown; pass "
                             "--DvpPatchMatchStereo.depth_min and depth_max.");
  }
  if (params.anchor_max_radius <= 0) {
    const HostImage& gray = ref.scales[pass.scale].gray;
    params.anchor_max_radius = std::max(gray.width, gray.height) / 2;
  }
  return params;
}

// A geometric pass starts from the photometric planes, a finer scale from
// the coarser scale's, the coarsest from the prior's depth when asked to,
// and otherwise from random planes (random_init, an empty vector).
std::vector<Plane> PassProblemBuilder::InitialPlanes(size_t problem_idx,
                                                     const SchedulePass& pass,
                                                     const ViewInfo& ref,
                                                     bool* random_init) const {
  const ImageScale& rs = ref.scales[pass.scale];
  *random_init = false;
  if (pass.geometric) return planes_before_(problem_idx, pass);
  if (pass.scale + 1 < num_scales_) {
    const ImageScale& coarse = ref.scales[pass.scale + 1];
    return UpsamplePlanes(planes_before_(problem_idx, pass), coarse.K, coarse.gray.width,
                          coarse.gray.height, rs.K, rs.gray.width, rs.gray.height);
  }
  if (settings_.init_from_prior_depth && !ref.prior_depth.Empty()) {
    return PlanesFromPriorDepth(ResampleNearest(ref.prior_depth, rs.gray.width, rs.gray.height),
                                rs.K);
  }
  *random_init = true;
  return {};
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
