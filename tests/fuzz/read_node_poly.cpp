// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz harness: read_domain of a .poly file that announces 0 vertices and so takes them from
// the .node file beside it (Triangle's convention), both read from disk. The input is the .node
// text, a line "%%", then the .poly text; without that line it is a .poly alone (no .node).
#include <unistd.h>

#include <fstream>

#include "fuzz.hpp"
#include "hodt/io.hpp"

namespace {

std::string dir;

void write(const std::string& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out) hodt::fuzz::finding("cannot write " + path);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  dir = hodt::fuzz::scratch_dir();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all = hodt::fuzz::bytes(data, size);
  std::string_view node, poly = all;
  bool has_node = false;
  if (all.substr(0, 3) == "%%\n") {
    node = {}, poly = all.substr(3), has_node = true;
  } else if (const auto at = all.find("\n%%\n"); at != std::string_view::npos) {
    node = all.substr(0, at + 1), poly = all.substr(at + 4), has_node = true;
  }
  const std::string poly_path = dir + "/input.poly", node_path = dir + "/input.node";
  write(poly_path, poly);
  if (has_node)
    write(node_path, node);
  else
    unlink(node_path.c_str());
  hodt::fuzz::guarded(
      [&] {
        std::vector<std::string> files;
        hodt::fuzz::check_domain(hodt::read_domain(poly_path, "", files));
        hodt::fuzz::check(files.size() == 1 || (files.size() == 2 && files[1] == node_path),
                          "read_domain names other files than the .poly and its .node");
      },
      poly_path, poly, node_path, node);
  return 0;
}
