// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The options of dvp_patch_match_stereo that are no kernel parameter (those
// are in kernel/kernel_params.inc): the workspace, the devices, the
// schedule, the priors and the switches of the paper's ablations. One row
// each, as kernel/kernel_params.inc describes (DVP_OPTION, DVP_SWITCH);
// DvpPatchMatchOptions holds them. Defaults are the paper's where it gives
// them, else APD-MVS's or COLMAP's.
#ifndef DVP_OPTION
#define DVP_OPTION(type, name, default_value, min, max, unit, help)
#endif
#ifndef DVP_SWITCH
#define DVP_SWITCH(name, default_value, help) \
  DVP_OPTION(bool, name, default_value, kNoLimit, kNoLimit, "", help)
#endif

// -1 or positive (Check).
DVP_OPTION(int, max_image_size, -1, kNoLimit, kNoLimit, "px",
           "downsize images, as in `patch_match_stereo`; -1: full size")
// The CPU backend takes only -1 or empty: a GPU index there would be
// silently ignored (Check).
DVP_OPTION(std::string, gpu_index, "-1", kNoLimit, kNoLimit, "",
           "GPUs to use, one worker each (`0,1`; `-1` or empty: all). Anything but integers is "
           "an error; so is an index of a GPU the machine lacks, and any index when the CPU "
           "backend runs (`cpu`, or `auto` without a GPU): it would be ignored")
DVP_OPTION(std::string, backend, "auto", kNoLimit, kNoLimit, "",
           "`cuda`, `cpu`, or auto (CUDA when a GPU is present)")
DVP_OPTION(int, num_threads, -1, kNoLimit, kNoLimit, "",
           "CPU backend threads; -1: all cores. Its loops run as AVX2 code where the CPU has "
           "it, else as x86-64 baseline code (the log's `Worker cpu (...)` line says which); "
           "both compute the same bits")
// As in PatchMatchStereo; the problems in flight hold what they read beyond it.
DVP_OPTION(double, cache_size, 32.0, Above(0.0), kNoLimit, "GB",
           "host memory for image pyramids, prior maps and source depths (as COLMAP's); each "
           "pass reads its own planes and its sources' depths of the pass before from "
           "`stereo/dvp_resume/`, so memory does not grow with the number of images")

// Schedule: coarse to fine; each scale runs one photometric pass, then
// num_geom_passes geometric passes (when geom_consistency), then the filter.
// num_scales 0 is refused too (Check).
DVP_OPTION(int, num_scales, -1, -1, 8, "",
           "coarse-to-fine scales; -1: until the long side is at most `coarsest_max_size`")
DVP_OPTION(int, coarsest_max_size, 1000, 16, 100000, "px",
           "the automatic num_scales' coarsest long side")
DVP_SWITCH(geom_consistency, true, "geometric passes after each scale's photometric pass")
DVP_OPTION(int, num_geom_passes, 2, 0, 10, "", "geometric passes per scale")

// The paper's ablation switches; off turns off all their kernel parts
// (ResolveRunSettings), the parts' own options left as they are.
DVP_SWITCH(cross_view_prior, true,
           "visibility maps as a prior; 0 turns off both parts (`visibility_restoration`, "
           "`visibility_aware_anchors`: \"w/o Cro.\")")
DVP_SWITCH(geometry_prior, true,
           "geometry-driven propagation and refinement; 0 turns off its three parts "
           "(`normal_aggregation_propagation`, `normal_aggregation_refinement`, "
           "`epipolar_depth_intervals`: \"w/o Geo.\")")

DVP_OPTION(std::string, prior_path, "", kNoLimit, kNoLimit, "",
           "priors of dvp_prior_extractor (a folder that must exist); empty: "
           "`<workspace>/stereo/dvp_priors`, without priors when it is absent")
// A textureless pixel's cost cannot pull a random plane to the surface; the
// coarse depth is there already. The suite's choice.
DVP_SWITCH(init_from_prior_depth, true,
           "ours: the first pass starts from the prior's aligned coarse depth and its surface "
           "normals instead of random planes")

// Resume and cluster runs (tools/dvp_slurm.py): the passes' states in
// stereo/dvp_resume/ carry a run from one pass to the next.
DVP_SWITCH(overwrite, false, "recompute problems whose outputs exist (default: skip them)")
DVP_OPTION(int, pass, -1, -1, 1000, "",
           "run this pass of the schedule only (-1: all); see \"Across machines\" in the "
           "README")
DVP_OPTION(std::string, shard, "", kNoLimit, kNoLimit, "",
           "with `pass`: only shard `i/n` of its problems (the i-th of every n in "
           "`patch-match.cfg`'s order); empty: all")
DVP_OPTION(std::string, image_names, "", kNoLimit, kNoLimit, "",
           "with `pass`: only these reference images (comma-separated), instead of a shard")
DVP_SWITCH(list_passes, false, "print the schedule (`pass <p> scale <s>/<n> <name>`) and exit")

#undef DVP_OPTION
#undef DVP_SWITCH
