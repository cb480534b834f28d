// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The depth-edge aligned prior over a COLMAP dense workspace: per image,
// coarse depth (monocular or an earlier stereo depth map), Roberts edges,
// the erosion-dilation strategy and filtering, written to
// <workspace>/stereo/dvp_priors/ (formats in prior_io.h).
#pragma once

#include "colmap/mvs/dvp/util/grid.h"
#include "colmap/mvs/dvp/priors/cross_view_alignment.h"
#include "colmap/mvs/dvp/priors/homogeneous_areas.h"
#include "colmap/mvs/dvp/priors/mono_depth.h"
#include "colmap/mvs/dvp/priors/prior_options.h"
#include "colmap/mvs/dvp/priors/region_planes.h"

#include <string>
#include <vector>

namespace colmap {
namespace mvs {
namespace dvp {

// Everything one image's prior is computed from.
struct ImagePriorInput {
  std::string name;
  Grid<float> gray;  // 0..255
  // Coarse inverse depth at the image size, NaN where missing. Metric (from
  // depth maps) or of unknown scale and shift (monocular).
  Grid<float> inverse_depth;
  bool metric = false;
  std::vector<DepthObservation> points;  // SfM points seen in the image
  PinholeIntrinsics intrinsics;
  // With samples, the alignment refit across views, whose scale and shift
  // replace those of the fit to the points.
  CrossViewFit cross_view;
};

struct ImagePrior {
  Grid<uint8_t> edges;  // 1 = edge
  Grid<float> depth;    // metric depth, 0 = invalid
  Grid<float> inverse_depth;  // what planarization used, NaN = missing
  HomogeneousAreas areas;
  Alignment alignment;
  bool aligned = false;  // metric input, or a successful alignment
  std::string warning;   // empty, or why the result is weaker than usual
};

// The per-image computation, without files.
ImagePrior ComputeImagePrior(const ImagePriorInput& input,
                             const DvpPriorOptions& options);

// Writes the label map, edge map and depth (and previews), label map last;
// if a write fails, the files already written for this image are removed.
void WriteImagePrior(const std::string& priors_dir,
                     const std::string& image_name,
                     const ImagePrior& prior,
                     const Grid<float>& gray,
                     bool write_previews);

struct PriorExtractionSummary {
  int num_images = 0;
  int num_written = 0;
  int num_skipped = 0;  // finished earlier (resume)
  std::vector<std::string> failed;  // "image: reason"
};

class DvpPriorExtractor {
 public:
  DvpPriorExtractor(const DvpPriorOptions& options, std::string workspace_path);

  // Processes all images of the workspace's sparse model, in parallel, with
  // one progress line per image. A bad input fails only its image (logged
  // with the file and the fix, listed in the summary, nothing written for
  // it); a workspace that cannot be read at all throws.
  PriorExtractionSummary Run();

 private:
  DvpPriorOptions options_;
  std::string workspace_path_;
};

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
