// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/sparse_model.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/util/sparse_model_test_scene.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

namespace fs = std::filesystem;

fs::path WriteModel(const std::string& name, bool text) {
  return testing::WriteSparseModel(name, text);
}

std::string ErrorOf(const fs::path& dir) {
  return testing::InvalidArgumentOf([&] { ReadSparseModel(dir.string()); });
}

TEST(SparseModel, ReadsTextAndBinaryModels) {
  for (const bool text : {true, false}) {
    const Reconstruction rec = ReadSparseModel(WriteModel("good", text).string());
    EXPECT_EQ(rec.NumImages(), 3u);
    EXPECT_EQ(rec.NumPoints3D(), 2u);
  }
}

TEST(SparseModel, ATruncatedImagesFileIsNamed) {
  const fs::path dir = WriteModel("truncated", true);
  std::ifstream in(dir / "images.txt");
  std::string kept, line;
  for (int n = 0; std::getline(in, line) && n < 6; ++n) kept += line + "\n";  // header + 1 image
  in.close();
  std::ofstream(dir / "images.txt", std::ios::trunc) << kept;
  const std::string error = ErrorOf(dir);
  EXPECT_NE(error.find((dir / "images.txt").string() + " says it holds 3 images but 1 were read"),
            std::string::npos) << error;
}

TEST(SparseModel, AnEmptyPointsFileIsNamed) {
  const fs::path dir = WriteModel("empty_points", true);
  std::ofstream(dir / "points3D.txt", std::ios::trunc).close();
  const std::string error = ErrorOf(dir);
  EXPECT_NE(error.find((dir / "points3D.txt").string() + " lacks"), std::string::npos) << error;
}

TEST(SparseModel, AMissingFileAndGarbageAreNamed) {
  const fs::path dir = WriteModel("missing", true);
  fs::remove(dir / "cameras.txt");
  EXPECT_NE(ErrorOf(dir).find("No sparse model in " + dir.string()), std::string::npos);
  const fs::path garbage = WriteModel("garbage", true);
  std::ofstream(garbage / "cameras.txt", std::ios::trunc) << "1 PINHOLE x y\n";
  EXPECT_NE(ErrorOf(garbage).find("Cannot read " + (garbage / "cameras.txt").string()),
            std::string::npos) << ErrorOf(garbage);
}

// A text model written beside a binary one of fewer images: two models,
// refused naming both files; the same model in both formats is read.
TEST(SparseModel, BinaryAndTextModelsThatDisagreeAreNamed) {
  const fs::path dir = WriteModel("both_formats", /*text=*/false);
  const fs::path other =
      testing::WriteSparseModel("both_formats_text", /*text=*/true, /*num_images=*/2);
  for (const char* name : {"cameras.txt", "images.txt", "points3D.txt"}) {
    fs::copy_file(other / name, dir / name);
  }
  const std::string error = ErrorOf(dir);
  EXPECT_NE(error.find((dir / "images.bin").string() + " holds 3 images but " +
                       (dir / "images.txt").string() + " says 2"),
            std::string::npos) << error;
  EXPECT_NE(error.find("Remove (or move away) the stale one"), std::string::npos) << error;
  const fs::path same = WriteModel("both_formats_text_same", /*text=*/true);
  for (const char* name : {"cameras.txt", "images.txt", "points3D.txt"}) {
    fs::copy_file(same / name, dir / name, fs::copy_options::overwrite_existing);
  }
  EXPECT_EQ(ErrorOf(dir), "");
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
