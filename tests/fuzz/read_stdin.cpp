// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz harness: read_domain("-", format) of standard input. The first byte names the format
// ('p' poly, 'n' node, 'c' csv, 't' txt, anything else xyz), the rest is standard input.
#include <sys/mman.h>
#include <unistd.h>

#include "fuzz.hpp"
#include "hodt/io.hpp"

namespace {
int memfd = -1;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  memfd = memfd_create("hodt-fuzz-stdin", 0);
  if (memfd < 0) hodt::fuzz::finding("memfd_create failed");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const char* format = data[0] == 'p'   ? "poly"
                       : data[0] == 'n' ? "node"
                       : data[0] == 'c' ? "csv"
                       : data[0] == 't' ? "txt"
                                        : "xyz";
  const std::string_view text = hodt::fuzz::bytes(data + 1, size - 1);
  // Standard input is a file holding the text, read from its start.
  if (ftruncate(memfd, 0) != 0 ||
      pwrite(memfd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    hodt::fuzz::finding("cannot write the memfd");
  if (dup2(memfd, 0) < 0) hodt::fuzz::finding("dup2 failed");
  std::clearerr(stdin);
  std::rewind(stdin);
  hodt::fuzz::guarded([&] { hodt::fuzz::check_domain(hodt::read_domain("-", format)); }, "-", text);
  return 0;
}
