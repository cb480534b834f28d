// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The options both commands read, one row each: --Dvp.<name> on the command
// line and in project files ([Dvp]), so that one switch sets both.
// DvpPriorOptions and DvpPatchMatchOptions each hold them as a field of
// that name (their Python attribute), and the older spellings
// --DvpPriors.<name> and --DvpPatchMatchStereo.<name> still set them for
// that command alone.
//
//   DVP_OPTION(type, name, default, min, max, unit, help): as in
//   kernel/kernel_params.inc, which says how to include a table.
#ifndef DVP_OPTION
#define DVP_OPTION(type, name, default_value, min, max, unit, help)
#endif
#ifndef DVP_SWITCH
#define DVP_SWITCH(name, default_value, help) \
  DVP_OPTION(bool, name, default_value, kNoLimit, kNoLimit, "", help)
#endif

// Each command applies its part (DvpPatchMatchOptions' run settings,
// DvpPriorOptions::CrossViewWeight).
DVP_SWITCH(paper_configuration, false,
           "1: the paper's configuration, whatever the options say: our components "
           "(`init_from_prior_depth`, `depth_range_from_prior`, `anchor_area_fallback`, "
           "`area_aware_patches`, `prior_depth_patches`, `planar_prior_weight`, "
           "`depth_fitted_normals`, `cost_anchors` (then 8: every anchor), "
           "`anchor_share_block` (then 1: every pixel searches), and the priors' "
           "`cross_view_weight`) off, the filter at `filter_min_num_consistent 1` and "
           "`filter_max_cost 0.8`")

#undef DVP_OPTION
#undef DVP_SWITCH
