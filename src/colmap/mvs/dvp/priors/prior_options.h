// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Options of the depth-edge aligned prior. Defaults are the paper's values
// where it gives one; the units below are ours, because the paper states
// none (see README and region_planes.h for why they were chosen).
#pragma once

#include <string>

#include "colmap/mvs/dvp/util/shard_selection.h"

namespace colmap {
namespace mvs {
namespace dvp {

struct DvpPriorOptions {
  // Folder of monocular maps; empty means <workspace>/mono_depth.
  std::string mono_depth_path;
  // What the monocular maps hold: "inverse_depth" (Depth Anything V2's
  // relative output, affine in 1/depth) or "depth".
  std::string mono_depth_type = "inverse_depth";
  // Where the coarse depth comes from: "mono", "depth_maps" (an earlier
  // patch_match_stereo run in stereo/depth_maps), or "" to choose mono if the
  // monocular folder exists and depth_maps otherwise.
  std::string coarse_depth_source;

  // eta: regions with at most this many pixels get no plane of their own.
  int min_region_size = 300;
  // sigma: plane-similarity threshold of erosion (split if sim <= sigma) and
  // dilation (merge if sim >= sigma). sim is in [-1, 1]; see region_planes.h.
  double sigma = 0.5;
  // gamma: erosion needs (r_i + r_j) / (2 r_k) >= gamma.
  double gamma = 1.2;
  // kappa: a plane is reliable when its inlier ratio r >= kappa.
  double kappa = 0.7;
  // delta: a pixel lies on a plane when its distance to it is <= delta, in
  // the space (x [px], y [px], 100 * w / w_k) with w the inverse depth and
  // w_k the median inverse depth of the plane's region; i.e. about delta
  // percent of the region's inverse depth. Used by filtering and, unless
  // inlier_threshold says otherwise, as RANSAC's inlier threshold.
  double delta = 0.8;
  // epsilon: a pixel is heterogeneous (on a depth edge) when
  // |grad w| / w > epsilon, per pixel of the workspace image; equal to
  // |grad log depth|. Heterogeneous pixels are never reassigned by filtering.
  double epsilon = 0.005;
  // RANSAC inlier distance, same units as delta; <= 0 means delta. It sets
  // what r, and so gamma and kappa, measure. On monocular maps that bend
  // large planes by several percent, walls then get r < kappa: they keep
  // their label but dilation and filtering do not extend them. Larger
  // values make them reliable but let fewer regions reach r_k <= 1 / gamma,
  // so erosion splits less (measured on the benchmark: purity 0.98 -> 0.95
  // at 2.0).
  double inlier_threshold = -1;
  // The relative inverse-depth gap between two planes (evaluated where the
  // regions meet) at which the offset term of sim reaches its maximum of 1.
  double similarity_offset_scale = 0.1;

  // Ablation switches, the paper's rows "w/o Ero.", "w/o Dil.", "w/o Fil.".
  bool erosion = true;
  bool dilation = true;
  bool filtering = true;

  // Roberts edges: the image is smoothed with a Gaussian of this sigma (px),
  // and a pixel is an edge when its Roberts magnitude exceeds
  // max(edge_min_threshold, edge_noise_factor * noise), where noise is the
  // per-component standard deviation implied by the median magnitude
  // (median / 1.1774, the median of a Rayleigh distribution). Gray levels
  // are 0..255.
  double edge_smoothing = 1.0;
  double edge_min_threshold = 4.0;
  double edge_noise_factor = 4.0;

  int ransac_iterations = 200;
  // Scale/shift alignment of monocular inverse depth to the SfM points.
  int min_alignment_points = 10;
  // Relative inverse-depth residual below which a point is an inlier.
  double alignment_inlier_threshold = 0.05;
  // Cross-view refit of the alignment (ours, cross_view_alignment.h): the
  // weight of the other views' aligned coarse depth against the view's own
  // SfM points (1); 0 turns it off. Each view uses the
  // cross_view_neighbors images it shares the most SfM points with.
  double cross_view_weight = 1.0;
  int cross_view_neighbors = 8;
  // The paper's configuration: the components of ours above off, whatever
  // they say (dvp_patch_match_stereo has the same switch for its own).
  bool paper_configuration = false;

  int num_threads = -1;
  bool overwrite = false;
  bool write_previews = false;
  // Cluster runs: only shard "i/n" of the images (sorted by name) or the
  // listed ones (comma-separated), as dvp_patch_match_stereo shards problems.
  std::string shard;
  std::string image_names;

  // mono_depth_path, or <workspace>/mono_depth when it is empty.
  std::string MonoDepthDir(const std::string& workspace_path) const;

  double CrossViewWeight() const { return paper_configuration ? 0.0 : cross_view_weight; }

  double InlierThreshold() const {
    return inlier_threshold > 0 ? inlier_threshold : delta;
  }

  // Logs the offending option and returns false when an option is invalid.
  bool Check() const;
  // shard and image_names; throws std::invalid_argument naming the option.
  ShardSelection Selection() const;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
