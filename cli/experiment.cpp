// SPDX-License-Identifier: GPL-3.0-or-later
// hodt experiment: the experiment of Silveira & van Kreveld, Section 6 (Tables 1 and 2). For
// each n and k, --runs uniform random point sets; per point set the average and the maximum,
// over the regions of its fixed order-k edges, of the number of components inside and of the
// size in Delaunay triangles; each figure averaged over the runs.
//
// Each point set's OrderK is built once for the largest k and every smaller k is read from it.
// Point sets run in parallel (oneTBB); every point set's seed comes from --seed, n and the run
// index alone and the figures are summed in run order, so the output does not depend on the
// number of threads.
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "common.hpp"
#include "hodt/generate.hpp"
#include "hodt/order_k.hpp"
#include "hodt/regions.hpp"
#include "output.hpp"
#include "subcommands.hpp"

namespace hodt::cli {

namespace {

constexpr std::uint64_t kMaxN = 10000000;  // 10^7 points per set
constexpr int kMaxK = 1000;
constexpr std::uint64_t kMaxRuns = 1000000;
constexpr int kMaxThreads = 1024;

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// The seed of run `run` of size n (documented in the help: reproducible anywhere).
std::uint64_t point_set_seed(std::uint64_t seed, std::uint64_t n, std::uint64_t run) {
  return splitmix64(splitmix64(splitmix64(seed) ^ n) ^ run);
}

bool parse_uint(const std::string& s, std::uint64_t& v) {
  if (s.empty() || s.size() > 19) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  return parts;
}

std::uint64_t parse_positive(const std::string& option, const std::string& s, std::uint64_t max) {
  std::uint64_t v = 0;
  if (!parse_uint(s, v) || v == 0)
    throw UsageError(option + ": expected a positive integer, got '" + s + "'");
  if (v > max)
    throw UsageError(option + ": " + s + " is too large (at most " + std::to_string(max) + ")");
  return v;
}

/// "--n 1000,2000": distinct sizes, each at least 3, in the order given.
std::vector<std::size_t> parse_sizes(const std::string& s) {
  std::vector<std::size_t> out;
  for (const std::string& part : split(s, ',')) {
    std::uint64_t v = 0;
    if (!parse_uint(part, v))
      throw UsageError("--n: expected a comma-separated list of point counts, got '" + s + "'");
    if (v < 3) throw UsageError("--n: a point set needs at least 3 points, got " + part);
    if (v > kMaxN) throw UsageError("--n: " + part + " is too large (at most 10^7)");
    if (std::find(out.begin(), out.end(), v) != out.end())
      throw UsageError("--n: " + part + " is given twice");
    out.push_back(static_cast<std::size_t>(v));
  }
  return out;
}

/// "--k 1-10", "--k 1,2,5", "--k 1-3,8": distinct orders, increasing.
std::vector<int> parse_orders(const std::string& s) {
  std::vector<int> out;
  const std::string what =
      "--k: expected orders as a range 'A-B' or a comma-separated list (e.g. 1-10 or 1,3,5), "
      "got '" +
      s + "'";
  for (const std::string& part : split(s, ',')) {
    const auto dash = part.find('-');
    std::uint64_t a = 0, b = 0;
    if (dash == std::string::npos) {
      if (!parse_uint(part, a)) throw UsageError(what);
      b = a;
    } else if (!parse_uint(part.substr(0, dash), a) || !parse_uint(part.substr(dash + 1), b)) {
      throw UsageError(what);
    }
    if (a > static_cast<std::uint64_t>(kMaxK) || b > static_cast<std::uint64_t>(kMaxK))
      throw UsageError("--k: orders up to " + std::to_string(kMaxK) + " only, got '" + part + "'");
    if (a > b)
      throw UsageError("--k: empty range '" + part + "' (the first order is larger than the last)");
    for (auto k = a; k <= b; ++k) {
      if (std::find(out.begin(), out.end(), static_cast<int>(k)) != out.end())
        throw UsageError("--k: order " + std::to_string(k) + " is given twice");
      out.push_back(static_cast<int>(k));
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// "--domain square,disk": distinct domains, in the order given.
std::vector<std::string> parse_domains(const std::string& s) {
  std::vector<std::string> out;
  for (const std::string& part : split(s, ',')) {
    if (part != "square" && part != "disk")
      throw UsageError("--domain: unknown domain '" + part +
                       "' (expected square, disk or square,disk)");
    if (std::find(out.begin(), out.end(), part) != out.end())
      throw UsageError("--domain: " + part + " is given twice");
    out.push_back(part);
  }
  return out;
}

/// The four figures of one point set for one k, or their means over the runs.
struct Figures {
  double avg_components = 0, max_components = 0, avg_size = 0, max_size = 0;
};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// A progress bar on stderr, drawn only when stderr is a terminal, at most 5 times a second.
class Progress {
 public:
  Progress(std::uint64_t total_points, std::size_t total_sets)
      : on_(isatty(STDERR_FILENO) != 0),
        total_points_(total_points),
        total_sets_(total_sets),
        t0_(std::chrono::steady_clock::now()) {}

  void advance(std::uint64_t points) {
    const auto p = points_.fetch_add(points) + points;
    const auto s = sets_.fetch_add(1) + 1;
    if (!on_) return;
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    const auto now = std::chrono::steady_clock::now();
    if (s != total_sets_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    draw(p, s, std::chrono::duration<double>(now - t0_).count());
  }

  void finish() {
    if (!on_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    std::cerr << "\r\033[K" << std::flush;  // leave no bar behind
  }

 private:
  void draw(std::uint64_t points, std::size_t sets, double seconds) {
    const double f = total_points_ > 0 ? static_cast<double>(points) / total_points_ : 1.0;
    const int width = 30;
    const int full = static_cast<int>(f * width);
    std::string bar(static_cast<std::size_t>(full), '#');
    bar.resize(width, '.');
    std::string eta;
    if (f > 0.02 && f < 1) {
      const int left = static_cast<int>(seconds * (1 - f) / f + 0.5);
      eta = ", about " + std::to_string(left / 60) + ":" + (left % 60 < 10 ? "0" : "") +
            std::to_string(left % 60) + " left";
    }
    std::cerr << "\r\033[Khodt experiment [" << bar << "] " << static_cast<int>(f * 100) << "% ("
              << sets << "/" << total_sets_ << " point sets" << eta << ")" << std::flush;
  }

  const bool on_;
  const std::uint64_t total_points_;
  const std::size_t total_sets_;
  const std::chrono::steady_clock::time_point t0_;
  std::chrono::steady_clock::time_point last_{};
  std::atomic<std::uint64_t> points_{0};
  std::atomic<std::size_t> sets_{0};
  std::mutex mutex_;
};

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// ---- the plot -------------------------------------------------------------------------------

/// A 2 x 2 grid of line charts (one per figure) of the means against k, one line per n.
/// mean[d][i][j]: domain d, size i, order j. One domain: solid lines (unit square) as before;
/// two: the second domain's lines dashed, and the legend names both.
std::string plot_svg(const std::vector<std::string>& domains, const std::vector<std::size_t>& sizes,
                     const std::vector<int>& orders,
                     const std::vector<std::vector<std::vector<Figures>>>& mean,
                     std::uint64_t runs) {
  static const char* kColours[] = {"#1b9e77", "#d95f02", "#7570b3", "#e7298a",
                                   "#66a61e", "#e6ab02", "#a6761d", "#666666"};
  struct Panel {
    const char* title;
    double Figures::*field;
  };
  const Panel panels[] = {
      {"average components per region", &Figures::avg_components},
      {"maximum components per region", &Figures::max_components},
      {"average region size (Delaunay triangles)", &Figures::avg_size},
      {"maximum region size (Delaunay triangles)", &Figures::max_size},
  };
  const double pw = 420, ph = 300;                  // panel size
  const double ml = 56, mr = 26, mt = 34, mb = 40;  // plot margins inside a panel
  const double legend = domains.size() > 1 ? 48 : 28;
  const double W = 2 * pw, Hh = 2 * ph + 40 + legend;
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << Hh
    << "\" viewBox=\"0 0 " << W << " " << Hh << "\" font-family=\"sans-serif\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"16\" y=\"26\" font-size=\"16\" fill=\"#222\">Regions of the fixed order-k "
       "edges of uniform random points"
    << (domains.size() == 1 && domains[0] == "disk" ? " in the unit disk" : "") << ", means over "
    << runs << " run" << (runs == 1 ? "" : "s") << "</text>\n";
  const int kmin = orders.front(), kmax = orders.back();
  for (int p = 0; p < 4; ++p) {
    const double ox = (p % 2) * pw, oy = 40 + (p / 2) * ph;
    const double x0 = ox + ml, x1 = ox + pw - mr, y0 = oy + ph - mb, y1 = oy + mt;
    double top = 0;
    for (const auto& per_domain : mean)
      for (const auto& row : per_domain)
        for (const auto& f : row) top = std::max(top, f.*panels[p].field);
    // A round upper end: 1, 2 or 5 times a power of ten, with 5 ticks.
    double step = 1;
    if (top > 0) {
      const double raw = top / 5;
      const double mag = std::pow(10.0, std::floor(std::log10(raw)));
      step = raw <= mag ? mag : raw <= 2 * mag ? 2 * mag : raw <= 5 * mag ? 5 * mag : 10 * mag;
    } else {
      step = 0.2;
    }
    const double ytop = step * std::ceil(std::max(top, 1e-12) / step);
    auto X = [&](double k) {
      return kmax == kmin ? (x0 + x1) / 2 : x0 + (k - kmin) / (kmax - kmin) * (x1 - x0);
    };
    auto Y = [&](double v) { return y0 - v / ytop * (y0 - y1); };
    s << "<text x=\"" << ox + ml << "\" y=\"" << oy + 22 << "\" font-size=\"13\" fill=\"#222\">"
      << panels[p].title << "</text>\n";
    s << "<g stroke=\"#ddd\" stroke-width=\"1\">\n";
    for (double v = 0; v <= ytop + step / 2; v += step)
      s << "<line x1=\"" << x0 << "\" y1=\"" << Y(v) << "\" x2=\"" << x1 << "\" y2=\"" << Y(v)
        << "\"/>\n";
    s << "</g>\n<g font-size=\"11\" fill=\"#444\" text-anchor=\"end\">\n";
    for (double v = 0; v <= ytop + step / 2; v += step)
      s << "<text x=\"" << x0 - 6 << "\" y=\"" << Y(v) + 4 << "\">"
        << (step < 1 ? fixed(v, step < 0.1 ? 2 : 1) : fixed(v, 0)) << "</text>\n";
    s << "</g>\n<g font-size=\"11\" fill=\"#444\" text-anchor=\"middle\">\n";
    for (int k : orders)
      s << "<text x=\"" << X(k) << "\" y=\"" << y0 + 16 << "\">" << k << "</text>\n";
    s << "<text x=\"" << (x0 + x1) / 2 << "\" y=\"" << y0 + 32 << "\">order k</text>\n</g>\n";
    s << "<path d=\"M" << x0 << " " << y1 << " L" << x0 << " " << y0 << " L" << x1 << " " << y0
      << "\" stroke=\"#444\" fill=\"none\"/>\n";
    for (std::size_t d = 0; d < domains.size(); ++d)
      for (std::size_t i = 0; i < sizes.size(); ++i) {
        const char* colour = kColours[i % 8];
        s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\""
          << (d > 0 ? " stroke-dasharray=\"6 4\"" : "") << " points=\"";
        for (std::size_t j = 0; j < orders.size(); ++j)
          s << (j ? " " : "") << X(orders[j]) << "," << Y(mean[d][i][j].*panels[p].field);
        s << "\"/>\n<g fill=\"" << colour << "\">\n";
        for (std::size_t j = 0; j < orders.size(); ++j)
          s << "<circle cx=\"" << X(orders[j]) << "\" cy=\"" << Y(mean[d][i][j].*panels[p].field)
            << "\" r=\"2.5\"/>\n";
        s << "</g>\n";
      }
  }
  // Legend: one entry per n.
  const double ly = 40 + 2 * ph + 16;
  s << "<g font-size=\"12\" fill=\"#222\">\n";
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const double lx = 16 + 130 * static_cast<double>(i);
    s << "<line x1=\"" << lx << "\" y1=\"" << ly - 4 << "\" x2=\"" << lx + 24 << "\" y2=\""
      << ly - 4 << "\" stroke=\"" << kColours[i % 8] << "\" stroke-width=\"2\"/>\n"
      << "<text x=\"" << lx + 30 << "\" y=\"" << ly << "\">n = " << sizes[i] << "</text>\n";
  }
  if (domains.size() > 1) {  // a second row: solid for the first domain, dashed for the second
    for (std::size_t d = 0; d < domains.size(); ++d) {
      const double x = 16 + 130 * static_cast<double>(d), y = ly + 20;
      s << "<line x1=\"" << x << "\" y1=\"" << y - 4 << "\" x2=\"" << x + 24 << "\" y2=\"" << y - 4
        << "\" stroke=\"#222\" stroke-width=\"2\"" << (d > 0 ? " stroke-dasharray=\"6 4\"" : "")
        << "/>\n"
        << "<text x=\"" << x + 30 << "\" y=\"" << y << "\">unit " << domains[d] << "</text>\n";
    }
  }
  s << "</g>\n</svg>\n";
  return s.str();
}

// ---- the command ----------------------------------------------------------------------------

struct ExperimentCmd {
  std::string n = "1000,2000,3000,4000,5000";
  std::string k = "1-10";
  std::string runs = "200";
  std::string seed = "1";
  std::string domain = "square";
  std::string threads;
  std::string csv;
  std::string svg;
  bool timing = false;

  void add(CLI::App& app) {
    auto* sub = app.add_subcommand("experiment", "The experiment of Section 6 of the paper");
    sub->group("Commands");
    sub->add_option("--n", n, "Point counts, comma-separated (default 1000,2000,3000,4000,5000)")
        ->type_name("N,...");
    sub->add_option("--k", k, "Orders: a range A-B or a list (default 1-10)")->type_name("K");
    sub->add_option("--runs", runs, "Random point sets per n (default 200)")->type_name("R");
    sub->add_option("--seed", seed, "Seed of the random numbers (default 1)")->type_name("S");
    sub->add_option("--domain", domain,
                    "Where the points are: square, disk or both, square,disk (default square)")
        ->type_name("D,...");
    sub->add_option("--threads", threads, "Worker threads (default 0: all cores)")->type_name("T");
    sub->add_option("--csv", csv, "Also write the figures as CSV to FILE")->type_name("FILE");
    sub->add_option("--svg", svg, "Also write a plot of the figures against k to FILE")
        ->type_name("FILE");
    sub->add_flag("--timing", timing, "Print where the time went on stderr");
    sub->footer(
        "The experiment of Section 6 of Silveira & van Kreveld (their Tables 1 and 2): for each\n"
        "n and k, R point sets of n points uniform in the unit square ('hodt generate points';\n"
        "with --domain disk in the unit disk, 'hodt generate points --domain disk');\n"
        "for each, the fixed order-k edges cut the convex hull into regions (faces of the\n"
        "planar graph of fixed edges, see 'hodt analyze'); per point set, the average and the\n"
        "maximum over its regions of the number of components strictly inside (connected\n"
        "pieces of fixed edges and isolated points) and of the size (Delaunay triangles); each\n"
        "of the four figures averaged over the R runs.\n\n"
        "Output: two Markdown tables on stdout (rows n, columns k, cells 'average / maximum'):\n"
        "components per region, and region size. --csv FILE: the header\n"
        "n,k,runs,avg_components,max_components,avg_size,max_size and one row per (n, k).\n"
        "--svg FILE: the four figures plotted against k, one line per n. Files are written\n"
        "whole or not at all. With --domain disk or square,disk: the two tables for each\n"
        "domain in the order given, their titles naming it, the CSV with a first column\n"
        "domain (square or disk), and in the plot the second domain's lines dashed.\n"
        "The paper names no domain; the disk reproduces its Tables 1 and 2 more closely (in\n"
        "the square more small regions lie along the hull: a boundary effect, see README).\n\n"
        "Run r (0, 1, ...) of size n uses the points of 'hodt generate points --n N --seed S2'\n"
        "(with --domain disk in the disk) with S2 = h(h(h(S) xor n) xor r) (h(x): the first\n"
        "output of SplitMix64 seeded with x), so the figures are the same for any --threads.\n"
        "A progress bar is drawn on stderr when it is a terminal. Each point set's order-k\n"
        "structure is built once for the largest k.\n\n"
        "Example:\n"
        "  hodt experiment --n 1000,2000 --k 1-6 --runs 50 --csv table.csv --svg plot.svg\n");
  }

  void run() const {
    const auto sizes = parse_sizes(n);
    const auto orders = parse_orders(k);
    const std::uint64_t r = parse_positive("--runs", runs, kMaxRuns);
    std::uint64_t s = 0;
    if (!parse_uint(seed, s))
      throw UsageError("--seed: expected a non-negative integer, got '" + seed + "'");
    // --threads 0 (or none): all cores, as every other command.
    std::uint64_t given = 0;
    if (!threads.empty() && !parse_uint(threads, given))
      throw UsageError("--threads: expected a non-negative integer, got '" + threads + "'");
    if (given > kMaxThreads)
      throw UsageError("--threads: " + threads + " is too large (at most " +
                       std::to_string(kMaxThreads) + ")");
    const int t = given == 0 ? tbb::info::default_concurrency() : static_cast<int>(given);
    const auto domains = parse_domains(domain);
    const bool plain = domains.size() == 1 && domains[0] == "square";  // today's output
    const int kmax = orders.back();
    // Before the runs, which can take hours: a file that cannot be written is known now.
    check_outputs({csv, svg});

    // One task per point set, the largest first (better balance at the end).
    struct Task {
      std::size_t domain_index, size_index;
      std::uint64_t run;
    };
    std::vector<Task> tasks;
    std::vector<std::size_t> by_size(sizes.size());
    for (std::size_t i = 0; i < sizes.size(); ++i) by_size[i] = i;
    std::stable_sort(by_size.begin(), by_size.end(),
                     [&](std::size_t a, std::size_t b) { return sizes[a] > sizes[b]; });
    std::uint64_t total_points = 0;
    for (std::size_t i : by_size)
      for (std::size_t d = 0; d < domains.size(); ++d)
        for (std::uint64_t q = 0; q < r; ++q) {
          tasks.push_back({d, i, q});
          total_points += sizes[i];
        }
    // result[domain_index][size_index][run][order]
    std::vector<std::vector<std::vector<std::vector<Figures>>>> result(domains.size());
    for (auto& per_domain : result) {
      per_domain.resize(sizes.size());
      for (auto& per_size : per_domain)
        per_size.assign(static_cast<std::size_t>(r), std::vector<Figures>(orders.size()));
    }
    std::vector<double> build_seconds(tasks.size()), region_seconds(tasks.size());

    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = cpu_seconds();
    Progress progress(total_points, tasks.size());
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(t));
    tbb::task_arena arena(t);
    arena.execute([&] {
      tbb::parallel_for(std::size_t{0}, tasks.size(), [&](std::size_t i) {
        const Task& task = tasks[i];
        const std::size_t size = sizes[task.size_index];
        const auto c0 = std::chrono::steady_clock::now();
        const std::uint64_t set_seed = point_set_seed(s, size, task.run);
        const auto points = domains[task.domain_index] == "disk"
                                ? random_disk_points(size, set_seed)
                                : random_points(size, set_seed);
        const OrderK ok(points, kmax);
        const auto c1 = std::chrono::steady_clock::now();
        const FixedEdgePartition partition(ok);
        auto& out = result[task.domain_index][task.size_index][task.run];
        for (std::size_t j = 0; j < orders.size(); ++j) {
          const RegionFigures f = partition.figures(std::min(orders[j], ok.max_k()));
          out[j] = {f.avg_components, static_cast<double>(f.max_components), f.avg_size,
                    static_cast<double>(f.max_size)};
        }
        const auto c2 = std::chrono::steady_clock::now();
        build_seconds[i] = std::chrono::duration<double>(c1 - c0).count();
        region_seconds[i] = std::chrono::duration<double>(c2 - c1).count();
        progress.advance(size);
      });
    });
    progress.finish();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double cpu = cpu_seconds() - cpu0;

    // Means over the runs, summed in run order.
    std::vector<std::vector<std::vector<Figures>>> mean(
        domains.size(),
        std::vector<std::vector<Figures>>(sizes.size(), std::vector<Figures>(orders.size())));
    const double runs_d = static_cast<double>(r);
    for (std::size_t d = 0; d < domains.size(); ++d)
      for (std::size_t i = 0; i < sizes.size(); ++i)
        for (std::size_t j = 0; j < orders.size(); ++j) {
          Figures m;
          for (const auto& per_run : result[d][i]) {
            m.avg_components += per_run[j].avg_components;
            m.max_components += per_run[j].max_components;
            m.avg_size += per_run[j].avg_size;
            m.max_size += per_run[j].max_size;
          }
          mean[d][i][j] = {m.avg_components / runs_d, m.max_components / runs_d,
                           m.avg_size / runs_d, m.max_size / runs_d};
        }

    // Write the files first, both or neither: a file error then leaves stdout empty.
    std::vector<OutputFile> files;
    if (!csv.empty()) {
      std::string text = std::string(plain ? "" : "domain,") +
                         "n,k,runs,avg_components,max_components,avg_size,max_size\n";
      for (std::size_t d = 0; d < domains.size(); ++d)
        for (std::size_t i = 0; i < sizes.size(); ++i)
          for (std::size_t j = 0; j < orders.size(); ++j) {
            const Figures& f = mean[d][i][j];
            text += (plain ? "" : domains[d] + ",") + std::to_string(sizes[i]) + "," +
                    std::to_string(orders[j]) + "," + std::to_string(r) + "," +
                    shortest(f.avg_components) + "," + shortest(f.max_components) + "," +
                    shortest(f.avg_size) + "," + shortest(f.max_size) + "\n";
          }
      files.push_back({csv, std::move(text)});
    }
    if (!svg.empty()) files.push_back({svg, plot_svg(domains, sizes, orders, mean, r)});
    write_outputs(files);

    std::string md;
    auto table = [&](std::size_t d, const std::string& title, double Figures::*avg,
                     double Figures::*max, int digits) {
      md += title + "\n\n| n |";
      for (int q : orders) md += " k = " + std::to_string(q) + " |";
      md += "\n|---|";
      for (std::size_t j = 0; j < orders.size(); ++j) md += "---|";
      md += "\n";
      for (std::size_t i = 0; i < sizes.size(); ++i) {
        md += "| " + std::to_string(sizes[i]) + " |";
        for (std::size_t j = 0; j < orders.size(); ++j)
          md += " " + fixed(mean[d][i][j].*avg, digits) + " / " +
                fixed(mean[d][i][j].*max, digits) + " |";
        md += "\n";
      }
    };
    const std::string over =
        " (average / maximum over the regions of a point set, each averaged "
        "over " +
        std::to_string(r) + " run" + (r == 1 ? "" : "s") + ")";
    for (std::size_t d = 0; d < domains.size(); ++d) {
      const std::string where = plain ? "" : ", points uniform in the unit " + domains[d];
      if (d > 0) md += "\n";
      table(d, "Table 1: components per region" + where + over, &Figures::avg_components,
            &Figures::max_components, 3);
      md += "\n";
      table(d, "Table 2: region size in Delaunay triangles" + where + over, &Figures::avg_size,
            &Figures::max_size, 2);
    }
    write_output(md, "");

    if (timing) {
      double build = 0, regions = 0;
      for (std::size_t i = 0; i < tasks.size(); ++i) {
        build += build_seconds[i];
        regions += region_seconds[i];
      }
      std::cerr << "hodt experiment: " << tasks.size() << " point sets, " << t << " thread"
                << (t == 1 ? "" : "s") << ": " << fixed(wall, 1) << " s wall, " << fixed(cpu, 1)
                << " s CPU (user+sys); in the tasks: points + OrderK builds " << fixed(build, 1)
                << " s, Delaunay + regions " << fixed(regions, 1) << " s" << std::endl;
    }
  }
};

}  // namespace

void add_experiment_command(CLI::App& app) {
  add_command<ExperimentCmd>(app, "experiment");
}

}  // namespace hodt::cli
