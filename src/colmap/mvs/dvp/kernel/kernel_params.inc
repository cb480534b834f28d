// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The parameters of a PatchMatch pass, one row each: the only place that
// gives a parameter's name, type, default, range, unit and help.
// KernelParams (pass_context.h) holds them for the kernel; from the same
// rows come the options --DvpPatchMatchStereo.<name> (KernelOptions,
// stereo/patch_match_options.h: command line, project files, Python),
// their range checks, the resume fingerprint (stereo/pass_checkpoint.cc)
// and the README's table of options.
//
//   DVP_OPTION(type, name, default, min, max, unit, help)
//       An option and a field of that type. min and max bound Check()
//       (inclusive): kNoLimit for none, Above(x) for an exclusive bound.
//   DVP_SWITCH(name, default, help)
//       A bool DVP_OPTION.
//   DVP_ANGLE(name, default, min, max, help)
//       The option <name>_deg takes degrees (a double); KernelParams::<name>
//       holds radians (a float). ResolveRunSettings converts.
//   DVP_FIXED(type, name, value, help)
//       A constant of the method, not an option: a field only so that the
//       kernel's tests can vary it.
//
// Not a header: a list to include where a macro above is defined. It
// defines the others as nothing, and undefines all four at its end.
//
// A new parameter is a row here, used as p.<name> in the kernel; its
// option, check, fingerprint entry and README row follow from the row
// (`dvp_options_table --update README.md` rewrites the README's table).
#ifndef DVP_OPTION
#define DVP_OPTION(type, name, default_value, min, max, unit, help)
#endif
#ifndef DVP_SWITCH
#define DVP_SWITCH(name, default_value, help) \
  DVP_OPTION(bool, name, default_value, kNoLimit, kNoLimit, "", help)
#endif
#ifndef DVP_ANGLE
#define DVP_ANGLE(name, default_deg, min_deg, max_deg, help)
#endif
#ifndef DVP_FIXED
#define DVP_FIXED(type, name, value, help)
#endif

DVP_OPTION(uint32_t, seed, 0, kNoLimit, kNoLimit, "",
           "random seed (counter-based per pixel: CPU and GPU draw the same numbers)")
DVP_OPTION(int, num_iterations, 3, 1, 100, "", "iterations per pass")

// The controller fills in the sparse points' range per problem, as COLMAP
// computes it.
DVP_OPTION(float, depth_min, -1.0f, kNoLimit, kNoLimit, "",
           "least depth of the search; <= 0: from the sparse points")
DVP_OPTION(float, depth_max, -1.0f, kNoLimit, kNoLimit, "",
           "greatest depth of the search; <= 0: from the sparse points")
// stereo/depth_range.h says why; the controller applies it.
DVP_SWITCH(depth_range_from_prior, true,
           "ours: the depth range from the sparse points (COLMAP's: their 1st and 99th "
           "percentiles, stretched by a quarter) is widened to hold the prior's coarse depth, "
           "taken the same way. A plain wall close to the camera lies in front of every sparse "
           "point the view sees, so COLMAP's range cannot reach it. `depth_min` / `depth_max`, "
           "when set, still win")

// Matching cost: 1 - bilateral-weighted NCC; the option names are
// patch_match_stereo's.
DVP_OPTION(int, window_radius, 5, 1, 10, "px", "radius of the matching cost's patch")
DVP_OPTION(int, window_step, 2, 1, 10, "px",
           "a regular pixel's patch samples every window_step-th row and column "
           "(at most window_radius)")
DVP_OPTION(float, sigma_color, 0.2f, 1e-3f, 10.0f, "", "bilateral weight's colour sigma")
DVP_OPTION(float, sigma_spatial, 5.0f, 1e-3f, 100.0f, "px", "bilateral weight's spatial sigma")

// Deformable PatchMatch.
DVP_SWITCH(use_anchors, true, "deformable PatchMatch (anchors for unreliable pixels)")
DVP_SWITCH(edge_aligned_anchors, true,
           "keep anchors inside p's homogeneous area (S'; paper \"w/o Agn.\" = 0)")
DVP_OPTION(int, centre_patch_step, 5, 1, 10, "px",
           "sampling interval of the centre patch B_p (the paper's; at most window_radius)")
DVP_OPTION(int, anchor_patch_step, 2, 1, 10, "px",
           "sampling interval of the anchor patches B_s (the paper's; at most window_radius)")
DVP_OPTION(float, lambda, 0.25f, 0.0f, 1.0f, "",
           "weight of the centre patch in the deformable cost")
DVP_OPTION(int, min_anchors, 4, 1, kNumAnchors, "",
           "anchors an unreliable pixel needs to be deformable (ours; APD's \"more than 3\"; "
           "3 scored higher on `medium`, at 480 px and on the GPU with "
           "`anchor_outside_source 1`, see the benchmark)")
// Ours, for speed: each anchor patch is a full cost evaluation per
// hypothesis and view, most of a deformable pixel's work. Half of them
// scored as well as all on both CPU suites (benchmark/RESULTS.md, 21
// December); the search still looks in all eight sectors, so min_anchors
// and the anchor plane are the paper's.
DVP_OPTION(int, cost_anchors, 4, 1, kNumAnchors, "",
           "ours: the anchors the deformable cost averages over, every k-th of a pixel's "
           "anchors, k = ceil(anchors / cost_anchors); 8 (all): the paper's")
// The controller fills in half the long side per scale.
DVP_OPTION(int, anchor_max_radius, -1, kNoLimit, kNoLimit, "px",
           "how far the anchor search reaches, at the current scale; <= 0: half the long side")
// Ours, for speed (kernel/anchor_blocks.h says how). 1 by default: blocks
// of 2 cost 0.6 points on the default suite with the other defaults; with
// the fastest options they cut a third of a pass at 768x480 for 0.2 to 0.4
// points (benchmark/RESULTS.md, 21 December, seventh part).
DVP_OPTION(int, anchor_share_block, 1, 1, 4, "px",
           "ours: the anchor search runs once per block of this many pixels a side, whose "
           "unreliable pixels of the same area share the anchors; 1: every pixel searches "
           "(the paper's)")
// The paper does not say; see AnchorOutsideSource (pass_context.h).
DVP_OPTION(int, anchor_outside_source, 0, 0, 2, "",
           "an anchor patch the plane warps out of a source image: 0 costs the maximum (APD), "
           "1 is left out for that plane, 2 is left out of that view for every plane of the "
           "update when the current plane warps it out (the paper does not say; see the "
           "benchmark)")
DVP_FIXED(int, anchor_tries, 4, "random tries per sector of the anchor search")
// Off: with the planar prior on, the suite scored higher without it
// (benchmark/RESULTS.md), and it hands a plain background's pixels anchors
// on the foreground beside it (occlusion_edge_test.cc).
DVP_SWITCH(anchor_area_fallback, false,
           "ours: a sector with no anchor in p's area takes the nearest reliable pixel of any "
           "area")
// The depth-edge prior applied to the patch as well as to the anchors.
DVP_SWITCH(area_aware_patches, false,
           "ours: p's own patch ignores samples of other homogeneous areas (against foreground "
           "fattening at occlusion edges)")
// Against foreground fattening where the labels cannot help: they leave
// the pixels along a depth edge without an area (kernel/prior_surface.h).
DVP_SWITCH(prior_depth_patches, false,
           "ours: a pixel's own patch ignores samples that the coarse depth puts off its "
           "surface (more than `prior_patch_tolerance` of the inverse depth from its own, "
           "extended by its slope), and a pixel of no area takes only anchors on its surface; "
           "against foreground fattening along depth edges, whose pixels the labels leave "
           "without an area. Off: it lowered the fattening but gained no F1 on the held-out "
           "suite")
DVP_OPTION(float, prior_patch_tolerance, 0.1f, 1e-3f, 10.0f, "",
           "relative inverse depth off the surface at which prior_depth_patches drops a sample")

// Planar prior (ours, after ACMP): an unreliable pixel's hypotheses pay
// planar_prior_weight * (1 - exp(-e^2 / 2)) for their distance e from the
// prior plane (relative depth over the depth sigma, normal angle over the
// normal sigma); the default is the suite's choice (benchmark/RESULTS.md).
DVP_OPTION(float, planar_prior_weight, 0.2f, 0.0f, 10.0f, "",
           "ours, after ACMP: unreliable pixels are pulled towards a prior plane (their anchor "
           "plane, else their area's plane in the aligned monocular depth, also tried as a "
           "hypothesis); 0 is off")
DVP_OPTION(float, planar_prior_depth_sigma, 0.02f, 1e-4f, 1.0f, "",
           "the planar prior's depth tolerance, relative depth")
DVP_ANGLE(planar_prior_normal_sigma, 15.0, 0.1, 90.0, "the planar prior's normal tolerance")

// Reliability (APD-style cost-curve test).
DVP_FIXED(int, reliability_samples, 21, "depth samples of the sweep")
DVP_FIXED(float, reliability_range, 30, "+- pixels along the epipolar line")
DVP_OPTION(float, reliable_max_cost, 0.5f, 0.0f, 2.0f, "",
           "reliability test: a pixel is reliable when its cost is at most this ...")
DVP_OPTION(float, reliable_margin, 0.1f, 0.0f, 2.0f, "",
           "... and every cost of the sweep 6 px or more along the epipolar line exceeds "
           "it by this margin")

// View selection (ACMMP-style).
DVP_FIXED(float, good_cost_base, 0.8f, "good-cost threshold at iteration 0")
DVP_FIXED(float, bad_cost, 1.2f, "bad-cost threshold")

// Refinement.
DVP_OPTION(float, depth_perturbation, 0.02f, 0.0f, 1.0f, "",
           "the refinement's relative depth perturbation (the epipolar depth intervals "
           "replace it)")
DVP_ANGLE(normal_perturbation, 15.0, 0.0, 90.0,
          "the refinement's normal perturbation at iteration 0")

// Cross-view prior: visibility restoration by round-trip reprojection and
// per-view anchor sets S''_ij; cross_view_prior 0 turns both off.
DVP_SWITCH(visibility_restoration, true, "restore visibility by round-trip reprojection (w/o Res.)")
DVP_SWITCH(visibility_aware_anchors, true, "per-view anchor sets S''_ij (w/o Vis.)")
DVP_OPTION(float, restoration_max_error, 2.0f, 0.0f, 100.0f, "px",
           "epsilon: the round trip's largest error")

// Geometry-driven propagation and refinement; geometry_prior 0 turns all
// three off.
DVP_SWITCH(normal_aggregation_propagation, true, "\"w/o Pro.\" = 0")
DVP_SWITCH(normal_aggregation_refinement, true, "\"w/o Ref.\" = 0")
DVP_SWITCH(epipolar_depth_intervals, true, "\"w/o Dep.\" = 0")
DVP_OPTION(float, interval_alpha, 1.0f, 0.01f, 100.0f, "px",
           "a depth interval moves the match at least alpha ...")
DVP_OPTION(float, interval_beta, 4.0f, 0.01f, 100.0f, "px", "... and at most alpha + beta")
DVP_OPTION(int, interval_mu, 3, 1, kMaxSourceViews, "",
           "... in at least mu visible views")

// Geometric consistency: cost + regularizer * min(error, max_cost), as
// patch_match_stereo names them.
DVP_OPTION(float, geom_consistency_regularizer, 0.2f, 0.0f, 10.0f, "",
           "weight of the geometric term in a geometric pass's cost")
DVP_OPTION(float, geom_consistency_max_cost, 3.0f, 0.0f, 100.0f, "px",
           "the geometric term's forward-backward reprojection error is capped here")

// Final filter. Its cost includes the geometric term, and a textureless
// pixel's NCC is noise, so 0.8 dropped right depth that the consistency
// check keeps; 1.5 scored higher on all ten scenes of the CPU suite
// (benchmark/RESULTS.md, 17 December, second session).
DVP_OPTION(float, filter_max_cost, 1.5f, 0.0f, 100.0f, "",
           "the final filter drops a pixel whose cost (photometric plus geometric) is higher; "
           "0.8 before 17 December: a textureless pixel's cost is noise, and the geometric "
           "consistency check (`filter_min_num_consistent`) already drops wrong depth. 1.5 "
           "scored higher on all ten scenes of the CPU suite")
DVP_OPTION(float, filter_geom_consistency_max_error, 1.0f, 0.0f, 100.0f, "px",
           "a source view is consistent when its depth reprojects within this error ...")
DVP_OPTION(float, filter_max_rel_depth_diff, 0.01f, 0.0f, 1.0f, "",
           "... and its depth differs by at most this fraction")
// As the paper's code (APD-MVS) has it.
DVP_OPTION(int, filter_min_num_consistent, kPaperFilterMinConsistentViews, 0, kMaxSourceViews, "",
           "the final filter keeps a pixel seen consistently in this many source views")

// Output: the written normal maps (ours, kernel/fitted_normals.h says why).
DVP_SWITCH(depth_fitted_normals, true,
           "write each pixel's normal fitted to its depth map's neighbourhood on the same "
           "surface instead of the PatchMatch plane's normal, so that `stereo_fusion`'s "
           "normal check (`max_normal_error`) keeps the points whose depths agree")

#undef DVP_OPTION
#undef DVP_SWITCH
#undef DVP_ANGLE
#undef DVP_FIXED
