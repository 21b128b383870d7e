// SPDX-License-Identifier: GPL-3.0-or-later
// TIN meshes without GDAL: PLY (binary little-endian, double x y z, a face property `order`),
// OBJ, STL (binary, single precision relative to an origin named in its 80-byte header), QGIS's
// 2DM and a LandXML 1.2 TIN surface; a .prj beside the meshes when the CRS is known.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "hodt/error.hpp"
#include "hodt/gis.hpp"

namespace hodt {

namespace {

std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that reads back
  return std::string(buf, r.ptr);
}

template <class T>
void put(std::string& s, T v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  s.append(b, sizeof v);
}

double zof(const Domain& d, std::size_t i) {
  return d.has_z() ? d.z()[i] : 0.0;
}

std::string lower_ext(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

std::string ply(const Domain& d, const Triangulation& t) {
  std::string s = "ply\nformat binary_little_endian 1.0\ncomment hodt TIN\nelement vertex " +
                  std::to_string(d.size()) +
                  "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                  std::to_string(t.triangles.size()) +
                  "\nproperty list uchar int vertex_indices\nproperty int order\nend_header\n";
  s.reserve(s.size() + 24 * d.size() + 17 * t.triangles.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    put(s, d.points()[i].x);
    put(s, d.points()[i].y);
    put(s, zof(d, i));
  }
  for (std::size_t f = 0; f < t.triangles.size(); ++f) {
    put(s, static_cast<std::uint8_t>(3));
    for (int c : t.triangles[f]) put(s, static_cast<std::int32_t>(c));
    put(s, static_cast<std::int32_t>(t.orders[f]));
  }
  return s;
}

std::string obj(const Domain& d, const Triangulation& t) {
  std::string s = "# hodt TIN: " + std::to_string(d.size()) + " vertices, " +
                  std::to_string(t.triangles.size()) + " triangles\n";
  for (std::size_t i = 0; i < d.size(); ++i)
    s += "v " + num(d.points()[i].x) + " " + num(d.points()[i].y) + " " + num(zof(d, i)) + "\n";
  for (const auto& tri : t.triangles)
    s += "f " + std::to_string(tri[0] + 1) + " " + std::to_string(tri[1] + 1) + " " +
         std::to_string(tri[2] + 1) + "\n";
  return s;
}

std::string stl(const Domain& d, const Triangulation& t) {
  // float coordinates relative to an integer origin (the floor of the smallest x, y, z), so
  // that UTM-sized coordinates keep their centimetres.
  double mx = d.points()[0].x, my = d.points()[0].y, mz = zof(d, 0);
  for (std::size_t i = 0; i < d.size(); ++i) {
    mx = std::min(mx, d.points()[i].x);
    my = std::min(my, d.points()[i].y);
    mz = std::min(mz, zof(d, i));
  }
  mx = std::floor(mx), my = std::floor(my), mz = std::floor(mz);
  std::string header = "hodt TIN origin " + num(mx) + " " + num(my) + " " + num(mz);
  if (header.size() > 80)
    throw InputError("the STL header cannot hold the origin " + header.substr(16) + " (80 bytes)");
  header.resize(80, ' ');
  std::string s = header;
  put(s, static_cast<std::uint32_t>(t.triangles.size()));
  for (const auto& tri : t.triangles) {
    double p[3][3];
    for (int c = 0; c < 3; ++c) {
      const auto i = static_cast<std::size_t>(tri[static_cast<std::size_t>(c)]);
      p[c][0] = d.points()[i].x - mx, p[c][1] = d.points()[i].y - my, p[c][2] = zof(d, i) - mz;
    }
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& c : n) c = len > 0 ? c / len : 0;
    for (double c : n) put(s, static_cast<float>(c));
    for (auto& q : p)
      for (double c : q) put(s, static_cast<float>(c));
    put(s, static_cast<std::uint16_t>(0));
  }
  return s;
}

std::string twodm(const Domain& d, const Triangulation& t) {
  std::string s = "MESH2D\n";
  for (std::size_t f = 0; f < t.triangles.size(); ++f) {
    const auto& tri = t.triangles[f];
    // The material id is the triangle's order.
    s += "E3T " + std::to_string(f + 1) + " " + std::to_string(tri[0] + 1) + " " +
         std::to_string(tri[1] + 1) + " " + std::to_string(tri[2] + 1) + " " +
         std::to_string(t.orders[f]) + "\n";
  }
  for (std::size_t i = 0; i < d.size(); ++i)
    s += "ND " + std::to_string(i + 1) + " " + num(d.points()[i].x) + " " + num(d.points()[i].y) +
         " " + num(zof(d, i)) + "\n";
  return s;
}

std::string landxml(const Domain& d, const Triangulation& t, const std::string& crs) {
  // Feet when the CRS says so, else metres.
  const bool feet = crs.find("\"foot\"") != std::string::npos ||
                    crs.find("\"US survey foot\"") != std::string::npos ||
                    crs.find("\"Foot_US\"") != std::string::npos;
  std::string s =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<LandXML xmlns=\"http://www.landxml.org/schema/LandXML-1.2\" "
      "version=\"1.2\" date=\"1970-01-01\" time=\"00:00:00\">\n<Units>";
  s += feet ? "<Imperial linearUnit=\"USSurveyFoot\" areaUnit=\"squareFoot\" "
              "volumeUnit=\"cubicFeet\" angularUnit=\"decimal degrees\"/>"
            : "<Metric linearUnit=\"meter\" areaUnit=\"squareMeter\" volumeUnit=\"cubicMeter\" "
              "angularUnit=\"decimal degrees\"/>";
  s += "</Units>\n<Application name=\"hodt\"/>\n<Surfaces>\n<Surface name=\"hodt TIN\">\n"
       "<Definition surfType=\"TIN\">\n<Pnts>\n";
  // LandXML writes northing (y) before easting (x); ids from 1.
  for (std::size_t i = 0; i < d.size(); ++i)
    s += "<P id=\"" + std::to_string(i + 1) + "\">" + num(d.points()[i].y) + " " +
         num(d.points()[i].x) + " " + num(zof(d, i)) + "</P>\n";
  s += "</Pnts>\n<Faces>\n";
  for (const auto& tri : t.triangles)
    s += "<F>" + std::to_string(tri[0] + 1) + " " + std::to_string(tri[1] + 1) + " " +
         std::to_string(tri[2] + 1) + "</F>\n";
  s += "</Faces>\n</Definition>\n</Surface>\n</Surfaces>\n</LandXML>\n";
  return s;
}

std::string stem_path(const std::string& path, const std::string& suffix_ext) {
  std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + suffix_ext)).string();
}

}  // namespace

bool is_vector_format(const std::string& f) {
  return f == "gpkg" || f == "geojson" || f == "shp" || f == "fgb";
}

bool is_tin_format(const std::string& f) {
  return is_vector_format(f) || f == "ply" || f == "obj" || f == "stl" || f == "2dm" || f == "xml";
}

std::string tin_format_of_path(const std::string& path) {
  const std::string e = lower_ext(path);
  if (e.size() < 2) return "";
  const std::string f = e.substr(1);
  return is_tin_format(f) ? f : "";
}

std::vector<std::string> tin_output_paths(const std::string& format, const std::string& path,
                                          bool has_crs) {
  if (format == "gpkg" || format == "xml") return {path};
  if (format == "geojson" || format == "fgb") return {path, stem_path(path, "_vertices." + format)};
  if (format == "shp") {
    std::vector<std::string> out;
    for (const std::string& base : {stem_path(path, ""), stem_path(path, "_vertices")})
      for (const char* e : {".shp", ".shx", ".dbf"}) out.push_back(base + e);
    if (has_crs) {
      out.push_back(stem_path(path, ".prj"));
      out.push_back(stem_path(path, "_vertices.prj"));
    }
    return out;
  }
  if (has_crs) return {path, stem_path(path, ".prj")};
  return {path};
}

namespace detail {
std::vector<OutputBytes> write_vector_tin(const std::string& format, const std::string& path,
                                          const Domain& d, const Triangulation& t,
                                          const std::vector<int>& local_minima,
                                          const std::string& crs);
}  // namespace detail

std::vector<OutputBytes> write_tin(const std::string& format, const std::string& path,
                                   const Domain& d, const Triangulation& t,
                                   const std::vector<int>& local_minima, const std::string& crs) {
  if (is_vector_format(format))
    return detail::write_vector_tin(format, path, d, t, local_minima, crs);
  std::vector<OutputBytes> out(1);
  out[0].path = path;
  if (format == "ply")
    out[0].bytes = ply(d, t);
  else if (format == "obj")
    out[0].bytes = obj(d, t);
  else if (format == "stl")
    out[0].bytes = stl(d, t);
  else if (format == "2dm")
    out[0].bytes = twodm(d, t);
  else if (format == "xml")
    return {{path, landxml(d, t, crs)}};
  else
    throw InputError("unknown TIN format '" + format + "'");
  if (!crs.empty()) out.push_back({stem_path(path, ".prj"), crs_prj(crs) + "\n"});
  return out;
}

}  // namespace hodt
