// The panel method's results in capytaine's layout (include/nami/io/bem_results.hpp).
#include "nami/io/bem_results.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "nami/core/check.hpp"

namespace nami::io {

namespace {

struct Variable {
  std::string name, units, description;
  std::vector<std::string> dims;
  std::vector<double> values;  ///< row-major over dims
};

// (omega, wave_direction, dof, complex) from one matrix (wave_direction, dof) per frequency.
std::vector<double> per_heading(const bem::BemResults& r, Eigen::MatrixXcd bem::FrequencyResult::*field) {
  std::vector<double> v;
  for (const auto& f : r.frequencies) {
    const auto& m = f.*field;
    for (Eigen::Index h = 0; h < static_cast<Eigen::Index>(r.wave_directions.size()); ++h)
      for (int j = 0; j < 6; ++j) {
        const auto z = m.rows() > h ? m(h, j) : std::complex<double>(NAN, NAN);
        v.push_back(z.real());
        v.push_back(z.imag());
      }
  }
  return v;
}

std::vector<double> per_mode(const bem::BemResults& r, bem::Matrix6d bem::FrequencyResult::*field) {
  std::vector<double> v;
  for (const auto& f : r.frequencies)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) v.push_back((f.*field)(i, j));
  return v;
}

// (omega, wave_direction, drift_dof) from one (wave direction, 3) matrix per frequency; NaN (JSON null) where the
// frequency has none (omega = 0 and inf, where the far-field drift is not computed).
std::vector<double> per_drift_dof(const bem::BemResults& r, Eigen::MatrixXd bem::FrequencyResult::*field) {
  std::vector<double> v;
  for (const auto& f : r.frequencies) {
    const auto& m = f.*field;
    for (Eigen::Index h = 0; h < static_cast<Eigen::Index>(r.wave_directions.size()); ++h)
      for (int j = 0; j < 3; ++j) v.push_back(m.rows() > h ? m(h, j) : NAN);
  }
  return v;
}

// (omega, wave_direction, influenced_dof) from one (wave direction, 6) matrix per frequency; NaN where none.
std::vector<double> per_heading_dof(const bem::BemResults& r, Eigen::MatrixXd bem::FrequencyResult::*field) {
  std::vector<double> v;
  for (const auto& f : r.frequencies) {
    const auto& m = f.*field;
    for (Eigen::Index h = 0; h < static_cast<Eigen::Index>(r.wave_directions.size()); ++h)
      for (int j = 0; j < 6; ++j) v.push_back(m.rows() > h ? m(h, j) : NAN);
  }
  return v;
}

bool has_field(const bem::BemResults& r, Eigen::MatrixXd bem::FrequencyResult::*field) {
  for (const auto& f : r.frequencies)
    if ((f.*field).size() > 0) return true;
  return false;
}

bool has_raos(const bem::BemResults& r) {
  for (const auto& f : r.frequencies)
    if (f.raos.size() > 0) return true;
  return false;
}

std::vector<Variable> variables(const bem::BemResults& r) {
  const std::vector<std::string> rad = {"omega", "radiating_dof", "influenced_dof"};
  const std::vector<std::string> exc = {"omega", "wave_direction", "influenced_dof", "complex"};
  const std::string force = "N/m (Surge, Sway, Heave), N m/m (Roll, Pitch, Yaw) per m of wave amplitude";
  std::vector<double> k, period;
  for (const auto& f : r.frequencies) {
    k.push_back(f.wavenumber);
    period.push_back(f.omega > 0 ? 2 * std::numbers::pi / f.omega : INFINITY);
  }
  std::vector<Variable> v = {
      {"wavenumber", "rad/m", "propagating wavenumber k0", {"omega"}, k},
      {"period", "s", "2 pi / omega", {"omega"}, period},
      {"added_mass", "kg, kg m, kg m^2", "A(radiating_dof, influenced_dof) about the rotation centre", rad, per_mode(r, &bem::FrequencyResult::added_mass)},
      {"radiation_damping", "kg/s, kg m/s, kg m^2/s", "B(radiating_dof, influenced_dof)", rad,
       per_mode(r, &bem::FrequencyResult::radiation_damping)},
      {"excitation_force", force, "Froude-Krylov plus diffraction, pressure integration", exc,
       per_heading(r, &bem::FrequencyResult::excitation)},
      {"diffraction_force", force, "diffracted-wave pressure", exc, per_heading(r, &bem::FrequencyResult::diffraction)},
      {"Froude_Krylov_force", force, "incident-wave pressure", exc, per_heading(r, &bem::FrequencyResult::froude_krylov)},
      {"Haskind_excitation_force", force, "excitation force from the radiation potentials (Haskind relation)", exc,
       per_heading(r, &bem::FrequencyResult::excitation_haskind)},
  };
  const std::vector<std::string> drift = {"omega", "wave_direction", "drift_dof"};
  const std::string drift_units = "N/m^2 (Surge, Sway), N m/m^2 (Yaw) per m^2 of wave amplitude squared";
  v.push_back({"drift_force_fixed", drift_units,
               "far-field (Kochin, Maruo/Newman) mean drift of the body held fixed; yaw about the rotation centre's vertical axis; "
               "null at omega = 0 and inf", drift, per_drift_dof(r, &bem::FrequencyResult::drift_force_fixed)});
  if (has_raos(r))
    v.push_back({"drift_force", drift_units,
                 "far-field (Kochin, Maruo/Newman) mean drift of the freely floating body (with raos); yaw about the rotation "
                 "centre's vertical axis; null at omega = 0 and inf", drift, per_drift_dof(r, &bem::FrequencyResult::drift_force)});
  const std::vector<std::string> near = {"omega", "wave_direction", "influenced_dof"};
  const std::string near_units = "N/m^2 (Surge, Sway, Heave), N m/m^2 (Roll, Pitch, Yaw) per m^2 of wave amplitude squared";
  if (has_field(r, &bem::FrequencyResult::drift_force_near_field_fixed))
    v.push_back({"drift_force_near_field_fixed", near_units,
                 "near-field (pressure integration, Pinkster) mean drift of the body held fixed, moments about the rotation centre; "
                 "null at omega = 0 and inf", near, per_heading_dof(r, &bem::FrequencyResult::drift_force_near_field_fixed)});
  if (has_field(r, &bem::FrequencyResult::drift_force_near_field))
    v.push_back({"drift_force_near_field", near_units,
                 "near-field (pressure integration, Pinkster) mean drift of the freely floating body (with raos), moments about "
                 "the rotation centre; null at omega = 0 and inf", near, per_heading_dof(r, &bem::FrequencyResult::drift_force_near_field)});
  if (has_raos(r))
    v.push_back({"raos", "m/m (Surge, Sway, Heave), rad/m (Roll, Pitch, Yaw)", "motions of the freely floating body per unit wave amplitude",
                 {"omega", "wave_direction", "radiating_dof", "complex"}, per_heading(r, &bem::FrequencyResult::raos)});
  return v;
}

std::map<std::string, std::size_t> sizes(const bem::BemResults& r) {
  return {{"omega", r.omega.size()}, {"wave_direction", r.wave_directions.size()}, {"radiating_dof", 6}, {"influenced_dof", 6}, {"drift_dof", 3}, {"complex", 2}};
}

std::map<std::string, std::string> attributes(const bem::BemResults& r, const BemAttributes& extra) {
  const auto& c = r.options.rotation_centre;
  std::map<std::string, std::string> a = {
      {"title", "nami hydro bem: 3-D panel method (constant-panel sources)"},
      {"convention", "complex amplitudes X of x(t) = Re{X exp(-i omega t)} (capytaine); complex dimension = (re, im); "
                     "wave_direction: going-to, counter-clockwise from +x [rad]"},
      {"frame", "x, y horizontal, z up, z = 0 the mean free surface"},
      {"water_depth_m", check::format_number(r.environment.depth)},
      {"g_m_s2", check::format_number(r.environment.g)},
      {"rho_kg_m3", check::format_number(r.environment.rho)},
      {"rotation_center_m", check::format_number(c.x()) + ", " + check::format_number(c.y()) + ", " + check::format_number(c.z())},
      {"panels", std::to_string(r.panels)},
      {"lid", std::string(bem::to_string(r.options.lid))},
  };
  std::string lid_panels;
  for (const auto& f : r.frequencies) lid_panels += (lid_panels.empty() ? "" : ", ") + std::to_string(f.lid_panels);
  a["lid_panels_per_omega"] = lid_panels;
  a["self_term"] = r.frequencies.empty() ? std::string(bem::to_string(r.options.self_term)) : std::string(bem::to_string(r.frequencies.front().self_term));
  if (r.options.hull_flow) {  // the velocity on the hull behind the near-field drift (bem::HullVelocity)
    a["hull_velocity"] = std::string(bem::to_string(r.options.hull_velocity));
    for (const auto& f : r.frequencies)  // the method used, at the first frequency with the flow (not omega = 0, inf)
      if (f.hull_velocity.size() > 0) {
        a["hull_velocity"] = std::string(bem::to_string(f.hull_velocity_method));
        break;
      }
  }
  for (const auto& [k, v] : extra) a[k] = v;
  return a;
}

nlohmann::json nested(const std::vector<double>& values, const std::vector<std::size_t>& shape, std::size_t& offset, std::size_t level) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < shape[level]; ++i) {
    if (level + 1 == shape.size()) {
      const double x = values[offset++];
      out.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
    } else {
      out.push_back(nested(values, shape, offset, level + 1));
    }
  }
  return out;
}

std::vector<std::string> dofs() { return {bem::dof_names.begin(), bem::dof_names.end()}; }
std::vector<std::string> drift_dofs() { return {"Surge", "Sway", "Yaw"}; }

}  // namespace

NetcdfDataset bem_netcdf_dataset(const bem::BemResults& r, const BemAttributes& extra) {
  NetcdfDataset nc;
  for (const auto& [name, size] : sizes(r)) nc.add_dimension(name, size);
  nc.add_variable("omega", {"omega"}, r.omega, {{"units", "rad/s"}});
  nc.add_variable("wave_direction", {"wave_direction"}, r.wave_directions, {{"units", "rad"}});
  nc.add_string_variable("radiating_dof", "radiating_dof", dofs());
  nc.add_string_variable("influenced_dof", "influenced_dof", dofs());
  nc.add_string_variable("drift_dof", "drift_dof", drift_dofs());
  nc.add_string_variable("complex", "complex", {"re", "im"});
  for (const auto& v : variables(r)) nc.add_variable(v.name, v.dims, v.values, {{"units", v.units}, {"description", v.description}});
  for (const auto& [k, value] : attributes(r, extra)) nc.set_attribute(k, value);
  return nc;
}

std::string bem_json(const bem::BemResults& r, const BemAttributes& extra) {
  const auto s = sizes(r);
  std::vector<nlohmann::json> omega;
  for (double w : r.omega) omega.push_back(std::isfinite(w) ? nlohmann::json(w) : nlohmann::json(nullptr));
  nlohmann::json coords = {
      {"omega", {{"dims", {"omega"}}, {"data", omega}, {"attrs", {{"units", "rad/s"}}}}},
      {"wave_direction", {{"dims", {"wave_direction"}}, {"data", r.wave_directions}, {"attrs", {{"units", "rad"}}}}},
      {"radiating_dof", {{"dims", {"radiating_dof"}}, {"data", dofs()}}},
      {"influenced_dof", {{"dims", {"influenced_dof"}}, {"data", dofs()}}},
      {"drift_dof", {{"dims", {"drift_dof"}}, {"data", drift_dofs()}}},
      {"complex", {{"dims", {"complex"}}, {"data", {"re", "im"}}}},
  };
  nlohmann::json vars = nlohmann::json::object();
  for (const auto& v : variables(r)) {
    std::vector<std::size_t> shape;
    for (const auto& d : v.dims) shape.push_back(s.at(d));
    std::size_t offset = 0;
    vars[v.name] = {{"dims", v.dims}, {"data", nested(v.values, shape, offset, 0)}, {"attrs", {{"units", v.units}, {"description", v.description}}}};
  }
  return nlohmann::json{{"coords", coords}, {"data_vars", vars}, {"attrs", attributes(r, extra)}}.dump(1) + "\n";
}

std::string bem_csv(const bem::BemResults& r) {
  std::string text =
      "# nami hydro bem: 3-D panel method. Units: A [kg, kg m^2], B [kg/s, kg m^2/s] (diagonal of the dof), forces per unit wave\n"
      "# amplitude [N/m, N m/m], raos [m/m, rad/m]; phases [deg] of Re{X exp(-i omega t)}; wave_direction going-to from +x [deg].\n"
      "omega_rad_s,wave_direction_deg,dof,added_mass,radiation_damping,excitation_abs,excitation_phase_deg,"
      "Froude_Krylov_abs,diffraction_abs,Haskind_abs,rao_abs,rao_phase_deg\n";
  auto num = [](double x) { return check::format_number(x); };
  const double deg = 180.0 / std::numbers::pi;
  for (const auto& f : r.frequencies) {
    const std::size_t headings = std::max<std::size_t>(1, r.wave_directions.size());
    for (std::size_t h = 0; h < headings; ++h)
      for (int j = 0; j < 6; ++j) {
        const bool wave = h < r.wave_directions.size() && f.excitation.rows() > static_cast<Eigen::Index>(h);
        const auto row = static_cast<Eigen::Index>(h);
        auto at = [&](const Eigen::MatrixXcd& m) { return wave && m.rows() > row ? m(row, j) : std::complex<double>(NAN, NAN); };
        text += num(f.omega) + "," + (h < r.wave_directions.size() ? num(r.wave_directions[h] * deg) : "") + "," + bem::dof_names[j] + "," +
                num(f.added_mass(j, j)) + "," + num(f.radiation_damping(j, j)) + "," + num(std::abs(at(f.excitation))) + "," +
                num(std::arg(at(f.excitation)) * deg) + "," + num(std::abs(at(f.froude_krylov))) + "," + num(std::abs(at(f.diffraction))) +
                "," + num(std::abs(at(f.excitation_haskind))) + "," + num(std::abs(at(f.raos))) + "," + num(std::arg(at(f.raos)) * deg) + "\n";
      }
  }
  return text;
}

}  // namespace nami::io
