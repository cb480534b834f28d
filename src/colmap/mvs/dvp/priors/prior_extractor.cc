// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/prior_extractor.h"

#include "colmap/mvs/dvp/priors/edges.h"
#include "colmap/mvs/dvp/priors/prior_io.h"
#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/mvs/dvp/util/gray_image.h"
#include "colmap/mvs/dvp/util/compact_sparse_model.h"
#include "colmap/mvs/dvp/workspace/image_selection.h"
#include "colmap/mvs/dvp/workspace/opened_workspace.h"
#include "colmap/util/logging.h"
#include "colmap/util/threading.h"
#include "colmap/util/timer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <mutex>
#include <sstream>
#include <unordered_map>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

// Below this fraction of inlying SfM points an alignment is reported as
// doubtful (the monocular map may not fit the scene).
constexpr double kDoubtfulInlierFraction = 0.5;

std::string Percent(double fraction) {
  std::ostringstream out;
  out.precision(1);
  out << std::fixed << 100.0 * fraction << "%";
  return out.str();
}

// The image as the prior's steps take it: gray levels 0..255.
Grid<float> ReadGrayLevels(const std::string& path) {
  const Grid<uint8_t> bytes = ReadGrayImage(
      path, "The workspace's images/ folder must hold every image of sparse/.");
  Grid<float> gray(bytes.width, bytes.height);
  std::copy(bytes.data.begin(), bytes.data.end(), gray.data.begin());
  return gray;
}

std::string FindDepthMapFile(const std::string& depth_maps_dir,
                             const std::string& image_name) {
  for (const char* kind : {".geometric.bin", ".photometric.bin"}) {
    const fs::path path = fs::path(depth_maps_dir) / (image_name + kind);
    if (fs::is_regular_file(path)) return path.string();
  }
  return "";
}

struct Workspace {
  std::string images_dir;
  std::string mono_dir;
  std::string depth_maps_dir;
  std::string priors_dir;
  bool use_mono = true;
  MapKind mono_kind = MapKind::kInverseDepth;
};

// An image's input without its gray levels: coarse depth, points, camera.
ImagePriorInput LoadCoarseInput(const Workspace& workspace, const CompactSparseModel& model,
                                const int view) {
  const CompactSparseModel::View& image = model.views[view];
  const CompactSparseModel::ViewObservations& observed = model.view_observations[view];
  ImagePriorInput input;
  input.name = image.name;
  input.intrinsics.fx = observed.focal_x;
  input.intrinsics.fy = observed.focal_y;
  input.intrinsics.cx = observed.principal_x;
  input.intrinsics.cy = observed.principal_y;

  std::string depth_path;
  Grid<float> map;
  MapKind kind = MapKind::kDepth;
  if (workspace.use_mono) {
    depth_path = FindMonoDepthFile(workspace.mono_dir, image.name);
    THROW_CHECK(!depth_path.empty())
        << "No monocular depth map for image " << image.name << " in "
        << workspace.mono_dir << " (looked for " << image.name
        << ".{npy,pfm,png,bin} and the same without the image extension). "
           "Run tools/depth_anything_v2.py on the workspace, or pass "
           "--DvpPriors.coarse_depth_source depth_maps.";
    map = ReadScalarMap(depth_path);
    kind = workspace.mono_kind;
  } else {
    depth_path = FindDepthMapFile(workspace.depth_maps_dir, image.name);
    THROW_CHECK(!depth_path.empty())
        << "No depth map for image " << image.name << " in "
        << workspace.depth_maps_dir << " (looked for " << image.name
        << ".geometric.bin and .photometric.bin). Run patch_match_stereo "
           "first, or provide monocular maps in "
        << workspace.mono_dir << ".";
    map = ReadFloatMat(depth_path);
    input.metric = true;
  }
  CheckNotNegated(map, kind, depth_path);
  const Grid<float> raw = ToInverseDepth(map, kind);
  input.inverse_depth = ResampleToSize(raw, static_cast<int>(image.width),
                                       static_cast<int>(image.height), depth_path);

  for (const CompactSparseModel::Observation& observation : observed.observations) {
    const Eigen::Vector3d in_camera = observed.cam_from_world * model.point_xyz[observation.point];
    if (in_camera.z() > 0) input.points.push_back({observation.x, observation.y, in_camera.z()});
  }
  return input;
}

ImagePriorInput LoadImageInput(const Workspace& workspace, const CompactSparseModel& model,
                               const int view) {
  const CompactSparseModel::View& image = model.views[view];
  const std::string image_path = (fs::path(workspace.images_dir) / image.name).string();
  Grid<float> gray = ReadGrayLevels(image_path);
  THROW_CHECK(gray.width == static_cast<int>(image.width) &&
              gray.height == static_cast<int>(image.height))
      << "Image " << image_path << " is " << gray.width << "x" << gray.height
      << " but its camera in sparse/ is " << image.width << "x" << image.height
      << ": the workspace is inconsistent; re-run image_undistorter.";
  ImagePriorInput input = LoadCoarseInput(workspace, model, view);
  input.gray = std::move(gray);
  return input;
}

// Samples along the longer side of the coarse maps the cross-view refit
// compares: enough for a 2-parameter fit, a few kB per image.
constexpr int kCrossViewSamples = 128;
constexpr size_t kCrossViewPoints = 1000;

// The coarse view of one image; unaligned (and so unused) if its inputs
// cannot be read, which its own prior then reports.
CoarseView LoadCoarseView(const Workspace& workspace, const CompactSparseModel& model,
                          const int image, const DvpPriorOptions& options) {
  CoarseView view;
  try {
    const ImagePriorInput input = LoadCoarseInput(workspace, model, image);
    const Rigid3d& cam_from_world = model.view_observations[image].cam_from_world;
    view.samples = SampleCoarse(input.inverse_depth, kCrossViewSamples, &view.step);
    view.intrinsics = input.intrinsics;
    view.rotation = cam_from_world.rotation.toRotationMatrix();
    view.translation = cam_from_world.translation;
    view.alignment = AlignToPoints(input.inverse_depth, input.points, options.min_alignment_points,
                                   options.alignment_inlier_threshold);
    // Every k-th point: the refit fits two numbers, and a few thousand
    // points per image would dominate the memory of a large model.
    const size_t stride = input.points.size() / kCrossViewPoints + 1;
    for (size_t k = 0; k < input.points.size(); k += stride) view.points.push_back(input.points[k]);
  } catch (const std::exception&) {
    view.alignment.success = false;
  }
  return view;
}

// The cross-view refit of each view of `image_ids`, from the coarse maps of
// those views and of the views they overlap most.
std::unordered_map<int, CrossViewFit> CrossViewFits(const Workspace& workspace,
                                                    const CompactSparseModel& model,
                                                    const std::vector<int>& image_ids,
                                                    const DvpPriorOptions& options) {
  Timer timer;
  timer.Start();
  std::unordered_map<int, std::vector<int>> neighbors;
  std::unordered_map<int, int> index;
  std::vector<int> involved;
  const auto involve = [&](int id) {
    if (index.emplace(id, static_cast<int>(involved.size())).second) involved.push_back(id);
  };
  for (const int id : image_ids) {
    involve(id);
    neighbors[id] = MostOverlappingViews(model, id, options.cross_view_neighbors);
    for (const int other : neighbors[id]) involve(other);
  }
  std::vector<CoarseView> views(involved.size());
  ThreadPool pool(GetEffectiveNumThreads(options.num_threads));
  for (size_t k = 0; k < involved.size(); ++k) {
    pool.AddTask([&, k]() { views[k] = LoadCoarseView(workspace, model, involved[k], options); });
  }
  pool.Wait();
  std::vector<CrossViewFit> refits(image_ids.size());
  for (size_t k = 0; k < image_ids.size(); ++k) {
    pool.AddTask([&, k]() {
      std::vector<int> others;
      for (const int other : neighbors.at(image_ids[k])) others.push_back(index.at(other));
      refits[k] = RefitAcrossViews(views, index.at(image_ids[k]), others, options.CrossViewWeight());
    });
  }
  pool.Wait();
  std::unordered_map<int, CrossViewFit> fits;
  for (size_t k = 0; k < image_ids.size(); ++k) fits[image_ids[k]] = refits[k];
  LOG(INFO) << "Cross-view alignment: " << image_ids.size() << " images refit against "
            << involved.size() << " coarse maps in " << std::fixed << std::setprecision(1)
            << timer.ElapsedSeconds() << " s";
  return fits;
}

void RemoveQuietly(const std::string& path) {
  std::error_code error;
  fs::remove(path, error);
}

bool AnyOutputExists(const std::string& priors_dir, const std::string& name) {
  return fs::exists(LabelMapPath(priors_dir, name)) ||
         fs::exists(EdgeMapPath(priors_dir, name)) ||
         fs::exists(PriorDepthPath(priors_dir, name));
}

}  // namespace

ImagePrior ComputeImagePrior(const ImagePriorInput& input,
                             const DvpPriorOptions& options) {
  THROW_CHECK_EQ(input.gray.width, input.inverse_depth.width);
  THROW_CHECK_EQ(input.gray.height, input.inverse_depth.height);
  ImagePrior prior;
  EdgeOptions edge_options;
  edge_options.smoothing = options.edge_smoothing;
  edge_options.min_threshold = options.edge_min_threshold;
  edge_options.noise_factor = options.edge_noise_factor;
  prior.edges = DetectEdges(input.gray, edge_options);

  if (input.metric) {
    prior.inverse_depth = input.inverse_depth;
    prior.aligned = true;
  } else {
    prior.alignment =
        AlignToPoints(input.inverse_depth, input.points,
                      options.min_alignment_points,
                      options.alignment_inlier_threshold);
    if (prior.alignment.success && input.cross_view.num_samples > 0) {
      prior.alignment.scale = input.cross_view.scale;
      prior.alignment.shift = input.cross_view.shift;
    }
    if (prior.alignment.success) {
      prior.inverse_depth = ApplyAlignment(input.inverse_depth, prior.alignment);
      prior.aligned = true;
      const double inliers =
          static_cast<double>(prior.alignment.num_inliers) /
          prior.alignment.num_points;
      if (inliers < kDoubtfulInlierFraction) {
        prior.warning = "only " + Percent(inliers) +
                        " of its SfM points fit the aligned monocular depth";
      }
    } else {
      // Without points the shift is unknown; a zero shift is the best guess
      // for relative inverse depth, and all the metric output is withheld.
      Alignment identity;
      prior.inverse_depth = ApplyAlignment(input.inverse_depth, identity);
      const std::string why =
          prior.alignment.num_points < options.min_alignment_points
              ? "only " + std::to_string(prior.alignment.num_points) +
                    " SfM points with depth (need " +
                    std::to_string(options.min_alignment_points) + ")"
              : "no positive scale maps its monocular map onto its " +
                    std::to_string(prior.alignment.num_points) +
                    " SfM points (is the map constant, or not of "
                    "--DvpPriors.mono_depth_type?)";
      prior.warning = why +
                      ", so its depth prior is written as invalid (zeros) and "
                      "its labels come from the unaligned monocular map";
    }
  }
  prior.depth = prior.aligned
                    ? InverseToDepth(prior.inverse_depth)
                    : Grid<float>(input.gray.width, input.gray.height, 0.0f);
  prior.areas = ComputeHomogeneousAreas(prior.edges, prior.inverse_depth,
                                        input.intrinsics, options);
  return prior;
}

void WriteImagePrior(const std::string& priors_dir,
                     const std::string& image_name,
                     const ImagePrior& prior,
                     const Grid<float>& gray,
                     const bool write_previews) {
  const std::string depth_path = PriorDepthPath(priors_dir, image_name);
  const std::string edges_path = EdgeMapPath(priors_dir, image_name);
  const std::string labels_path = LabelMapPath(priors_dir, image_name);
  std::vector<std::string> written;
  try {
    WriteFloatMat(depth_path, prior.depth);
    written.push_back(depth_path);
    Grid<uint8_t> edges = prior.edges;
    for (uint8_t& value : edges.data) value = value ? 255 : 0;
    WriteGrayPng(edges_path, edges);
    written.push_back(edges_path);
    if (write_previews) {
      const auto preview = [&](const char* what) {
        written.push_back(PreviewPath(priors_dir, image_name, what));
        return written.back();
      };
      WriteRgbPng(preview("regions"), RenderLabels(prior.areas.dispersed));
      WriteRgbPng(preview("eroded"), RenderLabels(prior.areas.eroded));
      WriteRgbPng(preview("dilated"), RenderLabels(prior.areas.dilated));
      WriteRgbPng(preview("labels"), RenderLabels(prior.areas.labels, &gray));
      WriteGrayPng(preview("inverse_depth"),
                   RenderInverseDepth(prior.inverse_depth));
    }
    // Last: with it the image counts as finished.
    WriteLabelMap(labels_path, prior.areas.labels);
  } catch (...) {
    for (const std::string& path : written) RemoveQuietly(path);
    RemoveQuietly(labels_path);
    throw;
  }
}

DvpPriorExtractor::DvpPriorExtractor(const DvpPriorOptions& options,
                                     std::string workspace_path)
    : options_(options), workspace_path_(std::move(workspace_path)) {}

namespace {

// The folders of the coarse depth, checked (the extractor's own checks of
// an opened workspace); logs where the coarse depth comes from.
Workspace ResolveInputs(const DvpPriorOptions& options, const WorkspacePaths& paths) {
  Workspace workspace;
  workspace.images_dir = paths.ImagesDir();
  workspace.mono_dir = options.MonoDepthDir(paths.Root());
  workspace.depth_maps_dir = paths.DepthMapsDir();
  workspace.priors_dir = paths.PriorsDir();
  workspace.mono_kind = options.mono_depth_type == "depth"
                            ? MapKind::kDepth
                            : MapKind::kInverseDepth;
  THROW_CHECK(options.mono_depth_path.empty() ||
              fs::is_directory(options.mono_depth_path))
      << "--DvpPriors.mono_depth_path " << options.mono_depth_path
      << " does not exist (or is no folder). Fix the path, or leave it empty "
         "for <workspace>/mono_depth.";
  if (options.coarse_depth_source.empty()) {
    workspace.use_mono = fs::is_directory(workspace.mono_dir);
  } else {
    workspace.use_mono = options.coarse_depth_source == "mono";
  }
  if (workspace.use_mono) {
    THROW_CHECK(fs::is_directory(workspace.mono_dir))
        << "Monocular depth folder " << workspace.mono_dir
        << " does not exist. Run tools/depth_anything_v2.py, set "
           "--DvpPriors.mono_depth_path, or use "
           "--DvpPriors.coarse_depth_source depth_maps.";
  } else {
    THROW_CHECK(fs::is_directory(workspace.depth_maps_dir))
        << "Neither monocular maps (" << workspace.mono_dir
        << ") nor depth maps (" << workspace.depth_maps_dir
        << ") exist. Run tools/depth_anything_v2.py on the workspace, or "
           "patch_match_stereo first.";
  }
  LOG(INFO) << "Coarse depth: "
            << (workspace.use_mono
                    ? "monocular maps in " + workspace.mono_dir + " (" +
                          options.mono_depth_type + ")"
                    : "depth maps in " + workspace.depth_maps_dir);
  return workspace;
}

// The progress line's account of one image's prior.
std::string DescribePrior(const ImagePriorInput& input, const ImagePrior& prior) {
  const HomogeneousAreas& areas = prior.areas;
  size_t labelled = 0;
  for (const int32_t label : areas.labels.data) labelled += label >= 0;
  std::ostringstream line;
  line << areas.num_dispersed << " regions > eta, " << areas.num_splits
       << " splits, " << areas.num_merges << " merges, "
       << areas.num_filtered << " px filtered -> " << areas.num_areas
       << " areas (" << areas.num_reliable << " reliable), "
       << Percent(static_cast<double>(labelled) / areas.labels.Size())
       << " labelled; ";
  if (input.metric) {
    line << "metric depth maps";
  } else if (prior.alignment.success) {
    line << "aligned to " << prior.alignment.num_inliers << "/"
         << prior.alignment.num_points << " SfM points (median residual "
         << Percent(prior.alignment.median_residual) << ", scale "
         << prior.alignment.scale << ", shift " << prior.alignment.shift << ")";
    if (input.cross_view.num_samples > 0) {
      line << " refit to " << input.cross_view.num_samples << " samples of "
           << input.cross_view.num_views << " other views";
    }
  } else {
    line << "not aligned";
  }
  return line.str();
}

// Per image of `image_ids`, why its prior must be computed: empty when its
// outputs exist and read back (resume skips it), "overwrite" with overwrite.
// The checks read the outputs back, so they run on the pool, once.
std::vector<std::string> ReasonsToCompute(const Workspace& workspace,
                                          const CompactSparseModel& model,
                                          const std::vector<int>& image_ids,
                                          const DvpPriorOptions& options) {
  std::vector<std::string> reasons(image_ids.size(), "overwrite");
  if (options.overwrite) return reasons;
  ThreadPool pool(GetEffectiveNumThreads(options.num_threads));
  for (size_t k = 0; k < image_ids.size(); ++k) {
    pool.AddTask([&, k]() {
      const CompactSparseModel::View& image = model.views[image_ids[k]];
      reasons[k] = CheckPriorOutputs(workspace.priors_dir, image.name,
                                     static_cast<int>(image.width),
                                     static_cast<int>(image.height));
    });
  }
  pool.Wait();
  return reasons;
}

// The cross-view refits of the images still to compute (a finished run
// resumed reads no map); their neighbours' maps are read whether finished
// or not. None without monocular maps or with the refit off.
std::unordered_map<int, CrossViewFit> PendingCrossViewFits(
    const Workspace& workspace, const CompactSparseModel& model,
    const std::vector<int>& image_ids, const std::vector<std::string>& reasons,
    const DvpPriorOptions& options) {
  if (!workspace.use_mono || options.CrossViewWeight() <= 0) return {};
  std::vector<int> pending;
  for (size_t k = 0; k < image_ids.size(); ++k) {
    if (!reasons[k].empty()) pending.push_back(image_ids[k]);
  }
  if (pending.empty()) return {};
  return CrossViewFits(workspace, model, pending, options);
}

// What the images of a run share while the pool computes their priors.
class PriorRun {
 public:
  PriorRun(const Workspace& workspace, const CompactSparseModel& model,
           const DvpPriorOptions& options,
           const std::unordered_map<int, CrossViewFit>& cross_view_fits)
      : workspace_(workspace),
        model_(model),
        options_(options),
        cross_view_fits_(cross_view_fits) {}

  // Computes and writes the prior of one image unless `reason` (to compute
  // it, ReasonsToCompute) is empty; logs its progress line. A failure is
  // the image's own: it goes to the summary.
  void Process(int view, const std::string& reason) {
    const std::string& name = model_.views[view].name;
    if (reason.empty()) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++summary.num_skipped;
      LOG(INFO) << Progress(name) << "done earlier, skipped";
      return;
    }
    if (!options_.overwrite && AnyOutputExists(workspace_.priors_dir, name)) {
      std::lock_guard<std::mutex> lock(mutex_);
      LOG(WARNING) << "Image " << name << ": " << reason << "; recomputing its prior.";
    }
    Timer timer;
    timer.Start();
    try {
      ImagePriorInput input = LoadImageInput(workspace_, model_, view);
      const auto fit = cross_view_fits_.find(view);
      if (fit != cross_view_fits_.end()) input.cross_view = fit->second;
      const ImagePrior prior = ComputeImagePrior(input, options_);
      WriteImagePrior(workspace_.priors_dir, name, prior, input.gray, options_.write_previews);
      const std::string line = DescribePrior(input, prior);
      std::lock_guard<std::mutex> lock(mutex_);
      ++summary.num_written;
      LOG(INFO) << Progress(name) << line << " in " << std::fixed << std::setprecision(1)
                << timer.ElapsedSeconds() << " s";
      if (!prior.warning.empty()) {
        LOG(WARNING) << "Image " << name << ": " << prior.warning << ".";
      }
    } catch (const std::exception& error) {
      std::lock_guard<std::mutex> lock(mutex_);
      summary.failed.push_back(name + ": " + error.what());
      LOG(ERROR) << Progress(name) << "FAILED, nothing written: " << error.what();
    }
  }

  PriorExtractionSummary summary;  // written under the mutex

 private:
  // "[finished/total] name: ", counting this image as finished.
  std::string Progress(const std::string& name) {
    return "[" + std::to_string(++finished_) + "/" + std::to_string(summary.num_images) + "] " +
           name + ": ";
  }

  const Workspace& workspace_;
  const CompactSparseModel& model_;
  const DvpPriorOptions& options_;
  const std::unordered_map<int, CrossViewFit>& cross_view_fits_;
  std::mutex mutex_;
  std::atomic<int> finished_{0};
};

}  // namespace

PriorExtractionSummary DvpPriorExtractor::Run() {
  THROW_CHECK(options_.Check()) << "Invalid DvpPriors options.";
  const WorkspacePaths paths(workspace_path_);
  const ShardSelection selection = options_.Selection();
  Workspace workspace;
  const OpenedWorkspace opened(
      paths, WorkspaceLayout::kColmap, "dvp_prior_extractor", selection,
      [&] { workspace = ResolveInputs(options_, paths); }, {paths.PriorsDir()});
  const CompactSparseModel model = opened.ReadModel(SparseModelParts::kWithObservations);
  const std::vector<int> image_ids = SelectViews(model, selection, "--DvpPriors.image_names");
  const std::vector<std::string> reasons =
      ReasonsToCompute(workspace, model, image_ids, options_);
  const std::unordered_map<int, CrossViewFit> cross_view_fits =
      PendingCrossViewFits(workspace, model, image_ids, reasons, options_);

  PriorRun run(workspace, model, options_, cross_view_fits);
  run.summary.num_images = static_cast<int>(image_ids.size());
  ThreadPool pool(GetEffectiveNumThreads(options_.num_threads));
  for (size_t k = 0; k < image_ids.size(); ++k) {
    pool.AddTask([&, k]() { run.Process(image_ids[k], reasons[k]); });
  }
  pool.Wait();
  return run.summary;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
