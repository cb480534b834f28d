// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/priors/homogeneous_areas.h"

#include "colmap/mvs/dvp/priors/edges.h"
#include "colmap/mvs/dvp/priors/region_partition.h"
#include "colmap/util/logging.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <tuple>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// Regions whose pixels lie within this many pixels of one boundary pixel
// are adjacent: Roberts edges of a smoothed image are 2 to 4 pixels wide.
constexpr int kAdjacencyRadius = 3;

int AddRegion(std::vector<int> pixels,
              const Grid<float>& inverse_depth,
              const PlaneFitOptions& fit,
              RegionSet* set) {
  Region region;
  region.plane = FitRegionPlane(inverse_depth, pixels, fit);
  region.pixels = std::move(pixels);
  const int id = static_cast<int>(set->regions.size());
  for (const int p : region.pixels) set->labels.data[p] = id;
  set->regions.push_back(std::move(region));
  return id;
}

bool Reliable(const Region& region, const DvpPriorOptions& options) {
  return region.alive && region.plane.valid &&
         region.plane.inlier_ratio >= options.kappa;
}

// Pixels of class 0 with a 4-neighbour of class 1 and vice versa.
std::vector<int> MeetingPixels(const std::vector<int>& pixels,
                               const std::vector<uint8_t>& classes,
                               const Grid<int32_t>& scratch) {
  std::vector<int> meeting;
  const int width = scratch.width;
  for (size_t i = 0; i < pixels.size(); ++i) {
    const int p = pixels[i];
    const int x = p % width;
    const int y = p / width;
    const int nx[4] = {x - 1, x + 1, x, x};
    const int ny[4] = {y, y, y - 1, y + 1};
    for (int k = 0; k < 4; ++k) {
      if (!scratch.Inside(nx[k], ny[k])) continue;
      const int32_t other = scratch(nx[k], ny[k]);
      if (other >= 0 && other != classes[i]) {
        meeting.push_back(p);
        break;
      }
    }
  }
  return meeting;
}

using Pair = std::pair<int, int>;
Pair MakePair(int u, int v) { return u < v ? Pair(u, v) : Pair(v, u); }

}  // namespace

int RegionSet::NumAlive() const {
  int count = 0;
  for (const Region& region : regions) count += region.alive;
  return count;
}

Grid<uint8_t> HeterogeneousPixels(const Grid<float>& w, const double epsilon) {
  Grid<uint8_t> heterogeneous(w.width, w.height, 1);
  const auto derivative = [&w](int x, int y, int dx, int dy, double* out) {
    const float center = w(x, y);
    const bool has_prev = w.Inside(x - dx, y - dy) &&
                          std::isfinite(w(x - dx, y - dy));
    const bool has_next = w.Inside(x + dx, y + dy) &&
                          std::isfinite(w(x + dx, y + dy));
    if (has_prev && has_next) {
      *out = 0.5 * (w(x + dx, y + dy) - w(x - dx, y - dy));
    } else if (has_next) {
      *out = w(x + dx, y + dy) - center;
    } else if (has_prev) {
      *out = center - w(x - dx, y - dy);
    } else {
      *out = 0;
    }
  };
  for (int y = 0; y < w.height; ++y) {
    for (int x = 0; x < w.width; ++x) {
      const float value = w(x, y);
      if (!std::isfinite(value) || !(value > 0)) continue;
      double gx = 0;
      double gy = 0;
      derivative(x, y, 1, 0, &gx);
      derivative(x, y, 0, 1, &gy);
      heterogeneous(x, y) =
          std::sqrt(gx * gx + gy * gy) / value > epsilon ? 1 : 0;
    }
  }
  return heterogeneous;
}

PlaneFitOptions PlaneFitOptionsFrom(const DvpPriorOptions& options) {
  PlaneFitOptions fit;
  fit.inlier_threshold = options.InlierThreshold();
  fit.max_iterations = options.ransac_iterations;
  return fit;
}

RegionSet PlanarizeRegions(const Grid<int32_t>& dispersed,
                           const Grid<float>& inverse_depth,
                           const DvpPriorOptions& options) {
  THROW_CHECK_EQ(dispersed.width, inverse_depth.width);
  THROW_CHECK_EQ(dispersed.height, inverse_depth.height);
  int32_t max_label = -1;
  for (const int32_t label : dispersed.data) max_label = std::max(max_label, label);
  std::vector<std::vector<int>> members(max_label + 1);
  for (size_t i = 0; i < dispersed.data.size(); ++i) {
    if (dispersed.data[i] >= 0) {
      members[dispersed.data[i]].push_back(static_cast<int>(i));
    }
  }
  RegionSet set;
  set.labels = Grid<int32_t>(dispersed.width, dispersed.height, -1);
  const PlaneFitOptions fit = PlaneFitOptionsFrom(options);
  for (auto& pixels : members) {
    if (static_cast<int>(pixels.size()) > options.min_region_size) {
      AddRegion(std::move(pixels), inverse_depth, fit, &set);
    }
  }
  return set;
}

namespace {

// One pre-division of a region (method 0: by plane residuals, 1: by
// orientation) put to the paper's erosion test. Returns the inlier gain when
// it passes, else -1; `classes` holds the division. `scratch` is -1 on the
// region's pixels before and after.
double TryDivision(int method, const std::vector<int>& pixels, const RegionPlane& plane_k,
                   const Grid<float>& inverse_depth, const PinholeIntrinsics& intrinsics,
                   const DvpPriorOptions& options, Grid<int32_t>* scratch,
                   std::vector<uint8_t>* classes_out) {
  const PlaneFitOptions fit = PlaneFitOptionsFrom(options);
  std::vector<uint8_t>& classes = *classes_out;
  const bool divided =
      method == 0
          ? ResidualPartition(pixels, plane_k, inverse_depth, fit, &classes)
          : OrientationPartition(pixels, inverse_depth, intrinsics,
                                 &classes);
  if (!divided) return -1;
  std::vector<int> part[2];
  for (size_t i = 0; i < pixels.size(); ++i) {
    part[classes[i]].push_back(pixels[i]);
  }
  const RegionPlane plane_i = FitRegionPlane(inverse_depth, part[0], fit);
  const RegionPlane plane_j = FitRegionPlane(inverse_depth, part[1], fit);
  if (!plane_i.valid || !plane_j.valid) return -1;
  for (size_t i = 0; i < pixels.size(); ++i) {
    scratch->data[pixels[i]] = classes[i];
  }
  const std::vector<int> meeting = MeetingPixels(pixels, classes, *scratch);
  SimilarityData data;
  data.inverse_depth = &inverse_depth;
  data.membership = scratch;
  data.id_i = 0;
  data.id_j = 1;
  const double sim =
      PlaneSimilarity(plane_i, plane_j, meeting, inverse_depth.width,
                      intrinsics, options.similarity_offset_scale, &data);
  for (const int p : pixels) scratch->data[p] = -1;
  const double gain = (plane_i.inlier_ratio + plane_j.inlier_ratio) /
                      (2.0 * plane_k.inlier_ratio);
  const bool passes = sim <= options.sigma && gain >= options.gamma;
  VLOG(2) << "erosion (" << (method == 0 ? "residual" : "orientation")
          << "): region of " << pixels.size() << " px, r_k "
          << plane_k.inlier_ratio << " -> " << part[0].size()
          << " px r_i " << plane_i.inlier_ratio << ", " << part[1].size()
          << " px r_j " << plane_j.inlier_ratio << ", sim " << sim
          << ", gain " << gain << (passes ? ": passes" : ": fails");
  return passes ? gain : -1;
}

// Where each pair of regions meets: pixels of one region beside the other,
// and unlabelled pixels with both within kAdjacencyRadius.
std::map<Pair, std::vector<int>> FindMeetings(const Grid<int32_t>& labels) {
  const int width = labels.width;
  std::map<Pair, std::vector<int>> meeting;
  std::vector<int32_t> nearby;
  for (int y = 0; y < labels.height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int p = y * width + x;
      const int32_t u = labels(x, y);
      if (u >= 0) {
        if (x + 1 < width && labels(x + 1, y) >= 0 && labels(x + 1, y) != u) {
          meeting[MakePair(u, labels(x + 1, y))].push_back(p);
        }
        if (y + 1 < labels.height && labels(x, y + 1) >= 0 &&
            labels(x, y + 1) != u) {
          meeting[MakePair(u, labels(x, y + 1))].push_back(p);
        }
        continue;
      }
      nearby.clear();
      for (int dy = -kAdjacencyRadius; dy <= kAdjacencyRadius; ++dy) {
        for (int dx = -kAdjacencyRadius; dx <= kAdjacencyRadius; ++dx) {
          if (!labels.Inside(x + dx, y + dy)) continue;
          const int32_t v = labels(x + dx, y + dy);
          if (v >= 0 &&
              std::find(nearby.begin(), nearby.end(), v) == nearby.end()) {
            nearby.push_back(v);
          }
        }
      }
      for (size_t i = 0; i < nearby.size(); ++i) {
        for (size_t j = i + 1; j < nearby.size(); ++j) {
          meeting[MakePair(nearby[i], nearby[j])].push_back(p);
        }
      }
    }
  }
  return meeting;
}

// After regions u and v merged into w (the newest region): w takes over
// their meetings and neighbours. Returns the regions w now meets.
std::set<int> MoveMeetings(int u, int v, int w, std::map<Pair, std::vector<int>>* meeting,
                           std::vector<std::set<int>>* neighbours) {
  neighbours->emplace_back();
  meeting->erase(MakePair(u, v));
  std::set<int> others;
  for (const int x : (*neighbours)[u]) others.insert(x);
  for (const int x : (*neighbours)[v]) others.insert(x);
  others.erase(u);
  others.erase(v);
  for (const int x : others) {
    std::vector<int> joined;
    for (const int old : {u, v}) {
      auto it = meeting->find(MakePair(old, x));
      if (it == meeting->end()) continue;
      joined.insert(joined.end(), it->second.begin(), it->second.end());
      meeting->erase(it);
    }
    (*neighbours)[x].erase(u);
    (*neighbours)[x].erase(v);
    (*neighbours)[x].insert(w);
    (*neighbours)[w].insert(x);
    (*meeting)[MakePair(w, x)] = std::move(joined);
  }
  (*neighbours)[u].clear();
  (*neighbours)[v].clear();
  return others;
}

}  // namespace

int ErodeRegions(const Grid<float>& inverse_depth,
                 const PinholeIntrinsics& intrinsics,
                 const DvpPriorOptions& options,
                 RegionSet* set) {
  const PlaneFitOptions fit = PlaneFitOptionsFrom(options);
  // Class of each pixel of the region being tried, -1 elsewhere.
  Grid<int32_t> scratch(inverse_depth.width, inverse_depth.height, -1);
  std::deque<int> worklist;
  for (size_t id = 0; id < set->regions.size(); ++id) {
    if (set->regions[id].alive) worklist.push_back(static_cast<int>(id));
  }
  int splits = 0;
  while (!worklist.empty()) {
    const int id = worklist.front();
    worklist.pop_front();
    const RegionPlane plane_k = set->regions[id].plane;
    if (!plane_k.valid || plane_k.inlier_ratio <= 0 ||
        plane_k.inlier_ratio * options.gamma > 1.0) {
      continue;
    }
    const std::vector<int> pixels = set->regions[id].pixels;
    // Both pre-divisions are tried; the one that passes the paper's test with
    // the larger inlier gain wins.
    std::vector<uint8_t> best_classes;
    double best_gain = -1;
    for (int method = 0; method < 2; ++method) {
      std::vector<uint8_t> classes;
      const double gain = TryDivision(method, pixels, plane_k, inverse_depth, intrinsics,
                                      options, &scratch, &classes);
      if (gain > best_gain) {
        best_gain = gain;
        best_classes = std::move(classes);
      }
    }
    const bool split = best_gain > 0;
    if (split) {
      for (size_t i = 0; i < pixels.size(); ++i) {
        scratch.data[pixels[i]] = best_classes[i];
      }
      const std::vector<std::vector<int>> pieces =
          ConnectedComponents(scratch, pixels);
      set->regions[id].alive = false;
      for (const int p : pixels) set->labels.data[p] = -1;
      for (const std::vector<int>& piece : pieces) {
        if (static_cast<int>(piece.size()) > options.min_region_size) {
          worklist.push_back(AddRegion(piece, inverse_depth, fit, set));
        }
      }
      ++splits;
    }
    for (const int p : pixels) scratch.data[p] = -1;
  }
  return splits;
}

int DilateRegions(const Grid<float>& inverse_depth,
                  const PinholeIntrinsics& intrinsics,
                  const DvpPriorOptions& options,
                  RegionSet* set) {
  const PlaneFitOptions fit = PlaneFitOptionsFrom(options);
  const Grid<int32_t>& labels = set->labels;
  const int width = labels.width;

  std::map<Pair, std::vector<int>> meeting = FindMeetings(labels);
  std::vector<std::set<int>> neighbours(set->regions.size());
  for (const auto& [pair, pixels] : meeting) {
    neighbours[pair.first].insert(pair.second);
    neighbours[pair.second].insert(pair.first);
  }

  // Most similar pairs first; entries of merged regions go stale.
  using Candidate = std::tuple<double, int, int>;
  std::priority_queue<Candidate> queue;
  const auto consider = [&](int u, int v) {
    const Region& ru = set->regions[u];
    const Region& rv = set->regions[v];
    if (!Reliable(ru, options) || !Reliable(rv, options)) return;
    SimilarityData data;
    data.inverse_depth = &inverse_depth;
    data.membership = &set->labels;
    data.id_i = u;
    data.id_j = v;
    const double sim =
        PlaneSimilarity(ru.plane, rv.plane, meeting[MakePair(u, v)], width,
                        intrinsics, options.similarity_offset_scale, &data);
    VLOG(2) << "dilation: " << ru.pixels.size() << " px (r "
            << ru.plane.inlier_ratio << ") and " << rv.pixels.size()
            << " px (r " << rv.plane.inlier_ratio << "): sim " << sim;
    if (sim >= options.sigma) queue.emplace(sim, u, v);
  };
  for (const auto& [pair, pixels] : meeting) consider(pair.first, pair.second);

  int merges = 0;
  while (!queue.empty()) {
    const auto [sim, u, v] = queue.top();
    queue.pop();
    if (!set->regions[u].alive || !set->regions[v].alive) continue;
    std::vector<int> pixels = set->regions[u].pixels;
    pixels.insert(pixels.end(), set->regions[v].pixels.begin(),
                  set->regions[v].pixels.end());
    set->regions[u].alive = false;
    set->regions[v].alive = false;
    set->regions[u].pixels.clear();
    set->regions[v].pixels.clear();
    const int w = AddRegion(std::move(pixels), inverse_depth, fit, set);
    VLOG(2) << "dilation: merged (sim " << sim << ") into " << set->regions[w].pixels.size()
            << " px (r " << set->regions[w].plane.inlier_ratio << ")";
    const std::set<int> others = MoveMeetings(u, v, w, &meeting, &neighbours);
    for (const int x : others) consider(w, x);
    ++merges;
  }
  return merges;
}

int FilterPixels(const Grid<float>& inverse_depth,
                 const Grid<uint8_t>& heterogeneous,
                 const DvpPriorOptions& options,
                 RegionSet* set) {
  Grid<int32_t>& labels = set->labels;
  const int width = labels.width;
  std::deque<int> queue;
  for (size_t p = 0; p < labels.data.size(); ++p) {
    if (labels.data[p] >= 0) continue;
    const int x = static_cast<int>(p) % width;
    const int y = static_cast<int>(p) / width;
    if ((x > 0 && labels(x - 1, y) >= 0) ||
        (x + 1 < width && labels(x + 1, y) >= 0) ||
        (y > 0 && labels(x, y - 1) >= 0) ||
        (y + 1 < labels.height && labels(x, y + 1) >= 0)) {
      queue.push_back(static_cast<int>(p));
    }
  }
  int assigned = 0;
  while (!queue.empty()) {
    const int p = queue.front();
    queue.pop_front();
    if (labels.data[p] >= 0) continue;
    const float value = inverse_depth.data[p];
    if (!std::isfinite(value) || heterogeneous.data[p]) continue;
    const int x = p % width;
    const int y = p / width;
    const int nx[4] = {x - 1, x + 1, x, x};
    const int ny[4] = {y, y, y - 1, y + 1};
    int best = -1;
    double best_distance = options.delta;
    for (int k = 0; k < 4; ++k) {
      if (!labels.Inside(nx[k], ny[k])) continue;
      const int32_t id = labels(nx[k], ny[k]);
      if (id < 0 || !Reliable(set->regions[id], options)) continue;
      const double distance = set->regions[id].plane.Distance(x, y, value);
      if (distance <= best_distance) {
        best_distance = distance;
        best = id;
      }
    }
    if (best < 0) continue;
    labels.data[p] = best;
    set->regions[best].pixels.push_back(p);
    ++assigned;
    for (int k = 0; k < 4; ++k) {
      if (labels.Inside(nx[k], ny[k]) && labels(nx[k], ny[k]) < 0) {
        queue.push_back(ny[k] * width + nx[k]);
      }
    }
  }
  return assigned;
}

Grid<int32_t> CompactLabels(const RegionSet& set, int* num_areas) {
  Grid<int32_t> compact(set.labels.width, set.labels.height, -1);
  std::vector<int32_t> remap(set.regions.size(), -1);
  int32_t next = 0;
  for (size_t p = 0; p < set.labels.data.size(); ++p) {
    const int32_t id = set.labels.data[p];
    if (id < 0) continue;
    if (remap[id] < 0) remap[id] = next++;
    compact.data[p] = remap[id];
  }
  if (num_areas != nullptr) *num_areas = next;
  return compact;
}

HomogeneousAreas ComputeHomogeneousAreas(const Grid<uint8_t>& edges,
                                         const Grid<float>& inverse_depth,
                                         const PinholeIntrinsics& intrinsics,
                                         const DvpPriorOptions& options) {
  THROW_CHECK_EQ(edges.width, inverse_depth.width);
  THROW_CHECK_EQ(edges.height, inverse_depth.height);
  HomogeneousAreas areas;
  const Grid<int32_t> dispersed = DispersedRegions(edges, nullptr);
  RegionSet set = PlanarizeRegions(dispersed, inverse_depth, options);
  if (VLOG_IS_ON(2)) {
    for (const Region& region : set.regions) {
      VLOG(2) << "region of " << region.pixels.size() << " px: "
              << (region.plane.valid ? "r " : "no plane, r ")
              << region.plane.inlier_ratio;
    }
  }
  areas.dispersed = CompactLabels(set, &areas.num_dispersed);
  if (options.erosion) {
    areas.num_splits = ErodeRegions(inverse_depth, intrinsics, options, &set);
  }
  areas.eroded = CompactLabels(set, nullptr);
  if (options.dilation) {
    areas.num_merges = DilateRegions(inverse_depth, intrinsics, options, &set);
  }
  areas.dilated = CompactLabels(set, nullptr);
  if (options.filtering) {
    const Grid<uint8_t> heterogeneous =
        HeterogeneousPixels(inverse_depth, options.epsilon);
    areas.num_filtered =
        FilterPixels(inverse_depth, heterogeneous, options, &set);
  }
  areas.labels = CompactLabels(set, &areas.num_areas);
  for (const Region& region : set.regions) {
    areas.num_reliable += Reliable(region, options);
  }
  return areas;
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
