// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file commands.hpp
/// The `hodt` command line (see docs/cli.md, the command-line contract): option
/// parsing, the subcommands, and the mapping of errors to exit codes. Thin: the work is done
/// by the library.

#include <string>
#include <vector>

namespace hodt::cli {

/// Exit codes of the contract.
enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,         ///< any unexpected exception (a bug)
  kExitBadInput = 2,         ///< bad input or usage; one line "hodt: error: ..." on stderr
  kExitNoTriangulation = 3,  ///< no order-k triangulation exists (later commands)
};

/// Runs `hodt` with the given arguments (argv[0] is the program name). Writes results to
/// stdout or the -o file, errors to stderr. \returns the exit code. Never throws.
int run(int argc, char** argv);

}  // namespace hodt::cli
