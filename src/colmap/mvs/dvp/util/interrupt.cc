// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
#include "colmap/mvs/dvp/util/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace colmap {
namespace mvs {
namespace dvp {
namespace {

// The lines are formatted before any signal comes: a handler may call only
// async-signal-safe functions (write, _exit), not printf or glog.
char term_line[256];
char int_line[256];
size_t term_length = 0;
size_t int_length = 0;

void Interrupted(int signal_number) {
  const bool term = signal_number == SIGTERM;
  const ssize_t written = write(STDERR_FILENO, term ? term_line : int_line,
                                term ? term_length : int_length);
  (void)written;  // nothing is left to report a failed write to
  _exit(128 + signal_number);
}

size_t FormatLine(char* line, size_t size, const char* command, const char* signal_name) {
  const int n = std::snprintf(line, size, "%s interrupted (%s); rerun the same command to resume.\n",
                              command, signal_name);
  return n < 0 ? 0 : std::min(static_cast<size_t>(n), size - 1);
}

}  // namespace

void ExitQuietlyOnInterrupt(const char* command) {
  term_length = FormatLine(term_line, sizeof(term_line), command, "SIGTERM");
  int_length = FormatLine(int_line, sizeof(int_line), command, "SIGINT");
  struct sigaction action;
  std::memset(&action, 0, sizeof(action));
  action.sa_handler = &Interrupted;
  // The other signal waits while one is handled: one line, one status.
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGTERM);
  sigaddset(&action.sa_mask, SIGINT);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
}

}  // namespace dvp
}  // namespace mvs
}  // namespace colmap
