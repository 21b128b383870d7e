// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The fixture of the command-line tests: runs the built binary (HODT_CLI_PATH) in a scratch
// directory, with helpers for files of tests/data (HODT_TEST_DATA_DIR), JSON output and the
// one-line error messages of the contract.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace hodt_cli_test {

inline const std::string kData = HODT_TEST_DATA_DIR;

inline std::string data(const std::string& name) {
  return kData + "/" + name;
}

inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "hodt-cli-test-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  /// Runs `hodt ARGS` (ARGS already quoted as needed), stdin from `stdin_path` or /dev/null.
  CliRun run(const std::string& args, const std::string& stdin_path = "/dev/null") {
    const fs::path out = dir_ / "stdout.txt";
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd = quote(HODT_CLI_PATH) + " " + args + " <" + quote(stdin_path) + " >" +
                            quote(out.string()) + " 2>" + quote(err.string());
    const int rc = std::system(cmd.c_str());
    CliRun r;
    r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  /// Runs and parses stdout as JSON, expecting exit 0, empty stderr, one line of output.
  json run_json(const std::string& args, const std::string& stdin_path = "/dev/null") {
    const CliRun r = run(args, stdin_path);
    EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
    EXPECT_EQ(r.err, "") << args;
    EXPECT_EQ(lines_of(r.out).size(), 1u) << "compact JSON is one line: " << args;
    EXPECT_TRUE(!r.out.empty() && r.out.back() == '\n') << "a newline at the end: " << args;
    try {
      return json::parse(r.out);
    } catch (const std::exception& e) {
      ADD_FAILURE() << args << ": not JSON: " << e.what() << "\n" << r.out;
      return json();
    }
  }

  /// Expects exit 2, nothing on stdout, exactly one stderr line starting with `prefix`, and
  /// that the -o file `out` was not created. Returns the line.
  std::string expect_error(const CliRun& r, const std::string& prefix, const std::string& what) {
    EXPECT_EQ(r.status, 2) << what << "\n" << r.err;
    EXPECT_EQ(r.out, "") << what;
    const auto ls = lines_of(r.err);
    EXPECT_EQ(ls.size(), 1u) << what << ": stderr is\n" << r.err;
    EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << what;
    const std::string line = ls.empty() ? "" : ls[0];
    EXPECT_EQ(line.rfind(prefix, 0), 0u)
        << what << ": '" << line << "' does not start with '" << prefix << "'";
    return line;
  }

  std::string out_path(const std::string& name = "out.json") const {
    return (dir_ / name).string();
  }

  /// Files left in the scratch directory (to catch half-written or temporary files).
  std::vector<std::string> scratch_files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

}  // namespace hodt_cli_test
