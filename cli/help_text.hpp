// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file help_text.hpp
/// The long --help footers of the commands (cli/help_text.cpp).

#include <string>

namespace hodt::cli {

/// The descriptions of `hodt triangulate`'s options with a long one.
namespace triangulate_help {
extern const char* const kFormat;
extern const char* const kMaxError;
extern const char* const kMaxPoints;
extern const char* const kMaxComponents;
extern const char* const kRegionSolver;
extern const char* const kTimeLimit;
extern const char* const kThreads;
}  // namespace triangulate_help

/// `hodt triangulate --help` after the options: the method, the measures (from the registry),
/// the formats, the domains, the output and an example.
std::string triangulate_help_footer();

}  // namespace hodt::cli
