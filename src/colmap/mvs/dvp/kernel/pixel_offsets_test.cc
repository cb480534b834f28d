// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The per-pixel arrays' offsets on large images, computed without
// allocating them: each is checked against the exact 64-bit value.
#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "colmap/mvs/dvp/kernel/pass_context.h"

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

constexpr int64_t kInt32Max = std::numeric_limits<int32_t>::max();

PassContext ContextOfSize(int width, int height) {
  PassContext ctx;
  ctx.ref = ImageView{nullptr, width, height};
  return ctx;
}

// 12,000 x 9,000 (108 megapixels): the anchors' 16 int16 a pixel end past
// 2^31 bytes, the normal and state maps' floats come close.
TEST(PixelOffsets, AreExactOnA12000By9000Image) {
  const int w = 12000, h = 9000;
  const PassContext ctx = ContextOfSize(w, h);
  const PixelOffset last = PixelIndex(ctx, w - 1, h - 1);
  EXPECT_EQ(last, int64_t{107999999});
  EXPECT_EQ(RowMajorOffset(w - 1, h - 1, w), last);
  const PixelOffset last_anchor = AnchorCoordinatesOffset(last) + 2 * kNumAnchors - 1;
  EXPECT_EQ(last_anchor, int64_t{1727999999});
  const int64_t anchor_bytes = (last_anchor + 1) * static_cast<int64_t>(sizeof(int16_t));
  EXPECT_EQ(anchor_bytes, int64_t{3456000000});
  EXPECT_GT(anchor_bytes, kInt32Max);
  EXPECT_EQ(AnchorMasksOffset(last) + kNumAnchors - 1, int64_t{863999999});
  // A Mat file's channel-planar index of the last normal and state values.
  EXPECT_EQ(3 * RowMajorOffset(0, h, w) - 1, int64_t{323999999});
  EXPECT_EQ(4 * RowMajorOffset(0, h, w) * static_cast<int64_t>(sizeof(float)),
            int64_t{1728000000});
}

// The largest reference the anchors allow (kMaxAnchorCoordinate a side):
// here int arithmetic would wrap the anchors' offsets (17 * 10^9 values).
TEST(PixelOffsets, DoNotWrapAtTheLargestReference) {
  const int side = kMaxAnchorCoordinate;
  const PassContext ctx = ContextOfSize(side, side);
  const PixelOffset last = PixelIndex(ctx, side - 1, side - 1);
  EXPECT_EQ(last, int64_t{32767} * 32767 - 1);
  EXPECT_EQ(AnchorCoordinatesOffset(last), int64_t{16} * (int64_t{32767} * 32767 - 1));
  EXPECT_GT(AnchorCoordinatesOffset(last), kInt32Max);
  EXPECT_GT(AnchorMasksOffset(last), kInt32Max);
}

}  // namespace
}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
