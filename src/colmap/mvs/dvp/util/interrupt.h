// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// How our commands end on SIGTERM and SIGINT. COLMAP's main installs glog's
// failure signal handler, which answers SIGTERM with "*** SIGTERM received
// ... ***" and a stack trace, as for a crash (and SIGINT ends the process
// without a word). Our commands are built to be stopped at any point: every
// file is written atomically and a rerun resumes (README, "Resume is
// exact"), so an interruption is no failure of the program, and the output
// should say what to do instead.
#pragma once

namespace colmap {
namespace mvs {
namespace dvp {

// From now on, SIGTERM and SIGINT print one line to stderr,
// "<command> interrupted (SIGTERM); rerun the same command to resume.",
// and end the process at once with the shell's status for a signal,
// 128 + its number (143, 130). At once (_exit), as the signal's default
// action would: the workspace's lock is an flock that goes with the
// process, and the temporaries it was writing are removed by the next
// run. For the command line only: a library user (Python) keeps its own
// handlers. `command` is copied.
void ExitQuietlyOnInterrupt(const char* command);

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
