// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// Per-pixel geometry shared by the CUDA and the CPU backends: small vector
// types, cameras, plane hypotheses, the plane-induced homography, bilinear
// sampling and a counter-based random number generator.
//
// Everything here is __host__ __device__ and includes nothing from COLMAP, so
// that the same code runs in the CUDA kernels, in the OpenMP backend and in
// the unit tests.
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__CUDACC__)
#define DVP_HD __host__ __device__ __forceinline__
#else
#define DVP_HD inline
#endif

namespace colmap {
namespace mvs {
namespace dvp {

// COLMAP's DegToRad is host code; this is the device's copy of pi.
constexpr float kPi = 3.14159265358979323846f;

struct Vec3 {
  float x = 0, y = 0, z = 0;
};

DVP_HD Vec3 MakeVec3(float x, float y, float z) {
  Vec3 v;
  v.x = x;
  v.y = y;
  v.z = z;
  return v;
}
DVP_HD Vec3 operator+(Vec3 a, Vec3 b) { return MakeVec3(a.x + b.x, a.y + b.y, a.z + b.z); }
DVP_HD Vec3 operator-(Vec3 a, Vec3 b) { return MakeVec3(a.x - b.x, a.y - b.y, a.z - b.z); }
DVP_HD Vec3 operator-(Vec3 a) { return MakeVec3(-a.x, -a.y, -a.z); }
DVP_HD Vec3 operator*(float s, Vec3 a) { return MakeVec3(s * a.x, s * a.y, s * a.z); }
DVP_HD float Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
DVP_HD Vec3 Cross(Vec3 a, Vec3 b) {
  return MakeVec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
DVP_HD float Norm(Vec3 a) { return sqrtf(Dot(a, a)); }
DVP_HD Vec3 Normalized(Vec3 a) {
  const float n = Norm(a);
  return n > 0 ? (1.0f / n) * a : a;
}

// Row-major 3x3 matrix.
struct Mat3 {
  float m[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
};
DVP_HD Vec3 operator*(const Mat3& A, Vec3 v) {
  return MakeVec3(A.m[0] * v.x + A.m[1] * v.y + A.m[2] * v.z,
                  A.m[3] * v.x + A.m[4] * v.y + A.m[5] * v.z,
                  A.m[6] * v.x + A.m[7] * v.y + A.m[8] * v.z);
}

// Pinhole intrinsics.
struct Intrinsics {
  float fx = 1, fy = 1, cx = 0, cy = 0;
};

// Viewing ray through pixel (u, v) with z = 1, in the camera frame.
DVP_HD Vec3 PixelRay(const Intrinsics& K, float u, float v) {
  return MakeVec3((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0f);
}

// Projects a camera-frame point; returns false behind the camera.
DVP_HD bool ProjectPoint(const Intrinsics& K, Vec3 X, float* u, float* v) {
  if (X.z <= 1e-8f) return false;
  *u = K.fx * X.x / X.z + K.cx;
  *v = K.fy * X.y / X.z + K.cy;
  return true;
}

// A rigid transform X_b = R * X_a + t.
struct Rigid {
  Mat3 R;
  Vec3 t;
};
DVP_HD Vec3 Apply(const Rigid& T, Vec3 X) { return T.R * X + T.t; }

// A plane hypothesis of a reference pixel: unit normal in the reference
// camera frame (facing the camera, n . ray < 0) and the depth (camera z) at
// the pixel it belongs to.
struct Plane {
  Vec3 n = MakeVec3(0, 0, -1);
  float depth = 0;
};

// Offset c of the plane n . X + c = 0 through the pixel's 3D point.
// Solves S x = r by Cramer's rule; false when |det S| < min_det.
DVP_HD bool SolveCramer3(const double S[3][3], const double r[3], double min_det, double x[3]) {
  const double det = S[0][0] * (S[1][1] * S[2][2] - S[1][2] * S[2][1]) -
                     S[0][1] * (S[1][0] * S[2][2] - S[1][2] * S[2][0]) +
                     S[0][2] * (S[1][0] * S[2][1] - S[1][1] * S[2][0]);
  if (fabs(det) < min_det) return false;
  for (int k = 0; k < 3; ++k) {
    double M[3][3];
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) M[a][b] = (b == k) ? r[a] : S[a][b];
    }
    x[k] = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
            M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
            M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) /
           det;
  }
  return true;
}

// A pixel's ray and unit ray, kept where many planes are fitted at one
// pixel (the same bits as computing them again).
struct PixelRays {
  Vec3 ray;
  Vec3 unit;
};
DVP_HD PixelRays MakePixelRays(const Intrinsics& K, float u, float v) {
  PixelRays r;
  r.ray = PixelRay(K, u, v);
  r.unit = Normalized(r.ray);
  return r;
}

// The plane at pixel (u, v) (with its rays) whose inverse depth over the
// image is 1/z = a (u' - u) + b (v' - v) + c. False behind the camera or
// grazing.
DVP_HD bool InverseDepthPlaneAt(const Intrinsics& K, float a, float b, float c, float u, float v,
                                const PixelRays& rays, Plane* plane) {
  if (!(c > 0)) return false;
  // With ray = ((u'-cx)/fx, (v'-cy)/fy, 1) and the plane n . X = -c0,
  // 1/z = -(n . ray) / c0, so n is proportional to
  // (a fx, b fy, c + a (cx - u) + b (cy - v)) up to sign.
  Vec3 normal = Normalized(MakeVec3(a * K.fx, b * K.fy, c + a * (K.cx - u) + b * (K.cy - v)));
  if (Dot(normal, rays.ray) > 0) normal = -normal;
  if (fabsf(Dot(normal, rays.unit)) < 0.05f) return false;  // grazing plane
  plane->n = normal;
  plane->depth = 1.0f / c;
  return true;
}
DVP_HD bool InverseDepthPlaneAt(const Intrinsics& K, float a, float b, float c, float u, float v,
                                Plane* plane) {
  return InverseDepthPlaneAt(K, a, b, c, u, v, MakePixelRays(K, u, v), plane);
}

// The least-squares inverse-depth plane 1/z = a du + b dv + c through
// points at offsets (du, dv) from a pixel: a 3D plane is linear in inverse
// depth over the image, so the fit is a 3x3 linear solve. Centred on the
// pixel for conditioning.
struct InverseDepthNormalEquations {
  double S[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double r[3] = {0, 0, 0};
  int count = 0;

  // The upper triangle only, mirrored by Solve: S is symmetric, and each
  // entry sums the same products in the same order as the full outer
  // product would (q_a q_b = q_b q_a and q_a * 1 are exact).
  DVP_HD void Add(double du, double dv, double inverse_depth) {
    S[0][0] += du * du;
    S[0][1] += du * dv;
    S[0][2] += du;
    S[1][1] += dv * dv;
    S[1][2] += dv;
    S[2][2] += 1.0;
    r[0] += du * inverse_depth;
    r[1] += dv * inverse_depth;
    r[2] += inverse_depth;
    ++count;
  }
  // The plane at pixel (u, v) (with its rays); false when degenerate,
  // behind or grazing.
  DVP_HD bool Solve(const Intrinsics& K, float u, float v, const PixelRays& rays, double min_det,
                    Plane* plane) const {
    const double full[3][3] = {{S[0][0], S[0][1], S[0][2]},
                               {S[0][1], S[1][1], S[1][2]},
                               {S[0][2], S[1][2], S[2][2]}};
    double sol[3];
    if (!SolveCramer3(full, r, min_det, sol)) return false;
    return InverseDepthPlaneAt(K, static_cast<float>(sol[0]), static_cast<float>(sol[1]),
                               static_cast<float>(sol[2]), u, v, rays, plane);
  }
  DVP_HD bool Solve(const Intrinsics& K, float u, float v, double min_det, Plane* plane) const {
    return Solve(K, u, v, MakePixelRays(K, u, v), min_det, plane);
  }
};

// The plane's offset c0 in n . X = -c0, from its pixel's ray: where many
// planes are met at one pixel (PixelRays), the ray is computed once.
DVP_HD float PlaneOffsetAlong(const Plane& plane, const Vec3& ray) {
  const Vec3 X = plane.depth * ray;
  return -Dot(plane.n, X);
}

DVP_HD float PlaneOffset(const Intrinsics& K, const Plane& plane, float u, float v) {
  return PlaneOffsetAlong(plane, PixelRay(K, u, v));
}

// Depth at pixel (qu, qv) of the plane through pixel (u, v); returns -1 where
// the ray is (almost) parallel to the plane or the plane lies behind.
DVP_HD float DepthOnPlane(const Intrinsics& K, const Plane& plane, float u, float v,
                          float qu, float qv) {
  const float c = PlaneOffset(K, plane, u, v);
  const float denom = Dot(plane.n, PixelRay(K, qu, qv));
  if (fabsf(denom) < 1e-6f) return -1.0f;
  const float d = -c / denom;
  return d > 0 ? d : -1.0f;
}

// Homography of a plane from reference pixels to source pixels:
// H = K_s (R - t n^T / c) K_r^-1 for the plane n . X + c = 0 and
// X_src = R X_ref + t. Stored row-major.
struct Homography {
  float h[9];
};

DVP_HD Homography PlaneHomography(const Intrinsics& Kr, const Intrinsics& Ks,
                                  const Rigid& src_from_ref, Vec3 n, float c) {
  // A = R - t n^T / c
  const float inv_c = 1.0f / c;
  float A[9];
  const float* R = src_from_ref.R.m;
  const float t[3] = {src_from_ref.t.x, src_from_ref.t.y, src_from_ref.t.z};
  const float nn[3] = {n.x, n.y, n.z};
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) A[3 * r + k] = R[3 * r + k] - t[r] * nn[k] * inv_c;
  }
  // B = A K_r^-1, with K_r^-1 = [1/fx 0 -cx/fx; 0 1/fy -cy/fy; 0 0 1].
  float B[9];
  for (int r = 0; r < 3; ++r) {
    B[3 * r + 0] = A[3 * r + 0] / Kr.fx;
    B[3 * r + 1] = A[3 * r + 1] / Kr.fy;
    B[3 * r + 2] = A[3 * r + 2] - A[3 * r + 0] * Kr.cx / Kr.fx - A[3 * r + 1] * Kr.cy / Kr.fy;
  }
  // H = K_s B.
  Homography H;
  for (int k = 0; k < 3; ++k) {
    H.h[0 + k] = Ks.fx * B[0 + k] + Ks.cx * B[6 + k];
    H.h[3 + k] = Ks.fy * B[3 + k] + Ks.cy * B[6 + k];
    H.h[6 + k] = B[6 + k];
  }
  return H;
}

DVP_HD bool ApplyHomography(const Homography& H, float u, float v, float* su, float* sv) {
  const float z = H.h[6] * u + H.h[7] * v + H.h[8];
  if (z <= 1e-8f) return false;
  const float inv_z = 1.0f / z;
  *su = (H.h[0] * u + H.h[1] * v + H.h[2]) * inv_z;
  *sv = (H.h[3] * u + H.h[4] * v + H.h[5]) * inv_z;
  return true;
}

// A single-channel float image in row-major order.
// Offsets into per-pixel arrays are 64-bit: y * width + x in int, times the
// values a pixel holds, passes 2^31 on large images (the anchors' 16 values
// a pixel at 134 megapixels, their bytes at 67), and the wrapped offset
// would read another pixel's data without a word. Coordinates stay int.
using PixelOffset = int64_t;

DVP_HD PixelOffset RowMajorOffset(int x, int y, int width) {
  return static_cast<PixelOffset>(y) * width + x;
}

struct ImageView {
  const float* data = nullptr;
  int width = 0;
  int height = 0;
};

DVP_HD float At(const ImageView& img, int x, int y) {
  return img.data[RowMajorOffset(x, y, img.width)];
}

// The bilinear interpolation of the four pixels around a sample, at
// fractions (ax, ay) from the top left one (a; b right of it, c below it).
DVP_HD float BilinearMix(float ax, float ay, float a, float b, float c, float d) {
  const float top = (1 - ax) * a + ax * b;
  const float bottom = (1 - ax) * c + ax * d;
  return (1 - ay) * top + ay * bottom;
}

// Bilinear sample at pixel-centre coordinates (integer = centre of a pixel).
// Samples outside the image are rejected (never wrapped or clamped): a patch
// that leaves the source image must not match wrapped-around content.
DVP_HD bool SampleBilinear(const ImageView& img, float x, float y, float* value) {
  if (!(x >= 0.0f && y >= 0.0f && x <= img.width - 1.0f && y <= img.height - 1.0f)) {
    return false;
  }
  const int x0 = static_cast<int>(x);
  const int y0 = static_cast<int>(y);
  const int x1 = x0 + 1 < img.width ? x0 + 1 : x0;
  const int y1 = y0 + 1 < img.height ? y0 + 1 : y0;
  *value = BilinearMix(x - x0, y - y0, At(img, x0, y0), At(img, x1, y0), At(img, x0, y1),
                       At(img, x1, y1));
  return true;
}

// Counter-based RNG: every draw is a pure function of (seed, pixel, stream,
// counter), so the CUDA and the CPU backends draw identical numbers in any
// thread order.
DVP_HD uint32_t MixBits(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

struct Rng {
  uint32_t key = 0;
  uint32_t counter = 0;

  DVP_HD static Rng ForPixel(uint32_t seed, uint32_t pixel, uint32_t stream) {
    Rng rng;
    rng.key = MixBits(seed ^ MixBits(pixel * 0x9E3779B9U + MixBits(stream + 0x85ebca6bU)));
    rng.counter = 0;
    return rng;
  }
  DVP_HD uint32_t NextU32() { return MixBits(key ^ MixBits(counter++ * 0xC2B2AE35U + 0x27d4eb2fU)); }
  // Uniform in [0, 1).
  DVP_HD float Uniform() { return (NextU32() >> 8) * (1.0f / 16777216.0f); }
  // Moves on as n draws would, without computing them.
  DVP_HD void Skip(uint32_t n) { counter += n; }
};

// A uniformly random unit vector.
DVP_HD Vec3 RandomUnitVector(Rng* rng) {
  const float z = 2.0f * rng->Uniform() - 1.0f;
  const float phi = 6.28318530718f * rng->Uniform();
  const float r = sqrtf(fmaxf(0.0f, 1.0f - z * z));
  return MakeVec3(r * cosf(phi), r * sinf(phi), z);
}

// A random normal that faces the camera along `ray` (n . ray < 0), built
// directly by reflecting a uniform unit vector into that hemisphere.
DVP_HD Vec3 RandomFacingNormal(Rng* rng, Vec3 ray) {
  Vec3 n = RandomUnitVector(rng);
  if (Dot(n, ray) > 0) n = -n;
  if (fabsf(Dot(n, Normalized(ray))) < 1e-3f) n = Normalized(n - 0.01f * Normalized(ray));
  return n;
}

// Rotates n by a random small angle (at most max_angle radians) and keeps it
// facing the camera.
DVP_HD Vec3 PerturbNormal(Rng* rng, Vec3 n, float max_angle, Vec3 ray) {
  // A random direction orthogonal to n.
  Vec3 a = RandomUnitVector(rng);
  Vec3 u = a - Dot(a, n) * n;
  if (Norm(u) < 1e-6f) return n;
  u = Normalized(u);
  const float angle = max_angle * rng->Uniform();
  Vec3 p = cosf(angle) * n + sinf(angle) * u;
  if (Dot(p, ray) >= 0) return n;
  return Normalized(p);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
