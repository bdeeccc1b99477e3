// The providers of the hydrodynamics stage (include/nami/workflow/hydrodynamics_provider.hpp).
#include "nami/workflow/hydrodynamics_provider.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail/run_stages.hpp"
#include "nami/bem/body_mesh.hpp"
#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/io/bem_results.hpp"
#include "nami/io/wamit.hpp"
#include "nami/workflow/case_file.hpp"

namespace nami::workflow {

namespace hydrodynamics_provider {

constexpr double tiny_angle = 1e-9;

// Lower-case names of the six modes for the tables (the statistics and the unstable-mode flags use them).
const std::vector<std::string> mode_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
const std::vector<std::string> mode_units = {"m/m", "m/m", "m/m", "rad/m", "rad/m", "rad/m"};

// The case's regular-wave periods as increasing frequencies (the strip's default grid when none).
std::vector<double> case_omegas(const Case& c) {
  std::vector<double> periods = c.seas.regular_periods;
  if (periods.empty())
    for (int i = 0; i <= 35; ++i) periods.push_back(6.5 + 0.5 * i);  // the paper's range, as the strip's default
  std::vector<double> omega;
  for (double t : periods) omega.push_back(two_pi / t);
  std::sort(omega.begin(), omega.end());
  omega.erase(std::unique(omega.begin(), omega.end()), omega.end());
  return omega;
}

std::vector<double> case_directions(const Case& c) {
  std::vector<double> d;
  for (double h : c.seas.headings) d.push_back(wave_direction(h));
  return d;
}

// Group velocity over phase velocity, n = (1 + 2 k h / sinh 2 k h) / 2 (1/2 in deep water).
double group_ratio(double k, double depth) {
  if (!std::isfinite(depth)) return 0.5;
  const double kh = k * depth;
  return kh > 350.0 ? 0.5 : 0.5 * (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
}

class StripProvider : public HydrodynamicsProvider {
 public:
  [[nodiscard]] std::string name() const override { return "strip"; }
  [[nodiscard]] std::string skip_reason(const Case& c) const override { return detail::strip_skip_reason(c); }
  void validate(const Case& c) const override { detail::validate_strip(c); }
  [[nodiscard]] HydrodynamicTables tables(const Case& c) const override { return strip_hydrodynamics(c); }
};

class BemProvider : public HydrodynamicsProvider {
 public:
  [[nodiscard]] std::string name() const override { return "bem"; }
  [[nodiscard]] std::string skip_reason(const Case&) const override { return {}; }
  void validate(const Case& c) const override {
    (void)case_mesh(c);
    (void)case_rigid_body(c);
    if (!c.environment.is_deep() && !c.hydrodynamics.deep_water) {
      const auto report = hydro::hydrostatic_report(c.structure, c.environment, c.weight_tolerance);
      if (!(report.draft - c.structure.body.lowest_point() < c.environment.depth))
        throw InvalidArgument("structure: the draft " + check::format_number(report.draft) + " m must be < environment.depth_m = " +
                              check::format_number(c.environment.depth) + " m (the panel solver needs water under the keel)");
    }
  }
  [[nodiscard]] HydrodynamicTables tables(const Case& c) const override {
    const bem::Mesh mesh = case_mesh(c);
    Environment env = c.environment;
    if (c.hydrodynamics.deep_water) env.depth = infinite_depth;
    const bem::SolverOptions options = case_solver_options(c);
    const auto omega = case_omegas(c);
    const auto directions = case_directions(c);
    bem::BemResults results = bem::solve(mesh, omega, directions, env, options);
    const std::string depth = env.is_deep() ? std::string("infinite depth (hydrodynamics.deep_water = true: the case's depth ") +
                                                  check::format_number(c.environment.depth) + " m is not used)"
                                            : "finite depth " + check::format_number(env.depth) + " m";
    // The self term used (auto: flat on hulls with sharp concave edges, flux otherwise; bem::SelfTerm).
    const std::string self_term =
        results.frequencies.empty() ? std::string(bem::to_string(options.self_term)) : std::string(bem::to_string(results.frequencies.front().self_term));
    std::string method = "3-D panel method (nami::bem, constant panels, " + std::to_string(mesh.size()) + " hull panels of about " +
                         check::format_number(c.hydrodynamics.panel_size > 0 ? c.hydrodynamics.panel_size : 0.0) +
                         " m, lid " + std::string(bem::to_string(options.lid)) + ", self term " + self_term + ") in " + depth +
                         "; rotation centre at G; far-field (Kochin) mean drift";
    if (!(c.hydrodynamics.panel_size > 0)) {
      method = "3-D panel method (nami::bem, constant panels, " + std::to_string(mesh.size()) +
               " hull panels, size the largest extent / 20, lid " + std::string(bem::to_string(options.lid)) + ", self term " +
               self_term + ") in " + depth +
               "; rotation centre at G; far-field (Kochin) mean drift";
    }
    return tables_from_coefficients(c, std::move(results), mesh, "bem", method);
  }
};

// The providers whose coefficients come from a file: the same checks and the same 3-D step (the restoring from the
// case's mesh, the motions from its mass properties); they differ in the reader and the method's description.
class CoefficientFileProvider : public HydrodynamicsProvider {
 public:
  [[nodiscard]] std::string skip_reason(const Case&) const override { return {}; }
  void validate(const Case& c) const override {
    (void)read(c);
    (void)case_rigid_body(c);
  }
  [[nodiscard]] HydrodynamicTables tables(const Case& c) const override {
    return tables_from_coefficients(c, read(c), case_mesh(c), name(), method(c));
  }

 private:
  [[nodiscard]] virtual bem::BemResults read(const Case& c) const = 0;
  [[nodiscard]] virtual std::string method(const Case& c) const = 0;
};

class ImportProvider : public CoefficientFileProvider {
 public:
  [[nodiscard]] std::string name() const override { return "import"; }

 private:
  [[nodiscard]] std::string method(const Case& c) const override {
    return "coefficients imported from " + c.hydrodynamics.file.string() +
           " (capytaine layout); restoring from the case's mesh; no mean drift (the file has no Kochin functions)";
  }
  [[nodiscard]] bem::BemResults read(const Case& c) const override {
    bem::BemResults r;
    try {
      r = io::read_bem_netcdf(c.hydrodynamics.file);
    } catch (const Error& e) {
      throw InvalidArgument("hydrodynamics.file: " + std::string(e.what()));
    }
    // The file's environment must be the case's: its coefficients scale with rho and depend on g and the depth.
    const auto differs = [](double a, double b) { return std::isfinite(a) || std::isfinite(b) ? !(std::abs(a - b) <= 1e-9 * std::abs(b)) : false; };
    if (differs(r.environment.rho, c.environment.rho) || differs(r.environment.g, c.environment.g) ||
        differs(r.environment.depth, c.environment.depth))
      throw InvalidArgument("hydrodynamics.file: " + c.hydrodynamics.file.string() + " was computed with rho " +
                            check::format_number(r.environment.rho) + " kg/m^3, g " + check::format_number(r.environment.g) +
                            " m/s^2, depth " + check::format_number(r.environment.depth) + " m; the case has rho " +
                            check::format_number(c.environment.rho) + ", g " + check::format_number(c.environment.g) + ", depth " +
                            check::format_number(c.environment.depth));
    r.environment = c.environment;
    return r;
  }
};

// WAMIT output files (io::read_wamit): PREFIX.1 and .3 (or .2) dimensionalised with ULEN and the case's rho and g,
// about the reference point the case names (WAMIT's files do not record it: nami hydro bem writes them about
// --rotation-centre). The restoring comes from the case's mesh, as for import.
class WamitProvider : public CoefficientFileProvider {
 public:
  [[nodiscard]] std::string name() const override { return "wamit"; }

 private:
  [[nodiscard]] std::string method(const Case& c) const override {
    const auto& p = c.hydrodynamics.reference_point;
    return "coefficients read from the WAMIT files " + c.hydrodynamics.file.string() + ".1/.3 (ULEN " +
           check::format_number(c.hydrodynamics.wamit_ulen) + " m, about (" + check::format_number(p[0]) + ", " +
           check::format_number(p[1]) + ", " + check::format_number(p[2]) +
           ") m); restoring from the case's mesh; no mean drift (the files hold no Kochin functions)";
  }
  [[nodiscard]] bem::BemResults read(const Case& c) const override {
    bem::BemResults r;
    try {
      r = io::read_wamit(c.hydrodynamics.file.string(), c.hydrodynamics.wamit_ulen, c.environment).results;
    } catch (const Error& e) {
      throw InvalidArgument("hydrodynamics.file: " + std::string(e.what()));
    }
    for (auto& f : r.frequencies) {
      if (f.excitation.size() == 0) f.excitation = f.excitation_haskind;  // .2 when there is no .3
      if (f.excitation.size() == 0 && std::isfinite(f.omega) && f.omega > 0.0)
        throw InvalidArgument("hydrodynamics.file: " + c.hydrodynamics.file.string() + " has no exciting forces at omega " +
                              check::format_number(f.omega) + " rad/s (neither a .3 nor a .2 file holds them)");
      // The motions and drift come from the case's own mass properties, not the files' (.4, .8, .9).
      f.raos.resize(0, 0);
      f.drift_force.resize(0, 0);
      f.drift_force_fixed.resize(0, 0);
      f.drift_force_near_field.resize(0, 0);
      f.drift_force_near_field_fixed.resize(0, 0);
    }
    r.environment = c.environment;
    const auto& p = c.hydrodynamics.reference_point;
    r.options.rotation_centre = {p[0], p[1], p[2]};
    return r;
  }
};

// Linear interpolation of y(x) on increasing x, clamped at the ends.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto upper = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double t = (at - x[upper - 1]) / (x[upper] - x[upper - 1]);
  return y[upper - 1] + t * (y[upper] - y[upper - 1]);
}

}  // namespace hydrodynamics_provider

double wave_direction(double relative_heading) { return pi - relative_heading; }

HydrodynamicsProviderPtr strip_provider() { return std::make_unique<hydrodynamics_provider::StripProvider>(); }
HydrodynamicsProviderPtr bem_provider() { return std::make_unique<hydrodynamics_provider::BemProvider>(); }
HydrodynamicsProviderPtr import_provider() { return std::make_unique<hydrodynamics_provider::ImportProvider>(); }
HydrodynamicsProviderPtr wamit_provider() { return std::make_unique<hydrodynamics_provider::WamitProvider>(); }

HydrodynamicsProviderPtr make_hydrodynamics_provider(std::string_view method) {
  if (method == "strip") return strip_provider();
  if (method == "bem") return bem_provider();
  if (method == "import") return import_provider();
  if (method == "wamit") return wamit_provider();
  throw InvalidArgument("hydrodynamics.method [-] must be bem, strip, import or wamit, got " + std::string(method));
}

bem::Mesh case_mesh(const Case& c, double panel_size, std::optional<double> edge_grading) {
  const auto report = hydro::hydrostatic_report(c.structure, c.environment, c.weight_tolerance);
  double extent = 0.0;
  for (const auto& b : c.structure.body.boxes) extent = std::max({extent, b.length, b.width});
  for (const auto& cy : c.structure.body.cylinders) extent = std::max(extent, cy.diameter);
  const double size = panel_size > 0 ? panel_size : c.hydrodynamics.panel_size > 0 ? c.hydrodynamics.panel_size : extent / 20.0;
  bem::MeshOptions options;
  options.panel_size = size;
  options.edge_grading = edge_grading.value_or(c.hydrodynamics.edge_grading);
  bem::Mesh mesh = bem::mesh_body(c.structure.body, report.draft, options);
  mesh.name = c.name;
  return mesh;
}

namespace {
// G in the mesh frame from a hydrostatic report already computed: (xg, yg, KG - draft).
Eigen::Vector3d centre_of_gravity(const hydro::HydrostaticReport& report) {
  return {report.stability.xg, report.stability.yg, report.stability.kg - report.draft};
}
}  // namespace

bem::SolverOptions case_solver_options(const Case& c) {
  bem::SolverOptions options;
  options.lid = bem::lid_mode_from_string(c.hydrodynamics.lid);
  options.lid_depth = c.hydrodynamics.lid_depth;
  options.self_term = bem::self_term_from_string(c.hydrodynamics.self_term);
  options.rotation_centre = case_centre_of_gravity(c);
  return options;
}

Eigen::Vector3d case_centre_of_gravity(const Case& c) {
  return centre_of_gravity(hydro::hydrostatic_report(c.structure, c.environment, c.weight_tolerance));
}

std::optional<bem::RigidBody> case_rigid_body_if_known(const Case& c) {
  const auto report = hydro::hydrostatic_report(c.structure, c.environment, c.weight_tolerance);
  const auto& s = report.stability;
  const auto roll = c.structure.inertia_roll ? c.structure.inertia_roll : s.inertia_roll;
  const auto pitch = c.structure.inertia_pitch ? c.structure.inertia_pitch : s.inertia_pitch;
  if (!roll || !pitch) return std::nullopt;
  bem::RigidBody body;
  body.mass = s.mass;
  body.centre_of_gravity = centre_of_gravity(report);  // the report above, not computed again
  body.inertia.diagonal() << *roll, *pitch, *roll + *pitch;
  if (c.mooring) body.mooring_stiffness(0, 0) = body.mooring_stiffness(1, 1) = c.mooring->stiffness;
  return body;
}

bem::RigidBody case_rigid_body(const Case& c) {
  if (auto body = case_rigid_body_if_known(c)) return *body;
  throw InvalidArgument("structure.weight: the 3-D hydrodynamics need the roll and pitch inertia (radius_of_gyration_x_m and "
                        "radius_of_gyration_y_m of every weight, or the structure's inertia)");
}

HydrodynamicTables tables_from_coefficients(const Case& c, bem::BemResults results, const bem::Mesh& mesh, std::string provider,
                                            std::string method) {
  using namespace hydrodynamics_provider;
  const bem::RigidBody body = case_rigid_body(c);
  const Eigen::Vector3d centre = results.options.rotation_centre;
  bem::add_raos(results, mesh, body);
  HydrodynamicTables t;
  t.provider = std::move(provider);
  t.method = std::move(method);
  t.reference_point = centre;
  t.mass_matrix = bem::rigid_body_mass_matrix(body, centre);
  t.hydrostatic_stiffness = bem::hydrostatic_stiffness(mesh.hydrostatics(), body, centre, results.environment);
  t.omega = results.omega;
  const auto& env = results.environment;
  for (std::size_t i = 0; i < c.seas.headings.size(); ++i) {
    const double heading = c.seas.headings[i];
    const double beta = wave_direction(heading);
    std::size_t column = results.wave_directions.size();
    for (std::size_t d = 0; d < results.wave_directions.size(); ++d)
      if (std::abs(std::remainder(results.wave_directions[d] - beta, two_pi)) < tiny_angle) column = d;
    if (column == results.wave_directions.size())
      throw InvalidArgument("seas.headings_deg: the hydrodynamic coefficients have no wave direction for the heading " +
                            check::format_number(heading * rad_to_deg) + " deg (wave_direction " +
                            check::format_number(beta) + " rad, going-to from +x)");
    const auto row = static_cast<Eigen::Index>(column);
    HydrodynamicHeading h;
    h.heading = heading;
    h.dofs = mode_names;
    h.units = mode_units;
    h.rao.assign(6, {});
    const double width = i < c.seas.loaded_widths.size() ? c.seas.loaded_widths[i] : 0.0;
    for (const auto& f : results.frequencies) {
      for (int j = 0; j < 6; ++j) h.rao[static_cast<std::size_t>(j)].push_back(f.raos(row, j));
      h.added_mass.push_back(f.added_mass);
      h.radiation_damping.push_back(f.radiation_damping);
      h.excitation.push_back(f.excitation.row(row).transpose());
      const double along_x = std::cos(beta), along_y = std::sin(beta);
      if (f.drift_force.rows() > row) {
        const Eigen::Vector3d floating = f.drift_force.row(row).transpose(), fixed = f.drift_force_fixed.row(row).transpose();
        h.drift_body.push_back(floating);
        h.drift_force.push_back(floating(0) * along_x + floating(1) * along_y);
        h.drift_force_fixed.push_back(fixed(0) * along_x + fixed(1) * along_y);
      } else {
        h.drift_force.push_back(0.0);
        h.drift_force_fixed.push_back(0.0);
      }
      // C = D / (n rho g l) with l the body's width across the waves, comparable with the strip's (Nagasaki eq. 3.5).
      const double k = f.wavenumber > 0 ? f.wavenumber : f.omega * f.omega / env.g;
      h.drift_coefficient.push_back(width > 0 ? h.drift_force.back() / (group_ratio(k, env.depth) * env.rho * env.g * width)
                                              : std::numeric_limits<double>::quiet_NaN());
    }
    t.headings.push_back(std::move(h));
  }
  return t;
}

std::vector<NaturalPeriod> natural_periods(const HydrodynamicTables& t) {
  using namespace hydrodynamics_provider;
  std::vector<NaturalPeriod> out;
  if (t.headings.empty() || t.headings.front().added_mass.size() != t.omega.size()) return out;
  const auto& first = t.headings.front();
  for (const auto& [mode, j] : std::vector<std::pair<std::string, int>>{{"heave", 2}, {"roll", 3}, {"pitch", 4}}) {
    NaturalPeriod p;
    p.mode = mode;
    p.mass = t.mass_matrix(j, j);
    p.stiffness = t.hydrostatic_stiffness(j, j);
    std::vector<double> a;
    for (const auto& m : first.added_mass) a.push_back(m(j, j));
    if (!(p.stiffness > 0)) {
      p.period = std::numeric_limits<double>::quiet_NaN();
      p.added_mass = interpolate(t.omega, a, t.omega.front());
      out.push_back(p);
      continue;
    }
    // omega_n = sqrt(C / (M + A(omega_n))): a contraction for the slowly varying A of these bodies.
    double w = std::sqrt(p.stiffness / (p.mass + a.front()));
    for (int iteration = 0; iteration < 200; ++iteration) {
      const double next = std::sqrt(p.stiffness / (p.mass + interpolate(t.omega, a, w)));
      const bool done = std::abs(next - w) <= 1e-12 * w;
      w = next;
      if (done) break;
    }
    p.added_mass = interpolate(t.omega, a, w);
    p.period = two_pi / w;
    p.within_grid = w >= t.omega.front() && w <= t.omega.back();
    out.push_back(p);
  }
  return out;
}

}  // namespace nami::workflow
