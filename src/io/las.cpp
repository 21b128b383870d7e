// SPDX-License-Identifier: GPL-3.0-or-later
// LAS 1.0-1.4 (ASPRS), read by hodt itself (Debian 12 has no LAS library): the public header,
// the variable-length records (the OGC WKT of the CRS, record 2112 of LASF_Projection, also as an
// extended record in 1.4), and point formats 0-10 with scale and offset. Compressed LAS (.laz,
// or a point format with LASzip's compression bits) is refused.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "hodt/error.hpp"
#include "terrain_internal.hpp"

namespace hodt::detail {

namespace {

template <class T>
T get(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // LAS is little-endian, as every machine hodt builds for
  return v;
}

std::string text_of(const unsigned char* p, std::size_t n) {
  std::size_t len = 0;
  while (len < n && p[len] != 0) ++len;
  return std::string(reinterpret_cast<const char*>(p), len);
}

/// The smallest record of each point format (0-10).
constexpr unsigned kMinRecord[11] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};

}  // namespace

RawPoints read_las_bytes(const unsigned char* d, std::size_t size, const std::string& name,
                         const ReadOptions& o) {
  const auto fail = [&](const std::string& what) { throw InputError(what, name); };
  if (size < 4 || std::memcmp(d, "LASF", 4) != 0)
    fail("not a LAS file: it does not start with the signature 'LASF'");
  if (size < 227)
    fail("truncated LAS header: " + std::to_string(size) + " bytes, at least 227 expected");
  const unsigned major = d[24], minor = d[25];
  if (major != 1 || minor > 4)
    fail("LAS version " + std::to_string(major) + "." + std::to_string(minor) +
         " is not read (1.0 to 1.4 are)");
  const unsigned header_size = get<std::uint16_t>(d + 94);
  const std::uint64_t point_offset = get<std::uint32_t>(d + 96);
  const std::uint32_t vlrs = get<std::uint32_t>(d + 100);
  const unsigned format_byte = d[104];
  const unsigned record = get<std::uint16_t>(d + 105);
  std::uint64_t count = get<std::uint32_t>(d + 107);
  if (format_byte & 0xC0)
    fail("the points are compressed (LASzip, point format byte " + std::to_string(format_byte) +
         "), which hodt does not read: decompress first (laszip -i IN.laz -o OUT.las)");
  const unsigned format = format_byte;
  if (format > 10) fail("point format " + std::to_string(format) + " is not a LAS format (0-10)");
  if (minor < 4 && format > 5)
    fail("point format " + std::to_string(format) + " needs LAS 1.4 (the file is 1." +
         std::to_string(minor) + ")");
  if (record < kMinRecord[format])
    fail("point record length " + std::to_string(record) + " is below the " +
         std::to_string(kMinRecord[format]) + " bytes of point format " + std::to_string(format));
  if (header_size < 227 || header_size > size)
    fail("header size " + std::to_string(header_size) + " is not within the file");
  if (minor >= 4) {
    if (header_size < 375 || size < 375)
      fail("truncated LAS 1.4 header: " + std::to_string(header_size) + " bytes, 375 expected");
    const std::uint64_t count64 = get<std::uint64_t>(d + 247);
    if (count64 != 0 || count == 0) count = count64;
  }
  const double sx = get<double>(d + 131), sy = get<double>(d + 139), sz = get<double>(d + 147);
  const double ox = get<double>(d + 155), oy = get<double>(d + 163), oz = get<double>(d + 171);
  if (!(std::isfinite(sx) && std::isfinite(sy) && std::isfinite(sz) && sx != 0 && sy != 0 &&
        sz != 0 && std::isfinite(ox) && std::isfinite(oy) && std::isfinite(oz)))
    fail("the header's scale factors must be finite and non-zero and its offsets finite");

  RawPoints out;
  out.src.file = name;
  // Variable-length records: the CRS as OGC WKT (LASF_Projection, record 2112).
  std::uint64_t at = header_size;
  for (std::uint32_t i = 0; i < vlrs; ++i) {
    if (at + 54 > point_offset || at + 54 > size)
      fail("truncated variable-length record " + std::to_string(i) + " (byte " +
           std::to_string(at) + ")");
    const std::string user = text_of(d + at + 2, 16);
    const unsigned id = get<std::uint16_t>(d + at + 18);
    const std::uint64_t len = get<std::uint16_t>(d + at + 20);
    if (at + 54 + len > size)
      fail("truncated variable-length record " + std::to_string(i) + " (byte " +
           std::to_string(at) + ")");
    if (user == "LASF_Projection" && id == 2112) out.crs = text_of(d + at + 54, len);
    at += 54 + len;
  }
  if (minor >= 4) {
    std::uint64_t e = get<std::uint64_t>(d + 235);
    const std::uint32_t evlrs = get<std::uint32_t>(d + 243);
    for (std::uint32_t i = 0; i < evlrs && e != 0; ++i) {
      if (e + 60 > size || e + 60 < e)
        fail("truncated extended variable-length record " + std::to_string(i));
      const std::string user = text_of(d + e + 2, 16);
      const unsigned id = get<std::uint16_t>(d + e + 18);
      const std::uint64_t len = get<std::uint64_t>(d + e + 20);
      if (len > size - e - 60)
        fail("truncated extended variable-length record " + std::to_string(i));
      if (user == "LASF_Projection" && id == 2112) out.crs = text_of(d + e + 60, len);
      e += 60 + len;
    }
  }
  if (point_offset < header_size || point_offset > size)
    fail("the offset to the points, " + std::to_string(point_offset) + ", is not within the file");
  if (count > (size - point_offset) / record)
    fail("truncated: the header announces " + std::to_string(count) + " points of " +
         std::to_string(record) + " bytes from byte " + std::to_string(point_offset) +
         ", the file has " + std::to_string(size) + " bytes");
  bool keep[256];
  std::fill(keep, keep + 256, o.keep_class.empty());
  for (int c : o.keep_class)
    if (c >= 0 && c < 256) keep[c] = true;
  const bool wide = format >= 6;
  out.points.reserve(count);
  out.z.reserve(count);
  const unsigned char* p = d + point_offset;
  for (std::uint64_t i = 0; i < count; ++i, p += record) {
    const unsigned cls = wide ? p[16] : (p[15] & 31u);
    if (!keep[cls]) continue;
    if (o.returns != Returns::All) {
      const unsigned ret = wide ? (p[14] & 15u) : (p[14] & 7u);
      const unsigned of = wide ? (p[14] >> 4) : ((p[14] >> 3) & 7u);
      if (o.returns == Returns::First ? ret != 1 : ret != of) continue;
    }
    const double x = get<std::int32_t>(p) * sx + ox;
    const double y = get<std::int32_t>(p + 4) * sy + oy;
    const double z = get<std::int32_t>(p + 8) * sz + oz;
    out.points.push_back({x, y});
    out.z.push_back(z);
  }
  if (out.points.empty()) {
    if (count == 0) fail("no points: the file holds none");
    fail("no points: none of the " + std::to_string(count) +
         " points has the classes and "
         "returns asked for (--keep-class, --returns)");
  }
  for (std::size_t i = 0; i < out.points.size(); ++i)
    if (!std::isfinite(out.points[i].x) || !std::isfinite(out.points[i].y) ||
        !std::isfinite(out.z[i]))
      fail("point " + std::to_string(i) + " is beyond the range of doubles after scale and offset");
  return out;
}

RawPoints read_las(const std::string& path, const ReadOptions& o) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(std::string("cannot open: ") + std::strerror(errno), path);
  struct stat st;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError("cannot read: a LAS input must be a regular file", path);
  }
  const std::size_t size = static_cast<std::size_t>(st.st_size);
  if (size == 0) {
    ::close(fd);
    return read_las_bytes(reinterpret_cast<const unsigned char*>(""), 0, path, o);
  }
  void* m = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (m == MAP_FAILED) throw InputError(std::string("cannot read: ") + std::strerror(errno), path);
  ::madvise(m, size, MADV_SEQUENTIAL);
  struct Unmap {
    void* m;
    std::size_t n;
    ~Unmap() { ::munmap(m, n); }
  } unmap{m, size};
  return read_las_bytes(static_cast<const unsigned char*>(m), size, path, o);
}

}  // namespace hodt::detail
