// nami.hydro: the region-matching solver of the 2-D floating rectangle (thin bindings).
#include <nanobind/stl/array.h>
#include <nanobind/stl/complex.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <complex>
#include <limits>

#include "common.hpp"
#include "nami/core/error.hpp"
#include "nami/hydro/drift_force.hpp"
#include "nami/hydro/model_test.hpp"
#include "nami/hydro/motions.hpp"
#include "nami/hydro/nagasaki1982.hpp"
#include "nami/hydro/rectangle.hpp"
#include "nami/hydro/rectangle_dataset.hpp"
#include "nami/hydro/section5_models.hpp"
#include "nami/hydro/truncated_cylinder.hpp"

namespace nami::python {

namespace bind_hydro_helpers {
using namespace nami::hydro;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Array matrix3(const Matrix3& m) {
  std::vector<double> v;
  for (const auto& row : m) v.insert(v.end(), row.begin(), row.end());
  return to_numpy(std::move(v), {3, 3});
}

ComplexArray forces(const std::array<ComplexVector3, 2>& f) {
  std::vector<std::complex<double>> v;
  for (const auto& row : f) v.insert(v.end(), row.begin(), row.end());
  return to_numpy(std::move(v), {2, 3});
}

Matrix3 matrix_from(nb::handle value, const char* name) {
  Matrix3 m{};
  if (value.is_none()) return m;
  const auto v = to_vector(value);
  if (v.size() != 9) throw nami::InvalidArgument(std::string(name) + " must be a 3 x 3 matrix (9 values), got " + std::to_string(v.size()));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] = v[static_cast<std::size_t>(3 * i + j)];
  return m;
}

BodyProperties properties(double mass, double kg, double gyradius, double height, double cog_x, nb::handle mooring, nb::handle damping) {
  BodyProperties p;
  p.mass = mass;
  p.kg = kg;
  p.gyradius = gyradius;
  p.height = height;
  p.cog_x = cog_x;
  p.mooring = matrix_from(mooring, "mooring");
  p.external_damping = matrix_from(damping, "external_damping");
  return p;
}

nb::dict convergence_dict(const ConvergenceSummary& c) {
  nb::dict d;
  d["method"] = std::string(to_string(c.method));
  d["converged"] = c.converged;
  d["modes"] = c.modes;
  d["exterior_terms"] = c.exterior_terms;
  d["estimate"] = c.estimate;
  d["note"] = c.note;
  return d;
}

Problem problem_from(const std::string& kind, int index) {
  if (kind == "radiation") return Problem::radiating(index);
  if (kind == "diffraction") return Problem::diffracting(index);
  throw nami::InvalidArgument("problem [-] must be radiation or diffraction, got " + kind);
}

const char* property_doc =
    "mass [kg/m] (NaN: the displaced mass, freely floating), kg [m] above the keel (NaN: height/2), gyradius [m] about "
    "the centre of gravity (NaN: uniform body), height [m] of the uniform body (NaN: the draft), cog_x [m], mooring and "
    "external_damping: 3 x 3 matrices about the reference point [N/m/m ..., N s/m/m ...] (None: zero).";
}  // namespace bind_hydro_helpers

void bind_hydro(nb::module_& m) {
  using namespace bind_hydro_helpers;
  nb::class_<FrequencyResult>(m, "FrequencyResult",
                              "Radiation and diffraction of the section at one frequency, per unit length, capytaine's "
                              "convention Re{X exp(-i omega t)}, dofs Surge, Heave, Pitch about the reference point, wave "
                              "directions beta = 0 (towards +x) and pi.")
      .def_prop_ro("omega", [](const FrequencyResult& r) { return r.omega; }, "angular frequency [rad/s]")
      .def_prop_ro("wavenumber", [](const FrequencyResult& r) { return r.wavenumber; }, "k0 [rad/m]")
      .def_prop_ro("added_mass", [](const FrequencyResult& r) { return nb::cast(matrix3(r.added_mass)); },
                   "A[i, j] [kg/m, kg m/m, kg m^2/m]: force i from acceleration of mode j")
      .def_prop_ro("radiation_damping", [](const FrequencyResult& r) { return nb::cast(matrix3(r.radiation_damping)); }, "B[i, j] [kg/s/m, ...]")
      .def_prop_ro("excitation_force", [](const FrequencyResult& r) { return nb::cast(forces(r.excitation)); },
                   "F[direction, i] per unit wave amplitude [N/m/m, N m/m/m] by pressure integration (direction 0: beta = 0, 1: pi)")
      .def_prop_ro("haskind_excitation_force", [](const FrequencyResult& r) { return nb::cast(forces(r.haskind_excitation)); },
                   "the same by the Haskind relation")
      .def_prop_ro("Froude_Krylov_force", [](const FrequencyResult& r) { return nb::cast(forces(r.froude_krylov)); }, "incident-wave part")
      .def_prop_ro("diffraction_force", [](const FrequencyResult& r) { return nb::cast(forces(r.diffraction)); }, "excitation minus Froude-Krylov")
      .def_prop_ro("reflection", [](const FrequencyResult& r) { return r.reflection; },
                   "fixed body: reflected amplitude per incident amplitude, referenced to x = 0 [-]")
      .def_prop_ro("transmission", [](const FrequencyResult& r) { return r.transmission; }, "fixed body: transmitted amplitude [-]")
      .def_prop_ro("radiated_plus",
                   [](const FrequencyResult& r) {
                     return nb::cast(to_numpy(std::vector<std::complex<double>>(r.radiated_plus.begin(), r.radiated_plus.end()), {3}));
                   },
                   "wave elevation radiated towards +x per unit motion amplitude of each mode [m/m, m/rad], at x = 0")
      .def_prop_ro("radiated_minus",
                   [](const FrequencyResult& r) {
                     return nb::cast(to_numpy(std::vector<std::complex<double>>(r.radiated_minus.begin(), r.radiated_minus.end()), {3}));
                   },
                   "towards -x")
      .def_prop_ro("convergence", [](const FrequencyResult& r) { return convergence_dict(r.convergence); },
                   "dict: method, converged, modes, exterior_terms, estimate, note")
      .def(
          "potential",
          [](const FrequencyResult& r, const std::string& problem, int index, double x, double y) {
            return potential(r, problem_from(problem, index), x, y);
          },
          "problem"_a, "index"_a, "x"_a, "y"_a,
          "Velocity potential [m^2/s] at (x, y) [m] of problem 'radiation' (index = dof, per unit velocity) or "
          "'diffraction' (index = wave direction 0 or 1, per unit wave amplitude). Pressure = 1j omega rho phi.")
      .def(
          "side_vertical_velocity",
          [](const FrequencyResult& r, const std::string& problem, int index, double x, double y) {
            return side_vertical_velocity(r, problem_from(problem, index), x, y);
          },
          "problem"_a, "index"_a, "x"_a, "y"_a, "d phi/dy [m/s] on a side x = +-b, -d < y <= 0.")
      .def(
          "drift_force_near_field",
          [](const FrequencyResult& r, int direction, int points) { return drift_force_near_field(r, direction, points); },
          "wave_direction"_a = 0, "points"_a = 40,
          "Fixed body: mean drift force [N/m per m^2] along +x by integrating the mean pressure over the sides.");

  nb::class_<RectangleSolver>(m, "RectangleSolver",
                              "Region-matching solver of a floating rectangle (half beam b, draft d) in water of depth h "
                              "(Nagasaki 1982 section 6; Galerkin matching with edge functions by default).")
      .def(
          "__init__",
          [](RectangleSolver* self, double half_beam, double draft, double depth, double g, double rho, double reference_x,
             double reference_y, const std::string& method, int modes, double tolerance, int max_modes, int exterior_terms) {
            SolverOptions o;
            o.method = matching_method_from_string(method);
            o.modes = modes;
            o.tolerance = tolerance;
            o.max_modes = max_modes;
            o.exterior_terms = exterior_terms;
            new (self) RectangleSolver(Rectangle{half_beam, draft, reference_x, reference_y}, Environment{g, rho, depth}, o);
          },
          "half_beam"_a, "draft"_a, "depth"_a, "g"_a = standard_gravity, "rho"_a = sea_water_density, "reference_x"_a = 0.0,
          "reference_y"_a = 0.0, "method"_a = "galerkin", "modes"_a = 0, "tolerance"_a = 1e-6, "max_modes"_a = 0,
          "exterior_terms"_a = 0,
          "half_beam, draft, depth [m] (0 < draft < depth); g [m/s^2]; rho [kg/m^3]; reference_x, reference_y [m]: the "
          "rotation centre (y up, 0 on the still water line); method galerkin | classical; modes (0: automatic to the "
          "relative tolerance), max_modes and exterior_terms (0: defaults).")
      .def("solve", [](const RectangleSolver& s, double omega) { return s.solve(omega); }, "omega"_a,
           "The FrequencyResult at omega [rad/s] > 0.")
      .def(
          "sweep",
          [](const RectangleSolver& s, nb::handle omega, double mass, double kg, double gyradius, double height, double cog_x,
             nb::handle mooring, nb::handle damping, bool near_field, nb::handle points) {
            const auto w = to_vector(omega);
            std::vector<std::array<double, 2>> pts;
            if (!points.is_none()) {
              const auto flat = to_vector(points);
              if (flat.size() % 2 != 0) throw nami::InvalidArgument("points [m] must be (x, y) pairs");
              for (std::size_t i = 0; i < flat.size(); i += 2) pts.push_back({flat[i], flat[i + 1]});
            }
            const auto ds = solve_dataset(s, w, properties(mass, kg, gyradius, height, cog_x, mooring, damping), near_field, pts);
            const std::size_t n = w.size();
            nb::dict d;
            d["omega"] = to_numpy(ds.omega);
            d["wavenumber"] = to_numpy(ds.wavenumber);
            d["wave_direction"] = to_numpy(ds.wave_direction);
            d["dofs"] = ds.dofs;
            d["added_mass"] = to_numpy(ds.added_mass, {n, 3, 3});
            d["radiation_damping"] = to_numpy(ds.radiation_damping, {n, 3, 3});
            d["excitation_force"] = to_numpy(ds.excitation_force, {n, 2, 3});
            d["Haskind_excitation_force"] = to_numpy(ds.haskind_excitation_force, {n, 2, 3});
            d["diffraction_force"] = to_numpy(ds.diffraction_force, {n, 2, 3});
            d["Froude_Krylov_force"] = to_numpy(ds.Froude_Krylov_force, {n, 2, 3});
            d["reflection"] = to_numpy(ds.reflection, {n, 2});
            d["transmission"] = to_numpy(ds.transmission, {n, 2});
            d["raos"] = to_numpy(ds.raos, {n, 2, 3});
            d["total_reflection"] = to_numpy(ds.total_reflection, {n, 2});
            d["total_transmission"] = to_numpy(ds.total_transmission, {n, 2});
            d["drift_force"] = to_numpy(ds.drift_force, {n, 2});
            d["drift_force_fixed"] = to_numpy(ds.drift_force_fixed, {n, 2});
            if (near_field) d["drift_force_near_field"] = to_numpy(ds.drift_force_near_field, {n, 2});
            d["drift_coefficient_CT"] = to_numpy(ds.drift_coefficient_CT);
            if (!pts.empty()) {
              d["points"] = to_numpy(to_vector(points), {pts.size(), 2});
              d["pressure"] = to_numpy(ds.pressure, {n, 2, pts.size()});
              d["pressure_fixed"] = to_numpy(ds.pressure_fixed, {n, 2, pts.size()});
              d["free_surface_elevation"] = to_numpy(ds.free_surface_elevation, {n, 2, pts.size()});
            }
            nb::list conv;
            for (const auto& c : ds.convergence) conv.append(convergence_dict(c));
            d["convergence"] = conv;
            nb::dict attrs;
            attrs["half_beam"] = ds.body.half_beam;
            attrs["draft"] = ds.body.draft;
            attrs["depth"] = ds.environment.depth;
            attrs["g"] = ds.environment.g;
            attrs["rho"] = ds.environment.rho;
            attrs["rotation_center"] = std::array<double, 2>{ds.body.reference_x, ds.body.reference_y};
            attrs["mass"] = ds.mass_properties.mass;
            attrs["center_of_mass"] = std::array<double, 2>{ds.mass_properties.cog_x, ds.mass_properties.cog_y};
            attrs["inertia"] = ds.mass_properties.inertia;
            attrs["method"] = std::string(to_string(ds.options.method));
            d["attrs"] = attrs;
            return d;
          },
          "omega"_a, "mass"_a = nan, "kg"_a = nan, "gyradius"_a = nan, "height"_a = nan, "cog_x"_a = 0.0, "mooring"_a = nb::none(),
          "external_damping"_a = nb::none(), "near_field"_a = false, "points"_a = nb::none(),
          "Solve every omega [rad/s]: a dict of numpy arrays in capytaine's layout (added_mass[omega, radiating_dof, "
          "influenced_dof], excitation_force[omega, wave_direction, influenced_dof], raos[omega, wave_direction, "
          "radiating_dof], reflection, transmission, total_reflection, total_transmission, drift_force [N/m per m^2], "
          "...). Body: see motions(). near_field adds the pressure-integrated drift of the fixed body; points: (x, y) "
          "pairs [m] for pressure [Pa/m] of the floating and the fixed body. nami.hydro.to_xarray makes an xarray Dataset.")
      .def_prop_ro("half_beam", [](const RectangleSolver& s) { return s.body().half_beam; }, "b [m]")
      .def_prop_ro("draft", [](const RectangleSolver& s) { return s.body().draft; }, "d [m]")
      .def_prop_ro("depth", [](const RectangleSolver& s) { return s.environment().depth; }, "h [m]");

  m.def(
      "motions",
      [](const FrequencyResult& r, const RectangleSolver& s, double mass, double kg, double gyradius, double height, double cog_x,
         nb::handle mooring, nb::handle damping) {
        const auto out = motions(r, s.body(), s.environment(), properties(mass, kg, gyradius, height, cog_x, mooring, damping));
        nb::dict d;
        d["raos"] = forces(out.rao);
        d["total_reflection"] = to_numpy(std::vector<std::complex<double>>(out.reflection.begin(), out.reflection.end()), {2});
        d["total_transmission"] = to_numpy(std::vector<std::complex<double>>(out.transmission.begin(), out.transmission.end()), {2});
        d["mass_matrix"] = matrix3(out.mass);
        d["hydrostatic_stiffness"] = matrix3(out.hydrostatic);
        return d;
      },
      "result"_a, "solver"_a, "mass"_a = nan, "kg"_a = nan, "gyradius"_a = nan, "height"_a = nan, "cog_x"_a = 0.0,
      "mooring"_a = nb::none(), "external_damping"_a = nb::none(),
      (std::string("Free motions: raos[direction, dof] per unit wave amplitude [m/m, rad/m], the floating body's total "
                   "reflection and transmission, the mass matrix and hydrostatic restoring used. ") +
       property_doc)
          .c_str());
  m.def(
      "drift_force_far_field",
      [](std::complex<double> R, std::complex<double> T, double k, double depth, double g, double rho) {
        return drift_force_far_field(R, T, k, Environment{g, rho, depth});
      },
      "reflection"_a, "transmission"_a, "wavenumber"_a, "depth"_a, "g"_a = standard_gravity, "rho"_a = sea_water_density,
      "(1/2) rho g n (1 + |R|^2 - |T|^2) [N/m per m^2], n = (1 + 2kh/sinh 2kh)/2 (Nagasaki eq. 3.1/3.6; Maruo in deep water).");
  m.def("phase_difference_coefficient", &phase_difference_coefficient, "eps_y"_a, "eps_x"_a,
        "C_T = cos^2(eps_y - eps_x) [-] of the heave and surge phases [rad] (Nagasaki eq. 6.51).");
  m.def(
      "paper_row",
      [](const FrequencyResult& r, const RectangleSolver& s, const std::string& relations) {
        const auto rel = relations == "paper" ? section5::Relations::paper_deep_water : section5::Relations::solver;
        if (relations != "paper" && relations != "solver") throw nami::InvalidArgument("relations [-] must be solver or paper, got " + relations);
        const auto p = section5::paper_row(r, s.body(), s.environment(), {}, rel);
        nb::dict d;
        d["kappa_A"] = p.kappa_A;
        d["T"] = p.period;
        d["omega"] = p.omega;
        d["m_H"] = p.m_H;
        d["m_S"] = p.m_S;
        d["N_H"] = p.N_H;
        d["N_S"] = p.N_S;
        d["eps_H"] = p.eps_H;
        d["eps_S"] = p.eps_S;
        d["eps_y_deg"] = p.eps_y_deg;
        d["eps_x_deg"] = p.eps_x_deg;
        d["C_T"] = p.C_T;
        d["C_T_coupled"] = p.C_T_coupled;
        return d;
      },
      "result"_a, "solver"_a, "relations"_a = "solver",
      "One row of Nagasaki's Tables 5-6: kappa_A = omega^2 B/(2g), T [s], omega [rad/s], m_H = A22/(rho 2bd), m_S, N_H = "
      "B22/(rho 2bd omega), N_S, eps_H, eps_S [rad] (force phases), eps_y, eps_x [deg] (1-DOF motion phases, eqs. 5.1-5.17, "
      "paper's e^{+i omega t} convention), C_T (eq. 6.51) and C_T of the coupled RAOs (uniform free body).");
  m.def(
      "nagasaki1982_case",
      [](int table) {
        const auto c = table == 5 ? nagasaki1982::head_sea() : table == 6 ? nagasaki1982::beam_sea() : nagasaki1982::head_sea();
        if (table != 5 && table != 6) (void)nagasaki1982::printed_table(table);  // throws InvalidArgument
        nb::dict d;
        d["name"] = c.name;
        d["half_beam"] = c.half_beam;
        d["draft"] = c.draft;
        d["depth"] = c.depth;
        d["g"] = c.g;
        d["rho"] = c.rho;
        d["kappa_A"] = to_numpy(nagasaki1982::kappa_grid());
        std::vector<double> v;
        for (const auto& r : nagasaki1982::printed_table(table))
          v.insert(v.end(), {r.kappa_A, r.period, r.omega, r.m_H, r.m_S, r.N_H, r.N_S, r.eps_H, r.eps_S, r.eps_y_deg, r.eps_x_deg, r.C_T});
        d["printed"] = to_numpy(v, {v.size() / 12, 12});
        d["printed_columns"] = std::vector<std::string>{"kappa_A", "T", "omega", "m_H", "m_S", "N_H", "N_S", "eps_H", "eps_S",
                                                        "eps_y_deg", "eps_x_deg", "C_T"};
        return d;
      },
      "table"_a = 5, "The paper's case of Table 5 (head sea, B = 1.30 m) or 6 (beam sea, B = 0.65 m) and its printed rows.");

  // Truncated vertical cylinder by eigenfunction matching (docs/theory/truncated_cylinder.md).
  auto vector3 = [](const ComplexVector3& x) { return nb::cast(to_numpy(std::vector<std::complex<double>>(x.begin(), x.end()), {3})); };
  nb::class_<CylinderResult>(m, "CylinderResult",
                             "Truncated cylinder at one frequency: capytaine's convention Re{X exp(-i omega t)}, dofs Surge, "
                             "Heave, Pitch (index 0, 1, 2) about (0, 0, reference_z), waves towards +x.")
      .def_prop_ro("omega", [](const CylinderResult& r) { return r.omega; }, "angular frequency [rad/s]")
      .def_prop_ro("wavenumber", [](const CylinderResult& r) { return r.wavenumber; }, "k0 [rad/m]")
      .def_prop_ro("modes", [](const CylinderResult& r) { return r.modes; }, "gap modes N used [-]")
      .def_prop_ro("added_mass", [](const CylinderResult& r) { return nb::cast(matrix3(r.added_mass)); },
                   "A[i, j] [kg, kg m, kg m^2]: force i from acceleration of mode j")
      .def_prop_ro("radiation_damping", [](const CylinderResult& r) { return nb::cast(matrix3(r.radiation_damping)); },
                   "B[i, j] [kg/s, kg m/s, kg m^2/s]")
      .def_prop_ro("excitation_force", [vector3](const CylinderResult& r) { return vector3(r.excitation); },
                   "X[i] per unit wave amplitude [N/m, N m/m], pressure integration, complex")
      .def_prop_ro("Froude_Krylov_force", [vector3](const CylinderResult& r) { return vector3(r.froude_krylov); }, "incident-wave part [N/m, N m/m]")
      .def_prop_ro("diffraction_force", [vector3](const CylinderResult& r) { return vector3(r.diffraction); }, "excitation minus Froude-Krylov [N/m, N m/m]")
      .def_prop_ro("radiated_amplitude", [vector3](const CylinderResult& r) { return vector3(r.radiated_amplitude); },
                   "far-field coefficient A_0 of each radiation problem [m^2/s per unit velocity]");
  nb::class_<TruncatedCylinderSolver>(m, "TruncatedCylinderSolver",
                                      "Floating truncated vertical cylinder (radius a, draft T) in water of finite depth h by "
                                      "eigenfunction matching (Yeung 1981 radiation, Garrett 1971 diffraction).")
      .def(
          "__init__",
          [](TruncatedCylinderSolver* self, double radius, double draft, double depth, double g, double rho, double reference_z, int modes,
             const std::string& matching, int edge_functions) {
            CylinderSolverOptions o;
            o.modes = modes;
            o.method = cylinder_matching_from_string(matching);
            o.edge_functions = edge_functions;
            new (self) TruncatedCylinderSolver(TruncatedCylinder{radius, draft, reference_z}, Environment{g, rho, depth}, o);
          },
          "radius"_a, "draft"_a, "depth"_a, "g"_a = standard_gravity, "rho"_a = sea_water_density, "reference_z"_a = 0.0, "modes"_a = 40,
          "matching"_a = "galerkin", "edge_functions"_a = 8,
          "radius a [m] > 0, draft T [m] in (0, depth), depth h [m] finite, g [m/s^2], rho [kg/m^3], reference_z [m] (z of the "
          "rotation centre, z up, 0 at the still water line), modes: gap modes N [-] (1..4000 galerkin, 1..400 classical), "
          "matching: 'galerkin' (edge functions, default) or 'classical', edge_functions: P [-] in [1, 16] (galerkin). "
          "Raises nami.InvalidArgument.")
      .def("solve", [](const TruncatedCylinderSolver& s, double omega) { return s.solve(omega); }, "omega"_a,
           "The solution at omega [rad/s] > 0 (a CylinderResult).")
      .def_prop_ro("radius", [](const TruncatedCylinderSolver& s) { return s.body().radius; }, "a [m]")
      .def_prop_ro("draft", [](const TruncatedCylinderSolver& s) { return s.body().draft; }, "T [m]")
      .def_prop_ro("depth", [](const TruncatedCylinderSolver& s) { return s.environment().depth; }, "h [m]");
}

}  // namespace nami::python
