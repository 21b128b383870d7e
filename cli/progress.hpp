// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// \file progress.hpp
/// What the long-running commands show on a terminal (stderr, only when it is one): stage lines
/// with their times and a bar for a stage that counts its work.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <string_view>

#include "hodt/triangulate.hpp"

namespace hodt::cli {

/// A bar of `width` characters, '#' for the done fraction f in [0, 1] and '.' for the rest.
std::string bar_text(double f, int width = 30);

/// Stage lines on stderr for large inputs, only when stderr is a terminal.
class StageProgress {
 public:
  static constexpr std::size_t kLargeInput = 100000;
  StageProgress() : terminal_(isatty(STDERR_FILENO) == 1), t0_(Clock::now()) {}
  /// After reading: turns progress on for a large input and reports the read stage.
  void read_done(std::size_t n) {
    on_ = terminal_ && n > kLargeInput;
    if (on_) std::cerr << "hodt: read " << n << " vertices (" << seconds() << " s)\n";
  }
  void begin(const std::string& stage) {
    if (!on_) return;
    t0_ = Clock::now();
    stage_ = "hodt: " + stage;
    std::cerr << stage_ << " ..." << std::flush;
  }
  void end() {
    if (!on_ || stage_.empty()) return;
    if (bar_) std::cerr << "\r\033[K" << stage_ << " done";
    bar_ = false;
    std::cerr << " " << seconds() << " s\n";
    stage_.clear();
  }
  bool on() const { return on_; }
  /// The library's progress callback: a new stage ends the last one; counts draw the bar.
  ProgressCallback callback() {
    return [this](std::string_view stage, std::size_t done, std::size_t all) {
      if (done == 0 && all == 0) {
        if (!stage_.empty()) end();
        begin(std::string(stage));
      } else {
        bar(done, all);
      }
      return true;
    };
  }
  /// The library's MILP callback: on a terminal (whatever the input's size) the stage line
  /// "MILP" with the incumbent and the bound, redrawn in place.
  std::function<bool(double, double)> milp_callback() {
    return [this](double incumbent, double bound) {
      if (!terminal_) return true;
      if (!on_) {
        on_ = true;
        begin("MILP");
      }
      char buf[96];
      if (std::isnan(incumbent))
        std::snprintf(buf, sizeof buf, "bound %.10g", bound);
      else
        std::snprintf(buf, sizeof buf, "incumbent %.10g, bound %.10g", incumbent, bound);
      bar_ = true;
      std::cerr << "\r\033[K" << stage_ << ": " << buf << std::flush;
      return true;
    };
  }
  /// A bar for the current stage (redrawn in place, at most every 1/10 s).
  void bar(std::size_t done, std::size_t all) {
    if (!on_ || all == 0) return;
    const auto now = Clock::now();
    if (bar_ && done < all && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    bar_ = true;
    std::cerr << "\r" << stage_ << " ["
              << bar_text(static_cast<double>(done) / static_cast<double>(all)) << "] " << done
              << "/" << all << std::flush;
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string seconds() const {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f",
                  std::chrono::duration<double>(Clock::now() - t0_).count());
    return buf;
  }
  bool terminal_;
  bool on_ = false;
  bool bar_ = false;
  std::string stage_;
  Clock::time_point t0_, last_;
};

}  // namespace hodt::cli
