// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "benchmark/generator/scene_generator.h"

#include "benchmark/generator/camera_path.h"
#include "benchmark/generator/gt_point_cloud.h"
#include "benchmark/generator/mono_depth.h"
#include "benchmark/generator/renderer.h"
#include "benchmark/generator/room_layout.h"
#include "benchmark/generator/scene_json.h"
#include "benchmark/generator/sparse_model.h"
#include "benchmark/generator/workspace_io.h"
#include "colmap/mvs/dvp/util/atomic_file.h"
#include "colmap/mvs/dvp/util/mat_file.h"
#include "colmap/mvs/dvp/util/npy_file.h"
#include "colmap/mvs/dvp/workspace/workspace_paths.h"
#include "colmap/util/logging.h"
#include "colmap/util/misc.h"
#include "colmap/util/timer.h"

#include <algorithm>
#include <set>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace colmap {
namespace dvp_bench {
namespace {

void MakeWorkspaceDirs(const std::string& root) {
  for (const char* dir :
       {"", "images", "sparse", "stereo", "stereo/depth_maps",
        "stereo/normal_maps", "stereo/consistency_graphs", "gt",
        "gt/depth_maps", "gt/normal_maps", "gt/segments", "gt/textureless",
        "mono_depth"}) {
    CreateDirIfNotExists(JoinPaths(root, dir), /*recursive=*/true);
  }
}

// Files from an earlier, larger run would be taken for part of this one.
void WarnAboutStaleImages(const std::string& root,
                          const std::vector<View>& views) {
  const std::string images = JoinPaths(root, "images");
  if (!ExistsDir(images)) {
    return;
  }
  std::set<std::string> names;
  for (const View& view : views) {
    names.insert(view.name);
  }
  for (const std::string& path : GetFileList(images)) {
    if (names.count(GetPathBaseName(path)) == 0) {
      LOG(WARNING) << path << " is not part of this scene: " << root
                   << " holds files of an earlier run. Use an empty "
                      "--output_path.";
      return;
    }
  }
}

void WriteStereoConfigs(const std::string& root,
                        const std::vector<View>& views,
                        const int num_sources) {
  const int n = std::min(num_sources, static_cast<int>(views.size()) - 1);
  std::ostringstream patch_match;
  std::ostringstream fusion;
  for (const View& view : views) {
    patch_match << view.name << "\n__auto__, " << n << "\n";
    fusion << view.name << "\n";
  }
  const mvs::dvp::WorkspacePaths paths(root);
  mvs::dvp::WriteFileAtomically(paths.PatchMatchConfigPath(), patch_match.str());
  mvs::dvp::WriteFileAtomically(JoinPaths(paths.StereoDir(), "fusion.cfg"),
                                fusion.str());
}

// A map of the renderer's (width x height, row-major) in the library's
// file formats.
void WriteMat(const std::string& path, int width, int height, int depth,
              const std::vector<float>& data) {
  mvs::dvp::WriteMatFile(path, {width, height, depth, data});
}

void WriteMonoDepth(const std::string& path, const MonoDepthMap& mono) {
  mvs::dvp::Grid<float> map;
  map.width = mono.width;
  map.height = mono.height;
  map.data = mono.data;
  mvs::dvp::WriteNpy(path, map);
}

// Pixels that show a thin structure (table legs, the pole).
std::vector<uint8_t> ThinMask(const Scene& scene,
                              const std::vector<float>& segments) {
  std::vector<uint8_t> mask(segments.size(), 0);
  for (size_t i = 0; i < segments.size(); ++i) {
    const int id = static_cast<int>(segments[i]);
    int face = 0;
    if (id > 0 && scene.ObjectOfSegment(id, &face).role == "thin") {
      mask[i] = 255;
    }
  }
  return mask;
}

}  // namespace

GenerationSummary GenerateScene(const SceneOptions& unresolved) {
  const SceneOptions options = unresolved.Resolved();
  THROW_CHECK(options.Check())
      << "Invalid dvp_make_scene options; the log names the failed check.";
#ifdef _OPENMP
  if (options.num_threads > 0) {
    omp_set_num_threads(options.num_threads);
  }
#endif
  Timer timer;
  timer.Start();

  const Scene scene = BuildRoomScene(options);
  const CameraIntrinsics camera =
      CameraIntrinsics::FromFov(options.width, options.height, options.fov_deg);
  const std::vector<View> views = MakeCameraPath(scene, options);
  const std::string& root = options.output_path;
  WarnAboutStaleImages(root, views);
  MakeWorkspaceDirs(root);
  LOG(INFO) << "Scene " << options.preset << " seed " << options.seed << ": "
            << scene.objects.size() << " objects, " << views.size()
            << " views of " << camera.width << "x" << camera.height;

  RenderOptions render_options;
  render_options.supersample = options.supersample;
  render_options.noise_sigma = options.noise_sigma;
  render_options.seed = options.seed;
  MonoDepthOptions mono_options;
  mono_options.long_side = options.mono_long_side;
  mono_options.seed = options.seed;
  mono_options.blur_sigma_px = options.mono_blur_px;
  mono_options.max_gain_distortion = options.mono_gain_distortion;
  mono_options.scale_drift = options.mono_scale_drift;

  GtPointCloud cloud(options.gt_voxel_size);
  std::vector<MonoDepthMap> mono(views.size());
  for (size_t i = 0; i < views.size(); ++i) {
    const View& view = views[i];
    render_options.view_index = static_cast<int>(i);
    const RenderedView rendered = RenderView(scene, camera, view, render_options);
    const int w = rendered.width;
    const int h = rendered.height;
    WritePngAtomic(mvs::dvp::WorkspacePaths(root).ImagePath(view.name), w, h, 3,
                   rendered.rgb);
    WriteMat(JoinPaths(root, "gt/depth_maps", view.name + ".bin"), w, h, 1,
             rendered.depth);
    WriteMat(JoinPaths(root, "gt/normal_maps", view.name + ".bin"), w, h, 3,
             rendered.normals);
    WriteMat(JoinPaths(root, "gt/segments", view.name + ".bin"), w, h, 1,
             rendered.segments);
    WritePngAtomic(JoinPaths(root, "gt/textureless", view.name + ".png"), w, h,
                   1, rendered.textureless);

    mono_options.view_index = static_cast<int>(i);
    mono[i] = SimulateMonoDepth(
        options.mono_drop_thin
            ? RemoveThinStructures(rendered.depth,
                                   ThinMask(scene, rendered.segments), w, h)
            : rendered.depth,
        w, h, mono_options);
    const std::string stem = view.name.substr(0, view.name.rfind('.'));
    WriteMonoDepth(JoinPaths(root, "mono_depth", stem + ".npy"), mono[i]);
    cloud.AddView(camera, view, rendered);
    LOG(INFO) << "Rendered " << view.name << " (" << i + 1 << "/"
              << views.size() << ", " << timer.ElapsedSeconds() << " s)";
  }

  SparseOptions sparse_options;
  sparse_options.points_per_view = options.points_per_view;
  sparse_options.keypoint_sigma = options.keypoint_sigma;
  sparse_options.seed = options.seed;
  const Reconstruction sparse =
      BuildSparseModel(scene, camera, views, sparse_options);
  WriteSparseModelAtomic(mvs::dvp::WorkspacePaths(root).SparseDir(), sparse);
  WriteStereoConfigs(root, views, options.num_sources);
  WritePlyAtomic(JoinPaths(root, "gt/points.ply"), cloud.Points());

  GenerationSummary summary;
  summary.num_images = static_cast<int>(views.size());
  summary.num_points3D = sparse.NumPoints3D();
  summary.num_gt_points = cloud.Points().size();
  summary.min_points3D_per_image = sparse.NumPoints3D();
  for (const auto& [image_id, image] : sparse.Images()) {
    summary.min_points3D_per_image =
        std::min<size_t>(summary.min_points3D_per_image, image.NumPoints3D());
  }
  // Last, so its presence marks a complete workspace.
  mvs::dvp::WriteFileAtomically(
      JoinPaths(root, "gt/scene.json"),
      SceneJson(options, scene, camera, views, mono, sparse,
                summary.num_gt_points));
  LOG(INFO) << "Wrote " << root << ": " << summary.num_points3D
            << " sparse points (at least " << summary.min_points3D_per_image
            << " per image), " << summary.num_gt_points << " GT points, in "
            << timer.ElapsedSeconds() << " s";
  return summary;
}

}  // namespace dvp_bench
}  // namespace colmap
