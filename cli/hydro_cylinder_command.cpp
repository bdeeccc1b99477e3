// nami hydro cylinder: a floating truncated vertical circular cylinder in finite depth by eigenfunction
// matching (Yeung 1981 radiation, Garrett 1971 diffraction; docs/theory/truncated_cylinder.md). Added mass,
// radiation damping and exciting forces in Surge, Heave, Pitch on a frequency grid, in capytaine's names and
// dimensions (text, JSON as xarray's to_dict, CSV, NetCDF).
#include <fmt/format.h>

#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>

#include "command.hpp"
#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/error.hpp"
#include "nami/core/grid.hpp"
#include "nami/hydro/truncated_cylinder.hpp"
#include "nami/io/netcdf.hpp"
#include "dataset_output.hpp"
#include "output.hpp"

namespace nami::cli {
namespace hydro_cylinder_command {

struct CylinderOptions {
  std::optional<double> radius, draft, depth;
  std::string omega_grid, freq_grid;
  double g = standard_gravity, rho = sea_water_density, reference_z = 0.0;
  int modes = 40, edge_functions = 8;
  std::string matching = "galerkin";
  std::string format = "text", output;
};

struct Variable {
  std::string name, units, description;
  std::vector<std::string> dims;
  std::vector<double> values;
};

const std::vector<std::string> dofs = {"Surge", "Heave", "Pitch"};

std::vector<Variable> variables(const std::vector<hydro::CylinderResult>& results) {
  Variable A{"added_mass", "kg, kg m, kg m^2", "A[omega, radiating_dof, influenced_dof]", {"omega", "radiating_dof", "influenced_dof"}, {}};
  Variable B{"radiation_damping", "kg/s, kg m/s, kg m^2/s", "B[omega, radiating_dof, influenced_dof]", A.dims, {}};
  const std::vector<std::string> exc = {"omega", "wave_direction", "influenced_dof", "complex"};
  Variable X{"excitation_force", "N/m, N m/m", "per unit wave amplitude, pressure integration", exc, {}};
  Variable FK{"Froude_Krylov_force", "N/m, N m/m", "incident-wave pressure only", exc, {}};
  Variable D{"diffraction_force", "N/m, N m/m", "excitation_force - Froude_Krylov_force", exc, {}};
  Variable k{"wavenumber", "rad/m", "propagating root k0", {"omega"}, {}};
  for (const auto& r : results) {
    k.values.push_back(r.wavenumber);
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        A.values.push_back(r.added_mass[i][j]);
        B.values.push_back(r.radiation_damping[i][j]);
      }
    for (int i = 0; i < 3; ++i) {
      for (auto [v, z] : {std::pair{&X, r.excitation[i]}, std::pair{&FK, r.froude_krylov[i]}, std::pair{&D, r.diffraction[i]}}) {
        v->values.push_back(z.real());
        v->values.push_back(z.imag());
      }
    }
  }
  return {A, B, X, FK, D, k};
}

std::map<std::string, std::string> attributes(const hydro::TruncatedCylinderSolver& s) {
  return {{"title", "nami hydro cylinder: truncated vertical cylinder by eigenfunction matching (Yeung 1981, Garrett 1971)"},
          {"time_convention", "Re{X exp(-i omega t)} (capytaine)"},
          {"radius_m", check::format_number(s.body().radius)},
          {"draft_m", check::format_number(s.body().draft)},
          {"depth_m", check::format_number(s.environment().depth)},
          {"g_m_s2", check::format_number(s.environment().g)},
          {"rho_kg_m3", check::format_number(s.environment().rho)},
          {"rotation_center_m", "0, 0, " + check::format_number(s.body().reference_z)},
          {"modes", std::to_string(s.options().modes)},
          {"matching", hydro::to_string(s.options().method)},
          {"edge_functions", s.options().method == hydro::CylinderMatching::galerkin ? std::to_string(s.options().edge_functions) : "none"}};
}

std::string to_json(const hydro::TruncatedCylinderSolver& s, const std::vector<double>& omega, const std::vector<hydro::CylinderResult>& results) {
  const std::map<std::string, std::size_t> sizes = {{"omega", omega.size()}, {"radiating_dof", 3}, {"influenced_dof", 3},
                                                    {"wave_direction", 1}, {"complex", 2}};
  nlohmann::json coords = {
      {"omega", {{"dims", {"omega"}}, {"data", omega}, {"attrs", {{"units", "rad/s"}}}}},
      {"radiating_dof", {{"dims", {"radiating_dof"}}, {"data", dofs}}},
      {"influenced_dof", {{"dims", {"influenced_dof"}}, {"data", dofs}}},
      {"wave_direction", {{"dims", {"wave_direction"}}, {"data", {0.0}}, {"attrs", {{"units", "rad"}}}}},
      {"complex", {{"dims", {"complex"}}, {"data", {"re", "im"}}}},
  };
  nlohmann::json vars = nlohmann::json::object();
  for (const auto& v : variables(results)) {
    std::vector<std::size_t> shape;
    for (const auto& d : v.dims) shape.push_back(sizes.at(d));
    std::size_t offset = 0;
    vars[v.name] = {{"dims", v.dims}, {"data", nested(v.values, shape, offset, 0)}, {"attrs", {{"units", v.units}, {"description", v.description}}}};
  }
  return nlohmann::json{{"coords", coords}, {"data_vars", vars}, {"attrs", attributes(s)}}.dump(1) + "\n";
}

void write_netcdf(const hydro::TruncatedCylinderSolver& s, const std::vector<double>& omega, const std::vector<hydro::CylinderResult>& results,
                  const std::string& path) {
  if (path.empty() || path == "-") throw InvalidArgument("--format netcdf needs -o FILE [-]");
  io::NetcdfDataset nc;
  nc.add_dimension("omega", omega.size());
  nc.add_dimension("radiating_dof", 3);
  nc.add_dimension("influenced_dof", 3);
  nc.add_dimension("wave_direction", 1);
  nc.add_dimension("complex", 2);
  nc.add_variable("omega", {"omega"}, omega, {{"units", "rad/s"}});
  nc.add_variable("wave_direction", {"wave_direction"}, std::vector<double>{0.0}, {{"units", "rad"}});
  nc.add_string_variable("radiating_dof", "radiating_dof", dofs);
  nc.add_string_variable("influenced_dof", "influenced_dof", dofs);
  nc.add_string_variable("complex", "complex", {"re", "im"});
  for (const auto& v : variables(results)) nc.add_variable(v.name, v.dims, v.values, {{"units", v.units}, {"description", v.description}});
  for (const auto& [k, value] : attributes(s)) nc.set_attribute(k, value);
  io::write_netcdf(nc, path);
}

int run_cylinder(const CylinderOptions& o) {
  if (!o.omega_grid.empty() && !o.freq_grid.empty()) throw InvalidArgument("give either --omega [rad/s] or --freq-hz [Hz], not both");
  if (o.omega_grid.empty() && o.freq_grid.empty()) throw InvalidArgument("--omega [rad/s] (or --freq-hz [Hz]) is required");
  std::vector<double> omega = o.omega_grid.empty() ? parse_grid(o.freq_grid, "--freq-hz", "Hz") : parse_grid(o.omega_grid, "--omega", "rad/s");
  if (!o.freq_grid.empty())
    for (double& f : omega) f *= two_pi;
  if (o.format != "text" && o.format != "json" && o.format != "csv" && o.format != "netcdf")
    throw InvalidArgument("--format must be text, json, csv or netcdf, got '" + o.format + "'");
  hydro::CylinderSolverOptions options;
  options.modes = o.modes;
  options.method = hydro::cylinder_matching_from_string(o.matching);
  options.edge_functions = o.edge_functions;
  const hydro::TruncatedCylinderSolver solver(hydro::TruncatedCylinder{*o.radius, *o.draft, o.reference_z},
                                              Environment{o.g, o.rho, *o.depth}, options);
  const auto results = solver.solve(omega);
  if (o.format == "netcdf") {
    write_netcdf(solver, omega, results, o.output);
    return 0;
  }
  if (o.format == "json") {
    emit(to_json(solver, omega, results), o.output);
    return 0;
  }
  const bool csv = o.format == "csv";
  std::string text = fmt::format("# nami hydro cylinder: radius {} m, draft {} m, depth {} m, rotation centre z = {} m, {} gap modes, {} matching; "
                                 "units kg, kg m, kg m^2 (A), kg/s ... (B), N/m, N m/m per m of wave amplitude (X, wave direction 0)\n",
                                 solver.body().radius, solver.body().draft, solver.environment().depth, o.reference_z, o.modes,
                                 o.matching == "galerkin" ? fmt::format("galerkin ({} edge functions)", o.edge_functions) : o.matching);
  text += csv ? "omega_rad_s,k0_rad_m,A11,A33,A55,A15,A51,B11,B33,B55,B15,B51,X1_abs,X1_phase_deg,X3_abs,X3_phase_deg,X5_abs,X5_phase_deg\n"
              : fmt::format("{:>8} {:>9} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}\n", "omega", "k0", "A11", "A33", "A55",
                            "A15", "B11", "B33", "B55", "|X1|", "|X3|");
  for (const auto& r : results) {
    const auto& A = r.added_mass;
    const auto& B = r.radiation_damping;
    if (csv) {
      text += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}", r.omega, r.wavenumber, A[0][0], A[1][1], A[2][2], A[0][2], A[2][0], B[0][0],
                          B[1][1], B[2][2], B[0][2], B[2][0]);
      for (const auto& x : r.excitation) text += fmt::format(",{},{}", std::abs(x), std::arg(x) * 180.0 / std::numbers::pi);
      text += "\n";
    } else {
      text += fmt::format("{:8.4f} {:9.5f} {:12.5g} {:12.5g} {:12.5g} {:12.5g} {:12.5g} {:12.5g} {:12.5g} {:12.5g} {:12.5g}\n", r.omega, r.wavenumber,
                          A[0][0], A[1][1], A[2][2], A[0][2], B[0][0], B[1][1], B[2][2], std::abs(r.excitation[0]), std::abs(r.excitation[1]));
    }
  }
  emit(text, o.output);
  return 0;
}

}  // namespace hydro_cylinder_command

void add_hydro_cylinder_command(CLI::App& hydro, std::vector<Command>& commands) {
  using namespace hydro_cylinder_command;
  auto o = std::make_shared<CylinderOptions>();
  auto* app = hydro.add_subcommand(
      "cylinder",
      "A floating truncated vertical circular cylinder in finite depth by eigenfunction matching (Yeung 1981, Garrett 1971): "
      "added mass, radiation damping and exciting forces in Surge, Heave, Pitch on a frequency grid. Frame: z up, origin on "
      "the still water line on the axis; waves travel towards +x; complex amplitudes Re{X exp(-i omega t)} (capytaine).");
  app->add_option("--radius", o->radius, "cylinder radius a [m] > 0")->required();
  app->add_option("--draft", o->draft, "draft T [m], 0 < T < depth")->required();
  app->add_option("--depth", o->depth, "water depth h [m], finite")->required();
  app->add_option("--omega", o->omega_grid, "angular frequencies [rad/s]: start:stop:step or a,b,c");
  app->add_option("--freq-hz", o->freq_grid, "frequencies [Hz]: start:stop:step or a,b,c");
  app->add_option("--g", o->g, "gravity [m/s^2]")->capture_default_str();
  app->add_option("--rho", o->rho, "water density [kg/m^3]")->capture_default_str();
  app->add_option("--reference-z", o->reference_z, "z of the rotation centre on the axis [m] (z up, 0 at the still water line)")
      ->capture_default_str();
  app->add_option("--modes", o->modes,
                  "gap modes N under the body [-]: 1..4000 (galerkin), 1..400 (classical); exterior: round(N h/(h - T)) + 1")
      ->capture_default_str();
  app->add_option("--matching", o->matching,
                  "galerkin (edge functions carrying the rho^(-1/3) velocity at the bottom edge; converges fast) | classical "
                  "(Yeung 1981 / Garrett 1971 mode matching; slow, not monotone)")
      ->capture_default_str();
  app->add_option("--edge-functions", o->edge_functions, "edge functions P of the galerkin matching [-], 1..16")->capture_default_str();
  app->add_option("--format", o->format, "text | json (xarray dict) | csv | netcdf (capytaine layout; needs -o)")->capture_default_str();
  app->add_option("-o,--output", o->output, "write to this file (atomically) instead of stdout");
  commands.push_back({app, [o]() { return run_cylinder(*o); }});
}

}  // namespace nami::cli
