// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// What each pass of a run read, kept on disk so that a run killed at any
// point and restarted writes the maps of an uninterrupted one, byte for
// byte. A pass of one problem reads its own planes and the other problems'
// depths of the previous pass; once its final maps exist, nothing else does.
// So after pass p of problem i its planes are saved as
// stereo/dvp_resume/<image>.pass<p>.bin (COLMAP Mat, W x H x 4: depth, then
// the normal's x, y, z), the states of pass p - 1 are removed once every
// problem has finished pass p, and the final pass saves none: its maps are
// its record. `run.txt` holds the run's fingerprint (options, problems,
// scales, priors): a resume with another fingerprint starts over.
#pragma once

#include <string>
#include <vector>

#include "colmap/mvs/dvp/kernel/pixel_math.h"
#include "colmap/mvs/dvp/stereo/patch_match_options.h"

namespace colmap {
namespace mvs {
namespace dvp {

class PassCheckpoints {
 public:
  explicit PassCheckpoints(std::string dir);
  const std::string& Dir() const { return dir_; }

  // run.txt: empty when there is none.
  std::string ReadManifest() const;
  void WriteManifest(const std::string& manifest) const;

  std::string StatePath(const std::string& image_name, int pass) const;
  // Saves the planes of one problem after `pass`.
  void Save(const std::string& image_name, int pass, int width, int height,
            const std::vector<Plane>& planes) const;
  // The saved planes, or false when the file is missing or not a state of
  // width x height (a warning names a corrupt one).
  bool Load(const std::string& image_name, int pass, int width, int height,
            std::vector<Plane>* planes) const;
  void Remove(const std::string& image_name, int pass) const;
  // The folder and everything in it.
  void RemoveAll() const;

 private:
  std::string dir_;
};

// Everything a run's maps depend on besides the input files: the kernel's
// parameters, the schedule, the priors folder read ("" for none) and the
// problems (reference: sources, by name).
std::string RunFingerprint(const KernelParams& params, int num_scales, bool geom_consistency,
                           int num_geom_passes, int max_image_size, bool init_from_prior_depth,
                           const std::string& priors, const std::vector<std::string>& problems);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
