#include "colmap/mvs/dvp/kernel/dvp_patch_match.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/kernel/image_pyramid.h"
#include "colmap/mvs/dvp/kernel/problem_config.h"
#include "colmap/mvs/dvp/kernel/work_queue.h"
#include "colmap/mvs/dvp/priors/prior_io.h"
#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/mvs/dvp/util/gray_image.h"
#include "colmap/mvs/mat.h"
#include "colmap/mvs/model.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"
#include "colmap/util/string.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

// COLMAP's patch_match_stereo default.
constexpr double kMinTriangulationAngleDeg = 1.0;

struct ImageScale {
  HostImage gray;
  Intrinsics K;
};

// Everything known about one workspace image.
struct ViewInfo {
  std::string name;
  std::vector<ImageScale> scales;  // index 0 = finest
  HostImage labels;                // at the finest working size; empty: none
  HostImage prior_depth;           // aligned metric depth of the prior; empty: none
  HostImage done_depth;            // final depth of a finished problem (resume)
  Rigid world_to_cam;
};

Rigid RigidFromColmap(const float* R, const float* T) {
  Rigid r;
  for (int i = 0; i < 9; ++i) r.R.m[i] = R[i];
  r.t = MakeVec3(T[0], T[1], T[2]);
  return r;
}

Rigid Inverse(const Rigid& a) {
  Rigid r;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) r.R.m[3 * i + k] = a.R.m[3 * k + i];
  r.t = -(r.R * a.t);
  return r;
}

Rigid Compose(const Rigid& b_from_a, const Rigid& a_from_c) {
  Rigid r;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      float s = 0;
      for (int m = 0; m < 3; ++m) s += b_from_a.R.m[3 * i + m] * a_from_c.R.m[3 * m + k];
      r.R.m[3 * i + k] = s;
    }
  r.t = b_from_a.R * a_from_c.t + b_from_a.t;
  return r;
}

// A workspace image at the working size, gray levels 0..1.
HostImage ReadWorkingImage(const std::string& path, int width, int height) {
  const Grid<uint8_t> bytes = ReadGrayImage(
      path, width, height,
      "The workspace's images/ must hold every image of sparse/ (run colmap "
      "image_undistorter again).");
  HostImage image;
  image.width = width;
  image.height = height;
  image.data.resize(bytes.data.size());
  for (size_t i = 0; i < bytes.data.size(); ++i) image.data[i] = bytes.data[i] / 255.0f;
  return image;
}

// A finished problem's depth map (resume), read as strictly as the priors.
HostImage ReadFinishedDepthMap(const std::string& path) {
  try {
    Grid<float> depth = ReadFloatMat(path);
    HostImage image;
    image.width = depth.width;
    image.height = depth.height;
    image.data = std::move(depth.data);
    return image;
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) +
                             " Delete it to recompute this problem, or pass "
                             "--DvpPatchMatchStereo.overwrite 1.");
  }
}

// A prior map (read through prior_io, the priors' only interface) must have
// the image's aspect ratio (it is resampled to the working size); anything
// else is a map of another image.
HostImage ReadPriorMap(const std::string& path, bool labels, int orig_width, int orig_height,
                       int width, int height) {
  HostImage map;
  if (labels) {
    const LabelMap label_map = ReadLabelMap(path);
    map.width = label_map.width;
    map.height = label_map.height;
    map.data.assign(label_map.data.begin(), label_map.data.end());
  } else {
    Grid<float> depth = ReadFloatMat(path);
    map.width = depth.width;
    map.height = depth.height;
    map.data = std::move(depth.data);
  }
  const double aspect_map = static_cast<double>(map.width) / map.height;
  const double aspect_img = static_cast<double>(orig_width) / orig_height;
  if (std::abs(aspect_map - aspect_img) > 0.02 * aspect_img) {
    throw std::runtime_error(path + " is " + std::to_string(map.width) + "x" +
                             std::to_string(map.height) + " but its image is " +
                             std::to_string(orig_width) + "x" + std::to_string(orig_height) +
                             "; rerun colmap dvp_prior_extractor on this workspace.");
  }
  for (float v : map.data) {
    if (!std::isfinite(v)) {
      throw std::runtime_error(path + " contains NaN or infinite values; rerun "
                               "colmap dvp_prior_extractor.");
    }
  }
  return ResampleNearest(map, width, height);
}

void WriteMatAtomically(const Mat<float>& mat, const std::string& path) {
  WriteAtomically(path, [&mat](const std::string& tmp) {
    mat.Write(tmp);
    return true;
  });
}

void WriteOutputs(const std::string& depth_path, const std::string& normal_path, int width,
                  int height, const std::vector<float>& depth, const std::vector<Plane>& planes) {
  Mat<float> depth_map(width, height, 1);
  Mat<float> normal_map(width, height, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const size_t i = static_cast<size_t>(y) * width + x;
      const float d = depth[i] > 0 ? depth[i] : 0.0f;
      depth_map.Set(y, x, d);
      const Vec3 n = d > 0 ? planes[i].n : MakeVec3(0, 0, 0);
      normal_map.Set(y, x, 0, n.x);
      normal_map.Set(y, x, 1, n.y);
      normal_map.Set(y, x, 2, n.z);
    }
  }
  // The normal map first: stereo_fusion and resume look at the depth map.
  WriteMatAtomically(normal_map, normal_path);
  WriteMatAtomically(depth_map, depth_path);
}

std::vector<int> ParseGpuIndices(const std::string& spec, int num_devices) {
  std::vector<int> gpus;
  for (const std::string& item : CSVToVector<std::string>(spec)) {
    int g = 0;
    try {
      g = std::stoi(item);
    } catch (const std::exception&) {
      throw std::runtime_error("--DvpPatchMatchStereo.gpu_index '" + spec +
                               "' is not a list of integers.");
    }
    if (g == -1) {
      for (int d = 0; d < num_devices; ++d) gpus.push_back(d);
    } else {
      gpus.push_back(g);
    }
  }
  if (gpus.empty()) gpus.push_back(0);
  return gpus;
}

struct ProblemState {
  std::vector<Plane> planes;  // latest pass at the current scale
  HostImage depth_image;      // unfiltered depth of the latest pass (source depth)
};

}  // namespace

std::vector<std::unique_ptr<Backend>> CreateBackends(const DvpPatchMatchOptions& options) {
  const int num_devices = NumCudaDevices();
  std::vector<std::unique_ptr<Backend>> backends;
  if (options.backend == "cpu" || (options.backend == "auto" && num_devices == 0)) {
    if (options.backend == "auto") {
      LOG(INFO) << "No CUDA device: running the CPU backend (slow; a GPU is much faster).";
    }
    backends.push_back(CreateCpuBackend(options.num_threads));
  } else {
    for (int g : ParseGpuIndices(options.gpu_index, num_devices)) {
      backends.push_back(CreateCudaBackend(g));
    }
  }
  return backends;
}

DvpRunSummary RunDvpPatchMatch(const DvpPatchMatchOptions& options,
                               const std::string& workspace_path,
                               const std::string& workspace_format,
                               const std::string& config_path) {
  return RunDvpPatchMatch(options, workspace_path, workspace_format, config_path,
                          [&options] { return CreateBackends(options); });
}

DvpRunSummary RunDvpPatchMatch(const DvpPatchMatchOptions& options,
                               const std::string& workspace_path,
                               const std::string& workspace_format,
                               const std::string& config_path_in,
                               const BackendFactory& make_backends) {
  const auto t_start = std::chrono::steady_clock::now();
  options.Check();
  std::string format = workspace_format;
  StringToLower(&format);
  if (format != "colmap" && format != "pmvs") {
    throw std::runtime_error("--workspace_format must be COLMAP or PMVS, not '" +
                             workspace_format + "'.");
  }
  if (!ExistsDir(workspace_path)) {
    throw std::runtime_error("Workspace " + workspace_path + " does not exist.");
  }
  const std::string stereo_path = JoinPaths(workspace_path, "stereo");
  const std::string config_path =
      config_path_in.empty() ? JoinPaths(stereo_path, "patch-match.cfg") : config_path_in;
  const std::string depth_dir = JoinPaths(stereo_path, "depth_maps");
  const std::string normal_dir = JoinPaths(stereo_path, "normal_maps");
  CreateDirIfNotExists(depth_dir);
  CreateDirIfNotExists(normal_dir);

  Model model;
  if (format == "colmap") {
    const std::string sparse = JoinPaths(workspace_path, "sparse");
    if (!ExistsFile(JoinPaths(sparse, "images.bin")) && !ExistsFile(JoinPaths(sparse, "images.txt"))) {
      throw std::runtime_error("No sparse model in " + sparse +
                               " (images.bin or images.txt); run colmap image_undistorter first.");
    }
  }
  model.Read(workspace_path, format);
  std::vector<std::pair<int, int>> original_sizes;
  for (auto& image : model.images) {
    original_sizes.emplace_back(image.GetWidth(), image.GetHeight());
    if (options.max_image_size > 0) image.Downsize(options.max_image_size, options.max_image_size);
  }

  std::vector<StereoProblem> problems =
      ReadStereoProblems(model, config_path, kMinTriangulationAngleDeg);
  problems.erase(std::remove_if(problems.begin(), problems.end(),
                                [&](const StereoProblem& p) {
                                  if (p.src_image_idxs.empty()) {
                                    LOG(WARNING) << "Ignoring " << model.GetImageName(p.ref_image_idx)
                                                 << ": it has no source images.";
                                    return true;
                                  }
                                  return false;
                                }),
                 problems.end());
  for (auto& p : problems) {
    if (p.src_image_idxs.size() > static_cast<size_t>(kMaxSourceViews)) {
      LOG(WARNING) << model.GetImageName(p.ref_image_idx) << ": using the first "
                   << kMaxSourceViews << " of " << p.src_image_idxs.size() << " source images.";
      p.src_image_idxs.resize(kMaxSourceViews);
    }
  }
  if (problems.empty()) throw std::runtime_error(config_path + " defines no usable problems.");

  // Depth ranges: COLMAP's robust ranges from the sparse points.
  const std::vector<std::pair<float, float>> depth_ranges = model.ComputeDepthRanges();

  const char* suffix = options.geom_consistency ? "geometric" : "photometric";
  auto out_path = [&](const std::string& dir, int image_idx, const char* type) {
    return JoinPaths(dir, model.GetImageName(image_idx) + "." + type + ".bin");
  };

  DvpRunSummary summary;
  summary.num_problems = static_cast<int>(problems.size());
  std::vector<bool> done(problems.size(), false);
  for (size_t i = 0; i < problems.size(); ++i) {
    const int r = problems[i].ref_image_idx;
    done[i] = !options.overwrite && ExistsFile(out_path(depth_dir, r, suffix)) &&
              ExistsFile(out_path(normal_dir, r, suffix));
    if (done[i]) ++summary.num_skipped;
  }
  if (summary.num_skipped == summary.num_problems) {
    LOG(INFO) << "All " << summary.num_problems << " problems have their outputs already; "
              << "nothing to do (--DvpPatchMatchStereo.overwrite 1 recomputes them).";
    return summary;
  }

  // Backends: created only once there is work, so that a finished
  // workspace resumes without touching a GPU.
  const std::vector<std::unique_ptr<Backend>> backends = make_backends();
  THROW_CHECK(!backends.empty());
  for (const auto& b : backends) summary.backend += (summary.backend.empty() ? "" : ",") + b->Name();

  // Images and priors of every image involved.
  std::vector<int> involved;
  for (const auto& p : problems) {
    involved.push_back(p.ref_image_idx);
    involved.insert(involved.end(), p.src_image_idxs.begin(), p.src_image_idxs.end());
  }
  std::sort(involved.begin(), involved.end());
  involved.erase(std::unique(involved.begin(), involved.end()), involved.end());

  int max_side = 0;
  for (int idx : involved) {
    max_side = std::max<int>(max_side, std::max(model.images[idx].GetWidth(), model.images[idx].GetHeight()));
  }
  int num_scales = options.num_scales;
  if (num_scales < 0) {
    num_scales = 1;
    while ((max_side >> (num_scales - 1)) > options.coarsest_max_size && num_scales < 8) ++num_scales;
  }
  summary.num_scales = num_scales;

  const std::string prior_path =
      options.prior_path.empty() ? JoinPaths(stereo_path, "dvp_priors") : options.prior_path;
  const bool want_labels = options.kernel.use_anchors && options.kernel.edge_aligned_anchors;
  const bool have_priors = ExistsDir(prior_path);
  if ((want_labels || options.init_from_prior_depth) && !have_priors) {
    if (options.init_from_prior_depth) {
      throw std::runtime_error("--DvpPatchMatchStereo.init_from_prior_depth needs the priors in " +
                               prior_path + "; run colmap dvp_prior_extractor first.");
    }
    LOG(WARNING) << "No priors in " << prior_path
                 << ": running without the depth-edge aligned prior (run colmap "
                    "dvp_prior_extractor first to use it).";
  }
  std::vector<bool> is_ref(model.images.size(), false);
  for (const auto& p : problems) is_ref[p.ref_image_idx] = true;

  std::vector<ViewInfo> views(model.images.size());
  for (int idx : involved) {
    const Image& image = model.images[idx];
    ViewInfo& v = views[idx];
    v.name = model.GetImageName(idx);
    v.world_to_cam = RigidFromColmap(image.GetR(), image.GetT());
    const int w = static_cast<int>(image.GetWidth()), h = static_cast<int>(image.GetHeight());
    ImageScale s0;
    s0.gray = ReadWorkingImage(image.GetPath(), w, h);
    s0.K = Intrinsics{image.GetK()[0], image.GetK()[4], image.GetK()[2], image.GetK()[5]};
    v.scales.push_back(std::move(s0));
    for (int s = 1; s < num_scales; ++s) {
      ImageScale next;
      next.gray = Downsample2x(v.scales.back().gray);
      next.K = ScaleIntrinsics(v.scales[0].K, w, h, next.gray.width, next.gray.height);
      v.scales.push_back(std::move(next));
    }
    const auto [ow, oh] = original_sizes[idx];
    if (is_ref[idx] && have_priors && want_labels) {
      const std::string path = JoinPaths(prior_path, v.name + ".labels.bin");
      if (!ExistsFile(path)) {
        throw std::runtime_error("Prior label map " + path +
                                 " is missing; run colmap dvp_prior_extractor on this workspace "
                                 "(or --DvpPatchMatchStereo.edge_aligned_anchors 0).");
      }
      v.labels = ReadPriorMap(path, /*labels=*/true, ow, oh, w, h);
    }
    if (is_ref[idx] && options.init_from_prior_depth) {
      const std::string path = JoinPaths(prior_path, v.name + ".depth.bin");
      if (!ExistsFile(path)) {
        throw std::runtime_error("Prior depth map " + path +
                                 " is missing; run colmap dvp_prior_extractor on this workspace.");
      }
      v.prior_depth = ReadPriorMap(path, /*labels=*/false, ow, oh, w, h);
    }
  }
  for (size_t i = 0; i < problems.size(); ++i) {
    if (!done[i]) continue;
    const int r = problems[i].ref_image_idx;
    views[r].done_depth = ReadFinishedDepthMap(out_path(depth_dir, r, suffix));
  }
  LOG(INFO) << "dvp_patch_match_stereo: " << problems.size() << " problems ("
            << summary.num_skipped << " already done), " << num_scales << " scale(s), backend "
            << summary.backend;

  std::vector<ProblemState> state(problems.size());
  // Latest depth of every image at the current scale, for geometric terms.
  auto source_depth = [&](int image_idx, int scale) -> const HostImage* {
    for (size_t i = 0; i < problems.size(); ++i) {
      if (problems[i].ref_image_idx != image_idx) continue;
      if (done[i]) return nullptr;  // filled below per scale
      return state[i].depth_image.Empty() ? nullptr : &state[i].depth_image;
    }
    return nullptr;
  };
  std::vector<HostImage> done_depth_at_scale(model.images.size());

  int pass_counter = 0;
  std::mutex log_mutex;
  auto run_pass = [&](int scale, bool geometric, const char* pass_name) {
    const int pass_index = pass_counter++;
    // Snapshot source depths so every problem of this pass sees the previous
    // pass (the order of problems and workers then cannot change results).
    // Photometric passes of finer scales see the coarser scale's depths
    // (for visibility restoration only: the geometric term is off there).
    std::vector<HostImage> depth_snapshot(model.images.size());
    for (int idx : involved) {
      const HostImage* d = source_depth(idx, scale);
      const HostImage& size = views[idx].scales[scale].gray;
      if (d != nullptr) {
        depth_snapshot[idx] = d->width == size.width ? *d : ResampleNearest(*d, size.width, size.height);
      } else if (!done_depth_at_scale[idx].Empty()) {
        depth_snapshot[idx] = done_depth_at_scale[idx];
      }
    }
    RunOnWorkers(problems.size(), backends.size(), [&](size_t w, size_t i) {
          if (done[i]) return;
          const auto t0 = std::chrono::steady_clock::now();
          const StereoProblem& prob = problems[i];
          const ViewInfo& ref = views[prob.ref_image_idx];
          const ImageScale& rs = ref.scales[scale];
          PassProblem pp;
          pp.ref_image = &rs.gray;
          pp.K = rs.K;
          HostImage labels;
          if (!ref.labels.Empty()) {
            labels = ResampleNearest(ref.labels, rs.gray.width, rs.gray.height);
            pp.labels = &labels;
          }
          for (int src : prob.src_image_idxs) {
            const ViewInfo& sv = views[src];
            PassSource ps;
            ps.image = &sv.scales[scale].gray;
            ps.K = sv.scales[scale].K;
            ps.src_from_ref = Compose(sv.world_to_cam, Inverse(ref.world_to_cam));
            ps.ref_from_src = Inverse(ps.src_from_ref);
            if (!depth_snapshot[src].Empty()) ps.depth = &depth_snapshot[src];
            pp.sources.push_back(ps);
          }
          KernelParams params = options.ToKernelParams();
          params.pass_index = pass_index;
          params.geometric = geometric;
          const float dmin =
              params.depth_min > 0 ? params.depth_min : depth_ranges[prob.ref_image_idx].first;
          const float dmax =
              params.depth_max > 0 ? params.depth_max : depth_ranges[prob.ref_image_idx].second;
          if (!(dmin > 0 && dmax > dmin)) {
            throw std::runtime_error(
                "Image " + ref.name +
                " sees no sparse points, so its depth range is unknown; pass "
                "--DvpPatchMatchStereo.depth_min and depth_max.");
          }
          params.depth_min = dmin;
          params.depth_max = dmax;
          if (params.anchor_max_radius <= 0) {
            params.anchor_max_radius = std::max(rs.gray.width, rs.gray.height) / 2;
          }
          std::vector<Plane> init;
          ProblemState& st = state[i];
          if (geometric) {
            pp.random_init = false;
            init = st.planes;
          } else if (scale + 1 < num_scales) {
            const ImageScale& coarse = ref.scales[scale + 1];
            pp.random_init = false;
            init = UpsamplePlanes(st.planes, coarse.K, coarse.gray.width, coarse.gray.height, rs.K,
                                  rs.gray.width, rs.gray.height);
          } else if (!ref.prior_depth.Empty()) {
            pp.random_init = false;
            const HostImage d = ResampleNearest(ref.prior_depth, rs.gray.width, rs.gray.height);
            init.resize(d.data.size());
            for (size_t k = 0; k < d.data.size(); ++k) {
              init[k].depth = d.data[k];
              init[k].n = MakeVec3(0, 0, 0);  // InitPixel draws a facing normal
            }
          }
          pp.init_planes = &init;
          pp.params = params;
          PassResult result = backends[w]->RunPass(pp);
          st.planes = std::move(result.planes);
          st.depth_image.width = rs.gray.width;
          st.depth_image.height = rs.gray.height;
          st.depth_image.data.resize(st.planes.size());
          for (size_t k = 0; k < st.planes.size(); ++k) st.depth_image.data[k] = st.planes[k].depth;
          // The deformable share shows how far the prior's areas let the
          // anchor search reach.
          size_t num_reliable = 0, num_valid = 0, num_deformable = 0;
          for (uint8_t r : result.reliable) num_reliable += r;
          for (size_t k = 0; k < result.num_anchors.size(); ++k) {
            num_deformable += IsDeformable(params, result.reliable[k], result.num_anchors[k]);
          }
          for (float d : result.filtered_depth) num_valid += d > 0;
          if (scale == 0) {
            const bool final_pass = std::string(pass_name) == (options.geom_consistency ? "geometric-final" : "photometric");
            if (!geometric || final_pass) {
              const char* type = geometric ? "geometric" : "photometric";
              WriteOutputs(out_path(depth_dir, prob.ref_image_idx, type),
                           out_path(normal_dir, prob.ref_image_idx, type), rs.gray.width,
                           rs.gray.height, result.filtered_depth, st.planes);
            }
          }
          const double secs =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::lock_guard<std::mutex> lock(log_mutex);
          const double n = static_cast<double>(st.planes.size());
          LOG(INFO) << StringPrintf(
              "[scale %d/%d, %s] %s (%dx%d, %d sources) on %s: %.2f s, %.0f%% reliable, "
              "%.0f%% deformable, %.0f%% kept",
              num_scales - scale, num_scales, pass_name, ref.name.c_str(), rs.gray.width,
              rs.gray.height, static_cast<int>(pp.sources.size()), backends[w]->Name().c_str(),
              secs, 100.0 * num_reliable / n, 100.0 * num_deformable / n, 100.0 * num_valid / n);
    });
  };

  for (int scale = num_scales - 1; scale >= 0; --scale) {
    for (size_t i = 0; i < problems.size(); ++i) {
      if (!done[i]) continue;
      const int r = problems[i].ref_image_idx;
      const ImageScale& s = views[r].scales[scale];
      done_depth_at_scale[r] = ResampleNearest(views[r].done_depth, s.gray.width, s.gray.height);
    }
    run_pass(scale, false, "photometric");
    if (options.geom_consistency) {
      for (int g = 0; g < options.num_geom_passes; ++g) {
        const bool last = g + 1 == options.num_geom_passes;
        run_pass(scale, true, last ? "geometric-final" : "geometric");
      }
    }
  }
  summary.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  LOG(INFO) << StringPrintf("dvp_patch_match_stereo finished %d problems in %.1f s",
                            summary.num_problems - summary.num_skipped, summary.seconds);
  return summary;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
