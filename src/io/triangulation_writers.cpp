// SPDX-License-Identifier: GPL-3.0-or-later
// Writers of triangulation files: the contract's JSON object, OFF, Triangle's .ele and .node
// (docs/cli.md, "Output"). Numbers are written in their shortest round-trip form.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hodt/triangulation_io.hpp"

namespace hodt {

std::string exact_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, r.ptr);
}

namespace {

/// A double as JSON: the shortest text that reads back the same, with ".0" when it would
/// read as an integer (as nlohmann::json writes it).
void append_number(std::string& out, double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
  if (std::find_if(buf, r.ptr, [](char ch) {
        return ch == '.' || ch == 'e' || ch == 'n' || ch == 'i';
      }) == r.ptr)
    out += ".0";
}

void append_int(std::string& out, long long v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

/// A measure's value: counts as integers (while a double holds them exactly), NaN and the
/// infinities as null (as nlohmann::json writes them).
void append_value(std::string& out, double v, bool integral) {
  if (!std::isfinite(v))
    out += "null";
  else if (integral && std::fabs(v) < 9e15)
    append_int(out, static_cast<long long>(v));
  else
    append_number(out, v);
}

}  // namespace

std::string triangulation_json(const Domain& d, const Triangulation& t, const ResultHeader& h) {
  // Written directly, in the text nlohmann::json would give the same object (its DOM of the
  // large arrays takes seconds at 10^6 points).
  // The arrays are formatted in blocks in parallel, then joined in order.
  constexpr std::size_t kBlock = std::size_t{1} << 15;
  const auto blocks = [&](std::size_t count, std::string& out, auto&& append) {
    std::vector<std::string> text((count + kBlock - 1) / kBlock);
    tbb::parallel_for(std::size_t{0}, text.size(), [&](std::size_t b) {
      const std::size_t last = std::min(count, (b + 1) * kBlock);
      text[b].reserve(48 * (last - b * kBlock));
      for (std::size_t i = b * kBlock; i < last; ++i) append(text[b], i);
    });
    for (const std::string& s : text) out += s;
  };
  std::string out;
  out.reserve(48 * d.size() + 40 * t.triangles.size() + 256);
  out += "{\"k\":" + (h.k ? std::to_string(*h.k) : std::string("\"inf\"")) +
         ",\"measure\":" + nlohmann::json(h.measure).dump() + ",\"value\":";
  append_value(out, h.value, h.integral);
  out += ",\"vertices\":[";
  blocks(d.size(), out, [&](std::string& s, std::size_t i) {
    const Point2& p = d.points()[i];
    s += i ? ",[" : "[";
    append_number(s, p.x);
    s += ',';
    append_number(s, p.y);
    if (d.has_z()) {
      s += ',';
      append_number(s, d.z()[i]);
    }
    s += ']';
  });
  out += "],\"triangles\":[";
  blocks(t.triangles.size(), out, [&](std::string& s, std::size_t i) {
    s += i ? ",[" : "[";
    for (int c = 0; c < 3; ++c) {
      if (c) s += ',';
      append_int(s, t.triangles[i][static_cast<std::size_t>(c)]);
    }
    s += ']';
  });
  out += "],\"orders\":[";
  blocks(t.orders.size(), out, [&](std::string& s, std::size_t i) {
    if (i) s += ',';
    append_int(s, t.orders[i]);
  });
  out += "],\"max_order\":";
  append_int(out, t.max_order);
  if (h.bound) {
    out += std::string(",\"optimal\":false,\"") +
           (h.bound_is_upper ? "upper_bound" : "lower_bound") + "\":";
    append_value(out, *h.bound, h.integral);
  } else if (h.optimal) {
    out += ",\"optimal\":true";
  }
  out += "}\n";
  return out;
}

std::string triangulation_off(const Domain& d, const Triangulation& t) {
  std::string s = "OFF\n";
  s += std::to_string(d.size()) + " " + std::to_string(t.triangles.size()) + " 0\n";
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Point2& p = d.points()[i];
    s += exact_number(p.x) + " " + exact_number(p.y) + " " +
         exact_number(d.has_z() ? d.z()[i] : 0.0) + "\n";
  }
  for (const auto& tri : t.triangles)
    s += "3 " + std::to_string(tri[0]) + " " + std::to_string(tri[1]) + " " +
         std::to_string(tri[2]) + "\n";
  return s;
}

std::string triangulation_ele(const Triangulation& t, const std::string& comment) {
  std::string s = "# " + comment + "\n";
  s += std::to_string(t.triangles.size()) + " 3 0\n";
  for (std::size_t i = 0; i < t.triangles.size(); ++i) {
    const auto& tri = t.triangles[i];
    s += std::to_string(i) + " " + std::to_string(tri[0]) + " " + std::to_string(tri[1]) + " " +
         std::to_string(tri[2]) + "\n";
  }
  return s;
}

std::string domain_node(const Domain& d, const std::string& comment) {
  std::string s = "# " + comment + "\n";
  s += std::to_string(d.size()) + " 2 " + (d.has_z() ? "1" : "0") + " 0\n";
  for (std::size_t i = 0; i < d.size(); ++i) {
    const Point2& p = d.points()[i];
    s += std::to_string(i) + " " + exact_number(p.x) + " " + exact_number(p.y);
    if (d.has_z()) s += " " + exact_number(d.z()[i]);
    s += "\n";
  }
  return s;
}

}  // namespace hodt
