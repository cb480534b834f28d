// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// The order of the steps of one pass, written once for both backends. An
// executor provides Init, Classify, SearchAnchors, ShareAnchors, Update and
// Filter over all pixels (Update over one checkerboard colour).
#pragma once

#include "colmap/mvs/dvp/kernel/pass_context.h"

namespace colmap {
namespace mvs {
namespace dvp {

template <class Executor>
void RunPassSchedule(Executor* exec, KernelParams params, bool random_init) {
  params.iteration = 0;
  params.color = 0;
  // A pass from random planes starts with every pixel reliable (nothing to
  // anchor to yet); a pass from earlier planes classifies them first.
  exec->Init(params, random_init);
  for (int it = 0; it < params.num_iterations; ++it) {
    params.iteration = it;
    params.color = 0;
    if (params.use_anchors && (it > 0 || !random_init)) {
      exec->Classify(params);
      exec->SearchAnchors(params);
      if (params.anchor_share_block > 1) exec->ShareAnchors(params);
    }
    for (int color = 0; color < 2; ++color) {
      params.color = color;
      exec->Update(params);
    }
  }
  params.color = 0;
  exec->Filter(params);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
