#include "nami/hydro/hydrostatics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"

namespace nami::hydro {

namespace {

// Every primitive is a prism in z: a plan shape (area, centroid, own second moments) extruded from
// z_bottom over height.
struct Prism {
  std::string label;  // "box 'pontoon'" for error messages
  std::string name;
  double x, y, z_bottom, height;
  double area;        // plan area [m^2]
  double own_ixx;     // integral of (y - y_c)^2 dA [m^4]
  double own_iyy;     // integral of (x - x_c)^2 dA [m^4]
};

std::string label_of(const char* kind, std::size_t index, const std::string& name) {
  std::string text = std::string(kind) + "[" + std::to_string(index) + "]";
  if (!name.empty()) text += " '" + name + "'";
  return text;
}

std::vector<Prism> prisms(const Body& body) {
  std::vector<Prism> out;
  for (std::size_t i = 0; i < body.boxes.size(); ++i) {
    const Box& b = body.boxes[i];
    out.push_back({label_of("box", i, b.name), b.name, b.x, b.y, b.z_bottom, b.height, b.length * b.width,
                   b.length * b.width * b.width * b.width / 12.0, b.width * b.length * b.length * b.length / 12.0});
  }
  for (std::size_t i = 0; i < body.cylinders.size(); ++i) {
    const VerticalCylinder& c = body.cylinders[i];
    const double r2 = 0.25 * c.diameter * c.diameter;
    const double own = pi * r2 * r2 / 4.0;  // pi d^4 / 64
    out.push_back({label_of("cylinder", i, c.name), c.name, c.x, c.y, c.z_bottom, c.height, pi * r2, own, own});
  }
  return out;
}

// Positive-length overlap of the open intervals (a0, a1) and (b0, b1), beyond a relative tolerance
// so that faces that touch up to rounding do not count as overlapping.
bool intervals_overlap(double a0, double a1, double b0, double b1) {
  const double tolerance = 1e-9 * std::max({1.0, std::abs(a0), std::abs(a1), std::abs(b0), std::abs(b1)});
  return std::min(a1, b1) - std::max(a0, b0) > tolerance;
}

bool plan_overlap_box_box(const Box& a, const Box& b) {
  return intervals_overlap(a.x - a.length / 2, a.x + a.length / 2, b.x - b.length / 2, b.x + b.length / 2) &&
         intervals_overlap(a.y - a.width / 2, a.y + a.width / 2, b.y - b.width / 2, b.y + b.width / 2);
}

bool plan_overlap_cylinder_cylinder(const VerticalCylinder& a, const VerticalCylinder& b) {
  const double reach = 0.5 * (a.diameter + b.diameter);
  return std::hypot(a.x - b.x, a.y - b.y) < reach * (1.0 - 1e-9);
}

bool plan_overlap_box_cylinder(const Box& b, const VerticalCylinder& c) {
  // Distance from the circle's centre to the nearest point of the rectangle.
  const double dx = std::max(std::abs(c.x - b.x) - b.length / 2, 0.0);
  const double dy = std::max(std::abs(c.y - b.y) - b.width / 2, 0.0);
  return std::hypot(dx, dy) < 0.5 * c.diameter * (1.0 - 1e-9);
}

void check_primitive(const std::string& label, double x, double y, double z_bottom,
                     std::initializer_list<std::pair<const char*, double>> dimensions) {
  check::finite(x, label + ".x", "m");
  check::finite(y, label + ".y", "m");
  check::finite(z_bottom, label + ".z_bottom", "m");
  for (const auto& [name, value] : dimensions) check::positive(value, label + "." + name, "m");
}

void require_draft(const Body& body, double draft) {
  const double low = body.lowest_point();
  const double high = body.highest_point();
  if (!(draft > low && draft < high))
    check::fail("draft", "m",
                "above the lowest point " + check::format_number(low) + " and below the top " +
                    check::format_number(high) + " of the body",
                draft);
}

}  // namespace

void Body::validate() const {
  if (boxes.empty() && cylinders.empty())
    throw InvalidArgument("body must have at least one box or cylinder, got none");
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Box& b = boxes[i];
    check_primitive(label_of("box", i, b.name), b.x, b.y, b.z_bottom,
                    {{"length", b.length}, {"width", b.width}, {"height", b.height}});
  }
  for (std::size_t i = 0; i < cylinders.size(); ++i) {
    const VerticalCylinder& c = cylinders[i];
    check_primitive(label_of("cylinder", i, c.name), c.x, c.y, c.z_bottom,
                    {{"diameter", c.diameter}, {"height", c.height}});
  }
  if (const auto pair = first_overlap()) {
    auto label = [&](const PrimitiveRef& p) {
      return std::string(p.kind) == "box" ? label_of("box", p.index, boxes[p.index].name)
                                          : label_of("cylinder", p.index, cylinders[p.index].name);
    };
    throw InvalidArgument("body geometry is inconsistent: " + label(pair->first) + " and " + label(pair->second) +
                          " overlap (primitives may touch but not overlap: their volumes are added)");
  }
}

std::optional<std::pair<Body::PrimitiveRef, Body::PrimitiveRef>> Body::first_overlap() const {
  auto z_overlap = [](double z0, double h0, double z1, double h1) { return intervals_overlap(z0, z0 + h0, z1, z1 + h1); };
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (z_overlap(boxes[i].z_bottom, boxes[i].height, boxes[j].z_bottom, boxes[j].height) &&
          plan_overlap_box_box(boxes[i], boxes[j]))
        return std::pair{PrimitiveRef{"box", i}, PrimitiveRef{"box", j}};
  for (std::size_t i = 0; i < cylinders.size(); ++i)
    for (std::size_t j = i + 1; j < cylinders.size(); ++j)
      if (z_overlap(cylinders[i].z_bottom, cylinders[i].height, cylinders[j].z_bottom, cylinders[j].height) &&
          plan_overlap_cylinder_cylinder(cylinders[i], cylinders[j]))
        return std::pair{PrimitiveRef{"cylinder", i}, PrimitiveRef{"cylinder", j}};
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = 0; j < cylinders.size(); ++j)
      if (z_overlap(boxes[i].z_bottom, boxes[i].height, cylinders[j].z_bottom, cylinders[j].height) &&
          plan_overlap_box_cylinder(boxes[i], cylinders[j]))
        return std::pair{PrimitiveRef{"box", i}, PrimitiveRef{"cylinder", j}};
  return std::nullopt;
}

double Body::lowest_point() const {
  double low = std::numeric_limits<double>::infinity();
  for (const auto& p : prisms(*this)) low = std::min(low, p.z_bottom);
  return low;
}

double Body::highest_point() const {
  double high = -std::numeric_limits<double>::infinity();
  for (const auto& p : prisms(*this)) high = std::max(high, p.z_bottom + p.height);
  return high;
}

double Body::total_volume() const {
  double volume = 0.0;
  for (const auto& p : prisms(*this)) volume += p.area * p.height;
  return volume;
}

double Body::projected_width(double travel_direction) const {
  check::finite(travel_direction, "travel direction", "rad");
  validate();
  // Extent of the plan along the unit normal n = (-sin beta, cos beta) to the direction of travel.
  const double nx = -std::sin(travel_direction), ny = std::cos(travel_direction);
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const Box& b : boxes) {
    const double centre = b.x * nx + b.y * ny;
    const double half = 0.5 * (b.length * std::abs(nx) + b.width * std::abs(ny));
    low = std::min(low, centre - half);
    high = std::max(high, centre + half);
  }
  for (const VerticalCylinder& c : cylinders) {
    const double centre = c.x * nx + c.y * ny;
    low = std::min(low, centre - 0.5 * c.diameter);
    high = std::max(high, centre + 0.5 * c.diameter);
  }
  return high - low;
}

Hydrostatics hydrostatics(const Body& body, double draft, const Environment& environment) {
  environment.validate();
  body.validate();
  check::finite(draft, "draft", "m");
  require_draft(body, draft);

  Hydrostatics h;
  h.draft = draft;
  double moment_x = 0.0, moment_y = 0.0, moment_z = 0.0;  // first moments of the submerged volume
  double area_x = 0.0, area_y = 0.0;                       // first moments of the waterplane
  const auto parts = prisms(body);
  for (const auto& p : parts) {
    PartHydrostatics part{p.name, 0.0, 0.0, 0.0};
    const double submerged = std::clamp(draft - p.z_bottom, 0.0, p.height);
    if (submerged > 0.0) {
      part.volume = p.area * submerged;
      part.zb = p.z_bottom + 0.5 * submerged;
    }
    if (p.z_bottom <= draft && draft < p.z_bottom + p.height) part.waterplane_area = p.area;
    h.volume += part.volume;
    moment_x += part.volume * p.x;
    moment_y += part.volume * p.y;
    moment_z += part.volume * part.zb;
    h.waterplane_area += part.waterplane_area;
    area_x += part.waterplane_area * p.x;
    area_y += part.waterplane_area * p.y;
    h.parts.push_back(part);
  }
  if (!(h.waterplane_area > 0.0))
    check::fail("draft", "m", "a level that cuts the waterplane of at least one box or cylinder", draft);
  h.xb = moment_x / h.volume;
  h.yb = moment_y / h.volume;
  h.kb = moment_z / h.volume;
  h.xf = area_x / h.waterplane_area;
  h.yf = area_y / h.waterplane_area;
  // Second moments through the centre of flotation (parallel-axis theorem on each cut primitive).
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!(h.parts[i].waterplane_area > 0.0)) continue;
    const auto& p = parts[i];
    h.inertia_transverse += p.own_ixx + p.area * (p.y - h.yf) * (p.y - h.yf);
    h.inertia_longitudinal += p.own_iyy + p.area * (p.x - h.xf) * (p.x - h.xf);
    h.inertia_product += p.area * (p.x - h.xf) * (p.y - h.yf);
  }
  h.displacement = environment.rho * h.volume;
  h.bm_transverse = h.inertia_transverse / h.volume;
  h.bm_longitudinal = h.inertia_longitudinal / h.volume;
  h.km_transverse = h.kb + h.bm_transverse;
  h.km_longitudinal = h.kb + h.bm_longitudinal;
  h.heave_stiffness = environment.rho * environment.g * h.waterplane_area;
  return h;
}

std::vector<Hydrostatics> hydrostatic_curves(const Body& body, std::span<const double> drafts,
                                             const Environment& environment) {
  check::not_empty(drafts.size(), "drafts");
  std::vector<Hydrostatics> out;
  out.reserve(drafts.size());
  for (double draft : drafts) out.push_back(hydrostatics(body, draft, environment));
  return out;
}

double equilibrium_draft(const Body& body, double mass, const Environment& environment) {
  environment.validate();
  body.validate();
  check::positive(mass, "mass", "kg");
  const double capacity = environment.rho * body.total_volume();
  if (!(mass < capacity))
    check::fail("mass", "kg",
                "< " + check::format_number(capacity) +
                    " kg, the mass of water the whole body displaces (it cannot float a larger weight)",
                mass);
  // V(T) is piecewise linear with breaks at every bottom and top: walk the segments upwards.
  const auto parts = prisms(body);
  std::vector<double> levels;
  for (const auto& p : parts) {
    levels.push_back(p.z_bottom);
    levels.push_back(p.z_bottom + p.height);
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  auto volume_at = [&](double draft) {
    double v = 0.0;
    for (const auto& p : parts) v += p.area * std::clamp(draft - p.z_bottom, 0.0, p.height);
    return v;
  };
  const double target = mass / environment.rho;
  for (std::size_t i = 1; i < levels.size(); ++i) {
    const double v0 = volume_at(levels[i - 1]);
    const double v1 = volume_at(levels[i]);
    if (target <= v1 && v1 > v0) {
      const double draft = levels[i - 1] + (target - v0) / (v1 - v0) * (levels[i] - levels[i - 1]);
      return std::clamp(draft, levels[i - 1], levels[i]);
    }
  }
  throw NumericalError("equilibrium_draft: no segment brackets the displaced volume (unreachable)");
}

Tank Tank::rectangular(std::string name, double liquid_density, double length, double width) {
  check::positive(liquid_density, "liquid_density", "kg/m^3");
  check::positive(length, "tank length", "m");
  check::positive(width, "tank width", "m");
  return {std::move(name), liquid_density, length * width * width * width / 12.0,
          width * length * length * length / 12.0};
}

Tank Tank::circular(std::string name, double liquid_density, double diameter) {
  check::positive(liquid_density, "liquid_density", "kg/m^3");
  check::positive(diameter, "tank diameter", "m");
  const double i = pi * std::pow(diameter, 4) / 64.0;
  return {std::move(name), liquid_density, i, i};
}

Stability stability(const Hydrostatics& h, std::span<const WeightGroup> weights, std::span<const Tank> tanks,
                    const Environment& environment) {
  environment.validate();
  check::positive(h.volume, "hydrostatics.volume", "m^3");
  check::not_empty(weights.size(), "weights");
  Stability s;
  double moment_x = 0.0, moment_y = 0.0, moment_z = 0.0;
  bool all_kx = true, all_ky = true;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const WeightGroup& w = weights[i];
    const std::string label = label_of("weight", i, w.name);
    check::positive(w.mass, label + ".mass", "kg");
    check::finite(w.kg, label + ".kg", "m");
    check::finite(w.x, label + ".x", "m");
    check::finite(w.y, label + ".y", "m");
    if (w.radius_of_gyration_x) check::non_negative(*w.radius_of_gyration_x, label + ".radius_of_gyration_x", "m");
    if (w.radius_of_gyration_y) check::non_negative(*w.radius_of_gyration_y, label + ".radius_of_gyration_y", "m");
    all_kx = all_kx && w.radius_of_gyration_x.has_value();
    all_ky = all_ky && w.radius_of_gyration_y.has_value();
    s.mass += w.mass;
    moment_x += w.mass * w.x;
    moment_y += w.mass * w.y;
    moment_z += w.mass * w.kg;
  }
  s.xg = moment_x / s.mass;
  s.yg = moment_y / s.mass;
  s.kg = moment_z / s.mass;
  // Mass moments of inertia about the centre of gravity (parallel-axis theorem per group).
  if (all_kx || all_ky) {
    double ixx = 0.0, iyy = 0.0;
    for (const WeightGroup& w : weights) {
      const double dz2 = (w.kg - s.kg) * (w.kg - s.kg);
      if (all_kx) ixx += w.mass * (*w.radius_of_gyration_x * *w.radius_of_gyration_x + (w.y - s.yg) * (w.y - s.yg) + dz2);
      if (all_ky) iyy += w.mass * (*w.radius_of_gyration_y * *w.radius_of_gyration_y + (w.x - s.xg) * (w.x - s.xg) + dz2);
    }
    if (all_kx) s.inertia_roll = ixx;
    if (all_ky) s.inertia_pitch = iyy;
  }
  const double displacement = environment.rho * h.volume;
  for (std::size_t i = 0; i < tanks.size(); ++i) {
    const Tank& t = tanks[i];
    const std::string label = label_of("tank", i, t.name);
    check::positive(t.liquid_density, label + ".liquid_density", "kg/m^3");
    check::non_negative(t.inertia_transverse, label + ".inertia_transverse", "m^4");
    check::non_negative(t.inertia_longitudinal, label + ".inertia_longitudinal", "m^4");
    // The free surface shifts the liquid's centre of gravity as the body heels: a virtual rise of G by
    // rho_liquid i / (rho V) for each independent tank.
    s.free_surface_transverse += t.liquid_density * t.inertia_transverse / displacement;
    s.free_surface_longitudinal += t.liquid_density * t.inertia_longitudinal / displacement;
  }
  s.gm_transverse_solid = h.kb + h.bm_transverse - s.kg;
  s.gm_longitudinal_solid = h.kb + h.bm_longitudinal - s.kg;
  s.gm_transverse = s.gm_transverse_solid - s.free_surface_transverse;
  s.gm_longitudinal = s.gm_longitudinal_solid - s.free_surface_longitudinal;
  s.mass_imbalance = (s.mass - displacement) / displacement;
  s.roll_stiffness = environment.rho * environment.g * h.volume * s.gm_transverse;
  s.pitch_stiffness = environment.rho * environment.g * h.volume * s.gm_longitudinal;
  return s;
}

NaturalPeriods natural_periods(const Hydrostatics& h, const Stability& s, const AddedMass& added,
                               const Environment& environment, std::optional<double> inertia_roll,
                               std::optional<double> inertia_pitch) {
  environment.validate();
  check::non_negative(added.heave, "added_mass.heave", "kg");
  check::non_negative(added.roll, "added_mass.roll", "kg m^2");
  check::non_negative(added.pitch, "added_mass.pitch", "kg m^2");
  if (inertia_roll) check::positive(*inertia_roll, "inertia_roll", "kg m^2");
  if (inertia_pitch) check::positive(*inertia_pitch, "inertia_pitch", "kg m^2");
  check::positive(s.mass, "stability.mass", "kg");
  check::positive(h.waterplane_area, "hydrostatics.waterplane_area", "m^2");
  NaturalPeriods t;
  const double c33 = environment.rho * environment.g * h.waterplane_area;
  t.heave = two_pi * std::sqrt((s.mass + added.heave) / c33);
  auto rotational = [&](const char* mode, double gm, double stiffness, std::optional<double> inertia,
                        double added_inertia) -> std::optional<double> {
    if (!inertia) {
      t.notes.push_back(std::string(mode) + " period: no moment of inertia (give radii of gyration of every weight "
                                            "group or the " + mode + " inertia)");
      return std::nullopt;
    }
    if (!(gm > 0.0)) {
      t.notes.push_back(std::string(mode) + " period: GM = " + check::format_number(gm) +
                        " m <= 0, statically unstable (no oscillation)");
      return std::nullopt;
    }
    return two_pi * std::sqrt((*inertia + added_inertia) / stiffness);
  };
  t.roll = rotational("roll", s.gm_transverse, s.roll_stiffness, inertia_roll ? inertia_roll : s.inertia_roll,
                      added.roll);
  t.pitch = rotational("pitch", s.gm_longitudinal, s.pitch_stiffness, inertia_pitch ? inertia_pitch : s.inertia_pitch,
                       added.pitch);
  return t;
}

HydrostaticReport hydrostatic_report(const LoadedBody& loaded, const Environment& environment, double weight_tolerance) {
  environment.validate();
  loaded.body.validate();
  check::positive(weight_tolerance, "weight_tolerance", "-");
  check::not_empty(loaded.weights.size(), "weights");
  double mass = 0.0;
  for (std::size_t i = 0; i < loaded.weights.size(); ++i)
    mass += check::positive(loaded.weights[i].mass, label_of("weight", i, loaded.weights[i].name) + ".mass", "kg");
  HydrostaticReport r;
  r.equilibrium_draft = equilibrium_draft(loaded.body, mass, environment);
  r.draft_from_weights = !loaded.draft.has_value();
  r.draft = loaded.draft.value_or(r.equilibrium_draft);
  r.hydrostatics = hydrostatics(loaded.body, r.draft, environment);
  r.stability = stability(r.hydrostatics, loaded.weights, loaded.tanks, environment);
  if (!(std::abs(r.stability.mass_imbalance) <= weight_tolerance))
    check::fail("draft", "m",
                "a draft where the weights (" + check::format_number(mass) + " kg) and the displacement (" +
                    check::format_number(r.hydrostatics.displacement) + " kg) agree within " +
                    check::format_number(100 * weight_tolerance) + " %; they differ by " +
                    check::format_number(100 * r.stability.mass_imbalance) + " %, the equilibrium draft is " +
                    check::format_number(r.equilibrium_draft) + " m",
                r.draft);
  r.periods = natural_periods(r.hydrostatics, r.stability, loaded.added_mass, environment, loaded.inertia_roll,
                              loaded.inertia_pitch);
  r.notes = r.periods.notes;
  if (loaded.added_mass.heave == 0.0 && loaded.added_mass.roll == 0.0 && loaded.added_mass.pitch == 0.0)
    r.notes.push_back("natural periods without added mass (none given): lower bounds of the periods in water");
  if (r.hydrostatics.inertia_product != 0.0 &&
      std::abs(r.hydrostatics.inertia_product) > 1e-9 * std::max(r.hydrostatics.inertia_transverse,
                                                                  r.hydrostatics.inertia_longitudinal))
    r.notes.push_back("the waterplane's axes of inertia are not the body axes (product of inertia " +
                      check::format_number(r.hydrostatics.inertia_product) + " m^4)");
  const double dx = r.stability.xg - r.hydrostatics.xb, dy = r.stability.yg - r.hydrostatics.yb;
  if (std::hypot(dx, dy) > 1e-6 * std::max(1.0, loaded.body.projected_width(0.0)))
    r.notes.push_back("the centre of gravity is not above the centre of buoyancy (" + check::format_number(dx) +
                      " m along x, " + check::format_number(dy) + " m along y): the body would trim or heel");
  return r;
}

double added_mass_from_period(double period, double inertia, double stiffness) {
  check::positive(period, "period", "s");
  check::positive(inertia, "inertia", "kg or kg m^2");
  check::positive(stiffness, "stiffness", "N/m or N m/rad");
  const double dry = two_pi * std::sqrt(inertia / stiffness);
  if (!(period >= dry))
    check::fail("period", "s", ">= " + check::format_number(dry) + " s, the period without added mass", period);
  const double w = period / two_pi;
  return stiffness * w * w - inertia;
}

}  // namespace nami::hydro
