// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of how the `hodt` command line writes its output files: through symbolic links, into
// FIFOs and devices in place, keeping the permission bits of a file it replaces, never over an
// input, and all the files of a command or none of them.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

using namespace hodt_cli_test;

namespace {

/// The edges of the kite: a small output (it must fit in a pipe's buffer for the FIFO test).
const std::string kKiteEdges = "edges " + quote(data("cli-kite.xyz")) + " --k 1";

// ---- what sits at OUT -----------------------------------------------------------------------

TEST_F(Cli, OutputThroughASymbolicLinkWritesItsTarget) {
  const std::string expected = run(kKiteEdges).out;
  ASSERT_FALSE(expected.empty());
  // A relative link into a subdirectory: the target is found beside the link, not in the
  // working directory, and is replaced while the link stays.
  fs::create_directory(dir_ / "sub");
  { std::ofstream(dir_ / "sub" / "target.json") << "old\n"; }
  fs::create_symlink("sub/target.json", dir_ / "link.json");
  CliRun r = run(kKiteEdges + " -o " + quote(out_path("link.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  EXPECT_EQ(fs::read_symlink(dir_ / "link.json"), "sub/target.json");
  EXPECT_EQ(slurp(dir_ / "sub" / "target.json"), expected);
  EXPECT_EQ(scratch_files(), (std::vector<std::string>{"link.json", "sub"}));
  // A chain of two links, and a dangling link, whose target is created.
  fs::create_symlink("link.json", dir_ / "link2.json");
  r = run(kKiteEdges + " --fixed -o " + quote(out_path("link2.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link2.json"));
  EXPECT_EQ(slurp(dir_ / "sub" / "target.json"), run(kKiteEdges + " --fixed").out);
  fs::create_symlink("sub/new.json", dir_ / "dangling.json");
  r = run(kKiteEdges + " -o " + quote(out_path("dangling.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "dangling.json"));
  EXPECT_EQ(slurp(dir_ / "sub" / "new.json"), expected);
  std::vector<std::string> in_sub;
  for (const auto& e : fs::directory_iterator(dir_ / "sub")) in_sub.push_back(e.path().filename());
  std::sort(in_sub.begin(), in_sub.end());
  EXPECT_EQ(in_sub, (std::vector<std::string>{"new.json", "target.json"}));
}

TEST_F(Cli, OutputIntoAFifoIsWrittenInPlace) {
  const std::string expected = run(kKiteEdges).out;
  const std::string fifo = out_path("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // The read end is opened first, without blocking, so that hodt's open() for writing does
  // not wait; the output is far smaller than a pipe's buffer, so its write does not either.
  const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  const CliRun r = run(kKiteEdges + " -o " + quote(fifo));
  std::string got;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) got.append(buf, static_cast<size_t>(n));
  ::close(fd);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(got, expected);
  EXPECT_TRUE(fs::is_fifo(fifo)) << "the FIFO was replaced";
  EXPECT_EQ(scratch_files(), std::vector<std::string>{"fifo"});
}

TEST_F(Cli, WriteErrorOnADeviceIsReported) {
  // /dev/full accepts open() and fails every write with ENOSPC. It is only written to: the
  // test creates and removes nothing in /dev, and checks that the device is still there.
  if (!fs::is_character_file("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string line =
      expect_error(run(kKiteEdges + " -o /dev/full"), "hodt: error: /dev/full: ", "/dev/full");
  EXPECT_TRUE(Contains(line, "No space left on device")) << line;
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_FALSE(fs::is_symlink("/dev/full"));
}

TEST_F(Cli, ReplacingAFileKeepsItsPermissionBits) {
  const std::string out = out_path();
  { std::ofstream(out) << "old\n"; }
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  const CliRun r = run(kKiteEdges + " -o " + quote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(out), run(kKiteEdges).out);
  EXPECT_EQ(fs::status(out).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(scratch_files(), std::vector<std::string>{"out.json"});
}

// ---- outputs that are inputs ----------------------------------------------------------------

/// The kite's six points as Triangle's .node text.
const std::string kKiteNode = "6 2 0 0\n0 0 0\n1 10 0\n2 5 1\n3 5 -1\n4 5 -4\n5 5 4\n";
/// A square with a point inside (the vertices of the .poly below).
const std::string kSquareNode = "5 2 0 0\n0 0 0\n1 4 0\n2 4 4\n3 0 4\n4 1 2\n";
/// The square alone (a simple polygon, for `hodt complete`).
const std::string kSquare4Node = "4 2 0 0\n0 0 0\n1 4 0\n2 4 4\n3 0 4\n";
/// The square's boundary as a .poly announcing 0 vertices: they are in the .node of its name.
const std::string kSquarePolyOfNode = "0 2 0 0\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n";

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

TEST_F(Cli, EleOutputNeverOverwritesTheNodeFileItReads) {
  const std::string tri = " --k 1 --measure min-weight --format ele -o ";
  // A .node input: -o X.ele would write X.node, the input itself.
  write_file(dir_ / "pts.node", kKiteNode);
  std::string line = expect_error(
      run("triangulate " + quote(out_path("pts.node")) + tri + quote(out_path("pts.ele"))),
      "hodt: error: " + out_path("pts.node") + ": ", "node input");
  EXPECT_TRUE(Contains(line, "input file")) << line;
  EXPECT_EQ(slurp(dir_ / "pts.node"), kKiteNode);
  EXPECT_EQ(scratch_files(), std::vector<std::string>{"pts.node"});
  // A .poly announcing 0 vertices reads them from the .node of its name, which -o X.ele would
  // overwrite: refused for triangulate and complete alike.
  write_file(dir_ / "sq.node", kSquareNode);
  write_file(dir_ / "sq.poly", kSquarePolyOfNode);
  line = expect_error(
      run("triangulate " + quote(out_path("sq.poly")) + tri + quote(out_path("sq.ele"))),
      "hodt: error: " + out_path("sq.node") + ": ", ".node of a .poly");
  EXPECT_TRUE(Contains(line, "input file")) << line;
  EXPECT_EQ(slurp(dir_ / "sq.node"), kSquareNode);
  write_file(dir_ / "poly.node", kSquare4Node);
  write_file(dir_ / "poly.poly", kSquarePolyOfNode);
  write_file(dir_ / "diag.txt", "0 2\n");
  expect_error(run("complete " + quote(out_path("poly.poly")) + " --diagonals " +
                   quote(out_path("diag.txt")) + " --format ele -o " + quote(out_path("poly.ele"))),
               "hodt: error: " + out_path("poly.node") + ": ", "complete, .node of a .poly");
  EXPECT_EQ(scratch_files(), (std::vector<std::string>{"diag.txt", "poly.node", "poly.poly",
                                                       "pts.node", "sq.node", "sq.poly"}));
  // The .node beside a .poly that holds its own vertices is not read: it is written.
  write_file(dir_ / "own.poly",
             kSquare4Node + kSquarePolyOfNode.substr(kSquarePolyOfNode.find('\n') + 1));
  write_file(dir_ / "own.node", "old\n");
  const CliRun r =
      run("triangulate " + quote(out_path("own.poly")) + tri + quote(out_path("own.ele")));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(dir_ / "own.node"), "old\n");
  EXPECT_TRUE(fs::exists(dir_ / "own.ele"));
}

TEST_F(Cli, OutputIsNeverAnInputFile) {
  const std::string xyz = out_path("in.xyz");
  const std::string kite = slurp(data("cli-kite.xyz"));
  write_file(xyz, kite);
  fs::create_symlink("in.xyz", dir_ / "alias.xyz");
  // The same file spelled three ways, for every command that reads INPUT and takes -o.
  for (const std::string& out : {xyz, (dir_ / "." / "in.xyz").string(), out_path("alias.xyz")}) {
    for (const std::string& cmd :
         {"edges " + quote(xyz) + " --k 1", "triangles " + quote(xyz) + " --k 1",
          "analyze " + quote(xyz) + " --k 1",
          "triangulate " + quote(xyz) + " --k 1 --measure min-weight",
          "triangulate " + quote(xyz) + " --k 1 --measure min-weight --format svg"}) {
      const std::string line =
          expect_error(run(cmd + " -o " + quote(out)), "hodt: error: " + out + ": ", cmd);
      EXPECT_TRUE(Contains(line, "is the input file")) << line;
      EXPECT_EQ(slurp(xyz), kite) << cmd;
    }
  }
  // The other files read: the triangulation of `order`, the diagonals of `complete`.
  const std::string tri = out_path("tri.json");
  write_file(tri, run("triangulate " + quote(xyz) + " --k 1 --measure min-weight").out);
  const std::string tri_text = slurp(tri);
  expect_error(run("order " + quote(xyz) + " --triangulation " + quote(tri) + " -o " + quote(tri)),
               "hodt: error: " + tri + ": ", "order -o FILE");
  EXPECT_EQ(slurp(tri), tri_text);
  expect_error(run("order " + quote(xyz) + " --triangulation " + quote(tri) + " -o " + quote(xyz)),
               "hodt: error: " + xyz + ": ", "order -o INPUT");
  write_file(dir_ / "sq.node", kSquare4Node);
  write_file(dir_ / "sq.poly", kSquarePolyOfNode);
  const std::string diag = out_path("diag.txt");
  write_file(diag, "0 2\n");
  expect_error(run("complete " + quote(out_path("sq.poly")) + " --diagonals " + quote(diag) +
                   " -o " + quote(diag)),
               "hodt: error: " + diag + ": ", "complete -o FILE");
  EXPECT_EQ(slurp(diag), "0 2\n");
  EXPECT_EQ(scratch_files(), (std::vector<std::string>{"alias.xyz", "diag.txt", "in.xyz", "sq.node",
                                                       "sq.poly", "tri.json"}));
  // Two outputs that are the same file.
  const std::string line =
      expect_error(run("experiment --n 20 --k 1 --runs 1 --csv " + quote(out_path("e.out")) +
                       " --svg " + quote((dir_ / "." / "e.out").string())),
                   "hodt: error: ", "--csv and --svg the same file");
  EXPECT_TRUE(Contains(line, "two outputs")) << line;
  EXPECT_FALSE(fs::exists(out_path("e.out")));
  // A FIFO (or a device) takes both, one after the other: the reader, opened first without
  // blocking, gets the CSV and then the SVG (together far smaller than a pipe's buffer).
  const std::string fifo = out_path("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  const CliRun r =
      run("experiment --n 20 --k 1 --runs 1 --csv " + quote(fifo) + " --svg " + quote(fifo));
  std::string got;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) got.append(buf, static_cast<size_t>(n));
  ::close(fd);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(got.rfind("n,k,runs,", 0), 0u) << got.substr(0, 80);
  EXPECT_TRUE(Contains(got, "</svg>"));
  EXPECT_TRUE(fs::is_fifo(fifo));
}

// ---- all the files of a command or none -----------------------------------------------------

TEST_F(Cli, EleWritesBothFilesOrNeither) {
  const std::string file = kData + "/../../examples/data/polygon-60.poly";
  const std::string tri = "triangulate " + quote(file) + " --k 2 --measure min-weight --format ele";
  // OUT a directory: found before the work, and no OUT.node is left behind.
  fs::create_directory(dir_ / "adir");
  expect_error(run(tri + " -o " + quote(out_path("adir"))),
               "hodt: error: " + out_path("adir") + ": ", "ele into a directory");
  EXPECT_EQ(scratch_files(), std::vector<std::string>{"adir"});
  EXPECT_TRUE(fs::is_empty(dir_ / "adir"));
  // OUT a device (a link to /dev/full): refused before the work, since the .node would be a
  // new file beside it (beside /dev/null, say); nothing is written.
  if (fs::is_character_file("/dev/full")) {
    fs::create_symlink("/dev/full", dir_ / "full.ele");
    const std::string line = expect_error(run(tri + " -o " + quote(out_path("full.ele"))),
                                          "hodt: error: -o: ", "ele into /dev/full");
    EXPECT_TRUE(Contains(line, "must be a regular file")) << line;
    EXPECT_EQ(scratch_files(), (std::vector<std::string>{"adir", "full.ele"}));
    EXPECT_TRUE(fs::is_symlink(dir_ / "full.ele"));
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
  }
}

TEST_F(Cli, ExperimentWritesBothFilesOrNeither) {
  const std::string args = "experiment --n 20 --k 1 --runs 2";
  fs::create_directory(dir_ / "adir");
  expect_error(
      run(args + " --svg " + quote(out_path("adir")) + " --csv " + quote(out_path("x.csv"))),
      "hodt: error: " + out_path("adir") + ": ", "--svg a directory");
  expect_error(
      run(args + " --csv " + quote(out_path("adir")) + " --svg " + quote(out_path("x.svg"))),
      "hodt: error: " + out_path("adir") + ": ", "--csv a directory");
  expect_error(
      run(args + " --csv " + quote(out_path("x.csv")) + " --svg " + quote(out_path("nodir/x.svg"))),
      "hodt: error: " + out_path("nodir/x.svg") + ": ", "--svg in no directory");
  EXPECT_EQ(scratch_files(), std::vector<std::string>{"adir"});
  if (fs::is_character_file("/dev/full")) {
    fs::create_symlink("/dev/full", dir_ / "full.svg");
    const std::string line = expect_error(
        run(args + " --csv " + quote(out_path("x.csv")) + " --svg " + quote(out_path("full.svg"))),
        "hodt: error: " + out_path("full.svg") + ": ", "--svg into /dev/full");
    EXPECT_TRUE(Contains(line, "No space left on device")) << line;
    EXPECT_EQ(scratch_files(), (std::vector<std::string>{"adir", "full.svg"}));
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
  }
}

}  // namespace

// An input read from standard input is an input too: the file behind descriptor 0.
TEST_F(Cli, StandardInputsFileIsNeverAnOutput) {
  const std::string xyz = out_path("in.xyz");
  const std::string kite = slurp(data("cli-kite.xyz"));
  write_file(xyz, kite);
  const std::string line =
      expect_error(run("edges - --input-format xyz --k 1 -o " + quote(xyz), xyz),
                   "hodt: error: " + xyz + ": ", "stdin's file as OUT");
  EXPECT_TRUE(Contains(line, "is the input file (standard input)")) << line;
  EXPECT_EQ(slurp(xyz), kite);
  // Another file is fine.
  const CliRun ok = run("edges - --input-format xyz --k 1 -o " + quote(out_path()), xyz);
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(slurp(out_path()), run(kKiteEdges).out);
}

// /dev/fd/N, /proc/self/fd/N and /dev/stderr are written through the descriptor the shell
// opened: a file behind a >> redirection keeps what it had (it was replaced, and opened again
// by name it would be written from its start); --format ele refuses them (its .node would be
// a new file beside them).
TEST_F(Cli, DescriptorPathsWriteThroughTheShellsDescriptor) {
  const std::string log = out_path("log.txt");
  const std::string edges = run(kKiteEdges).out;
  for (const std::string& out : {std::string("/dev/fd/3"), std::string("/proc/self/fd/3")}) {
    SCOPED_TRACE(out);
    write_file(log, "previous\n");
    const CliRun r = run(kKiteEdges + " -o " + out + " 3>>" + quote(log));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(slurp(log), "previous\n" + edges);
  }
  // /dev/stderr: the fixture sends descriptor 2 to its own file (written from the start).
  const CliRun e = run(kKiteEdges + " -o /dev/stderr");
  EXPECT_EQ(e.status, 0);
  EXPECT_EQ(e.err, edges);
  EXPECT_EQ(e.out, "");
  const std::string file = kData + "/../../examples/data/polygon-60.poly";
  const std::string line = expect_error(run("triangulate " + quote(file) +
                                            " --k 2 --measure min-weight --format ele -o /dev/fd/3 "
                                            "3>>" +
                                            quote(log)),
                                        "hodt: error: -o: ", "ele into a descriptor");
  EXPECT_TRUE(Contains(line, "must be a regular file")) << line;
  EXPECT_EQ(slurp(log), "previous\n" + edges);
  EXPECT_FALSE(fs::exists("/dev/fd/3.node"));
}
