// SPDX-License-Identifier: GPL-3.0-or-later
// --threads on every command that builds the order-k structure (edges, triangles, analyze,
// order; triangulate and experiment have their own tests): the output is the same byte for
// byte for every thread count, 0 (all cores) included, and the option takes decimal digits
// only.
#include "cli_fixture.hpp"

namespace hodt_cli_test {
namespace {

class CliThreads : public Cli {};

TEST_F(CliThreads, OutputDoesNotDependOnTheThreadCount) {
  // Random points (chunks of a parallel build exchange pairs), a 5 x 5 grid (cocircular and
  // collinear points) and a terrain.
  const std::string pts = out_path("points.xyz");
  ASSERT_EQ(run("generate points --n 3000 --seed 7 -o " + quote(pts)).status, 0);
  for (const std::string& input : {pts, data("grid5.xyz"), data("terrain-150.xyz")}) {
    for (const std::string cmd : {"edges --k 3 --fixed", "triangles --k 2",
                                  "analyze --k 5 --regions", "edges --k 1 --format svg"}) {
      const std::string base =
          cmd.substr(0, cmd.find(' ')) + " " + quote(input) + cmd.substr(cmd.find(' '));
      const CliRun one = run(base + " --threads 1");
      ASSERT_EQ(one.status, 0) << base << "\n" << one.err;
      EXPECT_FALSE(one.out.empty()) << base;
      for (const char* t : {"2", "3", "0", "8"}) {
        const CliRun r = run(base + " --threads " + t);
        EXPECT_EQ(r.status, 0) << base << " --threads " << t << "\n" << r.err;
        EXPECT_EQ(r.out, one.out) << base << " --threads " << t;
      }
      EXPECT_EQ(run(base).out, one.out) << base << " (default: all cores)";
    }
  }
  const std::string tri = out_path("tri.json");
  ASSERT_EQ(run("triangulate " + quote(data("terrain-150.xyz")) +
                " --k 1 --measure min-weight -o " + quote(tri))
                .status,
            0);
  const std::string order =
      "order " + quote(data("terrain-150.xyz")) + " --triangulation " + quote(tri);
  const CliRun one = run(order + " --threads 1");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(run(order + " --threads 2").out, one.out);
  EXPECT_EQ(run(order).out, one.out);
}

// experiment's --threads 0 is all cores, as on every other command: the same tables as one
// thread and as the default.
TEST_F(CliThreads, ExperimentThreadsZeroIsAllCores) {
  const std::string base = "experiment --n 100,150 --k 1-3 --runs 3 --seed 5";
  const CliRun one = run(base + " --threads 1");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_FALSE(one.out.empty());
  for (const char* t : {"0", "00", "2"}) {
    const CliRun r = run(base + " --threads " + t);
    EXPECT_EQ(r.status, 0) << t << "\n" << r.err;
    EXPECT_EQ(r.out, one.out) << "--threads " << t;
  }
  EXPECT_EQ(run(base).out, one.out) << "(default: all cores)";
}

TEST_F(CliThreads, ThreadsTakesDecimalDigitsOnly) {
  for (const std::string& cmd :
       {std::string("edges --k 1"), std::string("triangles --k 1"), std::string("analyze --k 1")}) {
    const std::string base = cmd.substr(0, cmd.find(' ')) + " " + quote(data("cli-kite.xyz")) +
                             cmd.substr(cmd.find(' ')) + " -o " + quote(out_path());
    for (const std::string value : {"-1", "1.5", "x", "0x10", "''", "99999999999999999999"}) {
      expect_error(run(base + " --threads " + value), "hodt: error: --threads: ", base + value);
      EXPECT_FALSE(fs::exists(out_path())) << base << " " << value;
    }
    const CliRun r = run(base + " --threads 02");  // decimal, leading zero dropped
    EXPECT_EQ(r.status, 0) << r.err;
    fs::remove(out_path());
  }
  expect_error(run("order " + quote(data("cli-kite.xyz")) + " --triangulation " +
                   quote(data("cli-kite.json")) + " --threads -2"),
               "hodt: error: --threads: ", "order --threads -2");
}

TEST_F(CliThreads, HelpNamesTheOption) {
  for (const char* cmd : {"edges", "triangles", "analyze", "order"}) {
    const CliRun r = run(std::string(cmd) + " --help");
    EXPECT_EQ(r.status, 0) << cmd;
    EXPECT_TRUE(Contains(r.out, "--threads")) << cmd;
  }
}

}  // namespace
}  // namespace hodt_cli_test
