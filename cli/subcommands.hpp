// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file subcommands.hpp
/// Subcommands that live in a file of their own (cli/<name>.cpp). Each adds itself to the app;
/// its state lives as long as the app's callbacks need it.

#include <CLI/CLI.hpp>
#include <memory>
#include <stdexcept>
#include <string>

namespace hodt::cli {

/// Adds the command Cmd (its add(app) makes the subcommand `name`) with run() as its
/// callback; the callback owns the command, whose members the options write to.
template <class Cmd>
void add_command(CLI::App& app, const char* name) {
  auto cmd = std::make_shared<Cmd>();
  cmd->add(app);
  app.get_subcommand(name)->callback([cmd] { cmd->run(); });
}

/// Thrown by a command to end with exit 3 ("no order-k triangulation exists"); what() is the
/// whole stderr line after "hodt: ".
class NoTriangulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `hodt triangulate INPUT --k K --measure M [-o OUT] [--format json|off|ele|svg]`.
void add_triangulate_command(CLI::App& app);

/// `hodt edges INPUT --k K [--fixed] [--format json|svg]` (cli/edges.cpp).
void add_edges_command(CLI::App& app);

/// `hodt triangles INPUT --k K` (cli/triangles.cpp).
void add_triangles_command(CLI::App& app);

/// `hodt order INPUT --triangulation FILE` (cli/order.cpp).
void add_order_command(CLI::App& app);

/// `hodt analyze INPUT --k K [--regions] [--format json|svg]` (cli/analyze.cpp).
void add_analyze_command(CLI::App& app);

/// `hodt complete INPUT --diagonals FILE [-o OUT] [--format json|off|ele|svg]`.
void add_complete_command(CLI::App& app);

/// `hodt generate points|polygon|terrain --n N [--seed S] [-o OUT]`.
void add_generate_command(CLI::App& app);

/// `hodt experiment [--n 1000,...] [--k 1-10] [--runs 200] [--seed S] [--threads T]
/// [--csv FILE] [--svg FILE]`: the experiment of Section 6 of the paper (cli/experiment.cpp).
void add_experiment_command(CLI::App& app);

}  // namespace hodt::cli
