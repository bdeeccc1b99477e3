// nami hydro bem: 3-D radiation and diffraction by the constant-panel method (include/nami/bem/solver.hpp,
// docs/theory/panel_method.md) for a mesh file (.gdf, Nemoh .dat), a case file's body at its draft, or a
// verification shape; added mass, damping, exciting forces (pressure and Haskind) and, with mass
// properties, RAOs; text, JSON (xarray dict), CSV or NetCDF (capytaine's layout).
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#include "command.hpp"
#include "nami/bem/body_mesh.hpp"
#include "nami/bem/mesh_io.hpp"
#include "nami/bem/post_processing.hpp"
#include "nami/bem/solver.hpp"
#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/grid.hpp"
#include "nami/io/bem_results.hpp"
#include "nami/io/wamit.hpp"
#include "nami/workflow/case_file.hpp"
#include "nami/workflow/hydrodynamics_provider.hpp"
#include "output.hpp"

namespace nami::cli {

namespace hydro_bem_command {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double deg = std::numbers::pi / 180.0;

struct BemOptions {
  std::string mesh_file, case_file, body, write_mesh;
  double panel_size = 0.0;
  double edge_grading = 1.0;
  std::string depth = "inf", omega, headings_deg = "0";
  double rho = sea_water_density, g = standard_gravity;
  bool rho_given = false, g_given = false, depth_given = false;
  bool edge_grading_given = false, lid_given = false, lid_depth_given = false, self_term_given = false;  // else --case takes the case file's
  int threads = 0;
  std::string lid = "auto";
  double lid_depth = 0.0;
  std::string symmetry = "auto";
  std::string self_term = "auto";
  std::string hull_velocity = "auto";
  std::string rotation_centre = "0,0,0";
  bool rotation_centre_given = false;
  std::optional<double> mass;
  std::string cog, gyradius;
  std::string format = "text", output;
  bool near_field = false;
  double ulen = 1.0;
};

// "a,b,c" as exactly `count` finite numbers.
std::vector<double> triple(const std::string& text, const std::string& flag, const std::string& unit, std::size_t count = 3) {
  const auto v = bem::parse_numbers(text, flag, unit);
  if (v.size() != count)
    check::fail(flag, unit, std::to_string(count) + " comma-separated numbers", std::string_view(text));
  return v;
}

// The frequency list: start:stop:step or a,b,c, where 0 and "inf" are the exact limits.
std::vector<double> omega_list(const std::string& text) {
  if (text.empty()) throw InvalidArgument("--omega [rad/s] is required (start:stop:step or a,b,c; 0 and inf are the limits)");
  std::vector<double> out;
  std::stringstream ss(text);
  std::string part;
  if (text.find(':') != std::string::npos) return parse_grid(text, "--omega", "rad/s");
  while (std::getline(ss, part, ',')) {
    if (part == "inf") out.push_back(inf);
    else out.push_back(parse_grid(part, "--omega", "rad/s").at(0));
  }
  return out;
}

std::string to_text(const bem::BemResults& r, const std::string& source) {
  std::string t = fmt::format(
      "3-D panel method: {} ({} panels), depth {} m, g {} m/s^2, rho {} kg/m^3, rotation centre ({}, {}, {}) m\n"
      "complex amplitudes Re{{X exp(-i omega t)}}; wave direction going-to, counter-clockwise from +x\n\n",
      source, r.panels, r.environment.depth, r.environment.g, r.environment.rho, r.options.rotation_centre.x(), r.options.rotation_centre.y(),
      r.options.rotation_centre.z());
  t += fmt::format("{:>9} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>5}\n", "omega", "A11", "A22", "A33", "A44", "A55",
                   "A66", "B11", "B33", "B55", "lid");
  t += fmt::format("{:>9} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>5}\n", "rad/s", "kg", "kg", "kg", "kg m^2",
                   "kg m^2", "kg m^2", "kg/s", "kg/s", "kg m^2/s", "-");
  for (const auto& f : r.frequencies)
    t += fmt::format("{:9.4f} {:11.5g} {:11.5g} {:11.5g} {:11.5g} {:11.5g} {:11.5g} {:11.5g} {:11.5g} {:11.5g} {:>5}\n", f.omega, f.added_mass(0, 0),
                     f.added_mass(1, 1), f.added_mass(2, 2), f.added_mass(3, 3), f.added_mass(4, 4), f.added_mass(5, 5),
                     f.radiation_damping(0, 0), f.radiation_damping(2, 2), f.radiation_damping(4, 4), f.lid_panels);
  if (!r.wave_directions.empty()) {
    t += "\nexciting forces per unit wave amplitude |F| [N/m, N m/m] (Haskind in brackets); RAOs |xi| [m/m, rad/m] when mass is given;\n"
         "far-field mean drift per unit wave amplitude squared [N/m^2, N m/m^2], yaw about the rotation centre\n";
    for (const auto& f : r.frequencies)
      for (std::size_t h = 0; h < r.wave_directions.size() && f.excitation.rows() > static_cast<Eigen::Index>(h); ++h) {
        const auto row = static_cast<Eigen::Index>(h);
        t += fmt::format("  omega {:8.4f}  direction {:6.1f} deg:", f.omega, r.wave_directions[h] / deg);
        for (int j = 0; j < 6; ++j) t += fmt::format(" {} {:.5g} ({:.5g})", bem::dof_names[j], std::abs(f.excitation(row, j)), std::abs(f.excitation_haskind(row, j)));
        if (f.raos.rows() > row) {
          t += "\n      RAO:";
          for (int j = 0; j < 6; ++j) t += fmt::format(" {} {:.5g}", bem::dof_names[j], std::abs(f.raos(row, j)));
        }
        if (f.drift_force_fixed.rows() > row) {
          t += fmt::format("\n      mean drift, fixed [N/m^2, N m/m^2]: Surge {:.5g} Sway {:.5g} Yaw {:.5g}", f.drift_force_fixed(row, 0),
                           f.drift_force_fixed(row, 1), f.drift_force_fixed(row, 2));
          if (f.drift_force.rows() > row)
            t += fmt::format("; floating: Surge {:.5g} Sway {:.5g} Yaw {:.5g}", f.drift_force(row, 0), f.drift_force(row, 1), f.drift_force(row, 2));
        }
        for (const auto* near : {&f.drift_force_near_field_fixed, &f.drift_force_near_field}) {
          if (near->rows() <= row) continue;
          t += near == &f.drift_force_near_field_fixed ? "\n      near-field drift, fixed [N/m^2, N m/m^2]:" : "\n      near-field drift, floating:";
          for (int j = 0; j < 6; ++j) t += fmt::format(" {} {:.5g}", bem::dof_names[j], (*near)(row, j));
        }
        t += "\n";
      }
  }
  return t;
}

int run_bem(const BemOptions& o) {
  if (o.format != "text" && o.format != "json" && o.format != "csv" && o.format != "netcdf" && o.format != "wamit")
    check::fail("--format", "-", "text, json, csv, netcdf or wamit", std::string_view(o.format));
  if (!(o.ulen > 0) || !std::isfinite(o.ulen)) check::fail("--ulen", "m", "> 0 and finite", o.ulen);
  const int sources = !o.mesh_file.empty() + !o.case_file.empty() + !o.body.empty();
  if (sources != 1) throw InvalidArgument("give exactly one of --mesh FILE, --case FILE.toml or --body SHAPE");
  Environment env{o.g, o.rho, infinite_depth};
  bem::Mesh mesh;
  std::optional<bem::RigidBody> rigid;
  std::string source;
  std::optional<bem::SolverOptions> case_options;
  if (!o.case_file.empty()) {
    const workflow::Case c = workflow::read_case_file(o.case_file);
    env = c.environment;
    const auto report = hydro::hydrostatic_report(c.structure, env, c.weight_tolerance);
    // the main job's mesh, lid and mass properties (the flags given override the case's)
    mesh = workflow::case_mesh(c, o.panel_size, o.edge_grading_given ? std::optional<double>(o.edge_grading) : std::nullopt);
    case_options = workflow::case_solver_options(c);
    source = c.name + " at draft " + check::format_number(report.draft) + " m";
    // The yaw inertia is taken as I_xx + I_yy (a flat body's), an assumption stated in the output's attributes.
    rigid = workflow::case_rigid_body_if_known(c);
  } else if (!o.mesh_file.empty()) {
    mesh = bem::read_mesh(o.mesh_file);
    source = o.mesh_file;
  } else {
    if (!(o.panel_size > 0)) check::fail("--panel-size", "m", "> 0 with --body", o.panel_size);
    mesh = bem::mesh_shape(o.body, o.panel_size, o.edge_grading);
    source = o.body;
  }
  if (o.rho_given) env.rho = o.rho;
  if (o.g_given) env.g = o.g;
  if (o.depth_given || o.case_file.empty())
    env.depth = o.depth == "inf" ? infinite_depth : check::positive(parse_grid(o.depth, "--depth", "m").at(0), "--depth", "m");
  env.validate();
  if (!o.write_mesh.empty()) {
    // With --symmetry auto the planes the mesh has are written as ISX/ISY, listing a half or a quarter.
    const bool off = bem::symmetry_mode_from_string(o.symmetry) == bem::SymmetryMode::off;
    const auto planes = off ? bem::PanelSymmetry{} : bem::find_symmetry(mesh.panels);
    bem::write_gdf(mesh, o.write_mesh, {source, 1.0, env.g, planes.x_plane ? 1 : 0, planes.y_plane ? 1 : 0});
    if (o.omega.empty()) return 0;
  }
  if (o.mass) {
    bem::RigidBody body;
    body.mass = check::positive(*o.mass, "--mass", "kg");
    if (!o.cog.empty()) {
      const auto c = triple(o.cog, "--cog", "m");
      body.centre_of_gravity = {c[0], c[1], c[2]};
    }
    if (o.gyradius.empty()) throw InvalidArgument("--gyradius kx,ky,kz [m] is required with --mass (radii of gyration about G)");
    const auto k = triple(o.gyradius, "--gyradius", "m");
    body.inertia.diagonal() << body.mass * k[0] * k[0], body.mass * k[1] * k[1], body.mass * k[2] * k[2];
    rigid = body;
  }
  bem::SolverOptions options;
  if (o.rotation_centre_given || !case_options) {
    const auto c = triple(o.rotation_centre, "--rotation-centre", "m");
    options.rotation_centre = {c[0], c[1], c[2]};
  } else {
    options.rotation_centre = case_options->rotation_centre;  // the case's G, as `nami run` solves
  }
  options.threads = o.threads;
  options.lid = o.lid_given || !case_options ? bem::lid_mode_from_string(o.lid) : case_options->lid;
  options.lid_depth = o.lid_depth_given || !case_options ? o.lid_depth : case_options->lid_depth;
  options.symmetry = bem::symmetry_mode_from_string(o.symmetry);
  options.self_term = o.self_term_given || !case_options ? bem::self_term_from_string(o.self_term) : case_options->self_term;
  options.hull_flow = o.near_field;
  options.hull_velocity = bem::hull_velocity_from_string(o.hull_velocity);
  const auto omegas = omega_list(o.omega);
  auto directions = parse_grid(o.headings_deg, "--headings-deg", "deg");
  for (double& d : directions) d *= deg;
  auto results = bem::solve(mesh, omegas, directions, env, options);
  if (rigid) bem::add_raos(results, mesh, *rigid);
  io::BemAttributes attributes{{"source", source}};
  if (rigid && !o.case_file.empty() && !o.mass) attributes["yaw_inertia"] = "I_zz taken as I_xx + I_yy of the case's weights (assumed)";
  if (o.format == "wamit") {
    if (o.output.empty() || o.output == "-") throw InvalidArgument("--format wamit needs -o PREFIX (writes PREFIX.1, .2, .3, ...)");
    io::WamitOutput wamit{o.ulen, std::nullopt};
    if (rigid) wamit.hydrostatic_stiffness = bem::hydrostatic_stiffness(mesh.hydrostatics(), *rigid, options.rotation_centre, env);
    io::write_wamit(results, o.output, wamit);
  } else if (o.format == "netcdf") {
    if (o.output.empty() || o.output == "-") throw InvalidArgument("--format netcdf needs -o FILE");
    io::write_netcdf(io::bem_netcdf_dataset(results, attributes), o.output);
  } else if (o.format == "json") {
    emit(io::bem_json(results, attributes), o.output);
  } else if (o.format == "csv") {
    emit(io::bem_csv(results), o.output);
  } else {
    emit(to_text(results, source), o.output);
  }
  return 0;
}

}  // namespace hydro_bem_command

void add_hydro_bem_command(CLI::App& hydro, std::vector<Command>& commands) {
  using namespace hydro_bem_command;
  auto o = std::make_shared<BemOptions>();
  auto* app = hydro.add_subcommand(
      "bem",
      "3-D radiation and diffraction by the constant-panel source method (docs/theory/panel_method.md): added mass, "
      "radiation damping, Froude-Krylov, diffraction and exciting forces (pressure integration and Haskind) in six dofs "
      "about the rotation centre, RAOs when mass properties are known, and far-field mean drift forces (Kochin functions, "
      "Maruo/Newman: Surge, Sway [N/m^2], Yaw [N m/m^2] per unit wave amplitude squared; drift_force_fixed, and drift_force "
      "of the floating body with mass). Frame: z up, z = 0 the free surface. Complex "
      "amplitudes Re{X exp(-i omega t)} (capytaine). omega = 0 and inf are the exact deep-water limits.");
  app->add_option("--mesh", o->mesh_file, "mesh file: WAMIT .gdf or Nemoh .dat [m], normals out of the body");
  app->add_option("--case", o->case_file, "case file (TOML, docs/case_files.md): its body at its draft, environment and weights");
  app->add_option("--body", o->body, "a verification shape [m]: hemisphere:R | sphere:R,z_centre | cylinder:R,draft | box:L,B,draft");
  app->add_option("--panel-size", o->panel_size, "target panel size [m] for --case/--body (--case default: largest plan dimension / 20)");
  app->add_option("--edge-grading", o->edge_grading,
                  "panel grading toward sharp edges [-] in [0, 1] for --case/--body: 0 equal panels, 1 cosine spacing (the "
                  "same panel count; boxes' faces toward their edges, cylinders' sides toward the bottom edge and the waterline, "
                  "their disks toward the rim; docs/verification.md \"Issue 10: panel grading\"; --case default: the case's "
                  "hydrodynamics.edge_grading)")
      ->capture_default_str()
      ->each([o](const std::string&) { o->edge_grading_given = true; });
  app->add_option("--write-mesh", o->write_mesh,
                  "also write the mesh used as a WAMIT .gdf file [m] (its planes of symmetry as ISX/ISY unless --symmetry off; "
                  "without --omega: only write it)");
  app->add_option("--depth", o->depth, "water depth [m] > 0, or inf (default inf, or the case's)")
      ->each([o](const std::string&) { o->depth_given = true; });
  app->add_option("--omega", o->omega, "angular frequencies [rad/s]: start:stop:step or a,b,c (0 and inf: the limits)");
  app->add_option("--headings-deg", o->headings_deg, "wave directions [deg], going-to, counter-clockwise from +x: start:stop:step or a,b,c")
      ->capture_default_str();
  app->add_option("--rho", o->rho, "water density [kg/m^3] (default 1025, or the case's)")->each([o](const std::string&) { o->rho_given = true; });
  app->add_option("--g", o->g, "acceleration of gravity [m/s^2] (default 9.80665, or the case's)")->each([o](const std::string&) { o->g_given = true; });
  app->add_option("--threads", o->threads, "assembly threads [-]; 0: all cores")->capture_default_str();
  app->add_option("--lid", o->lid, "irregular-frequency lid: auto (surface-piercing bodies at finite omega) | on | off (--case default: the case's hydrodynamics.lid)")
      ->capture_default_str()
      ->each([o](const std::string&) { o->lid_given = true; });
  app->add_option("--lid-depth", o->lid_depth,
                  "depth of the lid's plane below the free surface [m] >= 0; 0: automatic, a quarter of the lid panel size (the square root "
                  "of the mean hull panel area; --case default: the case's hydrodynamics.lid_depth_m)")
      ->capture_default_str()
      ->each([o](const std::string&) { o->lid_depth_given = true; });
  app->add_option("--symmetry", o->symmetry,
                  "planes of symmetry x = 0 / y = 0: auto (solve the half/quarter-size parity problems when hull and lid have "
                  "them; same results, faster) | off (the whole mesh)")
      ->capture_default_str();
  app->add_option("--self-term", o->self_term,
                  "the panels' self term: auto (flux unless the hull has a sharp concave edge, such as a column on a pontoon: "
                  "then flat; the output's self_term attribute says which) | flux (corrected so that each panel's source keeps "
                  "its flux through the closed double body; removes the flat-panel method's first-order error on curved hulls "
                  "and at convex edges) | flat (1/2 alone, the classical constant-panel method, as capytaine); --case default: "
                  "the case's hydrodynamics.self_term")
      ->capture_default_str()
      ->each([o](const std::string&) { o->self_term_given = true; });
  app->add_option("--rotation-centre", o->rotation_centre,
                  "x,y,z [m] of the rotations (mesh frame); --case default: the case's centre of gravity G, as `nami run` solves")
      ->capture_default_str()
      ->each([o](const std::string&) { o->rotation_centre_given = true; });
  app->add_option("--mass", o->mass, "body mass [kg] for RAOs (with --cog and --gyradius)");
  app->add_option("--cog", o->cog, "centre of gravity x,y,z [m] (mesh frame; default 0,0,0)");
  app->add_option("--gyradius", o->gyradius, "radii of gyration kx,ky,kz about the centre of gravity [m]");
  app->add_flag("--near-field", o->near_field,
               "also the near-field mean drift by pressure integration with the waterline term (Pinkster 1980) in all six dofs "
               "[N/m^2, N m/m^2 per unit wave amplitude squared, moments about the rotation centre]: drift_force_near_field_fixed "
               "of the fixed body and, with --mass, drift_force_near_field of the freely floating body (its rotation completed "
               "to second order about the rotation centre)");
  app->add_option("--hull-velocity", o->hull_velocity,
                  "the fluid velocity on the hull behind --near-field: auto (gradient on a hull without sharp edges solved with "
                  "the flux self term, sources otherwise; the output's hull_velocity attribute says which) | gradient (the "
                  "boundary condition's normal part and the least-squares tangential gradient of the panels' potentials: "
                  "brings the near field within 0.14 % of the far field from 256 hemisphere panels) | sources (the source "
                  "distribution's velocity, first order on curved hulls; also used next to sharp edges by gradient)")
      ->capture_default_str();
  app->add_option("--format", o->format,
                  "text | json (xarray dict) | csv | netcdf (capytaine layout; needs -o) | wamit (WAMIT v7 numeric files PREFIX.1, .2 "
                  "Haskind, .3 pressure, .4 RAOs, .8 momentum drift, .9 pressure drift (--near-field; floating with --mass), .hst (with mass); needs -o PREFIX)")
      ->capture_default_str();
  app->add_option("--ulen", o->ulen, "WAMIT's length scale ULEN [m] of the non-dimensional --format wamit files")->capture_default_str();
  app->add_option("-o,--output", o->output, "write to this file (atomically) instead of stdout");
  commands.push_back({app, [o]() { return run_bem(*o); }});
}

}  // namespace nami::cli
