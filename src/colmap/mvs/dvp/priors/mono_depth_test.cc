// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/mono_depth.h"

#include "colmap/mvs/dvp/priors/prior_io.h"
#include "colmap/mvs/dvp/priors/test_scenes.h"
#include "colmap/mvs/dvp/util/npy_file.h"
#include "colmap/mvs/dvp/util/test_support.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

Grid<float> Ramp(int width, int height) {
  Grid<float> map(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) map(x, y) = 0.5f + 0.25f * x - 0.125f * y;
  }
  return map;
}

// Reading `path` must fail with an error that names it.
void ExpectUnreadable(const std::string& path) {
  testing::ExpectThrowNaming([&] { ReadScalarMap(path); }, path);
}

TEST(MonoDepth, NpyRoundTripsAndMatchesNumpysLayout) {
  const std::string dir = testing::NewTestDir("npy");
  const Grid<float> map = Ramp(5, 3);
  WriteNpy(dir + "/a.npy", map);
  const std::string bytes = testing::FileBytes(dir + "/a.npy");
  // numpy.save: magic, version 1.0, header padded with spaces and a
  // newline so that the data starts at a multiple of 64 (here 128).
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  EXPECT_EQ(bytes.size(), 128u + 5 * 3 * 4);
  EXPECT_EQ(bytes[127], '\n');
  EXPECT_NE(bytes.find("'shape': (3, 5)"), std::string::npos);
  testing::ExpectSameGrid(ReadScalarMap(dir + "/a.npy"), map);
}

TEST(MonoDepth, NpyAcceptsFloat64AndSqueezedShapes) {
  const std::string dir = testing::NewTestDir("npy64");
  // A hand-made (1, 2, 3) float64 array, as numpy writes it.
  std::string header =
      "{'descr': '<f8', 'fortran_order': False, 'shape': (1, 2, 3), }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string bytes = std::string("\x93NUMPY\x01\x00", 8);
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>(header.size() >> 8);
  bytes += header;
  for (int i = 0; i < 6; ++i) {
    const double v = i * 1.5;
    bytes += std::string(reinterpret_cast<const char*>(&v), 8);
  }
  std::ofstream(dir + "/b.npy", std::ios::binary) << bytes;
  const Grid<float> read = ReadScalarMap(dir + "/b.npy");
  ASSERT_EQ(read.width, 3);
  ASSERT_EQ(read.height, 2);
  EXPECT_FLOAT_EQ(read(2, 1), 7.5f);
}

TEST(MonoDepth, PfmRoundTripsBottomUp) {
  const std::string dir = testing::NewTestDir("pfm");
  const Grid<float> map = Ramp(4, 3);
  WritePfm(dir + "/a.pfm", map);
  const std::string bytes = testing::FileBytes(dir + "/a.pfm");
  ASSERT_EQ(bytes.substr(0, 10), "Pf\n4 3\n-1\n");
  // The first stored row is the image's bottom row.
  float first = 0;
  std::memcpy(&first, bytes.data() + 10, 4);
  EXPECT_FLOAT_EQ(first, map(0, 2));
  EXPECT_EQ(ReadScalarMap(dir + "/a.pfm").data, map.data);
}

TEST(MonoDepth, Png16RoundTripsAndEightBitIsRefused) {
  const std::string dir = testing::NewTestDir("png16");
  Grid<uint16_t> map(6, 4);
  for (size_t i = 0; i < map.data.size(); ++i) {
    map.data[i] = static_cast<uint16_t>(1000 * i + 7);
  }
  WritePng16(dir + "/a.png", map);
  const Grid<float> read = ReadScalarMap(dir + "/a.png");
  ASSERT_EQ(read.width, 6);
  for (size_t i = 0; i < map.data.size(); ++i) {
    EXPECT_EQ(read.data[i], static_cast<float>(map.data[i]));
  }
  WriteGrayPng(dir + "/eight.png", Grid<uint8_t>(6, 4, 9));
  ExpectUnreadable(dir + "/eight.png");
}

TEST(MonoDepth, ColmapBinRoundTrips) {
  const std::string dir = testing::NewTestDir("bin");
  const Grid<float> map = Ramp(3, 7);
  WriteFloatMat(dir + "/a.bin", map);
  EXPECT_EQ(ReadScalarMap(dir + "/a.bin").data, map.data);
}

TEST(MonoDepth, BadFilesGiveErrorsNamingThem) {
  const std::string dir = testing::NewTestDir("bad");
  ExpectUnreadable(dir + "/none.npy");

  WriteNpy(dir + "/cut.npy", Ramp(8, 8));
  const std::string bytes = testing::FileBytes(dir + "/cut.npy");
  std::ofstream(dir + "/cut.npy", std::ios::binary | std::ios::trunc)
      << bytes.substr(0, bytes.size() - 10);
  ExpectUnreadable(dir + "/cut.npy");

  std::ofstream(dir + "/junk.npy", std::ios::binary) << "hello world";
  ExpectUnreadable(dir + "/junk.npy");
  std::ofstream(dir + "/junk.pfm", std::ios::binary) << "P6 1 1 255 x";
  ExpectUnreadable(dir + "/junk.pfm");
  std::ofstream(dir + "/junk.png", std::ios::binary) << "not a png";
  ExpectUnreadable(dir + "/junk.png");
  std::ofstream(dir + "/map.tiff", std::ios::binary) << "x";
  ExpectUnreadable(dir + "/map.tiff");

  Grid<float> with_nan = Ramp(4, 4);
  with_nan(2, 1) = std::numeric_limits<float>::quiet_NaN();
  WriteNpy(dir + "/nan.npy", with_nan);
  ExpectUnreadable(dir + "/nan.npy");
  with_nan(2, 1) = std::numeric_limits<float>::infinity();
  WritePfm(dir + "/inf.pfm", with_nan);
  ExpectUnreadable(dir + "/inf.pfm");
}

TEST(MonoDepth, FindsMapsByImageNameWithOrWithoutExtension) {
  const std::string dir = testing::NewTestDir("find");
  EXPECT_EQ(FindMonoDepthFile(dir, "view_000.png"), "");
  WriteNpy(dir + "/view_000.npy", Ramp(2, 2));
  EXPECT_EQ(FindMonoDepthFile(dir, "view_000.png"), dir + "/view_000.npy");
  WritePfm(dir + "/view_000.png.npy", Ramp(2, 2));
  EXPECT_EQ(FindMonoDepthFile(dir, "view_000.png"), dir + "/view_000.png.npy");
  WriteFloatMat(dir + "/cam/b.jpg.bin", Ramp(2, 2));
  EXPECT_EQ(FindMonoDepthFile(dir, "cam/b.jpg"), dir + "/cam/b.jpg.bin");
}

TEST(MonoDepth, ResamplingKeepsPlanesAndRejectsOtherAspectRatios) {
  // A plane of inverse depth stays the same plane under bilinear
  // resampling (away from the clamped border).
  const int w = 518, h = 345;
  Grid<float> map(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) map(x, y) = 1.0f + 0.002f * x + 0.001f * y;
  }
  const Grid<float> big = ResampleToSize(map, 960, 640, "m.npy");
  ASSERT_EQ(big.width, 960);
  ASSERT_EQ(big.height, 640);
  const double sx = 518.0 / 960, sy = 345.0 / 640;
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{
           {10, 10}, {500, 300}, {900, 600}}) {
    const double mx = (x + 0.5) * sx - 0.5, my = (y + 0.5) * sy - 0.5;
    EXPECT_NEAR(big(x, y), 1.0 + 0.002 * mx + 0.001 * my, 1e-5);
  }
  // 518 x 336 (a multiple of 14) is still the same aspect up to rounding
  // only if within one pixel: 960 x 640 needs 345.3, so 336 is refused.
  testing::ExpectThrowNaming(
      [&] { ResampleToSize(Grid<float>(518, 336, 1.f), 960, 640, "x.npy"); },
      "x.npy");
  testing::ExpectThrowNaming(
      [&] { ResampleToSize(Grid<float>(64, 64, 1.f), 960, 640, "sq.npy"); },
      "sq.npy");
  EXPECT_NO_THROW(ResampleToSize(Grid<float>(346, 230, 1.f), 960, 640, "ok"));
}

TEST(MonoDepth, InverseDepthConversionMarksInvalidDepth) {
  Grid<float> depth(3, 1);
  depth.data = {2.0f, 0.0f, -1.0f};
  const Grid<float> w = ToInverseDepth(depth, MapKind::kDepth);
  EXPECT_FLOAT_EQ(w.data[0], 0.5f);
  EXPECT_TRUE(std::isnan(w.data[1]));
  EXPECT_TRUE(std::isnan(w.data[2]));
  const Grid<float> back = InverseToDepth(w);
  EXPECT_FLOAT_EQ(back.data[0], 2.0f);
  EXPECT_EQ(back.data[1], 0.0f);
  // Inverse-depth maps pass through, zeros included (a shift may make them
  // valid).
  EXPECT_EQ(ToInverseDepth(depth, MapKind::kInverseDepth).data, depth.data);
}

TEST(MonoDepth, ANegatedMapIsRefusedNamingItsFile) {
  Grid<float> negated(2, 2);
  negated.data = {-0.5f, -0.25f, 0.0f, -1.0f};
  const auto inverse_depth = [&] { CheckNotNegated(negated, MapKind::kInverseDepth, "m/v.npy"); };
  testing::ExpectThrowNaming(inverse_depth,
                             "Depth map m/v.npy holds no positive value (3 of 4 pixels negative");
  testing::ExpectThrowNaming(inverse_depth, "--DvpPriors.mono_depth_type depth");
  testing::ExpectThrowNaming([&] { CheckNotNegated(negated, MapKind::kDepth, "d.bin"); },
                             "A depth is positive");
}

TEST(MonoDepth, ZeroAndPartlyNegativeMapsAreNotNegated) {
  // All zero: empty, not negated (the alignment reports it). Partly
  // negative: an affine-invariant map shifted below zero, which the
  // alignment's shift undoes.
  EXPECT_NO_THROW(CheckNotNegated(Grid<float>(3, 2, 0.0f), MapKind::kInverseDepth, "z.npy"));
  Grid<float> shifted(3, 1);
  shifted.data = {-0.2f, 0.1f, 0.4f};
  EXPECT_NO_THROW(CheckNotNegated(shifted, MapKind::kInverseDepth, "s.npy"));
  EXPECT_NO_THROW(CheckNotNegated(shifted, MapKind::kDepth, "s.bin"));
}

TEST(MonoDepth, AlignmentRecoversKnownScaleAndShift) {
  // True inverse depth of a slanted plane; the "monocular" map is
  // (w - t) / s, with outliers among the SfM points.
  const double scale = 0.37, shift = 0.12;
  const int width = 200, height = 150;
  Grid<float> mono(width, height);
  const auto true_w = [](double x, double y) {
    return 0.3 + 0.001 * x + 0.0015 * y;
  };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      mono(x, y) = static_cast<float>((true_w(x, y) - shift) / scale);
    }
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(1, width - 1), uy(1, height - 1);
  std::normal_distribution<double> noise(0, 0.005);
  std::vector<DepthObservation> points;
  for (int i = 0; i < 200; ++i) {
    DepthObservation point;
    point.x = ux(rng);
    point.y = uy(rng);
    double w = true_w(point.x - 0.5, point.y - 0.5) * (1 + noise(rng));
    if (i % 5 == 0) w *= 1.6;  // 20 % gross outliers
    point.depth = 1.0 / w;
    points.push_back(point);
  }
  const Alignment alignment = AlignToPoints(mono, points, 10, 0.05);
  ASSERT_TRUE(alignment.success);
  EXPECT_NEAR(alignment.scale, scale, 0.01 * scale);
  EXPECT_NEAR(alignment.shift, shift, 0.01);
  EXPECT_EQ(alignment.num_points, 200);
  EXPECT_NEAR(alignment.num_inliers, 160, 8);
  EXPECT_LT(alignment.median_residual, 0.01);

  const Grid<float> depth = InverseToDepth(ApplyAlignment(mono, alignment));
  EXPECT_NEAR(depth(100, 75), 1.0 / true_w(100, 75), 0.01 / true_w(100, 75));
}

TEST(MonoDepth, AlignmentFailsWithTooFewPoints) {
  Grid<float> mono(10, 10, 1.0f);
  std::vector<DepthObservation> points(5, DepthObservation{5, 5, 2.0});
  const Alignment alignment = AlignToPoints(mono, points, 10, 0.05);
  EXPECT_FALSE(alignment.success);
  EXPECT_EQ(alignment.num_points, 5);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
