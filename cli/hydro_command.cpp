// nami hydro: linear hydrodynamics of a 2-D floating rectangle in finite depth by region matching
// (Nagasaki 1982, section 6; docs/theory/region_matching.md).
//   nami hydro rect ...          one section on a frequency grid: added mass, damping, exciting forces,
//                                R and T, RAOs, drift forces, pressures; text, JSON, CSV or NetCDF
//                                (capytaine's names and dimensions)
//   nami hydro nagasaki1982 ...  the paper's 1:200 model beside its Tables 5-6
//   nami hydro bem ...           3-D panel method (cli/hydro_bem_command.cpp)
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>

#include "command.hpp"
#include "dataset_output.hpp"
#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/grid.hpp"
#include "nami/hydro/drift_force.hpp"
#include "nami/hydro/nagasaki1982.hpp"
#include "nami/hydro/rectangle_dataset.hpp"
#include "nami/hydro/section5_models.hpp"
#include "nami/io/netcdf.hpp"
#include "output.hpp"

namespace nami::cli {

// `nami hydro bem` (cli/hydro_bem_command.cpp), registered under this group.
void add_hydro_bem_command(CLI::App& hydro, std::vector<Command>& commands);
// `nami hydro hemisphere` (cli/hydro_hemisphere_command.cpp): the multipole reference.
void add_hydro_hemisphere_command(CLI::App& hydro, std::vector<Command>& commands);

namespace hydro_command {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double pi = std::numbers::pi;

struct SolverFlags {
  std::string method = "galerkin";
  int modes = 0;
  double tol = 1e-6;
  int max_modes = 0;
  int exterior_terms = 0;
};

void add_solver_flags(CLI::App& app, SolverFlags& f) {
  app.add_option("--method", f.method, "galerkin (edge-behaviour Galerkin matching) | classical (the paper's eigenfunction matching)")
      ->capture_default_str();
  app.add_option("--modes", f.modes,
                 "number of modes [-]: galerkin edge functions, classical gap modes; 0 chooses them to --tol")
      ->capture_default_str();
  app.add_option("--tol", f.tol, "relative tolerance of the automatic choice of modes [-]")->capture_default_str();
  app.add_option("--max-modes", f.max_modes, "upper limit of the automatic choice [-] (0: 64 galerkin, 512 classical)");
  app.add_option("--exterior-terms", f.exterior_terms, "galerkin: exterior eigenmodes in the inner sums [-] (0: automatic)");
}

hydro::SolverOptions solver_options(const SolverFlags& f) {
  hydro::SolverOptions o;
  o.method = hydro::matching_method_from_string(f.method);
  o.modes = f.modes;
  o.tolerance = f.tol;
  o.max_modes = f.max_modes;
  o.exterior_terms = f.exterior_terms;
  return o;
}

struct RectOptions {
  std::optional<double> half_beam, draft, depth;
  std::string omega_grid, freq_grid;
  double g = standard_gravity, rho = sea_water_density;
  double reference_x = 0.0, reference_y = 0.0;
  double mass = nan, kg = nan, gyradius = nan, height = nan, cog_x = 0.0;
  double mooring_surge = 0.0, mooring_heave = 0.0, mooring_pitch = 0.0;
  double damping_surge = 0.0, damping_heave = 0.0, damping_pitch = 0.0;
  SolverFlags solver;
  bool near_field = false;
  std::vector<std::string> points;
  std::string format = "text", output;
};

std::vector<double> frequency_grid(const RectOptions& o) {
  if (!o.omega_grid.empty() && !o.freq_grid.empty())
    throw InvalidArgument("give either --omega [rad/s] or --freq-hz [Hz], not both");
  if (o.omega_grid.empty() && o.freq_grid.empty()) throw InvalidArgument("--omega [rad/s] (or --freq-hz [Hz]) is required");
  std::vector<double> grid = o.omega_grid.empty() ? parse_grid(o.freq_grid, "--freq-hz", "Hz") : parse_grid(o.omega_grid, "--omega", "rad/s");
  if (!o.freq_grid.empty())
    for (double& f : grid) f *= two_pi;
  return grid;
}

std::vector<std::array<double, 2>> parse_points(const std::vector<std::string>& texts) {
  std::vector<std::array<double, 2>> points;
  for (const auto& text : texts) {
    const auto comma = text.find(',');
    if (comma == std::string::npos) check::fail("--point", "m", "x,y", std::string_view(text));
    const auto x = parse_grid(text.substr(0, comma), "--point x", "m");
    const auto y = parse_grid(text.substr(comma + 1), "--point y", "m");
    if (x.size() != 1 || y.size() != 1) check::fail("--point", "m", "one x,y pair", std::string_view(text));
    points.push_back({x[0], y[0]});
  }
  return points;
}

std::vector<Variable> dataset_variables(const hydro::RectangleDataset& ds) {
  const std::vector<std::string> rad = {"omega", "radiating_dof", "influenced_dof"};
  const std::vector<std::string> exc = {"omega", "wave_direction", "influenced_dof", "complex"};
  const std::vector<std::string> wave = {"omega", "wave_direction", "complex"};
  const std::vector<std::string> rao = {"omega", "wave_direction", "radiating_dof", "complex"};
  const std::string force_units = "N/m per m (Surge, Heave); N m/m per m (Pitch)";
  std::vector<Variable> v = {
      {"wavenumber", "rad/m", "propagating wavenumber k0", {"omega"}, ds.wavenumber},
      {"added_mass", "kg/m, kg m/m, kg m^2/m", "A_ij: force on influenced_dof i from acceleration of radiating_dof j", rad, ds.added_mass},
      {"radiation_damping", "kg/s/m, kg m/s/m, kg m^2/s/m", "B_ij", rad, ds.radiation_damping},
      {"excitation_force", force_units, "per unit incident wave amplitude, pressure integration", exc, split_complex(ds.excitation_force)},
      {"Haskind_excitation_force", force_units, "the same from the Haskind relation", exc, split_complex(ds.haskind_excitation_force)},
      {"diffraction_force", force_units, "excitation minus Froude-Krylov", exc, split_complex(ds.diffraction_force)},
      {"Froude_Krylov_force", force_units, "incident-wave pressure only", exc, split_complex(ds.Froude_Krylov_force)},
      {"reflection", "-", "fixed body, reflected amplitude per incident amplitude, referenced to x = 0", wave, split_complex(ds.reflection)},
      {"transmission", "-", "fixed body, transmitted amplitude per incident amplitude", wave, split_complex(ds.transmission)},
      {"raos", "m/m (Surge, Heave), rad/m (Pitch)", "free motions per unit incident wave amplitude", rao, split_complex(ds.raos)},
      {"total_reflection", "-", "floating body: diffraction plus the waves radiated by its motions", wave, split_complex(ds.total_reflection)},
      {"total_transmission", "-", "floating body", wave, split_complex(ds.total_transmission)},
      {"drift_force", "N/m per m^2", "floating body, far field (1/2) rho g n (1 + |R|^2 - |T|^2), along +x", {"omega", "wave_direction"}, ds.drift_force},
      {"drift_force_fixed", "N/m per m^2", "fixed body, far field, along +x", {"omega", "wave_direction"}, ds.drift_force_fixed},
      {"drift_coefficient_CT", "-", "Nagasaki eq. 6.51, cos^2(eps_y - eps_x) of the 1-DOF models, beta = 0", {"omega"}, ds.drift_coefficient_CT},
  };
  if (!ds.drift_force_near_field.empty())
    v.push_back({"drift_force_near_field", "N/m per m^2", "fixed body, mean pressure over the wetted sides, along +x", {"omega", "wave_direction"},
                 ds.drift_force_near_field});
  if (!ds.points.empty()) {
    const std::vector<std::string> at = {"omega", "wave_direction", "point", "complex"};
    v.push_back({"pressure", "Pa per m", "floating body, linear dynamic pressure per unit wave amplitude", at, split_complex(ds.pressure)});
    v.push_back({"pressure_fixed", "Pa per m", "fixed body", at, split_complex(ds.pressure_fixed)});
    v.push_back({"free_surface_elevation", "m/m", "floating body, at points on y = 0 outside the body (NaN elsewhere)", at,
                 split_complex(ds.free_surface_elevation)});
    std::vector<double> px, py;
    for (const auto& p : ds.points) {
      px.push_back(p[0]);
      py.push_back(p[1]);
    }
    v.push_back({"point_x", "m", "x of the points", {"point"}, px});
    v.push_back({"point_y", "m", "y of the points (up, 0 at the still water line)", {"point"}, py});
  }
  std::vector<double> modes, terms, estimate;
  for (const auto& c : ds.convergence) {
    modes.push_back(c.modes);
    terms.push_back(c.exterior_terms);
    estimate.push_back(c.estimate);
  }
  v.push_back({"modes", "-", "edge functions (galerkin) or gap modes (classical) used", {"omega"}, modes});
  v.push_back({"exterior_terms", "-", "exterior eigenmodes in the sums", {"omega"}, terms});
  v.push_back({"convergence_estimate", "-", "relative change between the last two refinements", {"omega"}, estimate});
  return v;
}

DatasetAxes dataset_axes(const hydro::RectangleDataset& ds) { return {ds.omega, ds.dofs, ds.wave_direction, {{"point", ds.points.size()}}}; }

std::map<std::string, std::string> dataset_attributes(const hydro::RectangleDataset& ds) {
  return {{"title", "nami hydro rect: 2-D floating rectangle by region matching (Nagasaki 1982, section 6)"},
          {"convention", "complex amplitudes X of x(t) = Re{X exp(-i omega t)} (capytaine); complex dimension = (re, im)"},
          {"frame", "x along the waves, y up, origin on the still water line at the centre of the section; per unit length"},
          {"half_beam_m", check::format_number(ds.body.half_beam)},
          {"draft_m", check::format_number(ds.body.draft)},
          {"depth_m", check::format_number(ds.environment.depth)},
          {"g_m_s2", check::format_number(ds.environment.g)},
          {"rho_kg_m3", check::format_number(ds.environment.rho)},
          {"rotation_center_m", check::format_number(ds.body.reference_x) + ", " + check::format_number(ds.body.reference_y)},
          {"mass_kg_m", check::format_number(ds.mass_properties.mass)},
          {"center_of_mass_m", check::format_number(ds.mass_properties.cog_x) + ", " + check::format_number(ds.mass_properties.cog_y)},
          {"inertia_kg_m2_m", check::format_number(ds.mass_properties.inertia)},
          {"method", std::string(hydro::to_string(ds.options.method))},
          {"tolerance", check::format_number(ds.options.tolerance)}};
}

std::string to_json(const hydro::RectangleDataset& ds) { return dataset_json(dataset_axes(ds), dataset_variables(ds), dataset_attributes(ds)); }

void write_netcdf(const hydro::RectangleDataset& ds, const std::string& path) {
  write_dataset_netcdf(dataset_axes(ds), dataset_variables(ds), dataset_attributes(ds), path);
}

double magnitude(hydro::Complex z) { return std::abs(z); }
double phase_deg(hydro::Complex z) { return std::arg(z) * 180.0 / pi; }

std::string to_csv(const hydro::RectangleDataset& ds) {
  std::string header = "omega_rad_s,k0_rad_m";
  for (const char* ij : {"11", "22", "33", "13", "12", "23"}) header += fmt::format(",A{}", ij);
  for (const char* ij : {"11", "22", "33", "13", "12", "23"}) header += fmt::format(",B{}", ij);
  const char* dof[] = {"surge", "heave", "pitch"};
  for (int dir = 0; dir < 2; ++dir) {
    const char* beta = dir == 0 ? "beta0" : "beta180";
    for (const char* d : dof) header += fmt::format(",F_{0}_{1}_abs,F_{0}_{1}_phase_deg", d, beta);
    header += fmt::format(",R_{0}_abs,T_{0}_abs", beta);
    for (const char* d : dof) header += fmt::format(",rao_{0}_{1}_abs,rao_{0}_{1}_phase_deg", d, beta);
    header += fmt::format(",R_total_{0}_abs,T_total_{0}_abs,drift_{0},drift_fixed_{0}", beta);
    if (!ds.drift_force_near_field.empty()) header += fmt::format(",drift_fixed_near_field_{0}", beta);
  }
  header += ",C_T,modes,exterior_terms,convergence_estimate\n";
  std::string text = "# nami hydro rect: 2-D rectangle, half beam " + check::format_number(ds.body.half_beam) + " m, draft " +
                     check::format_number(ds.body.draft) + " m, depth " + check::format_number(ds.environment.depth) +
                     " m; per unit length. Units: A [kg/m, kg m/m, kg m^2/m], B [kg/s/m ...], F [N/m or N m/m per m of wave],\n"
                     "# rao [m/m, rad/m], drift [N/m per m^2] along +x; phases in capytaine's Re{X exp(-i omega t)} [deg].\n";
  text += header;
  const int idx[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 2}, {0, 1}, {1, 2}};
  for (std::size_t k = 0; k < ds.omega.size(); ++k) {
    text += fmt::format("{},{}", ds.omega[k], ds.wavenumber[k]);
    for (const auto& ij : idx) text += fmt::format(",{}", ds.added_mass[9 * k + 3 * ij[1] + ij[0]]);
    for (const auto& ij : idx) text += fmt::format(",{}", ds.radiation_damping[9 * k + 3 * ij[1] + ij[0]]);
    for (int dir = 0; dir < 2; ++dir) {
      for (int i = 0; i < 3; ++i) {
        const auto F = ds.excitation_force[6 * k + 3 * static_cast<std::size_t>(dir) + static_cast<std::size_t>(i)];
        text += fmt::format(",{},{}", magnitude(F), phase_deg(F));
      }
      text += fmt::format(",{},{}", magnitude(ds.reflection[2 * k + static_cast<std::size_t>(dir)]),
                          magnitude(ds.transmission[2 * k + static_cast<std::size_t>(dir)]));
      for (int i = 0; i < 3; ++i) {
        const auto x = ds.raos[6 * k + 3 * static_cast<std::size_t>(dir) + static_cast<std::size_t>(i)];
        text += fmt::format(",{},{}", magnitude(x), phase_deg(x));
      }
      const auto w = 2 * k + static_cast<std::size_t>(dir);
      text += fmt::format(",{},{},{},{}", magnitude(ds.total_reflection[w]), magnitude(ds.total_transmission[w]), ds.drift_force[w],
                          ds.drift_force_fixed[w]);
      if (!ds.drift_force_near_field.empty()) text += fmt::format(",{}", ds.drift_force_near_field[w]);
    }
    const auto& c = ds.convergence[k];
    text += fmt::format(",{},{},{},{}\n", ds.drift_coefficient_CT[k], c.modes, c.exterior_terms, c.estimate);
  }
  return text;
}

std::string to_text(const hydro::RectangleDataset& ds) {
  std::string text = fmt::format(
      "2-D rectangle by region matching ({}): half beam b = {} m, draft d = {} m, depth h = {} m, g = {} m/s^2, rho = {} kg/m^3\n"
      "per unit length; rotation centre ({}, {}) m; mass {:.6g} kg/m, centre of gravity ({:.4g}, {:.4g}) m, inertia {:.6g} kg m^2/m\n"
      "complex amplitudes Re{{X exp(-i omega t)}}; wave beta = 0 travels to +x\n\n",
      hydro::to_string(ds.options.method), ds.body.half_beam, ds.body.draft, ds.environment.depth, ds.environment.g, ds.environment.rho,
      ds.body.reference_x, ds.body.reference_y, ds.mass_properties.mass, ds.mass_properties.cog_x, ds.mass_properties.cog_y,
      ds.mass_properties.inertia);
  text += fmt::format("{:>8} {:>7} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>7} {:>7} {:>8} {:>8} {:>9} {:>11} {:>7} {:>4} {:>8}\n",
                      "omega", "k0h", "A11", "A22", "A33", "B11", "B22", "B33", "|R|", "|T|", "|xi1|", "|xi2|", "|xi3|",
                      "drift", "C_T", "P", "estimate");
  text += fmt::format("{:>8} {:>7} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>7} {:>7} {:>8} {:>8} {:>9} {:>11} {:>7} {:>4} {:>8}\n",
                      "rad/s", "-", "kg/m", "kg/m", "kg m^2/m", "kg/s/m", "kg/s/m", "kg m^2/s/m", "fixed", "fixed", "m/m", "m/m",
                      "rad/m", "N/m/m^2", "-", "-", "-");
  for (std::size_t k = 0; k < ds.omega.size(); ++k) {
    text += fmt::format("{:8.4f} {:7.3f} {:11.5g} {:11.5g} {:11.5g} {:11.5g} {:11.5g} {:11.5g} {:7.4f} {:7.4f} {:8.4f} {:8.4f} {:9.5f} {:11.5g} {:7.4f} {:4d} {:8.1e}\n",
                        ds.omega[k], ds.wavenumber[k] * ds.environment.depth, ds.added_mass[9 * k], ds.added_mass[9 * k + 4],
                        ds.added_mass[9 * k + 8], ds.radiation_damping[9 * k], ds.radiation_damping[9 * k + 4], ds.radiation_damping[9 * k + 8],
                        magnitude(ds.reflection[2 * k]), magnitude(ds.transmission[2 * k]), magnitude(ds.raos[6 * k]),
                        magnitude(ds.raos[6 * k + 1]), magnitude(ds.raos[6 * k + 2]), ds.drift_force[2 * k], ds.drift_coefficient_CT[k],
                        ds.convergence[k].modes, ds.convergence[k].estimate);
  }
  if (!ds.drift_force_near_field.empty()) {
    text += "\nfixed-body drift force [N/m per m^2], beta = 0: far field (momentum flux) vs near field (mean pressure on the sides)\n";
    for (std::size_t k = 0; k < ds.omega.size(); ++k)
      text += fmt::format("  omega {:8.4f}  far {:12.6g}  near {:12.6g}  relative difference {:9.2e}\n", ds.omega[k], ds.drift_force_fixed[2 * k],
                          ds.drift_force_near_field[2 * k], ds.drift_force_near_field[2 * k] / ds.drift_force_fixed[2 * k] - 1.0);
  }
  if (!ds.points.empty()) {
    text += "\npressure per unit wave amplitude [Pa/m], beta = 0: floating body (fixed body)\n";
    for (std::size_t k = 0; k < ds.omega.size(); ++k)
      for (std::size_t p = 0; p < ds.points.size(); ++p) {
        const auto i = (2 * k) * ds.points.size() + p;
        text += fmt::format("  omega {:8.4f}  (x, y) = ({:g}, {:g}) m: |p| = {:.6g} ({:.6g}), phase {:.2f} ({:.2f}) deg\n", ds.omega[k],
                            ds.points[p][0], ds.points[p][1], magnitude(ds.pressure[i]), magnitude(ds.pressure_fixed[i]),
                            phase_deg(ds.pressure[i]), phase_deg(ds.pressure_fixed[i]));
      }
  }
  return text;
}

int run_rect(const RectOptions& o) {
  if (!o.half_beam) throw InvalidArgument("--half-beam [m] is required");
  if (!o.draft) throw InvalidArgument("--draft [m] is required");
  if (!o.depth) throw InvalidArgument("--depth [m] is required");
  if (o.format != "text" && o.format != "json" && o.format != "csv" && o.format != "netcdf")
    check::fail("--format", "-", "text, json, csv or netcdf", o.format);
  const auto grid = frequency_grid(o);
  for (double w : grid) check::positive(w, "--omega", "rad/s");
  const Environment env{o.g, o.rho, *o.depth};
  const hydro::Rectangle body{*o.half_beam, *o.draft, o.reference_x, o.reference_y};
  const hydro::RectangleSolver solver(body, env, solver_options(o.solver));
  hydro::BodyProperties props;
  props.mass = o.mass;
  props.kg = o.kg;
  props.gyradius = o.gyradius;
  props.height = o.height;
  props.cog_x = o.cog_x;
  props.mooring[0][0] = o.mooring_surge;
  props.mooring[1][1] = o.mooring_heave;
  props.mooring[2][2] = o.mooring_pitch;
  props.external_damping[0][0] = o.damping_surge;
  props.external_damping[1][1] = o.damping_heave;
  props.external_damping[2][2] = o.damping_pitch;
  const auto points = parse_points(o.points);
  const auto ds = hydro::solve_dataset(solver, grid, props, o.near_field, points);
  if (o.format == "netcdf") {
    write_netcdf(ds, o.output);
    return 0;
  }
  emit(o.format == "json" ? to_json(ds) : o.format == "csv" ? to_csv(ds) : to_text(ds), o.output);
  return 0;
}

// --- the paper's case -------------------------------------------------------------------------------

struct PaperOptions {
  std::string table = "both";
  std::string relations = "solver";
  SolverFlags solver;
  std::string format = "text", output;
};

struct PaperComparison {
  hydro::nagasaki1982::Case paper_case;
  std::vector<hydro::nagasaki1982::PrintedRow> printed;
  std::vector<hydro::section5::PaperRow> nami;
};

PaperComparison compare_case(const hydro::nagasaki1982::Case& c, const PaperOptions& o) {
  PaperComparison out{c, {}, {}};
  const auto printed = hydro::nagasaki1982::printed_table(c.table);
  out.printed.assign(printed.begin(), printed.end());
  const Environment env{c.g, c.rho, c.depth};
  const hydro::Rectangle body{c.half_beam, c.draft};
  const hydro::RectangleSolver solver(body, env, solver_options(o.solver));
  const auto relations = o.relations == "paper" ? hydro::section5::Relations::paper_deep_water : hydro::section5::Relations::solver;
  for (double kappa : hydro::nagasaki1982::kappa_grid()) {
    const double w = std::sqrt(2.0 * c.g * kappa / (2.0 * c.half_beam));
    out.nami.push_back(hydro::section5::paper_row(solver.solve(w), body, env, {}, relations));
  }
  return out;
}

const char* paper_notes =
    "Where the columns differ, and why:\n"
    "  * T and omega follow from kappa_A = omega^2 B/(2g) with g = 9.8 (both columns agree; the paper's T is 2 pi over\n"
    "    its rounded omega, hence 3.619 and 2.558 for 3.6183 and 2.5585).\n"
    "  * m_H, m_S, N_H, N_S: nami divides by the displaced mass rho 2bd (and omega for N), eqs. 5.1, 6.48-6.49. The\n"
    "    paper's 2-D model (Fig. 12) is lost and its columns cannot be reproduced by any single scaling of these (the\n"
    "    head-sea m_H is ~1.9 times nami's, N_H ~5.7 times, the beam-sea ratios differ again): not a reliable target.\n"
    "  * eps_H, eps_S: nami's are the phases of the exciting force in the paper's convention (F = i|F|e^{i eps},\n"
    "    e^{+i omega t}, crest at x = 0). The printed eps_H ~ -kappa_A follows eq. 6.47 (-k b + atan(...)) evaluated in\n"
    "    the e^{-i omega t} convention of section 6 and used in section 5's e^{+i omega t}: the paper mixes conventions.\n"
    "  * eps_y, eps_x and C_T: from the 1-DOF models 5.1-5.17 with nami's coefficients. C_T depends only on the\n"
    "    difference of the phases (the same in either convention); it differs where the coefficients do. The paper's\n"
    "    own C_T does follow from its eps_y and eps_x (tests/cpp/hydro, 40 rows to the printed digit). C_T(3-DOF) uses\n"
    "    the coupled RAOs of a uniform freely floating section.\n";

std::string paper_text(const std::vector<PaperComparison>& cases, const PaperOptions& o) {
  std::string text = "Nagasaki (1982) Tables 5-6, the 1:200 model: paper / nami (" + o.relations + " relations, " + o.solver.method + ")\n";
  for (const auto& c : cases) {
    text += fmt::format("\n{}: B = {} m, draft {} m, depth {} m, g = {}, rho = {}\n", c.paper_case.name, 2 * c.paper_case.half_beam,
                        c.paper_case.draft, c.paper_case.depth, c.paper_case.g, c.paper_case.rho);
    text += fmt::format("{:>5} {:>13} {:>13} {:>15} {:>15} {:>15} {:>15} {:>15} {:>15} {:>17} {:>17} {:>13} {:>7}\n", "kA", "T [s]", "omega",
                        "m_H", "m_S", "N_H", "N_S", "eps_H [rad]", "eps_S [rad]", "eps_y [deg]", "eps_x [deg]", "C_T", "C_T(3)");
    for (std::size_t i = 0; i < c.nami.size(); ++i) {
      const auto& p = c.printed[i];
      const auto& n = c.nami[i];
      text += fmt::format(
          "{:5.2f} {:6.3f}/{:6.3f} {:6.3f}/{:6.3f} {:7.3f}/{:7.3f} {:7.3f}/{:7.3f} {:7.3f}/{:7.3f} {:7.3f}/{:7.3f} {:7.3f}/{:7.3f} "
          "{:7.3f}/{:7.3f} {:8.3f}/{:8.3f} {:8.3f}/{:8.3f} {:6.3f}/{:6.3f} {:7.3f}\n",
          p.kappa_A, p.period, n.period, p.omega, n.omega, p.m_H, n.m_H, p.m_S, n.m_S, p.N_H, n.N_H, p.N_S, n.N_S, p.eps_H, n.eps_H,
          p.eps_S, n.eps_S, p.eps_y_deg, n.eps_y_deg, p.eps_x_deg, n.eps_x_deg, p.C_T, n.C_T, n.C_T_coupled);
    }
  }
  return text + "\n" + paper_notes;
}

int run_paper(const PaperOptions& o) {
  if (o.table != "5" && o.table != "6" && o.table != "both") check::fail("--table", "-", "5, 6 or both", o.table);
  if (o.relations != "solver" && o.relations != "paper") check::fail("--relations", "-", "solver or paper", o.relations);
  if (o.format != "text" && o.format != "json" && o.format != "csv") check::fail("--format", "-", "text, json or csv", o.format);
  std::vector<PaperComparison> cases;
  if (o.table != "6") cases.push_back(compare_case(hydro::nagasaki1982::head_sea(), o));
  if (o.table != "5") cases.push_back(compare_case(hydro::nagasaki1982::beam_sea(), o));
  if (o.format == "text") {
    emit(paper_text(cases, o), o.output);
    return 0;
  }
  const char* names[] = {"kappa_A", "T_s", "omega_rad_s", "m_H", "m_S", "N_H", "N_S", "eps_H", "eps_S", "eps_y_deg", "eps_x_deg", "C_T"};
  if (o.format == "csv") {
    std::string text = "# Nagasaki (1982) Tables 5-6 (paper_*) beside nami (nami_*); definitions in `nami hydro nagasaki1982 --help`.\n";
    text += "table";
    for (const char* n : names) text += fmt::format(",paper_{0},nami_{0}", n);
    text += ",nami_eps_y_coupled_deg,nami_eps_x_coupled_deg,nami_C_T_coupled\n";
    for (const auto& c : cases)
      for (std::size_t i = 0; i < c.nami.size(); ++i) {
        const auto& p = c.printed[i];
        const auto& n = c.nami[i];
        const double pv[] = {p.kappa_A, p.period, p.omega, p.m_H, p.m_S, p.N_H, p.N_S, p.eps_H, p.eps_S, p.eps_y_deg, p.eps_x_deg, p.C_T};
        const double nv[] = {n.kappa_A, n.period, n.omega, n.m_H, n.m_S, n.N_H, n.N_S, n.eps_H, n.eps_S, n.eps_y_deg, n.eps_x_deg, n.C_T};
        text += std::to_string(c.paper_case.table);
        for (int k = 0; k < 12; ++k) text += fmt::format(",{},{}", pv[k], nv[k]);
        text += fmt::format(",{},{},{}\n", n.eps_y_coupled_deg, n.eps_x_coupled_deg, n.C_T_coupled);
      }
    emit(text, o.output);
    return 0;
  }
  nlohmann::json out = {{"relations", o.relations}, {"method", o.solver.method}, {"notes", paper_notes}, {"tables", nlohmann::json::array()}};
  for (const auto& c : cases) {
    nlohmann::json t = {{"table", c.paper_case.table}, {"case", c.paper_case.name}, {"half_beam_m", c.paper_case.half_beam},
                        {"draft_m", c.paper_case.draft}, {"depth_m", c.paper_case.depth}, {"g_m_s2", c.paper_case.g}};
    nlohmann::json paper = nlohmann::json::object(), nami = nlohmann::json::object();
    for (int k = 0; k < 12; ++k) {
      std::vector<double> pv, nv;
      for (std::size_t i = 0; i < c.nami.size(); ++i) {
        const auto& p = c.printed[i];
        const auto& n = c.nami[i];
        const double a[] = {p.kappa_A, p.period, p.omega, p.m_H, p.m_S, p.N_H, p.N_S, p.eps_H, p.eps_S, p.eps_y_deg, p.eps_x_deg, p.C_T};
        const double b[] = {n.kappa_A, n.period, n.omega, n.m_H, n.m_S, n.N_H, n.N_S, n.eps_H, n.eps_S, n.eps_y_deg, n.eps_x_deg, n.C_T};
        pv.push_back(a[k]);
        nv.push_back(b[k]);
      }
      paper[names[k]] = pv;
      nami[names[k]] = nv;
    }
    std::vector<double> ct3;
    for (const auto& n : c.nami) ct3.push_back(n.C_T_coupled);
    nami["C_T_coupled"] = ct3;
    t["paper"] = paper;
    t["nami"] = nami;
    out["tables"].push_back(t);
  }
  emit(out.dump(1) + "\n", o.output);
  return 0;
}

}  // namespace hydro_command

void add_hydro_command(CLI::App& root, std::vector<Command>& commands) {
  using namespace hydro_command;
  auto* hydro = root.add_subcommand("hydro", "Linear hydrodynamics of a 2-D floating rectangle in finite depth by region matching "
                                             "(Nagasaki 1982, section 6), and of 3-D bodies by the panel method (bem).");
  hydro->require_subcommand(1);

  auto rect = std::make_shared<RectOptions>();
  auto* app = hydro->add_subcommand(
      "rect",
      "One rectangular section: added mass, radiation damping, exciting forces (pressure and Haskind), reflection and "
      "transmission, RAOs, drift forces and pressures on a frequency grid. Frame: x along the waves, y up, origin on the "
      "still water line at the centre; per unit length; complex amplitudes Re{X exp(-i omega t)} (capytaine).");
  app->add_option("--half-beam", rect->half_beam, "half beam b [m] > 0")->required();
  app->add_option("--draft", rect->draft, "draft d [m], 0 < d < depth")->required();
  app->add_option("--depth", rect->depth, "water depth h [m], finite")->required();
  app->add_option("--omega", rect->omega_grid, "angular frequencies [rad/s]: start:stop:step or a,b,c");
  app->add_option("--freq-hz", rect->freq_grid, "frequencies [Hz]: start:stop:step or a,b,c");
  app->add_option("--g", rect->g, "gravity [m/s^2]")->capture_default_str();
  app->add_option("--rho", rect->rho, "water density [kg/m^3]")->capture_default_str();
  app->add_option("--reference-x", rect->reference_x, "rotation centre x [m] (Pitch and moments about it)")->capture_default_str();
  app->add_option("--reference-y", rect->reference_y, "rotation centre y [m] (y up, 0 at the still water line)")->capture_default_str();
  app->add_option("--mass", rect->mass, "mass per unit length [kg/m] (default: the displaced mass, freely floating)");
  app->add_option("--kg", rect->kg, "centre of gravity above the keel [m] (default: height/2)");
  app->add_option("--gyradius", rect->gyradius, "radius of gyration about the centre of gravity [m] (default: uniform body)");
  app->add_option("--height", rect->height, "height of the uniform body [m] >= draft (default: the draft)");
  app->add_option("--cog-x", rect->cog_x, "x of the centre of gravity [m]")->capture_default_str();
  app->add_option("--mooring-surge", rect->mooring_surge, "linear mooring stiffness in surge [N/m per m]")->capture_default_str();
  app->add_option("--mooring-heave", rect->mooring_heave, "linear mooring stiffness in heave [N/m per m]")->capture_default_str();
  app->add_option("--mooring-pitch", rect->mooring_pitch, "linear mooring stiffness in pitch [N m/rad per m]")->capture_default_str();
  app->add_option("--damping-surge", rect->damping_surge, "external linear damping in surge [N s/m per m]")->capture_default_str();
  app->add_option("--damping-heave", rect->damping_heave, "external linear damping in heave [N s/m per m]")->capture_default_str();
  app->add_option("--damping-pitch", rect->damping_pitch, "external linear damping in pitch [N m s/rad per m]")->capture_default_str();
  add_solver_flags(*app, rect->solver);
  app->add_flag("--near-field", rect->near_field, "also the fixed body's drift force by integrating the mean pressure over the sides");
  app->add_option("--point", rect->points, "x,y [m]: a point where to give the pressure [Pa/m] (repeatable)");
  app->add_option("--format", rect->format, "text | json (xarray dict) | csv | netcdf (capytaine layout; needs -o)")->capture_default_str();
  app->add_option("-o,--output", rect->output, "write to this file (atomically) instead of stdout");
  commands.push_back({app, [rect]() { return run_rect(*rect); }});

  auto paper = std::make_shared<PaperOptions>();
  auto* example = hydro->add_subcommand(
      "nagasaki1982",
      "The paper's case (built in): the 1:200 model's 2-D section in head seas (B = 1.30 m) and beam seas (B = 0.65 m), "
      "draft 0.2235 m, depth 1.08 m, g = 9.8 m/s^2, on kappa_A = omega^2 B/(2g) = 0.2 .. 4.0, beside the paper's Tables 5-6. "
      "m_H = A22/(rho 2bd), m_S = A11/(rho 2bd), N_H = B22/(rho 2bd omega), N_S = B11/(rho 2bd omega); eps_H, eps_S: force "
      "phases [rad] and eps_y, eps_x: 1-DOF motion phases [deg], all in the paper's e^{+i omega t} convention relative to "
      "the crest at x = 0; C_T = cos^2(eps_y - eps_x) (eq. 6.51).");
  example->add_option("--table", paper->table, "5 (head sea) | 6 (beam sea) | both")->capture_default_str();
  example->add_option("--relations", paper->relations,
                      "solver (the solver's damping and force in the 1-DOF models) | paper (eqs. 5.4 and 5.1, deep water)")
      ->capture_default_str();
  add_solver_flags(*example, paper->solver);
  example->add_option("--format", paper->format, "text | json | csv")->capture_default_str();
  example->add_option("-o,--output", paper->output, "write to this file (atomically) instead of stdout");
  commands.push_back({example, [paper]() { return run_paper(*paper); }});

  add_hydro_bem_command(*hydro, commands);
  add_hydro_cylinder_command(*hydro, commands);
  add_hydro_hemisphere_command(*hydro, commands);
}

}  // namespace nami::cli
