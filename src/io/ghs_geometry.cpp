// GHS Geometry File (.gf) (Creative Systems, "General HydroStatics System: Geometry File Format", GHS manual appendix
// A, 1997-1999; reprinted in the docstrings of pymeshup's ghs_import.py). Lines: a title, then optional reference,
// comment (`\...`) and information lines (`L:`, `P:` ...) up to the first record; records begin with
//   *      a shape:     name / n / n sections (`location, m` then m points `trans, vert[, surface code, radius, line
//                       code]`) / optional shell thicknesses `bottom, sides, top` / optional `PROP, n` and n rows
//   **     a component: name / side factor (-1, 0: half shape mirrored, 1) / effectiveness / origin shift `long, trans,
//                       vert` / shape name / optional margins
//   ***    a part:      name[\description] / fluid / type (1 displacement, 4 containment, 10 windage) / specific gravity /
//                       reference point / n / n component names / optional sounding tube and shear factor
//   *CRT   a critical point (two lines)
//   ****   the end of the file.
// Distances are always in feet; longitudinal coordinates increase AFT, transverse to starboard, vertical up. Section
// curves are closed, counter-clockwise with starboard to the right; a half curve (side factor 0) is completed by its
// mirror image traversed backwards. Arcs (a radius on the point line) are read as their chords, as the format allows.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "nami/io/hull_file.hpp"

namespace nami::io {

namespace ghs_geometry {

constexpr double metres_per_foot = 0.3048;  // exact (international foot)

struct Line {
  std::string text;
  std::size_t number = 0;  // 1-based
};

std::string trimmed(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

class Lines {
 public:
  Lines(std::string_view text, std::string source) : source_(std::move(source)) {
    std::istringstream in{std::string(text)};
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) lines_.push_back({trimmed(line), ++n});
  }
  [[nodiscard]] bool done() const { return at_ >= lines_.size(); }
  [[nodiscard]] const Line& peek() const { return lines_[at_]; }
  const Line& next(const std::string& what) {
    if (done()) throw IoError(source_ + ": the file ends before " + what + " (and before the closing `****`)");
    return lines_[at_++];
  }
  [[nodiscard]] std::string where(const Line& l) const { return source_ + ":" + std::to_string(l.number) + ": "; }
  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::vector<Line> lines_;
  std::size_t at_ = 0;
};

// Comma-separated numbers on one line: at least `minimum`, at most `maximum` of them numeric (later fields, e.g. a
// point's line code, are returned as NaN and ignored).
std::vector<double> numbers(const Lines& in, const Line& l, const std::string& what, std::size_t minimum, std::size_t maximum) {
  std::vector<double> out;
  std::stringstream ss(l.text);
  std::string field;
  while (std::getline(ss, field, ',')) {
    field = trimmed(field);
    if (out.size() >= maximum) break;
    try {
      std::size_t used = 0;
      const double v = std::stod(field, &used);
      if (used != field.size() || !std::isfinite(v)) throw std::invalid_argument("trailing");
      out.push_back(v);
    } catch (const std::exception&) {
      if (out.size() < minimum) throw IoError(in.where(l) + what + ": field " + std::to_string(out.size() + 1) + " is not a number: `" + field + "`");
      break;
    }
  }
  if (out.size() < minimum)
    throw IoError(in.where(l) + what + ": expected " + std::to_string(minimum) + " comma-separated numbers, got `" + l.text + "`");
  return out;
}

long long integer(const Lines& in, const Line& l, const std::string& what) {
  try {
    std::size_t used = 0;
    const long long v = std::stoll(l.text, &used);
    if (used != l.text.size()) throw std::invalid_argument("trailing");
    return v;
  } catch (const std::exception&) {
    throw IoError(in.where(l) + what + " must be an integer, got `" + l.text + "`");
  }
}

struct GhsSection {
  double location = 0.0;  // [ft]
  std::size_t line = 0;
  std::vector<double> t, v;  // [ft]
};
struct GhsShape {
  std::vector<GhsSection> sections;
  std::size_t line = 0;
};
struct GhsComponent {
  int side = 0;
  double effectiveness = 1.0;
  double shift[3] = {0.0, 0.0, 0.0};  // [ft]
  std::string shape;
  std::size_t line = 0;
};
struct GhsPart {
  std::string name;
  int type = 0;
  std::vector<std::string> components;
};

bool record_line(const Line& l) { return !l.text.empty() && l.text[0] == '*'; }

void skip_to_record(Lines& in) {
  while (!in.done() && !record_line(in.peek())) in.next("a record");
}

GhsShape read_shape(Lines& in, std::string& name) {
  GhsShape shape;
  const Line& n_line = in.next("the shape's name");
  name = n_line.text;
  shape.line = n_line.number;
  const Line& count = in.next("the number of sections of shape " + name);
  const long long n = integer(in, count, "the number of sections of shape " + name);
  if (n < 1 || n > 100000) throw IoError(in.where(count) + "the number of sections of shape " + name + " must be >= 1, got " + count.text);
  for (long long k = 0; k < n; ++k) {
    const std::string what = "section " + std::to_string(k + 1) + " of shape " + name;
    const Line& head = in.next(what);
    const auto h = numbers(in, head, what + " (`location, number of points`)", 2, 2);
    GhsSection s;
    s.location = h[0];
    s.line = head.number;
    if (h[1] != std::floor(h[1]) || h[1] < 1 || h[1] > 100000)
      throw IoError(in.where(head) + what + ": the number of points must be an integer >= 1, got " + check::format_number(h[1]));
    for (int i = 0; i < static_cast<int>(h[1]); ++i) {
      const Line& p = in.next("point " + std::to_string(i + 1) + " of " + what);
      const auto tv = numbers(in, p, "point " + std::to_string(i + 1) + " of " + what + " (`trans, vert[, code, radius, line code]`)", 2, 4);
      s.t.push_back(tv[0]);
      s.v.push_back(tv[1]);
    }
    if (!shape.sections.empty() && !(s.location > shape.sections.back().location))
      throw IoError(in.where(head) + what + ": locations [ft] must increase, got " + check::format_number(s.location) + " after " +
                    check::format_number(shape.sections.back().location));
    shape.sections.push_back(std::move(s));
  }
  // Optional shell thicknesses and property table: not geometry nami uses (the outline is the moulded surface).
  skip_to_record(in);
  return shape;
}

GhsComponent read_component(Lines& in, std::string& name) {
  GhsComponent c;
  const Line& n_line = in.next("the component's name");
  name = n_line.text;
  c.line = n_line.number;
  const Line& side = in.next("the side factor of component " + name);
  const long long s = integer(in, side, "the side factor of component " + name);
  if (s < -1 || s > 1) throw IoError(in.where(side) + "the side factor of component " + name + " must be -1, 0 or 1, got " + side.text);
  c.side = static_cast<int>(s);
  const Line& e = in.next("the effectiveness of component " + name);
  c.effectiveness = numbers(in, e, "the effectiveness of component " + name, 1, 1)[0];
  const Line& shift = in.next("the origin shift of component " + name);
  const auto v = numbers(in, shift, "the origin shift of component " + name + " (`long, trans, vert` [ft])", 3, 3);
  std::copy(v.begin(), v.end(), c.shift);
  c.shape = in.next("the shape name of component " + name).text;
  skip_to_record(in);  // optional margins
  return c;
}

GhsPart read_part(Lines& in) {
  GhsPart p;
  const Line& n_line = in.next("the part's name");
  p.name = trimmed(n_line.text.substr(0, n_line.text.find('\\')));
  in.next("the fluid of part " + p.name);
  const Line& type = in.next("the type of part " + p.name);
  p.type = static_cast<int>(integer(in, type, "the type of part " + p.name));
  in.next("the specific gravity of part " + p.name);
  in.next("the reference point of part " + p.name);
  const Line& count = in.next("the number of components of part " + p.name);
  const long long n = integer(in, count, "the number of components of part " + p.name);
  if (n < 1 || n > 100000) throw IoError(in.where(count) + "the number of components of part " + p.name + " must be >= 1, got " + count.text);
  for (long long k = 0; k < n; ++k) p.components.push_back(in.next("component " + std::to_string(k + 1) + " of part " + p.name).text);
  skip_to_record(in);  // sounding tube, shear correction factor
  return p;
}

// The starboard half of one section below the waterline, keel (y = 0) first, in nami's frame [m]: the curve (t, v) [ft]
// in the component's frame is shifted, converted and cut at z = 0. Empty for a section above the water or of one point.
ship::SectionOffsets starboard_half(const GhsSection& s, const GhsComponent& c, double waterline_z, bool half_curve, const std::string& where) {
  std::vector<double> y, z;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const double t = (c.side == -1 ? -s.t[i] : s.t[i]) + c.shift[1];
    y.push_back(t * metres_per_foot);
    z.push_back((s.v[i] + c.shift[2]) * metres_per_foot - waterline_z);
  }
  if (half_curve) {  // complete it: the mirror image traversed backwards
    for (std::size_t i = y.size(); i-- > 0;) {
      y.push_back(-y[i]);
      z.push_back(z[i]);
    }
  }
  const std::size_t n = y.size();
  ship::SectionOffsets out;
  if (n < 3) return out;
  // The keel: the lowest point where the closed curve crosses y = 0 going to starboard (y increasing, counter-clockwise).
  std::optional<double> keel_z;
  std::size_t keel_next = 0;  // the first vertex after the keel point
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (y[i] <= 0.0 && y[j] > 0.0) {
      const double f = (0.0 - y[i]) / (y[j] - y[i]);
      const double zc = z[i] + f * (z[j] - z[i]);
      if (!keel_z || zc < *keel_z) keel_z = zc, keel_next = j;
    }
  }
  if (!keel_z) throw InvalidArgument(where + "the section curve never crosses the centre plane towards starboard (is it counter-clockwise, starboard to the right?)");
  if (*keel_z >= 0.0) return out;  // the keel is above the water: no immersed section here
  out.y.push_back(0.0);
  out.z.push_back(*keel_z);
  std::size_t i = keel_next;
  for (std::size_t steps = 0; steps < n; ++steps, i = (i + 1) % n) {
    if (z[i] >= 0.0) {  // the waterline: cut the segment from the last point kept (below the water)
      const double y0 = out.y.back(), z0 = out.z.back();
      const double yc = z[i] == 0.0 ? y[i] : y0 + (0.0 - z0) / (z[i] - z0) * (y[i] - y0);
      out.y.push_back(yc);
      out.z.push_back(0.0);
      break;
    }
    if (y[i] <= 0.0)
      throw InvalidArgument(where + "the section returns to the centre plane below the waterline (a fully submerged section or a "
                                    "tunnel): nami's sections pierce the surface once on each side");
    if (y[i] != out.y.back() || z[i] != out.z.back()) {
      out.y.push_back(y[i]);
      out.z.push_back(z[i]);
    }
  }
  if (out.z.back() != 0.0) throw InvalidArgument(where + "the section curve does not reach the waterline");
  // After the waterline the starboard side must stay above it until the curve is back on the centre plane.
  for (std::size_t steps = 0; steps < n && y[i] > 0.0; ++steps, i = (i + 1) % n)
    if (z[i] < 0.0)
      throw InvalidArgument(where + "the section crosses the waterline more than once on the starboard side: nami's sections pierce it once");
  return out;
}

}  // namespace ghs_geometry

HullFile parse_ghs_geometry(std::string_view text, std::string_view source_view, double waterline_z, std::string_view component_name) {
  using namespace ghs_geometry;
  Lines in(text, std::string(source_view));
  if (std::isnan(waterline_z))
    throw InvalidArgument(in.source() + ": a GHS geometry file has no waterline: give its height waterline_z [m] in the vessel's frame "
                                        "(--waterline-z-m; the file's vertical coordinate converted from feet)");
  check::finite(waterline_z, "waterline_z", "m");
  const std::string title = in.next("the title").text;
  std::map<std::string, GhsShape> shapes;
  std::map<std::string, GhsComponent> components;
  std::vector<GhsPart> parts;
  bool closed = false;
  skip_to_record(in);  // reference number, comments, information lines
  while (!in.done()) {
    const Line& l = in.next("a record");
    if (l.text == "****") {
      closed = true;
      break;
    }
    if (l.text == "***") {
      parts.push_back(read_part(in));
    } else if (l.text == "**") {
      std::string name;
      GhsComponent c = read_component(in, name);
      components[name] = c;
    } else if (l.text == "*") {
      std::string name;
      GhsShape s = read_shape(in, name);
      shapes[name] = std::move(s);
    } else if (l.text.rfind("*CRT", 0) == 0) {
      skip_to_record(in);
    } else {
      throw IoError(in.where(l) + "unknown record `" + l.text + "` (expected *, **, ***, *CRT or ****)");
    }
  }
  if (!closed) throw IoError(in.source() + ": no closing `****` line: the file is incomplete");

  // The hull: the named component, else the only component of the only displacement part, else the only component.
  std::string chosen(component_name);
  if (chosen.empty()) {
    std::vector<const GhsPart*> displacers;
    for (const auto& p : parts)
      if (p.type == 1) displacers.push_back(&p);
    std::string names;
    for (const auto& [n, c] : components) names += (names.empty() ? "" : ", ") + n;
    if (displacers.size() == 1 && displacers[0]->components.size() == 1) {
      chosen = displacers[0]->components[0];
    } else if (displacers.empty() && components.size() == 1) {
      chosen = components.begin()->first;
    } else {
      throw InvalidArgument(in.source() + ": choose the hull's component (--ghs-component NAME; components: " + names + "): " +
                            (displacers.size() == 1 ? "the displacement part " + displacers[0]->name + " has " +
                                                          std::to_string(displacers[0]->components.size()) + " components (nami reads one shape)"
                                                    : std::to_string(displacers.size()) + " displacement parts"));
    }
  }
  const auto found = components.find(chosen);
  if (found == components.end()) throw InvalidArgument(in.source() + ": no component named `" + chosen + "`");
  const GhsComponent& c = found->second;
  const std::string at = in.source() + ":" + std::to_string(c.line) + ": component " + chosen + ": ";
  if (c.effectiveness != 1.0)
    throw InvalidArgument(at + "effectiveness [-] must be 1 for the hull (a displacer taken whole), got " + check::format_number(c.effectiveness));
  if (c.shift[1] != 0.0)
    throw InvalidArgument(at + "transverse origin shift [ft] must be 0 (nami's hull is symmetric about its centre plane), got " + check::format_number(c.shift[1]));
  const auto shape = shapes.find(c.shape);
  if (shape == shapes.end()) throw InvalidArgument(at + "its shape `" + c.shape + "` is not defined in the file");

  HullFile out;
  out.format = HullFormat::ghs;
  out.waterline_z = waterline_z;
  const auto& sections = shape->second.sections;
  // nami's x is forward: the sections in reverse order (GHS locations increase aft).
  for (std::size_t k = sections.size(); k-- > 0;) {
    const GhsSection& s = sections[k];
    const std::string where = in.source() + ":" + std::to_string(s.line) + ": section " + std::to_string(k + 1) + " of shape " + c.shape +
                              " (location " + check::format_number(s.location) + " ft): ";
    ship::SectionOffsets half;
    if (c.side == 0) {
      for (double t : s.t)
        if (t < 0.0) throw InvalidArgument(where + "a half section (side factor 0) must lie on the starboard side (trans >= 0), got trans = " + check::format_number(t) + " ft");
      half = starboard_half(s, c, waterline_z, true, where);
    } else {
      half = starboard_half(s, c, waterline_z, false, where);
      // A full section must be symmetric: its port side, mirrored, must give the same half.
      GhsSection mirrored = s;
      for (double& t : mirrored.t) t = -t;
      std::reverse(mirrored.t.begin(), mirrored.t.end());
      std::reverse(mirrored.v.begin(), mirrored.v.end());
      const ship::SectionOffsets port = starboard_half(mirrored, c, waterline_z, false, where);
      const bool same = half.y.empty() == port.y.empty() &&
                        (half.y.empty() || (std::abs(half.area() - port.area()) <= 1e-6 * std::max(half.area(), port.area()) &&
                                            std::abs(half.half_beam() - port.half_beam()) <= 1e-6 * std::max(half.half_beam(), port.half_beam())));
      if (!same)
        throw InvalidArgument(where + "the section is not symmetric about the centre plane (starboard half-beam " +
                              check::format_number(half.y.empty() ? 0.0 : half.half_beam()) + " m, port " +
                              check::format_number(port.y.empty() ? 0.0 : port.half_beam()) + " m): nami's sections are symmetric");
    }
    if (!half.y.empty()) {
      try {
        half.validate();
      } catch (const InvalidArgument& e) {
        throw InvalidArgument(where + e.what());
      }
    }
    out.hull.x.push_back(-(s.location + c.shift[0]) * metres_per_foot);
    out.hull.sections.push_back(std::move(half));
  }
  out.hull.validate();
  out.description = "GHS geometry file " + in.source() + " (`" + title + "`): component " + chosen + ", shape " + c.shape + ", " +
                    std::to_string(sections.size()) + " sections, " + (c.side == 0 ? "half sections mirrored" : "full sections") +
                    "; feet converted to metres, x forward = -(longitudinal), waterline z = " + check::format_number(waterline_z) + " m";
  return out;
}

}  // namespace nami::io
