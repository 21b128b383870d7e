// SPDX-License-Identifier: GPL-3.0-or-later
#include "output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "hodt/error.hpp"

namespace hodt::cli {

namespace {

bool all_scalars(const Json& j) {
  return std::all_of(j.begin(), j.end(), [](const Json& e) { return e.is_primitive(); });
}

void pretty(const Json& j, std::string& out, int indent) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out += pad + Json(it.key()).dump() + ": ";
      pretty(it.value(), out, indent + 2);
    }
    out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}";
  } else if (j.is_array() && !j.empty() && !all_scalars(j)) {
    out += "[\n";
    bool first = true;
    for (const auto& e : j) {
      if (!first) out += ",\n";
      first = false;
      out += pad;
      pretty(e, out, indent + 2);
    }
    out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "]";
  } else if (j.is_array()) {
    out += "[";
    bool first = true;
    for (const auto& e : j) {
      if (!first) out += ", ";
      first = false;
      out += e.dump();
    }
    out += "]";
  } else {
    out += j.dump();
  }
}

}  // namespace

int named_descriptor(const std::string& path) {
  if (path == "/dev/stdout") return 1;
  if (path == "/dev/stderr") return 2;
  if (path == "/dev/stdin") return 0;
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    const std::string pre(prefix);
    if (path.size() <= pre.size() || path.compare(0, pre.size(), pre) != 0) continue;
    const std::string digits = path.substr(pre.size());
    if (digits.size() > 9 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return -1;
    return std::stoi(digits);
  }
  return -1;
}

bool is_stdout(const std::string& path) {
  return path.empty() || path == "-" || named_descriptor(path) == 1;
}

namespace {

std::string errno_text(int err = errno) {
  return std::strerror(err);
}

/// How a write to an output path is carried out.
struct Target {
  enum class Kind {
    Create,      ///< nothing there yet: a new file at `path`, through a temporary file
    Replace,     ///< a regular file at `path`: replaced through a temporary file with its mode
    Direct,      ///< a device, FIFO or socket (or a link /proc makes up): written in place
    Descriptor,  ///< /dev/stderr, /dev/fd/N, /proc/self/fd/N: written to descriptor `fd`
  };
  Kind kind = Kind::Create;
  /// The file to write: the end of the symbolic link chain for Create and Replace (the
  /// temporary file goes beside it, so the rename replaces the target, not the link), the
  /// path as given for Direct (open() follows every kind of link).
  std::string path;
  mode_t mode = 0;  ///< permission bits of the file replaced (Replace)
  int fd = -1;      ///< Descriptor
};

/// Where writing `out` ends up. \throws InputError naming `out` for a directory or a path
/// that cannot be looked at.
Target resolve(const std::string& out) {
  // A descriptor this process already holds (a shell's 2>> or 3> redirection): written through
  // it, as the shell opened it (appending or not); opened again by name, a regular file behind
  // it would be replaced or written from its start.
  if (const int fd = named_descriptor(out); fd >= 0) {
    struct stat st {};
    if (::fstat(fd, &st) != 0) throw InputError("cannot write: " + errno_text(), out);
    Target t{Target::Kind::Descriptor, out, 0};
    t.fd = fd;
    return t;
  }
  struct stat final_st {};
  bool exists = true;
  if (::stat(out.c_str(), &final_st) != 0) {
    if (errno != ENOENT) throw InputError("cannot write: " + errno_text(), out);
    exists = false;  // nothing there, or a dangling symbolic link
  }
  if (exists && S_ISDIR(final_st.st_mode))
    throw InputError("cannot write: " + errno_text(EISDIR), out);
  // Devices, FIFOs and sockets cannot be replaced by a file (that would destroy a device
  // node, or leave a reader of a FIFO waiting): they are written in place.
  if (exists && !S_ISREG(final_st.st_mode)) return {Target::Kind::Direct, out, 0};
  // Follow the link chain by hand to find the directory entry to replace. stat() above has
  // caught loops already; the bound only guards against links changed meanwhile.
  std::string p = out;
  for (int hops = 0; hops < 64; ++hops) {
    struct stat st {};
    const bool found = ::lstat(p.c_str(), &st) == 0;
    if (!found && errno == ENOENT && !exists) return {Target::Kind::Create, p, 0};
    if (found && S_ISLNK(st.st_mode)) {
      std::error_code ec;
      const std::filesystem::path link = std::filesystem::read_symlink(p, ec);
      if (ec) throw InputError("cannot write: " + ec.message(), out);
      p = link.is_absolute() ? link.string()
                             : (std::filesystem::path(p).parent_path() / link).string();
      continue;
    }
    if (found && exists && st.st_dev == final_st.st_dev && st.st_ino == final_st.st_ino)
      // The permission bits only: a set-user-ID or set-group-ID bit is not given to the new
      // file (it would be owned by whoever runs hodt).
      return {Target::Kind::Replace, p, static_cast<mode_t>(st.st_mode & 0777)};
    // The chain does not end at the file open() reaches: a link of /proc such as
    // /proc/self/fd/3 names a file by descriptor (even a deleted one), not by a path whose
    // entry could be replaced.
    if (exists) return {Target::Kind::Direct, out, 0};
    throw InputError("cannot write: " + errno_text(found ? ENOENT : errno), out);
  }
  throw InputError("cannot write: " + errno_text(ELOOP), out);
}

/// Writes all of `text` to `fd`; false (errno set) on failure.
bool write_all(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  return true;
}

/// Writes `text` to a temporary file beside `t.path` and returns its name; the caller renames
/// it over `t.path`. \throws InputError naming `out` (and leaves no temporary file).
std::string write_temporary(const Target& t, const std::string& text, const std::string& out) {
  std::string tmpl = t.path + ".tmp-XXXXXX";
  const int fd = mkstemp(tmpl.data());
  if (fd < 0) throw InputError("cannot create the output file: " + errno_text(), out);
  // mkstemp creates the file with mode 0600: give it the mode of the file it replaces, or
  // the mode a plain open() would give a new file.
  mode_t mode = t.mode;
  if (t.kind == Target::Kind::Create) {
    const mode_t mask = umask(0);
    umask(mask);
    mode = 0666 & ~mask;
  }
  bool ok = ::fchmod(fd, mode) == 0 && write_all(fd, text);
  int err = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    std::remove(tmpl.c_str());
    throw InputError("cannot write the output file: " + errno_text(err), out);
  }
  return tmpl;
}

/// Writes `text` into the device, FIFO or socket `t.path` in place (or the file a link of
/// /proc names). \throws InputError
/// naming `out` when opening, writing or closing fails (as on /dev/full).
void write_direct(const Target& t, const std::string& text, const std::string& out) {
  if (t.kind == Target::Kind::Descriptor) {
    if (!write_all(t.fd, text))
      throw InputError("cannot write the output file: " + errno_text(), out);
    return;
  }
  const int fd = ::open(t.path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) throw InputError("cannot open the output file: " + errno_text(), out);
  // A regular file reached through a link of /proc is emptied first, as a plain writer's
  // O_TRUNC would; a device or FIFO has nothing to empty.
  struct stat st {};
  bool ok = ::fstat(fd, &st) == 0 && (!S_ISREG(st.st_mode) || ::ftruncate(fd, 0) == 0) &&
            write_all(fd, text);
  int err = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (!ok) throw InputError("cannot write the output file: " + errno_text(err), out);
}

}  // namespace

bool writes_regular_file(const std::string& path) {
  if (is_stdout(path)) return false;
  const Target t = resolve(path);
  return t.kind == Target::Kind::Create || t.kind == Target::Kind::Replace;
}

std::string json_text(const Json& j, bool pretty_print) {
  std::string out;
  if (pretty_print)
    pretty(j, out, 0);
  else
    out = j.dump();
  out += '\n';
  return out;
}

void check_outputs(const std::vector<std::string>& outputs,
                   const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  // What identifies each output's file: its device and inode when it exists, else the
  // absolute path it would be created at.
  struct Seen {
    std::string path;
    bool exists;
    dev_t dev;
    ino_t ino;
    fs::path created;
  };
  std::vector<Seen> seen;
  for (const std::string& out : outputs) {
    if (is_stdout(out)) continue;
    const Target t = resolve(out);  // throws for a directory
    if (t.kind == Target::Kind::Descriptor) continue;
    if (t.kind != Target::Kind::Direct) {
      // The temporary file is created beside the target: its directory must take a new file.
      const std::string dir = fs::path(t.path).parent_path().empty()
                                  ? std::string(".")
                                  : fs::path(t.path).parent_path().string();
      struct stat st {};
      if (::stat(dir.c_str(), &st) != 0)
        throw InputError("cannot create the output file: " + errno_text(), out);
      if (!S_ISDIR(st.st_mode))
        throw InputError("cannot create the output file: " + errno_text(ENOTDIR), out);
      if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw InputError("cannot create the output file: " + errno_text(), out);
    } else if (::access(out.c_str(), W_OK) != 0) {
      throw InputError("cannot open the output file: " + errno_text(), out);
    }
    Seen s{out, false, 0, 0, {}};
    struct stat st {};
    if (::stat(out.c_str(), &st) == 0) {
      s.exists = true;
      s.dev = st.st_dev;
      s.ino = st.st_ino;
      std::error_code ec;
      for (const std::string& in : inputs) {
        // An input read from standard input: the file behind descriptor 0, if any.
        struct stat in_st {};
        if (in == "-" ? ::fstat(0, &in_st) == 0 && S_ISREG(in_st.st_mode) &&
                            in_st.st_dev == st.st_dev && in_st.st_ino == st.st_ino
                      : fs::equivalent(in, out, ec) && !ec)
          throw InputError(
              "is the input file" +
                  (in == out ? std::string()
                             : " " + (in == "-" ? std::string("(standard input)") : in)) +
                  "; writing it would overwrite it",
              out);
      }
    } else {
      std::error_code ec;
      s.created = fs::weakly_canonical(fs::absolute(t.path), ec);
      if (ec) s.created = fs::absolute(t.path).lexically_normal();
    }
    // Two renames onto one file would keep only the second text; a device or FIFO (say
    // /dev/null for both) simply takes both.
    if (t.kind == Target::Kind::Direct) continue;
    for (const Seen& o : seen)
      if (s.exists ? o.exists && o.dev == s.dev && o.ino == s.ino
                   : !o.exists && o.created == s.created)
        throw InputError("named for two outputs (" + o.path + " is the same file)", out);
    seen.push_back(std::move(s));
  }
}

void write_outputs(const std::vector<OutputFile>& files) {
  std::vector<std::string> paths;
  for (const OutputFile& f : files) paths.push_back(f.path);
  check_outputs(paths, {});
  struct Pending {
    const OutputFile* file;
    Target target;
    std::string temp;  ///< the temporary file, once written
  };
  std::vector<Pending> replaced;  // new and regular files: temporary file, then rename
  std::vector<Pending> direct;    // devices and FIFOs: written in place
  std::vector<const OutputFile*> to_stdout;
  for (const OutputFile& f : files) {
    if (is_stdout(f.path)) {
      to_stdout.push_back(&f);
      continue;
    }
    Target t = resolve(f.path);
    const bool in_place = t.kind == Target::Kind::Direct || t.kind == Target::Kind::Descriptor;
    (in_place ? direct : replaced).push_back({&f, std::move(t), {}});
  }
  const auto remove_temporaries = [&](std::size_t from) {
    for (std::size_t i = from; i < replaced.size(); ++i)
      if (!replaced[i].temp.empty()) std::remove(replaced[i].temp.c_str());
  };
  // Every temporary file is written before anything is renamed, and the devices (whose
  // writes can fail, as on /dev/full) before the renames too: a failure up to there leaves
  // every regular file as it was (bytes a device took cannot be taken back). Only a failed
  // rename, after the others, cannot be undone.
  try {
    for (Pending& p : replaced) p.temp = write_temporary(p.target, p.file->text, p.file->path);
    for (const Pending& p : direct) write_direct(p.target, p.file->text, p.file->path);
  } catch (...) {
    remove_temporaries(0);
    throw;
  }
  for (std::size_t i = 0; i < replaced.size(); ++i) {
    if (std::rename(replaced[i].temp.c_str(), replaced[i].target.path.c_str()) != 0) {
      const std::string why = errno_text();
      remove_temporaries(i);
      throw InputError("cannot write the output file: " + why, replaced[i].file->path);
    }
  }
  for (const OutputFile* f : to_stdout) {
    std::cout << f->text << std::flush;
    if (!std::cout) throw InputError("cannot write to standard output", "-");
  }
}

void write_output(const std::string& text, const std::string& path) {
  write_outputs({{path, text}});
}

Bounds bounds_of(const std::vector<Point2>& points) {
  Bounds b{points[0].x, points[0].x, points[0].y, points[0].y};
  for (const auto& p : points) {
    b.x0 = std::min(b.x0, p.x);
    b.x1 = std::max(b.x1, p.x);
    b.y0 = std::min(b.y0, p.y);
    b.y1 = std::max(b.y1, p.y);
  }
  return b;
}

std::string edges_svg(const std::vector<Point2>& points,
                      const std::vector<std::array<int, 2>>& light,
                      const std::vector<std::array<int, 2>>& heavy, const std::string& title) {
  const auto [x0, x1, y0, y1] = bounds_of(points);
  // Extents and pixel scale in long double: a span of doubles may overflow (-1e308..1e308) or be
  // subnormal, and a picture of such points must still have finite coordinates.
  const long double w = std::max<long double>(LD(x1) - x0, kTinyExtent);
  const long double h = std::max<long double>(LD(y1) - y0, kTinyExtent);
  // Fit the drawing in 800 x 800 pixels (keeping the aspect ratio), 24 px margins, 36 px title.
  const long double scale = std::min(800.0L / w, 800.0L / h);
  const double margin = 24;
  const double top = 36;
  const double width = static_cast<double>(w * scale) + 2 * margin;
  const double height = static_cast<double>(h * scale) + 2 * margin + top;
  // x0 and y1 are copied: clang before 16 cannot capture a structured binding.
  auto px = [&, x0 = x0](const Point2& p) {
    return margin + static_cast<double>((LD(p.x) - x0) * scale);
  };
  auto py = [&, y1 = y1](const Point2& p) {  // y up
    return top + margin + static_cast<double>((LD(y1) - p.y) * scale);
  };
  const double r = std::clamp(240.0 / std::sqrt(static_cast<double>(points.size())), 1.5, 4.0);

  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" viewBox=\"0 0 " << width << " " << height << "\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << margin
    << "\" y=\"24\" font-family=\"sans-serif\" font-size=\"16\" "
       "fill=\"#222\">"
    << title << "</text>\n";
  auto draw = [&](const std::vector<std::array<int, 2>>& edges, const char* style) {
    s << "<g " << style << " stroke-linecap=\"round\" fill=\"none\">\n";
    for (auto [a, b] : edges)
      s << "<line x1=\"" << px(points[a]) << "\" y1=\"" << py(points[a]) << "\" x2=\""
        << px(points[b]) << "\" y2=\"" << py(points[b]) << "\"/>\n";
    s << "</g>\n";
  };
  draw(light, "stroke=\"#9db8d6\" stroke-width=\"1\"");
  draw(heavy, "stroke=\"#1b2a49\" stroke-width=\"2.4\"");
  s << "<g fill=\"#c0392b\">\n";
  for (const auto& p : points)
    s << "<circle cx=\"" << px(p) << "\" cy=\"" << py(p) << "\" r=\"" << r << "\"/>\n";
  s << "</g>\n</svg>\n";
  return s.str();
}

Json pairs_json(const std::vector<std::array<int, 2>>& edges) {
  Json a = Json::array();
  for (auto [u, v] : edges) a.push_back({u, v});
  return a;
}

}  // namespace hodt::cli
