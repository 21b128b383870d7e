#include "output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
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

std::string errno_text() {
  return std::strerror(errno);
}

}  // namespace

std::string json_text(const Json& j, bool pretty_print) {
  std::string out;
  if (pretty_print)
    pretty(j, out, 0);
  else
    out = j.dump();
  out += '\n';
  return out;
}

void write_output(const std::string& text, const std::string& path) {
  if (path.empty() || path == "-") {
    std::cout << text << std::flush;
    if (!std::cout) throw InputError("cannot write to standard output", "-");
    return;
  }
  std::string tmpl = path + ".tmp-XXXXXX";
  const int fd = mkstemp(tmpl.data());
  if (fd < 0) throw InputError("cannot create the output file: " + errno_text(), path);
  // mkstemp creates the file with mode 0600; give it the mode a plain open would.
  const mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      const std::string why = errno_text();
      ::close(fd);
      std::remove(tmpl.c_str());
      throw InputError("cannot write the output file: " + why, path);
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  if (::close(fd) != 0) {
    const std::string why = errno_text();
    std::remove(tmpl.c_str());
    throw InputError("cannot write the output file: " + why, path);
  }
  if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
    const std::string why = errno_text();
    std::remove(tmpl.c_str());
    throw InputError("cannot write the output file: " + why, path);
  }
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
  auto px = [&](const Point2& p) { return margin + static_cast<double>((LD(p.x) - x0) * scale); };
  auto py = [&](const Point2& p) {  // y up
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

}  // namespace hodt::cli
