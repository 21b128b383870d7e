// SPDX-License-Identifier: GPL-3.0-or-later
// hodt: optimal higher-order Delaunay triangulations, from the command line.
#include <csignal>

#include "commands.hpp"

int main(int argc, char** argv) {
  // A reader that goes away (a FIFO, `| head`) makes writes fail with EPIPE instead of killing
  // the process: the error is reported (exit 2) and no temporary output file is left behind.
  std::signal(SIGPIPE, SIG_IGN);
  return hodt::cli::run(argc, argv);
}
