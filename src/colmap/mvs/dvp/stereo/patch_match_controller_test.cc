// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The controller on a small workspace written here (three views of a
// textured plane): outputs in COLMAP's format, resume, and clear errors for
// bad input that name the file.
#include "colmap/mvs/dvp/stereo/patch_match_controller.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/backend.h"
#include "colmap/mvs/dvp/stereo/test_workspace.h"
#include "colmap/mvs/dvp/util/process_lock.h"
#include "colmap/mvs/dvp/util/test_support.h"
#include "colmap/mvs/mat.h"
#include "colmap/scene/reconstruction.h"
#include "colmap/sensor/bitmap.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;
constexpr int kW = testing::kViewWidth, kH = testing::kViewHeight;

class DvpPatchMatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = testing::NewThreeViewWorkspace(&rec_);
    options_.backend = "cpu";
    options_.kernel.num_iterations = 2;
    options_.num_geom_passes = 1;
    options_.kernel.anchor_max_radius = 30;
  }
  void TearDown() override { fs::remove_all(root_); }

  // The sparse model with its points at depth points_z (the plane is at z = 2).
  void WriteSparseModel(double points_z) { testing::WriteSparseModel(rec_, points_z, root_); }

  std::string Map(const std::string& kind, const std::string& name, const char* type) const {
    return (root_ / "stereo" / kind / (name + "." + type + ".bin")).string();
  }
  // Every map of the run, as bytes.
  std::vector<std::string> ReadAllMaps() const {
    std::vector<std::string> bytes;
    for (const char* kind : {"depth_maps", "normal_maps"}) {
      for (const char* type : {"photometric", "geometric"}) {
        for (int i = 0; i < 3; ++i) {
          bytes.push_back(testing::FileBytes(Map(kind, "view" + std::to_string(i) + ".png", type)));
        }
      }
    }
    return bytes;
  }
  // Runs and returns the error message ("" on success).
  std::string RunAndCatch() {
    try {
      RunDvpPatchMatch(options_, root_.string());
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  // The parts that read the prior's depth off: these tests write labels only.
  void UseLabelsOnly() {
    options_.init_from_prior_depth = false;
    options_.kernel.planar_prior_weight = 0.0f;
    options_.kernel.depth_range_from_prior = false;
  }

  void WriteLabels(const std::string& name, int w, int h) {
    fs::create_directories(root_ / "stereo" / "dvp_priors");
    Mat<float> labels(w, h, 1);
    labels.Fill(0.0f);
    labels.Write((root_ / "stereo" / "dvp_priors" / (name + ".labels.bin")).string());
  }

  fs::path root_;
  Reconstruction rec_;  // cameras and images, without points
  DvpPatchMatchOptions options_;
};

TEST_F(DvpPatchMatchTest, WritesColmapMapsThatMatchThePlane) {
  const DvpRunSummary summary = RunDvpPatchMatch(options_, root_.string());
  EXPECT_EQ(summary.num_problems, 3);
  EXPECT_EQ(summary.num_skipped, 0);
  for (int i = 0; i < 3; ++i) {
    const std::string name = "view" + std::to_string(i) + ".png";
    for (const char* type : {"photometric", "geometric"}) {
      Mat<float> depth, normal;
      depth.Read(Map("depth_maps", name, type));
      normal.Read(Map("normal_maps", name, type));
      ASSERT_EQ(depth.GetWidth(), static_cast<size_t>(kW));
      ASSERT_EQ(depth.GetHeight(), static_cast<size_t>(kH));
      ASSERT_EQ(normal.GetDepth(), 3u);
      int valid = 0, good = 0, facing = 0;
      for (int y = 8; y < kH - 8; ++y) {
        for (int x = 8; x < kW - 8; ++x) {
          const float d = depth.Get(y, x);
          if (d <= 0) continue;
          ++valid;
          good += std::fabs(d - 2.0f) < 0.02f;
          // Camera-frame normals of the plane z = 2 point at the camera: (0, 0, -1).
          facing += normal.Get(y, x, 2) < -0.9f;
        }
      }
      EXPECT_GT(valid, 1500) << name << " " << type;
      EXPECT_GT(good, 0.9 * valid) << name << " " << type;
      EXPECT_GT(facing, 0.9 * valid) << name << " " << type;
    }
  }
  for (const auto& entry : fs::recursive_directory_iterator(root_)) {
    EXPECT_NE(entry.path().extension(), ".tmp") << entry.path();
  }
}

// A plane in front of every sparse point (the points at z = 4, the plane at
// z = 2: a wall before the furniture that holds the points). COLMAP's range
// from the points, [3, 5], cannot hold the plane; the prior's coarse depth
// widens it, and the start from that depth is kept.
TEST_F(DvpPatchMatchTest, APlaneInFrontOfTheSparsePointsIsReachedThroughThePriorsDepth) {
  WriteSparseModel(4.0);
  for (int i = 0; i < 3; ++i) {
    const std::string name = "view" + std::to_string(i) + ".png";
    WriteLabels(name, kW, kH);
    Mat<float> coarse(kW, kH, 1);
    coarse.Fill(2.0f);
    coarse.Write((root_ / "stereo" / "dvp_priors" / (name + ".depth.bin")).string());
  }
  const auto share_on_plane = [&]() {
    Mat<float> depth;
    depth.Read(Map("depth_maps", "view0.png", "geometric"));
    int on_plane = 0;
    for (int y = 8; y < kH - 8; ++y) {
      for (int x = 8; x < kW - 8; ++x) on_plane += std::fabs(depth.Get(y, x) - 2.0f) < 0.02f;
    }
    return static_cast<double>(on_plane) / ((kW - 16) * (kH - 16));
  };
  RunDvpPatchMatch(options_, root_.string());
  EXPECT_GT(share_on_plane(), 0.9);
  options_.kernel.depth_range_from_prior = false;
  options_.overwrite = true;
  RunDvpPatchMatch(options_, root_.string());
  EXPECT_LT(share_on_plane(), 0.05);
}

TEST_F(DvpPatchMatchTest, ResumeSkipsFinishedProblems) {
  ASSERT_EQ(RunAndCatch(), "");
  const auto before = fs::last_write_time(Map("depth_maps", "view1.png", "geometric"));
  const DvpRunSummary again = RunDvpPatchMatch(options_, root_.string());
  EXPECT_EQ(again.num_skipped, 3);
  EXPECT_EQ(fs::last_write_time(Map("depth_maps", "view1.png", "geometric")), before);
  // One missing output: only that problem is recomputed.
  fs::remove(Map("depth_maps", "view1.png", "geometric"));
  const DvpRunSummary partial = RunDvpPatchMatch(options_, root_.string());
  EXPECT_EQ(partial.num_skipped, 2);
  EXPECT_TRUE(fs::exists(Map("depth_maps", "view1.png", "geometric")));
}

// A finished output is skipped only once it passes the check; a truncated,
// wrong-sized or non-finite map, or one without its normal map, is
// recomputed (with a warning naming it).
TEST_F(DvpPatchMatchTest, ResumeRecomputesFinishedOutputsThatFailTheCheck) {
  ASSERT_EQ(RunAndCatch(), "");
  const std::vector<std::string> good = ReadAllMaps();
  std::ofstream(Map("depth_maps", "view0.png", "geometric"), std::ios::trunc) << "96&72&1&short";
  Mat<float> nan_map(kW, kH, 1);
  nan_map.Fill(std::numeric_limits<float>::quiet_NaN());
  nan_map.Write(Map("depth_maps", "view1.png", "geometric"));
  fs::remove(Map("normal_maps", "view2.png", "geometric"));
  const DvpRunSummary again = RunDvpPatchMatch(options_, root_.string());
  EXPECT_EQ(again.num_skipped, 0);
  EXPECT_TRUE(ReadAllMaps() == good);  // recomputed from the same inputs, so the same maps
  Mat<float> small(kW / 2, kH, 1);
  small.Fill(1.0f);
  small.Write(Map("depth_maps", "view1.png", "geometric"));
  EXPECT_EQ(RunDvpPatchMatch(options_, root_.string()).num_skipped, 2);
  Mat<float> redone;
  redone.Read(Map("depth_maps", "view1.png", "geometric"));
  EXPECT_EQ(redone.GetWidth(), static_cast<size_t>(kW));
  const std::vector<std::string> after = ReadAllMaps();
  EXPECT_TRUE(after[3] == good[3] && after[5] == good[5]);  // view0's and view2's, untouched
}

TEST_F(DvpPatchMatchTest, MissingPriorFileIsNamed) {
  UseLabelsOnly();
  WriteLabels("view0.png", kW, kH);  // priors exist, but not for view1 and view2
  const std::string error = RunAndCatch();
  const bool names_missing_one = error.find("view1.png.labels.bin is missing") != std::string::npos ||
                                 error.find("view2.png.labels.bin is missing") != std::string::npos;
  EXPECT_TRUE(names_missing_one) << error;
  EXPECT_NE(error.find("dvp_prior_extractor"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(Map("depth_maps", "view0.png", "geometric")));
}

TEST_F(DvpPatchMatchTest, PriorOfTheWrongAspectRatioIsNamed) {
  for (int i = 0; i < 3; ++i) WriteLabels("view" + std::to_string(i) + ".png", kW, kW);
  const std::string error = RunAndCatch();
  EXPECT_NE(error.find(".png.labels.bin is 96x96 but its image is 96x72"), std::string::npos)
      << error;
}

TEST_F(DvpPatchMatchTest, CorruptPriorIsNamed) {
  UseLabelsOnly();
  for (int i = 0; i < 3; ++i) WriteLabels("view" + std::to_string(i) + ".png", kW, kH);
  std::ofstream(root_ / "stereo" / "dvp_priors" / "view2.png.labels.bin") << "96&72&1&garbage";
  const std::string error = RunAndCatch();
  EXPECT_NE(error.find("view2.png.labels.bin"), std::string::npos) << error;
}

TEST_F(DvpPatchMatchTest, MissingImageIsNamed) {
  fs::remove(root_ / "images" / "view2.png");
  const std::string error = RunAndCatch();
  EXPECT_NE(error.find("view2.png"), std::string::npos) << error;
  EXPECT_NE(error.find("missing"), std::string::npos) << error;
}

TEST_F(DvpPatchMatchTest, UnknownImageInConfigIsNamed) {
  std::ofstream(root_ / "stereo" / "patch-match.cfg") << "view0.png\nview1.png, nope.png\n";
  const std::string error = RunAndCatch();
  EXPECT_NE(error.find("patch-match.cfg:2"), std::string::npos) << error;
  EXPECT_NE(error.find("nope.png"), std::string::npos) << error;
}

TEST_F(DvpPatchMatchTest, InvalidOptionsAreRejectedWithTheirName) {
  options_.kernel.lambda = 1.5;
  EXPECT_NE(RunAndCatch().find("DvpPatchMatchStereo.lambda"), std::string::npos);
  options_.kernel.lambda = 0.25;
  options_.kernel.anchor_outside_source = 3;
  EXPECT_NE(RunAndCatch().find("DvpPatchMatchStereo.anchor_outside_source"), std::string::npos);
  options_.kernel.anchor_outside_source = 0;
  options_.backend = "gpu";
  EXPECT_NE(RunAndCatch().find("DvpPatchMatchStereo.backend"), std::string::npos);
}

// Which worker ran which pass, over all workers of a run.
struct PassLog {
  std::mutex mutex;
  std::condition_variable started;
  int num_started = 0;
  std::vector<std::pair<int, const HostImage*>> calls;  // (worker, reference image)
};

// A CPU backend standing in for one GPU. Its first pass waits (a few
// seconds at most) until every worker has started one, so that each worker
// provably gets work and two passes really run at the same time.
class RecordingBackend : public Backend {
 public:
  RecordingBackend(int worker, int num_workers, PassLog* log)
      : worker_(worker), num_workers_(num_workers), log_(log), cpu_(CreateCpuBackend(1)) {}
  std::string Name() const override { return "cpu" + std::to_string(worker_); }
  PassResult RunPass(const PassProblem& problem) override {
    {
      std::unique_lock<std::mutex> lock(log_->mutex);
      log_->calls.emplace_back(worker_, problem.ref_image);
      if (first_) {
        first_ = false;
        ++log_->num_started;
        log_->started.notify_all();
        log_->started.wait_for(lock, std::chrono::seconds(5),
                               [&] { return log_->num_started >= num_workers_; });
      }
    }
    return cpu_->RunPass(problem);
  }

 private:
  int worker_, num_workers_;
  PassLog* log_;
  std::unique_ptr<Backend> cpu_;
  bool first_ = true;
};

BackendFactory RecordingWorkers(int n, PassLog* log) {
  return [n, log] {
    std::vector<std::unique_ptr<Backend>> workers;
    for (int w = 0; w < n; ++w) workers.push_back(std::make_unique<RecordingBackend>(w, n, log));
    return workers;
  };
}

// Passes per reference image, sorted: the same for any number of workers
// when every problem of every pass runs exactly once.
std::vector<int> PassesPerImage(const PassLog& log) {
  std::map<const HostImage*, int> count;
  for (const auto& call : log.calls) ++count[call.second];
  std::vector<int> counts;
  for (const auto& c : count) counts.push_back(c.second);
  std::sort(counts.begin(), counts.end());
  return counts;
}

// The multi-GPU scheduling on CPU backends, so that it runs in CI: two
// workers share out the problems, each problem of each pass runs once, and
// the maps are byte for byte those of one worker.
TEST_F(DvpPatchMatchTest, TwoWorkersRunEachProblemOnceAndWriteTheMapsOfOne) {
  PassLog one_log;
  RunDvpPatchMatch(options_, root_.string(), "COLMAP", "", RecordingWorkers(1, &one_log));
  const std::vector<std::string> one = ReadAllMaps();
  for (size_t k = 0; k < one.size(); ++k) EXPECT_GT(one[k].size(), 1000u) << "map " << k;

  PassLog two_log;
  options_.overwrite = true;
  const DvpRunSummary summary =
      RunDvpPatchMatch(options_, root_.string(), "COLMAP", "", RecordingWorkers(2, &two_log));
  EXPECT_EQ(summary.backend, "cpu0,cpu1");
  int per_worker[2] = {0, 0};
  for (const auto& call : two_log.calls) ++per_worker[call.first];
  EXPECT_GT(per_worker[0], 0);
  EXPECT_GT(per_worker[1], 0);
  // 3 images, a photometric and a geometric pass each.
  EXPECT_EQ(PassesPerImage(one_log), std::vector<int>(3, 2));
  EXPECT_EQ(PassesPerImage(two_log), PassesPerImage(one_log));
  const std::vector<std::string> two = ReadAllMaps();
  ASSERT_EQ(one.size(), two.size());
  for (size_t k = 0; k < one.size(); ++k) EXPECT_TRUE(one[k] == two[k]) << "map " << k;
}

// Several CUDA workers (the multi-GPU path) write the maps one worker
// writes: the random streams are per pixel and pass, never per worker.
// "0,0" runs two workers on one GPU; "0,1" needs a second GPU.
class DvpMultiWorkerTest : public DvpPatchMatchTest,
                           public ::testing::WithParamInterface<const char*> {};

TEST_P(DvpMultiWorkerTest, WritesTheMapsOfOneWorker) {
  const std::string spec = GetParam();
  const int needed = spec == "0,1" ? 2 : 1;
  if (NumCudaDevices() < needed) {
    GTEST_SKIP() << "gpu_index " << spec << " needs " << needed
                 << " CUDA device(s); this machine has " << NumCudaDevices();
  }
  options_.backend = "cuda";
  options_.gpu_index = "0";
  ASSERT_EQ(RunAndCatch(), "");
  std::vector<Mat<float>> one(3);
  for (int i = 0; i < 3; ++i) one[i].Read(Map("depth_maps", "view" + std::to_string(i) + ".png", "geometric"));
  options_.gpu_index = spec;
  options_.overwrite = true;
  const DvpRunSummary summary = RunDvpPatchMatch(options_, root_.string());
  EXPECT_EQ(std::count(summary.backend.begin(), summary.backend.end(), ','), 1) << summary.backend;
  for (int i = 0; i < 3; ++i) {
    Mat<float> two;
    two.Read(Map("depth_maps", "view" + std::to_string(i) + ".png", "geometric"));
    int both = 0, agree = 0;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        const float a = one[i].Get(y, x), b = two.Get(y, x);
        if (a <= 0 || b <= 0) continue;
        ++both;
        agree += std::fabs(a - b) <= 0.01f * a;
      }
    }
    EXPECT_GT(both, 1500) << "view" << i;
    EXPECT_GE(agree, 0.99 * both) << "view" << i;
  }
}

// A backend that dies (throws, as a kill stops a run) at its n-th pass.
class DyingBackend : public Backend {
 public:
  explicit DyingBackend(int die_at) : die_at_(die_at), cpu_(CreateCpuBackend(1)) {}
  std::string Name() const override { return "cpu"; }
  PassResult RunPass(const PassProblem& problem) override {
    if (++num_passes_ == die_at_) throw std::runtime_error("killed");
    return cpu_->RunPass(problem);
  }

 private:
  int die_at_, num_passes_ = 0;
  std::unique_ptr<Backend> cpu_;
};

BackendFactory DyingWorker(int die_at) {
  return [die_at] {
    std::vector<std::unique_ptr<Backend>> workers;
    workers.push_back(std::make_unique<DyingBackend>(die_at));
    return workers;
  };
}

// Killed at any pass of any problem (3 problems, a photometric and a
// geometric pass each, at one scale or two), a run resumes from its pass
// states and writes the maps of an uninterrupted run, byte for byte.
TEST_F(DvpPatchMatchTest, ARunKilledAtAnyPassResumesToTheMapsOfAnUninterruptedOne) {
  options_.kernel.num_iterations = 1;
  for (const int num_scales : {1, 2}) {
    options_.num_scales = num_scales;
    options_.overwrite = true;
    ASSERT_EQ(RunAndCatch(), "");
    const std::vector<std::string> uninterrupted = ReadAllMaps();
    EXPECT_FALSE(fs::exists(root_ / "stereo" / "dvp_resume"));
    const int num_passes = 3 * 2 * num_scales;
    // 1 scale: in the photometric pass, the first and the last geometric
    // problem; 2 scales: in the coarse geometric, fine photometric and fine
    // geometric pass.
    for (int die_at = num_scales == 1 ? 2 : 5; die_at <= num_passes; die_at += 3 - num_scales % 2) {
      options_.overwrite = true;
      EXPECT_THROW(RunDvpPatchMatch(options_, root_.string(), "COLMAP", "", DyingWorker(die_at)),
                   std::runtime_error);
      options_.overwrite = false;
      const DvpRunSummary resumed = RunDvpPatchMatch(options_, root_.string());
      EXPECT_EQ(resumed.resumed_from_pass, (die_at - 1) / 3) << "killed at pass " << die_at;
      EXPECT_TRUE(ReadAllMaps() == uninterrupted) << num_scales << " scales, killed at " << die_at;
      EXPECT_FALSE(fs::exists(root_ / "stereo" / "dvp_resume"));
    }
  }
}

// A cache far smaller than one image (every read evicts the one before)
// gives the maps of an unbounded run, byte for byte, at one scale and two.
TEST_F(DvpPatchMatchTest, ATinyCacheGivesTheMapsOfALargeOne) {
  options_.kernel.num_iterations = 1;
  for (const int num_scales : {1, 2}) {
    options_.num_scales = num_scales;
    options_.overwrite = true;
    options_.cache_size = 32;
    const DvpRunSummary large = RunDvpPatchMatch(options_, root_.string());
    const std::vector<std::string> large_maps = ReadAllMaps();
    options_.cache_size = 1e-9;
    const DvpRunSummary tiny = RunDvpPatchMatch(options_, root_.string());
    EXPECT_TRUE(ReadAllMaps() == large_maps) << num_scales << " scales";
    // Each image once with room for all; again and again without.
    EXPECT_EQ(large.num_image_loads, 3);
    EXPECT_GT(tiny.num_image_loads, 3 * large.num_image_loads);
  }
}

// Pass states of a run with other options are not used, nor the maps that
// run finished before it was killed.
TEST_F(DvpPatchMatchTest, AResumeWithOtherOptionsStartsOver) {
  EXPECT_THROW(RunDvpPatchMatch(options_, root_.string(), "COLMAP", "", DyingWorker(5)),
               std::runtime_error);
  options_.kernel.seed = 7;
  const DvpRunSummary summary = RunDvpPatchMatch(options_, root_.string());
  EXPECT_EQ(summary.resumed_from_pass, -1);
  const std::vector<std::string> after_restart = ReadAllMaps();
  options_.overwrite = true;
  RunDvpPatchMatch(options_, root_.string());
  EXPECT_TRUE(ReadAllMaps() == after_restart);
}

TEST_F(DvpPatchMatchTest, ASecondRunOnTheWorkspaceIsRefusedByName) {
  const ProcessLock lock((root_ / "stereo" / ".dvp_patch_match_stereo.lock").string(),
                         "dvp_patch_match_stereo");
  const std::string error = RunAndCatch();
  EXPECT_NE(error.find("Another dvp_patch_match_stereo"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(Map("depth_maps", "view0.png", "photometric")));
}

TEST_F(DvpPatchMatchTest, ConfigDuplicatesAndSelfSourcesAreComputedOnce) {
  std::ofstream(root_ / "stereo" / "patch-match.cfg", std::ios::trunc)
      << "view0.png\nview0.png, view1.png, view1.png\nview1.png\n__all__\nview0.png\n"
         "view2.png\n";
  PassLog log;
  const DvpRunSummary summary =
      RunDvpPatchMatch(options_, root_.string(), "COLMAP", "", RecordingWorkers(1, &log));
  EXPECT_EQ(summary.num_problems, 2);
  EXPECT_EQ(PassesPerImage(log), std::vector<int>(2, 2));
}

TEST_F(DvpPatchMatchTest, GpuIndicesTheCpuBackendCannotUseAreRejected) {
  for (const char* spec : {"5", "0", "abc", "1.5", "-2"}) {
    options_.gpu_index = spec;
    EXPECT_NE(RunAndCatch().find("DvpPatchMatchStereo.gpu_index"), std::string::npos) << spec;
  }
  options_.gpu_index = "";
  EXPECT_EQ(RunAndCatch(), "");
}

TEST_F(DvpPatchMatchTest, AnImageOfAnotherSizeThanItsCameraIsNamed) {
  Bitmap bitmap;
  bitmap.Allocate(kW / 2, kH / 2, /*as_rgb=*/false);
  bitmap.Fill(BitmapColor<uint8_t>(128));
  ASSERT_TRUE(bitmap.Write((root_ / "images" / "view1.png").string()));
  const std::string error = RunAndCatch();
  EXPECT_NE(error.find("view1.png is 48x36 but its camera in sparse/ is 96x72"), std::string::npos)
      << error;
}

// Finite and of the right size, yet no depth map: no run writes a negative
// depth, so resume recomputes it (from the other two's final maps, as any
// problem recomputed alone: not to the same bytes).
TEST_F(DvpPatchMatchTest, ResumeRecomputesANegatedDepthMap) {
  ASSERT_EQ(RunAndCatch(), "");
  const std::vector<std::string> good = ReadAllMaps();
  Mat<float> depth;
  depth.Read(Map("depth_maps", "view1.png", "geometric"));
  float* values = depth.GetPtr();
  for (size_t i = 0; i < depth.GetData().size(); ++i) values[i] = -values[i];
  depth.Write(Map("depth_maps", "view1.png", "geometric"));
  EXPECT_EQ(RunDvpPatchMatch(options_, root_.string()).num_skipped, 2);
  depth.Read(Map("depth_maps", "view1.png", "geometric"));
  const std::vector<float>& redone = depth.GetData();
  EXPECT_EQ(std::count_if(redone.begin(), redone.end(), [](float d) { return d < 0; }), 0);
  EXPECT_GT(std::count_if(redone.begin(), redone.end(), [](float d) { return d > 0; }), 1500);
  const std::vector<std::string> after = ReadAllMaps();
  EXPECT_TRUE(after[3] == good[3] && after[5] == good[5]);  // view0's and view2's, untouched
}

TEST_F(DvpPatchMatchTest, ANegativePriorDepthIsNamed) {
  for (int i = 0; i < 3; ++i) {
    const std::string name = "view" + std::to_string(i) + ".png";
    WriteLabels(name, kW, kH);
    Mat<float> coarse(kW, kH, 1);
    coarse.Fill(i == 2 ? -2.0f : 2.0f);
    coarse.Write((root_ / "stereo" / "dvp_priors" / (name + ".depth.bin")).string());
  }
  const std::string error = RunAndCatch();
  EXPECT_NE(error.find("view2.png.depth.bin holds 6912 negative depths"), std::string::npos)
      << error;
  EXPECT_NE(error.find("--DvpPriors.overwrite 1"), std::string::npos) << error;
}

// The default prior folder may be absent (a run before dvp_prior_extractor);
// one the user names must exist.
TEST_F(DvpPatchMatchTest, AGivenPriorPathThatDoesNotExistIsAnError) {
  options_.prior_path = (root_ / "no_such_priors").string();
  const std::string error = RunAndCatch();
  EXPECT_NE(error.find("--DvpPatchMatchStereo.prior_path " + options_.prior_path +
                       " does not exist"),
            std::string::npos) << error;
  EXPECT_FALSE(fs::exists(Map("depth_maps", "view0.png", "geometric")));
}

TEST_F(DvpPatchMatchTest, ImageNamesThatLeaveTheWorkspaceAreRefused) {
  std::ofstream(root_ / "stereo" / "patch-match.cfg") << "view0.png\n__all__\n../view1.png\n__all__\n";
  std::string error = RunAndCatch();
  EXPECT_NE(error.find("patch-match.cfg:3: image name '../view1.png' has a '..' component"),
            std::string::npos) << error;
  std::ofstream(root_ / "stereo" / "patch-match.cfg", std::ios::trunc) << "view0.png\n__all__\n";
  rec_.Image(2).SetName("/tmp/view1.png");
  WriteSparseModel(2.0);
  error = RunAndCatch();
  EXPECT_NE(error.find("images.bin: image name '/tmp/view1.png' is absolute"), std::string::npos)
      << error;
}

TEST_F(DvpPatchMatchTest, AReferenceWiderThanTheAnchorsAllowIsNamed) {
  rec_.Camera(1).width = 40000;
  rec_.Camera(1).height = 30000;
  WriteSparseModel(2.0);
  const std::string error = RunAndCatch();
  EXPECT_NE(error.find("Image view0.png is 40000x30000 at its working size"), std::string::npos)
      << error;
  EXPECT_NE(error.find("--DvpPatchMatchStereo.max_image_size 32767"), std::string::npos) << error;
}

// A CPU backend that fails as a GPU would: `fault` on the second problem of
// pass `fail_pass`, after the first one finished it.
class FaultyBackend : public Backend {
 public:
  FaultyBackend(DeviceFault fault, int fail_pass)
      : fault_(fault), fail_pass_(fail_pass), cpu_(CreateCpuBackend(1)) {}
  std::string Name() const override { return "injected:0"; }
  PassResult RunPass(const PassProblem& problem) override {
    if (problem.params.pass_index == fail_pass_ && ++num_calls_ == 2) {
      throw DeviceError(fault_, "CUDA error in update: injected");
    }
    return cpu_->RunPass(problem);
  }

 private:
  DeviceFault fault_;
  int fail_pass_;
  int num_calls_ = 0;
  std::unique_ptr<Backend> cpu_;
};

// Out of memory, a kernel fault and a lost device, each in the geometric
// pass: the run ends naming the image, its size and the fix for that
// fault, and a rerun resumes to the maps of an uninterrupted run.
TEST_F(DvpPatchMatchTest, DeviceFaultsNameTheImageAndTheFixAndARerunResumes) {
  ASSERT_EQ(RunAndCatch(), "");
  const std::vector<std::string> uninterrupted = ReadAllMaps();
  const std::pair<DeviceFault, std::string> faults[] = {
      {DeviceFault::kOutOfMemory, "lower --DvpPatchMatchStereo.max_image_size (the image is "
                                  "96x72 at this scale), list fewer source images"},
      {DeviceFault::kKernelFault, "A kernel faulted on the GPU"},
      {DeviceFault::kDeviceLost, "The GPU is lost"}};
  for (const auto& [fault, advice] : faults) {
    for (const char* dir : {"depth_maps", "normal_maps", "dvp_resume"}) {
      fs::remove_all(root_ / "stereo" / dir);
    }
    std::string error;
    try {
      RunDvpPatchMatch(options_, root_.string(), "COLMAP", "", [fault = fault] {
        std::vector<std::unique_ptr<Backend>> workers;
        workers.push_back(std::make_unique<FaultyBackend>(fault, /*fail_pass=*/1));
        return workers;
      });
    } catch (const std::exception& e) {
      error = e.what();
    }
    EXPECT_NE(error.find(".png (96x72, 2 sources) failed on injected:0: CUDA error in update: "
                         "injected. "),
              std::string::npos) << error;
    EXPECT_NE(error.find(advice), std::string::npos) << error;
    EXPECT_NE(error.find("gpu_index"), std::string::npos) << error;
    const DvpRunSummary resumed = RunDvpPatchMatch(options_, root_.string());
    EXPECT_EQ(resumed.resumed_from_pass, 1) << error;
    EXPECT_TRUE(ReadAllMaps() == uninterrupted) << error;
  }
}

INSTANTIATE_TEST_SUITE_P(GpuIndex, DvpMultiWorkerTest, ::testing::Values("0,0", "0,1"),
                         [](const auto& info) { return std::string(info.param[2] == '0' ? "TwoWorkersOneGpu" : "TwoGpus"); });

// Issue #18 (sharded_pass_runner.h): the passes of a schedule run one at a time,
// each in shards, in any order of the shards, write the maps of a single
// run byte for byte, and leave no states behind.
class DvpShardedPassTest : public DvpPatchMatchTest {
 protected:
  std::string RunPass(int pass, const std::string& shard) {
    DvpPatchMatchOptions o = options_;
    o.pass = pass;
    o.shard = shard;
    try {
      RunDvpPatchMatch(o, root_.string());
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(DvpShardedPassTest, ShardedPassesWriteTheMapsOfASingleRun) {
  options_.num_scales = 2;
  options_.kernel.num_iterations = 1;
  ASSERT_EQ(RunAndCatch(), "");
  const std::vector<std::string> single = ReadAllMaps();
  fs::remove_all(root_ / "stereo" / "depth_maps");
  fs::remove_all(root_ / "stereo" / "normal_maps");
  for (int pass = 0; pass < 4; ++pass) {
    for (const char* shard : {"1/2", "0/2"}) ASSERT_EQ(RunPass(pass, shard), "") << pass;
    EXPECT_EQ(fs::exists(root_ / "stereo" / "dvp_resume"), pass < 3) << pass;
  }
  EXPECT_TRUE(ReadAllMaps() == single);
  // The run has ended: a shard of its final pass again has nothing to do.
  EXPECT_EQ(RunPass(3, "0/2"), "");
  EXPECT_TRUE(ReadAllMaps() == single);
}

// A killed shard's finished problem keeps its state; the rerun skips it.
TEST_F(DvpShardedPassTest, ARerunShardKeepsWhatItFinished) {
  options_.kernel.num_iterations = 1;
  ASSERT_EQ(RunPass(0, ""), "");
  DvpPatchMatchOptions o = options_;
  o.pass = 1;
  o.image_names = "view1.png";
  const DvpRunSummary first = RunDvpPatchMatch(o, root_.string());
  EXPECT_EQ(first.num_problems, 1);
  const DvpRunSummary again = RunDvpPatchMatch(o, root_.string());
  EXPECT_EQ(again.resumed_from_pass, 1);
  EXPECT_TRUE(fs::exists(root_ / "stereo" / "dvp_resume" / "view1.png.pass1.bin"));
  EXPECT_FALSE(fs::exists(root_ / "stereo" / "dvp_resume" / "view0.png.pass1.bin"));
}

TEST_F(DvpShardedPassTest, AShardWithoutThePassBeforeIsRefusedByName) {
  std::string error = RunPass(1, "0/2");
  EXPECT_NE(error.find("Run the passes from 0"), std::string::npos) << error;
  error = RunPass(9, "0/2");
  EXPECT_NE(error.find("passes 0 to 1"), std::string::npos) << error;
  options_.image_names = "nope.png";
  error = RunPass(0, "");
  EXPECT_NE(error.find("nope.png is no problem's reference"), std::string::npos) << error;
  options_.image_names = "";
  options_.overwrite = true;
  error = RunPass(0, "0/2");
  EXPECT_NE(error.find("overwrite cannot be combined with pass"), std::string::npos) << error;
  options_.overwrite = false;
  options_.shard = "0/2";  // without pass
  error = RunAndCatch();
  EXPECT_NE(error.find("need --DvpPatchMatchStereo.pass"), std::string::npos) << error;
}

// Shards share the workspace's lock: a plain run is refused while one runs.
TEST_F(DvpShardedPassTest, APlainRunIsRefusedWhileAShardRuns) {
  const ProcessLock shard((root_ / "stereo" / ".dvp_patch_match_stereo.lock").string(),
                          "dvp_patch_match_stereo", LockMode::kShared);
  EXPECT_NE(RunAndCatch().find("Another dvp_patch_match_stereo"), std::string::npos);
  EXPECT_EQ(RunPass(0, "1/3"), "");
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
