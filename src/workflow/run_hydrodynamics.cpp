// The hydrodynamics stage of `nami run`: RAOs and mean drift coefficients of the structure per heading.
//
// Nagasaki (1982) applies 2-D results to the 3-D body through its loaded width l (eqs. 3.4-3.5, 5.1): the
// structure is taken as a rectangular section as broad as the body is long along the waves (260 m in head
// seas, 130 m in beam seas) at the case's draft, and every force per unit length is multiplied by the width
// l across the waves (130 m, 260 m). nami does the same with its region-matching solver (hydro/rectangle.hpp),
// with the structure's mass, KG and radius of gyration per unit loaded width from the hydrostatics; the
// section's own waterplane gives the restoring (the paper's rho g B l of eq. 5.1, consistent with the
// section's exciting force, so that the heave RAO tends to 1 in long waves). The result is a generic
// HydrodynamicTables that a 3-D solver or a RAO file could provide instead.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "detail/run_stages.hpp"
#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/plot_grid.hpp"
#include "nami/hydro/rectangle_dataset.hpp"
#include "nami/hydro/nagasaki1982.hpp"
#include "nami/io/atomic.hpp"
#include "nami/workflow/hydrodynamics_provider.hpp"
#include <array>
#include <map>

namespace nami::workflow {

namespace {

using detail::csv_table;
using detail::format_g;
using detail::markdown_table;

constexpr double tiny_angle = 1e-9;

using detail::is_beam;
bool is_head_or_following(double heading) { return heading < tiny_angle || std::abs(heading - pi) < tiny_angle; }

// The paper's period range at full scale (Table 1: 0.46-1.70 s at 1:200 -> 6.5-24 s), every 0.5 s.
std::vector<double> default_periods() {
  std::vector<double> t;
  for (int i = 0; i <= 35; ++i) t.push_back(6.5 + 0.5 * i);
  return t;
}

struct StripSection {
  double heading = 0.0, loaded_width = 0.0, breadth = 0.0;
  hydro::RectangleDataset dataset;
  /// The plots' curves: |RAO| of the three motions and C on the case's grid refined near their peaks.
  RefinedCurves plot;
};

struct StripResult {
  HydrodynamicTables tables;
  std::vector<StripSection> sections;
  std::vector<double> period;  ///< [s], on tables.omega
  double structure_mass = 0.0;  ///< [kg]
  hydro::Hydrostatics structure_hydrostatics;  ///< the 3-D body's, to compare the strip's restoring with
};

// The 2-D problem of one heading: the rectangular section along the waves and its mass properties per
// unit loaded width. The same set-up feeds the run and its validation.
struct StripInput {
  double heading = 0.0, loaded_width = 0.0, breadth = 0.0;
  hydro::Rectangle body;
  hydro::BodyProperties props;
};

hydro::SolverOptions solver_options(const Case& c) {
  hydro::SolverOptions options;
  options.method = hydro::matching_method_from_string(c.hydrodynamics.matching);
  options.modes = c.hydrodynamics.modes;
  options.tolerance = c.hydrodynamics.tolerance;
  return options;
}

std::vector<double> strip_periods(const Case& c) {
  return c.seas.regular_periods.empty() ? default_periods() : c.seas.regular_periods;
}

std::vector<StripInput> strip_inputs(const Case& c, const hydro::HydrostaticReport& report) {
  for (double h : c.seas.headings)
    if (!is_beam(h) && !is_head_or_following(h))
      throw InvalidArgument("seas.headings: the 2-D strip method (Nagasaki 1982) applies in head, beam and following "
                            "seas only (0, 90, 180 deg), got " + check::format_number(h * rad_to_deg) + " deg");
  const auto& st = report.stability;
  std::vector<StripInput> inputs;
  for (std::size_t i = 0; i < c.seas.headings.size(); ++i) {
    StripInput in;
    in.heading = c.seas.headings[i];
    const bool beam = is_beam(in.heading);
    in.loaded_width = c.seas.loaded_widths[i];
    // Extent along the waves: the width across a direction normal to their travel (pi - heading in the body frame).
    in.breadth = c.structure.body.projected_width(pi - in.heading + 0.5 * pi);
    const double keel = c.structure.body.lowest_point();
    in.body = hydro::Rectangle{0.5 * in.breadth, report.draft - keel, 0.0, 0.0};
    const double l = in.loaded_width;
    in.props.mass = st.mass / l;
    in.props.kg = st.kg - keel;
    in.props.height = c.structure.body.highest_point() - keel;
    const std::optional<double> section_inertia = beam ? (c.structure.inertia_roll ? c.structure.inertia_roll : st.inertia_roll)
                                               : (c.structure.inertia_pitch ? c.structure.inertia_pitch : st.inertia_pitch);
    if (section_inertia) in.props.gyradius = std::sqrt(*section_inertia / st.mass);
    if (c.mooring) in.props.mooring[hydro::surge][hydro::surge] = c.mooring->stiffness / l;
    inputs.push_back(in);
  }
  return inputs;
}

// What the run would reject, found before it computes: a section the solver cannot hold (draft deeper than
// the water, a plate far thinner than the water under it, a depth of 1e308 m) and, by a trial solve at the
// shortest and the longest period of each heading, a method that does not converge there (periods of
// 0.5 s, the classical method at long periods). Messages name the case's keys.
void check_strip(const Case& c) {
  const auto report = hydro::hydrostatic_report(c.structure, c.environment, c.weight_tolerance);
  const hydro::SolverOptions options = solver_options(c);
  const std::vector<double> periods = strip_periods(c);
  const double t_min = *std::min_element(periods.begin(), periods.end());
  const double t_max = *std::max_element(periods.begin(), periods.end());
  const std::string depth = "environment.depth_m = " + format_g(c.environment.depth, 10) + " m";
  for (const StripInput& in : strip_inputs(c, report)) {
    const std::string section = "the hydrodynamics stage's section for heading " + format_g(in.heading * rad_to_deg, 4) +
                                " deg (" + format_g(in.breadth, 6) + " m along the waves, draft " +
                                format_g(in.body.draft, 6) + " m)";
    if (!(in.body.draft < c.environment.depth))
      throw InvalidArgument("structure: the draft " + format_g(in.body.draft, 6) + " m must be < " + depth +
                            ": the structure stands on the sea bed (the hydrodynamics stage needs water under the keel)");
    try {
      hydro::check_feasible(in.body, c.environment, options.method,
                            options.modes > 0 ? options.modes : options.method == hydro::MatchingMethod::classical ? 512 : 64);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(section + " in " + depth + " is beyond the region-matching solver: " + e.what() +
                            "; a deep-water case can give depth_m = inf (the hydrodynamics stage is then skipped)");
    }
    const hydro::RectangleSolver solver(in.body, c.environment, options);
    for (double t : {t_min, t_max}) {
      try {
        (void)solver.solve(two_pi / t);
      } catch (const NumericalError& e) {
        throw InvalidArgument("seas.regular.periods_s: a trial solve of " + section + " at period " + format_g(t, 6) +
                              " s with hydrodynamics.matching = \"" + c.hydrodynamics.matching + "\" failed: " + e.what() +
                              (options.method == hydro::MatchingMethod::classical ? std::string() : std::string(" (shorten the period range)")));
      }
      if (t_min == t_max) break;
    }
  }
}

StripResult compute_strip(const Case& c) {
  const auto report = hydro::hydrostatic_report(c.structure, c.environment, c.weight_tolerance);
  const auto& st = report.stability;
  StripResult out;
  out.structure_mass = st.mass;
  out.structure_hydrostatics = report.hydrostatics;
  const std::vector<double> periods = strip_periods(c);
  out.period.assign(periods.rbegin(), periods.rend());  // decreasing period: increasing omega
  std::vector<double> omega;
  for (double t : out.period) omega.push_back(two_pi / t);
  out.tables.omega = omega;
  out.tables.provider = "strip";

  const hydro::SolverOptions options = solver_options(c);
  out.tables.method = "2-D strip results applied through loaded width l (Nagasaki 1982 eqs. 3.4-3.5, 5.1): "
                      "region-matching solver (" + c.hydrodynamics.matching + " matching) on the rectangular section "
                      "along the waves at the case's draft (method = \"bem\" computes the body in 3-D)";

  const std::vector<StripInput> inputs = strip_inputs(c, report);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const StripInput& in = inputs[i];
    const double heading = in.heading;
    const bool beam = is_beam(heading);
    StripSection section;
    section.heading = heading;
    section.loaded_width = in.loaded_width;
    section.breadth = in.breadth;
    const double l = section.loaded_width;
    const hydro::BodyProperties& props = in.props;
    const hydro::RectangleSolver solver(in.body, c.environment, options);
    section.dataset = hydro::solve_dataset(solver, omega, props);
    const auto& ds = section.dataset;

    HydrodynamicHeading h;
    h.heading = heading;
    h.loaded_width = l;
    h.dofs = beam ? std::vector<std::string>{"sway", "heave", "roll"} : std::vector<std::string>{"surge", "heave", "pitch"};
    h.units = {"m/m", "m/m", "rad/m"};
    h.rao.assign(3, {});
    for (std::size_t k = 0; k < omega.size(); ++k) {
      // Wave direction 0 of the section (beta = 0: x along the wave travel).
      for (int dof = 0; dof < 3; ++dof) h.rao[dof].push_back(ds.raos[(k * 2 + 0) * 3 + static_cast<std::size_t>(dof)]);
      const double kh = ds.wavenumber[k] * c.environment.depth;
      const double n = 0.5 * (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
      h.drift_force.push_back(ds.drift_force[k * 2] * l);
      h.drift_force_fixed.push_back(ds.drift_force_fixed[k * 2] * l);
      h.drift_coefficient.push_back(ds.drift_force[k * 2] / (n * c.environment.rho * c.environment.g));
      // The section's diagonal coefficients times l, in the body's modes (surge, heave, pitch or sway, heave, roll).
      Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero(), b = a;
      const std::array<int, 3> mode = beam ? std::array<int, 3>{1, 2, 3} : std::array<int, 3>{0, 2, 4};
      for (int dof = 0; dof < 3; ++dof) {
        a(mode[dof], mode[dof]) = ds.added_mass[(k * 3 + static_cast<std::size_t>(dof)) * 3 + static_cast<std::size_t>(dof)] * l;
        b(mode[dof], mode[dof]) = ds.radiation_damping[(k * 3 + static_cast<std::size_t>(dof)) * 3 + static_cast<std::size_t>(dof)] * l;
      }
      h.added_mass.push_back(a);
      h.radiation_damping.push_back(b);
    }
    // The case's period grid (0.5 s by default) cuts sharp resonances: the plots add solves where the curves
    // bend or peak between its points (one solve gives all four curves), when the case asks for plots.
    auto plot_values = [&](const hydro::RectangleDataset& d, std::size_t k, double coefficient) {
      std::vector<double> v;
      for (int dof = 0; dof < 3; ++dof) v.push_back(std::abs(d.raos[(k * 2 + 0) * 3 + static_cast<std::size_t>(dof)]));
      v.push_back(coefficient);
      return v;
    };
    std::vector<std::vector<double>> curves(4);
    for (std::size_t k = 0; k < omega.size(); ++k) {
      const auto v = plot_values(ds, k, h.drift_coefficient[k]);
      for (std::size_t j = 0; j < 4; ++j) curves[j].push_back(v[j]);
    }
    if (c.outputs.plots && omega.size() >= 2) {
      RefineOptions refine;
      refine.max_added = 100;
      section.plot = refine_curves(omega, curves, [&](double w) {
        const auto one = hydro::solve_dataset(solver, std::vector<double>{w}, props);
        const double kh = one.wavenumber[0] * c.environment.depth;
        const double n = 0.5 * (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
        return plot_values(one, 0, one.drift_force[0] / (n * c.environment.rho * c.environment.g));
      }, refine);
    } else {
      section.plot.x = omega;
      section.plot.y = curves;
    }
    out.tables.headings.push_back(std::move(h));
    out.sections.push_back(std::move(section));
  }
  return out;
}

// The rows of the summary table: the grid periods nearest to 8, 12, 16, 20, 24 s (each once).
std::vector<std::size_t> summary_rows(const std::vector<double>& period) {
  std::vector<std::size_t> rows;
  for (double target : {8.0, 12.0, 16.0, 20.0, 24.0}) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < period.size(); ++k)
      if (std::abs(period[k] - target) < std::abs(period[best] - target)) best = k;
    if (std::find(rows.begin(), rows.end(), best) == rows.end()) rows.push_back(best);
  }
  std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return period[a] < period[b]; });
  return rows;
}

// hydrodynamics.csv of the strip (or hydrodynamics_strip.csv beside a 3-D provider's): one row per heading and
// frequency.
void write_strip_csv(const Case& c, const StripResult& strip, const std::filesystem::path& file) {
  const auto& t = strip.tables;
  const std::vector<std::string> unstable_modes = detail::statically_unstable_modes(c);
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < t.headings.size(); ++i) {
    const auto& h = t.headings[i];
    const auto& ds = strip.sections[i].dataset;
    const bool unstable = detail::is_statically_unstable("rotation", h.heading, unstable_modes);
    for (std::size_t k = 0; k < t.omega.size(); ++k) {
      std::vector<double> r = {h.heading * rad_to_deg, h.loaded_width, strip.sections[i].breadth, strip.period[k], t.omega[k]};
      for (int dof = 0; dof < 3; ++dof) {
        r.push_back(std::abs(h.rao[dof][k]));
        r.push_back(std::arg(h.rao[dof][k]));
      }
      r.push_back(h.drift_force[k]);
      r.push_back(h.drift_force_fixed[k]);
      r.push_back(h.drift_coefficient[k]);
      for (int dof = 0; dof < 3; ++dof) r.push_back(ds.added_mass[(k * 3 + dof) * 3 + dof] * h.loaded_width);
      for (int dof = 0; dof < 3; ++dof) r.push_back(ds.radiation_damping[(k * 3 + dof) * 3 + dof] * h.loaded_width);
      r.push_back(unstable ? 1.0 : 0.0);
      rows.push_back(std::move(r));
    }
  }
  io::write_file_atomically(
      file,
      csv_table({"heading_deg", "loaded_width_m", "section_breadth_m", "period_s", "omega_rad_per_s",
                 "horizontal_rao_m_per_m", "horizontal_phase_rad", "heave_rao_m_per_m", "heave_phase_rad",
                 "rotation_rao_rad_per_m", "rotation_phase_rad", "drift_force_n_per_m2", "drift_force_fixed_n_per_m2",
                 "drift_coefficient", "added_mass_horizontal_kg", "added_mass_heave_kg", "added_mass_rotation_kg_m2",
                 "damping_horizontal_n_s_per_m", "damping_heave_n_s_per_m", "damping_rotation_n_m_s",
                 "rotation_statically_unstable"},
                rows,
                t.method + ". horizontal = surge (head/following seas) or sway (beam seas), rotation = pitch or roll; "
                "phases relative to the incident crest at the body's centre, Re{X e^{-i omega t}}, x along the wave "
                "travel; drift force along the wave travel, F = D zeta_A^2; C = D / (n rho g l); added mass and "
                "damping of the section times l; rotation_statically_unstable = 1 where the rotation is a mode with GM < 0 "
                "(no hydrostatic restoring: its RAO is not physical)"));
}

class HydrodynamicsStage : public Stage {
 public:
  using Stage::run;
  using Stage::skip_reason;
  [[nodiscard]] std::string id() const override { return "hydrodynamics"; }
  [[nodiscard]] std::string title() const override { return "RAOs and drift coefficients"; }
  [[nodiscard]] std::string skip_reason(const Case& c) const override {
    return make_hydrodynamics_provider(c.hydrodynamics.method)->skip_reason(c);
  }
  [[nodiscard]] StageOutput run(const Case& c, const std::filesystem::path& folder) const override {
    RunContext context;
    return run(c, folder, context);
  }
  void validate(const Case& c) const override {
    const auto provider = make_hydrodynamics_provider(c.hydrodynamics.method);
    if (provider->skip_reason(c).empty()) provider->validate(c);
  }
  [[nodiscard]] StageOutput run(const Case& c, const std::filesystem::path& folder, RunContext& context) const override {
    if (c.hydrodynamics.method != "strip") return run_three_d(c, folder, context);
    return run_strip(c, folder, context);
  }

 private:
  [[nodiscard]] StageOutput run_three_d(const Case& c, const std::filesystem::path& folder, RunContext& context) const;
  [[nodiscard]] StageOutput run_strip(const Case& c, const std::filesystem::path& folder, RunContext& context) const {
    StripResult strip = compute_strip(c);
    const auto& t = strip.tables;
    // The rotation of a heading is roll (beam seas) or pitch (head, following): flagged where GM < 0.
    const std::vector<std::string> unstable_modes = detail::statically_unstable_modes(c);
    const auto rotation_unstable = [&](double heading) {
      return detail::is_statically_unstable("rotation", heading, unstable_modes);
    };
    const std::size_t nf = t.omega.size(), nh = t.headings.size();
    StageOutput out;
    out.id = id();
    out.title = title();

    // CSV: one row per heading and frequency.
    nlohmann::json headings = nlohmann::json::array();
    int max_modes = 0;
    for (std::size_t i = 0; i < nh; ++i) {
      const auto& h = t.headings[i];
      for (const auto& cs : strip.sections[i].dataset.convergence) max_modes = std::max(max_modes, cs.modes);
      headings.push_back({{"heading_deg", h.heading * rad_to_deg},
                          {"loaded_width", h.loaded_width},
                          {"section_breadth", strip.sections[i].breadth},
                          {"dofs", h.dofs},
                          {"statically_unstable_dofs", rotation_unstable(h.heading) ? nlohmann::json::array({h.dofs[2]})
                                                                                    : nlohmann::json::array()},
                          {"units", h.units},
                          {"section_mass_per_length", strip.sections[i].dataset.mass_properties.mass},
                          {"section_inertia_per_length", strip.sections[i].dataset.mass_properties.inertia}});
    }
    if (c.outputs.csv) {
      write_strip_csv(c, strip, folder / "hydrodynamics.csv");
      out.files.push_back("hydrodynamics.csv");
    }

    // NetCDF: dims heading x omega (x dof).
    auto& nc = context.netcdf;
    nc.add_dimension("heading", nh);
    nc.add_dimension("omega", nf);
    nc.add_dimension("dof", 3);
    std::vector<double> heading_values, widths, amplitude, phase, drift, fixed, coefficient, unstable;
    for (const auto& h : t.headings) {
      heading_values.push_back(h.heading);
      widths.push_back(h.loaded_width);
      for (int dof = 0; dof < 3; ++dof) unstable.push_back(dof == 2 && rotation_unstable(h.heading) ? 1.0 : 0.0);
      for (std::size_t k = 0; k < nf; ++k) {
        for (int dof = 0; dof < 3; ++dof) {
          amplitude.push_back(std::abs(h.rao[dof][k]));
          phase.push_back(std::arg(h.rao[dof][k]));
        }
        drift.push_back(h.drift_force[k]);
        fixed.push_back(h.drift_force_fixed[k]);
        coefficient.push_back(h.drift_coefficient[k]);
      }
    }
    nc.add_variable("heading", {"heading"}, heading_values, {{"units", "rad"}, {"long_name", "relative heading, 0 head seas, pi/2 beam seas"}});
    nc.add_variable("omega", {"omega"}, t.omega, {{"units", "rad/s"}, {"long_name", "wave frequency"}});
    nc.add_variable("period", {"omega"}, strip.period, {{"units", "s"}});
    nc.add_string_variable("dof", "dof", {"horizontal", "heave", "rotation"},
                           {{"long_name", "surge (head/following seas) or sway (beam seas); heave; pitch or roll"}});
    nc.add_variable("loaded_width", {"heading"}, widths, {{"units", "m"}});
    nc.add_variable("rao_amplitude", {"heading", "omega", "dof"}, amplitude,
                    {{"units", "m/m (horizontal, heave), rad/m (rotation)"}, {"long_name", "RAO amplitude per unit wave amplitude"}});
    nc.add_variable("rao_phase", {"heading", "omega", "dof"}, phase,
                    {{"units", "rad"}, {"long_name", "RAO phase, Re{X e^{-i omega t}}, crest at the centre"}});
    nc.add_variable("rao_statically_unstable", {"heading", "dof"}, unstable,
                    {{"units", "1"}, {"flag_values", "0 1"}, {"flag_meanings", "restored statically_unstable"},
                     {"long_name", "1 where the mode has no hydrostatic restoring (GM < 0): its RAO is not physical"}});
    nc.add_variable("drift_force", {"heading", "omega"}, drift,
                    {{"units", "N/m^2"}, {"long_name", "mean drift force per unit wave amplitude squared, floating body"}});
    nc.add_variable("drift_force_fixed", {"heading", "omega"}, fixed, {{"units", "N/m^2"}, {"long_name", "the same, body fixed"}});
    nc.add_variable("drift_coefficient", {"heading", "omega"}, coefficient, {{"units", "1"}, {"long_name", "C = D / (n rho g l)"}});
    nc.set_attribute("hydrodynamics_method", t.method);

    // Figures.
    std::vector<FigurePanel> rao_panels = {{"Horizontal RAO |X| / zeta_A [m/m] (surge / sway)", "period [s]", "|X| / zeta_A [m/m]", {}, false},
                                           {"Heave RAO |Z| / zeta_A [m/m]", "period [s]", "|Z| / zeta_A [m/m]", {}, false},
                                           {"Rotation RAO |theta| / zeta_A [rad/m] (pitch / roll)", "period [s]", "|theta| / zeta_A [rad/m]", {}, false}};
    FigurePanel drift_panel{"Mean drift coefficient C = D / (n rho g l) [-]", "period [s]", "C [-]", {}, false};
    std::size_t plotted = 0, added = 0;
    for (std::size_t i = 0; i < nh; ++i) {
      const auto& h = t.headings[i];
      const auto& plot = strip.sections[i].plot;
      std::vector<double> period;
      for (double w : plot.x) period.push_back(two_pi / w);
      plotted = std::max(plotted, plot.x.size());
      added = std::max(added, plot.added);
      const std::string name = format_g(h.heading * rad_to_deg, 4) + " deg";
      for (int dof = 0; dof < 3; ++dof)
        rao_panels[dof].series.push_back({name + " (" + h.dofs[dof] + (dof == 2 && rotation_unstable(h.heading) ? ", GM < 0: not physical" : "") + ")",
                                          period, plot.y[dof]});
      drift_panel.series.push_back({name, period, plot.y[3]});
    }
    out.figures.push_back({"raos.png", rao_panels, {}});
    out.figures.push_back({"drift_coefficients.png", {drift_panel}, {}});

    // Summary.
    std::string displaced;
    for (std::size_t i = 0; i < nh; ++i)
      displaced += std::string(i ? " and " : "") +
                   format_g(c.environment.rho * strip.sections[i].breadth * strip.sections[i].dataset.body.draft *
                                t.headings[i].loaded_width / 1e3, 4) + " t";
    std::string md = t.method + ". Sections: ";
    for (std::size_t i = 0; i < nh; ++i)
      md += std::string(i ? "; " : "") + format_g(t.headings[i].heading * rad_to_deg, 4) + " deg: breadth B = " +
            format_g(strip.sections[i].breadth, 6) + " m along the waves, loaded width l = " +
            format_g(t.headings[i].loaded_width, 6) + " m";
    md += ". Mass (" + format_g(strip.structure_mass / 1e3, 7) + " t; the sections displace " + displaced +
          "), KG and radius of gyration per unit l from the hydrostatics; restoring of the section's waterplane "
          "(rho g B l, eq. 5.1)" + std::string(c.mooring ? "; mooring stiffness / l in the horizontal mode" : "") +
          ". Solver: up to " + std::to_string(max_modes) + " modes, tolerance " + format_g(c.hydrodynamics.tolerance, 3) +
          ". Phases and every frequency in `hydrodynamics.csv` and `results.nc`." +
          (c.outputs.plots ? " The plots are drawn on up to " + std::to_string(plotted) + " frequencies: the grid plus " +
                                 std::to_string(added) + " solves where the curves bend or peak between its points (sharp resonances)."
                           : std::string()) +
          "\n\n";
    // The strip's restoring is a surface-piercing box's: its waterplane (B l) and its second moment (l B^3 / 12)
    // against the structure's, whose waterplane may be columns only.
    nlohmann::json restoring = nlohmann::json::array();
    const auto& hs3 = strip.structure_hydrostatics;
    md += "Restoring of the strip against the structure's own waterplane: ";
    for (std::size_t i = 0; i < nh; ++i) {
      const double b = strip.sections[i].breadth, l = t.headings[i].loaded_width;
      const double area = b * l, second_moment = l * b * b * b / 12.0;
      const bool beam = is_beam(t.headings[i].heading);
      const double structure_moment = beam ? hs3.inertia_transverse : hs3.inertia_longitudinal;
      md += std::string(i ? "; " : "") + format_g(t.headings[i].heading * rad_to_deg, 4) + " deg: area " +
            format_g(area, 4) + " vs " + format_g(hs3.waterplane_area, 4) + " m^2, second moment " +
            format_g(second_moment, 4) + " vs " + format_g(structure_moment, 4) + " m^4 (" + (beam ? "I_T" : "I_L") + ")";
      restoring.push_back({{"heading_deg", t.headings[i].heading * rad_to_deg}, {"section_waterplane_area", area},
                           {"structure_waterplane_area", hs3.waterplane_area}, {"section_second_moment", second_moment},
                           {"structure_second_moment", structure_moment}});
    }
    md += ". Where they differ, the heave and rotation natural periods, and near them the RAOs and the floating "
          "section's drift force, are the box section's, not the structure's (the paper's 2-D approach; a 3-D solver "
          "or measured RAOs remove this).\n\n";
    std::vector<std::vector<std::string>> table;
    for (const std::size_t k : summary_rows(strip.period))
      for (const auto& h : t.headings)
        table.push_back({format_g(strip.period[k], 4), format_g(h.heading * rad_to_deg, 4), format_g(std::abs(h.rao[0][k]), 4),
                         format_g(std::abs(h.rao[1][k]), 4), format_g(std::abs(h.rao[2][k]), 4),
                         format_g(h.drift_coefficient[k], 4), format_g(h.drift_force[k] / 1e3, 4)});
    md += markdown_table({"period [s]", "heading [deg]", "horizontal RAO [m/m]", "heave RAO [m/m]", "rotation RAO [rad/m]",
                          "drift coefficient C [-]", "drift force D [kN/m^2]"},
                         table);
    out.summary_markdown = md;

    nlohmann::json json = {{"method", t.method},
                           {"restoring_comparison", restoring},
                           {"headings", headings},
                           {"period", strip.period},
                           {"omega", t.omega},
                           {"max_modes", max_modes},
                           {"units", {{"period", "s"}, {"omega", "rad/s"}, {"loaded_width", "m"}, {"section_breadth", "m"},
                                      {"section_mass_per_length", "kg/m"}, {"section_inertia_per_length", "kg m^2/m"}}},
                           {"files", {"hydrodynamics.csv", "results.nc"}}};
    out.json = json.dump(2);
    context.hydrodynamics = std::make_shared<const HydrodynamicTables>(std::move(strip.tables));
    return out;
  }
};

// The strip beside a 3-D provider: at the case's headings where it applies (0, 90, 180 deg), in finite depth.
// Returns why it did not run, or empty when it wrote `file`.
std::string strip_beside(const Case& c, const std::filesystem::path& file) {
  if (!c.hydrodynamics.strip_beside) return "hydrodynamics.strip_beside = false";
  Case strip_case = c;
  strip_case.hydrodynamics.method = "strip";
  strip_case.seas.headings.clear();
  strip_case.seas.loaded_widths.clear();
  for (std::size_t i = 0; i < c.seas.headings.size(); ++i)
    if (is_beam(c.seas.headings[i]) || is_head_or_following(c.seas.headings[i])) {
      strip_case.seas.headings.push_back(c.seas.headings[i]);
      strip_case.seas.loaded_widths.push_back(c.seas.loaded_widths[i]);
    }
  if (strip_case.seas.headings.empty()) return "the case has no head, beam or following heading";
  if (c.environment.is_deep()) return "the region-matching solver needs a finite depth";
  detail::validate_strip(strip_case);
  write_strip_csv(strip_case, compute_strip(strip_case), file);
  return {};
}

// Pairs (key, value) of the natural periods for results.json and rows for the summary, against the paper's
// measured values where the case is the paper's structure (Nagasaki 1982, Table 2 at full scale).
StageOutput HydrodynamicsStage::run_three_d(const Case& c, const std::filesystem::path& folder, RunContext& context) const {
  const auto provider = make_hydrodynamics_provider(c.hydrodynamics.method);
  HydrodynamicTables t = provider->tables(c);
  const std::vector<std::string> unstable_modes = detail::statically_unstable_modes(c);
  const std::size_t nf = t.omega.size(), nh = t.headings.size();
  std::vector<double> period;
  for (double w : t.omega) period.push_back(two_pi / w);
  StageOutput out;
  out.id = id();
  out.title = title();

  // hydrodynamics.csv: one row per heading, frequency and dof, with the method.
  std::vector<std::vector<double>> rows;
  for (const auto& h : t.headings)
    for (std::size_t k = 0; k < nf; ++k)
      for (std::size_t j = 0; j < 6; ++j) {
        const auto& a = h.added_mass[k];
        const auto& b = h.radiation_damping[k];
        const auto e = h.excitation[k](static_cast<Eigen::Index>(j));
        const bool drift = !h.drift_body.empty();
        rows.push_back({h.heading * rad_to_deg, period[k], t.omega[k], static_cast<double>(j), std::abs(h.rao[j][k]),
                        std::arg(h.rao[j][k]), a(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)),
                        b(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)), std::abs(e), std::arg(e),
                        h.drift_force[k], h.drift_force_fixed[k], h.drift_coefficient[k],
                        drift ? h.drift_body[k](0) : std::nan(""), drift ? h.drift_body[k](1) : std::nan(""),
                        drift ? h.drift_body[k](2) : std::nan(""),
                        detail::is_statically_unstable(h.dofs[j], h.heading, unstable_modes) ? 1.0 : 0.0});
      }
  if (c.outputs.csv) {
    io::write_file_atomically(
        folder / "hydrodynamics.csv",
        csv_table({"heading_deg", "period_s", "omega_rad_per_s", "dof", "rao", "rao_phase_rad", "added_mass", "radiation_damping",
                   "excitation_force", "excitation_phase_rad", "drift_force_n_per_m2", "drift_force_fixed_n_per_m2",
                   "drift_coefficient", "drift_surge_n_per_m2", "drift_sway_n_per_m2", "drift_yaw_n_m_per_m2", "statically_unstable"},
                  rows,
                  "method = " + t.provider + ": " + t.method + ". dof 0..5 = surge, sway, heave, roll, pitch, yaw (body axes, x forward, y to "
                  "port, about G); rao per unit wave amplitude [m/m, rad/m], phase of Re{X e^{-i omega t}} relative to the incident "
                  "crest at the origin; added_mass [kg, kg m^2] and radiation_damping [kg/s, kg m^2/s] of the dof's diagonal; "
                  "excitation_force [N/m, N m/m]; drift_force along the wave travel F = D zeta_A^2 (floating, and fixed body); "
                  "drift_coefficient C = D / (n rho g l) with l the body's width across the waves; drift_surge/sway/yaw in body axes"));
    out.files.push_back("hydrodynamics.csv");
  }
  std::string strip_note;
  if (c.outputs.csv) {
    strip_note = strip_beside(c, folder / "hydrodynamics_strip.csv");
    if (strip_note.empty()) out.files.push_back("hydrodynamics_strip.csv");
  }

  // results.nc: heading x omega x dof, every heading and all six dofs.
  auto& nc = context.netcdf;
  nc.add_dimension("heading", nh);
  nc.add_dimension("omega", nf);
  nc.add_dimension("dof", 6);
  nc.add_dimension("influenced_dof", 6);
  nc.add_dimension("drift_dof", 3);
  std::vector<double> heading_values, amplitude, phase, drift, fixed, coefficient, unstable, body_drift, a, b;
  for (const auto& h : t.headings) {
    heading_values.push_back(h.heading);
    for (std::size_t j = 0; j < 6; ++j) unstable.push_back(detail::is_statically_unstable(h.dofs[j], h.heading, unstable_modes) ? 1.0 : 0.0);
    for (std::size_t k = 0; k < nf; ++k) {
      for (std::size_t j = 0; j < 6; ++j) {
        amplitude.push_back(std::abs(h.rao[j][k]));
        phase.push_back(std::arg(h.rao[j][k]));
      }
      drift.push_back(h.drift_force[k]);
      fixed.push_back(h.drift_force_fixed[k]);
      coefficient.push_back(h.drift_coefficient[k]);
      for (int j = 0; j < 3; ++j) body_drift.push_back(h.drift_body.empty() ? std::nan("") : h.drift_body[k](j));
    }
  }
  for (std::size_t k = 0; k < nf; ++k)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        a.push_back(t.headings.front().added_mass[k](i, j));
        b.push_back(t.headings.front().radiation_damping[k](i, j));
      }
  nc.add_variable("heading", {"heading"}, heading_values, {{"units", "rad"}, {"long_name", "relative heading, 0 head seas, pi/2 beam seas"}});
  nc.add_variable("omega", {"omega"}, t.omega, {{"units", "rad/s"}, {"long_name", "wave frequency"}});
  nc.add_variable("period", {"omega"}, period, {{"units", "s"}});
  nc.add_string_variable("dof", "dof", t.headings.front().dofs, {{"long_name", "rigid-body modes, body axes (x forward, y to port, z up), about G"}});
  nc.add_variable("rao_amplitude", {"heading", "omega", "dof"}, amplitude,
                  {{"units", "m/m (surge, sway, heave), rad/m (roll, pitch, yaw)"}, {"long_name", "RAO amplitude per unit wave amplitude"}});
  nc.add_variable("rao_phase", {"heading", "omega", "dof"}, phase,
                  {{"units", "rad"}, {"long_name", "RAO phase, Re{X e^{-i omega t}}, incident crest at the origin"}});
  nc.add_variable("rao_statically_unstable", {"heading", "dof"}, unstable,
                  {{"units", "1"}, {"flag_values", "0 1"}, {"flag_meanings", "restored statically_unstable"},
                   {"long_name", "1 where the mode has no hydrostatic restoring (GM < 0): its RAO is not physical"}});
  nc.add_variable("added_mass", {"omega", "dof", "influenced_dof"}, a, {{"units", "kg, kg m, kg m^2"}, {"long_name", "A(radiating, influenced) about G"}});
  nc.add_variable("radiation_damping", {"omega", "dof", "influenced_dof"}, b, {{"units", "kg/s, kg m/s, kg m^2/s"}, {"long_name", "B(radiating, influenced) about G"}});
  nc.add_variable("drift_force", {"heading", "omega"}, drift,
                  {{"units", "N/m^2"}, {"long_name", "far-field mean drift force along the wave travel per unit wave amplitude squared, floating body"}});
  nc.add_variable("drift_force_fixed", {"heading", "omega"}, fixed, {{"units", "N/m^2"}, {"long_name", "the same, body fixed"}});
  nc.add_variable("drift_coefficient", {"heading", "omega"}, coefficient, {{"units", "1"}, {"long_name", "C = D / (n rho g l), l the width across the waves"}});
  nc.add_variable("drift_force_body", {"heading", "omega", "drift_dof"}, body_drift,
                  {{"units", "N/m^2 (surge, sway), N m/m^2 (yaw)"}, {"long_name", "far-field mean drift of the floating body in body axes: surge, sway, yaw about G"}});
  nc.set_attribute("hydrodynamics_method", t.provider + ": " + t.method);

  // Natural periods in water from the computed added mass, against Table 2's measured values for the paper's structure.
  const auto periods = natural_periods(t);
  const std::map<std::string, double> measured = {{"heave", hydro::nagasaki1982::measured_heave_period},
                                                  {"pitch", hydro::nagasaki1982::measured_pitch_period}};
  const bool paper = c.name.find("Nagasaki 1982") != std::string::npos;
  nlohmann::json json_periods = nlohmann::json::object();
  std::vector<std::vector<std::string>> period_table;
  for (const auto& p : periods) {
    json_periods["natural_period_" + p.mode] = std::isfinite(p.period) ? nlohmann::json(p.period) : nlohmann::json(nullptr);
    json_periods["added_mass_" + p.mode] = p.added_mass;
    json_periods["mass_" + p.mode] = p.mass;
    json_periods["stiffness_" + p.mode] = p.stiffness;
    json_periods["within_grid_" + p.mode] = p.within_grid;
    std::vector<std::string> row = {p.mode, std::isfinite(p.period) ? format_g(p.period, 4) : std::string("no restoring"),
                                    format_g(p.mass, 4), format_g(p.added_mass, 4), format_g(p.stiffness, 4)};
    const auto m = measured.find(p.mode);
    if (paper && m != measured.end() && std::isfinite(p.period)) {
      json_periods["measured_natural_period_" + p.mode] = m->second;
      row.push_back(format_g(m->second, 3));
      row.push_back(format_g(p.period - m->second, 3) + " s (" + format_g(100.0 * (p.period - m->second) / m->second, 3) + " %)");
    } else {
      row.push_back("-");
      row.push_back("-");
    }
    if (!p.within_grid) row.front() += " (outside the grid: A at its end)";
    period_table.push_back(std::move(row));
  }

  // Figures: |RAO| of heave, roll, pitch at head and beam seas, and the drift coefficient.
  std::vector<FigurePanel> rao_panels;
  for (const std::size_t j : {0, 2, 3, 4}) {
    FigurePanel panel{t.headings.front().dofs[j] + " RAO [" + t.headings.front().units[j] + "]", "period [s]", "|RAO|", {}, false};
    for (const auto& h : t.headings)
      if (is_beam(h.heading) || is_head_or_following(h.heading)) {
        std::vector<double> y;
        for (std::size_t k = 0; k < nf; ++k) y.push_back(std::abs(h.rao[j][k]));
        panel.series.push_back({format_g(h.heading * rad_to_deg, 4) + " deg", period, y});
      }
    rao_panels.push_back(std::move(panel));
  }
  out.figures.push_back({"raos.png", rao_panels, {}});
  FigurePanel drift_panel{"Mean drift coefficient C = D / (n rho g l) [-], l the width across the waves", "period [s]", "C [-]", {}, false};
  for (const auto& h : t.headings)
    if (is_beam(h.heading) || is_head_or_following(h.heading))
      drift_panel.series.push_back({format_g(h.heading * rad_to_deg, 4) + " deg", period, h.drift_coefficient});
  out.figures.push_back({"drift_coefficients.png", {drift_panel}, {}});

  // Summary.
  std::string md = "Provider `" + t.provider + "`: " + t.method + ". " + std::to_string(nh) + " headings (" +
                   format_g(t.headings.front().heading * rad_to_deg, 4) + " to " + format_g(t.headings.back().heading * rad_to_deg, 4) +
                   " deg), " + std::to_string(nf) + " frequencies (" + format_g(period.back(), 4) + " to " + format_g(period.front(), 4) +
                   " s), six dofs; mass properties from the hydrostatics (yaw inertia taken as I_roll + I_pitch), restoring from the "
                   "mesh's waterplane. Every heading, dof and frequency in `hydrodynamics.csv` and `results.nc`. ";
  md += strip_note.empty() ? "The 2-D strip (Nagasaki's method) at the head, beam and following headings is beside it in "
                             "`hydrodynamics_strip.csv`.\n\n"
                           : "The 2-D strip is not beside it: " + strip_note + ".\n\n";
  md += "Natural periods in water, T = 2 pi sqrt((M + A(T)) / C), from the computed added mass" +
        std::string(paper ? ", against the model tests' measured periods (Nagasaki 1982, Table 2, at full scale):\n\n" : ":\n\n");
  md += markdown_table({"mode", "T_n [s]", "M [kg or kg m^2]", "A(T_n) [kg or kg m^2]", "C [N/m or N m/rad]", "measured [s]", "difference"},
                       period_table);
  if (t.provider == "bem" && (c.hydrodynamics.deep_water || c.environment.is_deep()))
    md += "\nThe panel solver ran in **deep water**" +
          std::string(c.environment.is_deep() ? "" : " (hydrodynamics.deep_water = true; the case's depth is " + format_g(c.environment.depth, 4) +
                                                         " m)") + ".\n";
  md += "\n";
  std::vector<std::vector<std::string>> table;
  for (const std::size_t k : summary_rows(period))
    for (const auto& h : t.headings)
      if (is_beam(h.heading) || is_head_or_following(h.heading))
        table.push_back({format_g(period[k], 4), format_g(h.heading * rad_to_deg, 4), format_g(std::abs(h.rao[0][k]), 4),
                         format_g(std::abs(h.rao[1][k]), 4), format_g(std::abs(h.rao[2][k]), 4), format_g(std::abs(h.rao[3][k]), 4),
                         format_g(std::abs(h.rao[4][k]), 4), format_g(h.drift_force[k] / 1e3, 4)});
  md += markdown_table({"period [s]", "heading [deg]", "surge [m/m]", "sway [m/m]", "heave [m/m]", "roll [rad/m]", "pitch [rad/m]",
                        "drift force D [kN/m^2]"},
                       table);
  out.summary_markdown = md;

  nlohmann::json headings = nlohmann::json::array();
  for (const auto& h : t.headings) headings.push_back({{"heading_deg", h.heading * rad_to_deg}, {"dofs", h.dofs}, {"units", h.units}});
  nlohmann::json json = {{"method", t.provider + ": " + t.method},
                         {"provider", t.provider},
                         {"headings", headings},
                         {"dofs", t.headings.front().dofs},
                         {"period", period},
                         {"omega", t.omega},
                         {"natural_periods", json_periods},
                         {"strip_beside", strip_note.empty() ? nlohmann::json("hydrodynamics_strip.csv") : nlohmann::json(strip_note)},
                         {"units", {{"period", "s"}, {"omega", "rad/s"}, {"natural_periods", "s (periods), kg or kg m^2 (added mass)"}}},
                         {"files", out.files}};
  for (const auto& [key, value] : json_periods.items()) json[key] = value;
  out.json = json.dump(2);
  context.hydrodynamics = std::make_shared<const HydrodynamicTables>(std::move(t));
  return out;
}

}  // namespace

HydrodynamicTables strip_hydrodynamics(const Case& c) { return compute_strip(c).tables; }

namespace detail {
std::string strip_skip_reason(const Case& c) {
  if (c.environment.is_deep()) return "the region-matching solver needs a finite depth ([environment] depth_m)";
  for (double h : c.seas.headings)
    if (!is_beam(h) && !is_head_or_following(h))
      return "the 2-D strip method applies in head, beam and following seas only (headings 0, 90, 180 deg); the case "
             "gives " + format_g(h * rad_to_deg, 4) + " deg";
  return {};
}
void validate_strip(const Case& c) { check_strip(c); }

StagePtr make_hydrodynamics_stage() { return std::make_unique<HydrodynamicsStage>(); }
}  // namespace detail

}  // namespace nami::workflow
