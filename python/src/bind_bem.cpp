// nami.hydro.bem: the 3-D panel method (thin binding: the library meshes, solves and lays out the
// results; Python turns the xarray dict into a Dataset in python/nami/hydro.py).
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>

#include "common.hpp"
#include "nami/bem/body_mesh.hpp"
#include "nami/bem/hemisphere_multipole.hpp"
#include "nami/bem/mesh_io.hpp"
#include "nami/bem/post_processing.hpp"
#include "nami/bem/solver.hpp"
#include "nami/core/error.hpp"
#include "nami/io/bem_results.hpp"

namespace nami::python {

namespace bind_bem_helpers {

std::string solve_to_json(const std::optional<std::string>& mesh_file, const std::optional<std::string>& body, double panel_size,
                          double edge_grading, nb::handle omega, nb::handle wave_direction, double depth, double rho, double g,
                          const std::vector<double>& rotation_centre, int threads, const std::string& lid, double lid_depth, const std::string& symmetry,
                          const std::string& self_term, std::optional<double> mass, const std::vector<double>& cog, const std::vector<double>& gyradius,
                          bool near_field, const std::string& hull_velocity) {
  if (mesh_file.has_value() == body.has_value()) throw InvalidArgument("give exactly one of mesh (a .gdf or .dat file) or body (a shape)");
  const bem::Mesh mesh = mesh_file ? bem::read_mesh(*mesh_file) : bem::mesh_shape(*body, panel_size, edge_grading);
  if (rotation_centre.size() != 3) throw InvalidArgument("rotation_centre [m] must have 3 values (x, y, z)");
  bem::SolverOptions options;
  options.rotation_centre = {rotation_centre[0], rotation_centre[1], rotation_centre[2]};
  options.threads = threads;
  options.lid = bem::lid_mode_from_string(lid);
  options.lid_depth = lid_depth;
  options.symmetry = bem::symmetry_mode_from_string(symmetry);
  options.self_term = bem::self_term_from_string(self_term);
  options.hull_flow = near_field;
  options.hull_velocity = bem::hull_velocity_from_string(hull_velocity);
  const Environment env{g, rho, depth};
  auto results = bem::solve(mesh, to_vector(omega), to_vector(wave_direction), env, options);
  if (mass) {
    if (cog.size() != 3 || gyradius.size() != 3) throw InvalidArgument("cog [m] and gyradius [m] must have 3 values each with mass");
    bem::RigidBody rigid;
    rigid.mass = *mass;
    rigid.centre_of_gravity = {cog[0], cog[1], cog[2]};
    rigid.inertia.diagonal() << *mass * gyradius[0] * gyradius[0], *mass * gyradius[1] * gyradius[1], *mass * gyradius[2] * gyradius[2];
    bem::add_raos(results, mesh, rigid);
  }
  return io::bem_json(results, {{"source", mesh_file ? *mesh_file : *body}});
}

}  // namespace bind_bem_helpers

void bind_bem(nb::module_& m) {
  using namespace bind_bem_helpers;
  m.def("_bem_json", &solve_to_json, "mesh"_a.none(), "body"_a.none(), "panel_size"_a, "edge_grading"_a, "omega"_a, "wave_direction"_a, "depth"_a, "rho"_a,
        "g"_a, "rotation_centre"_a, "threads"_a, "lid"_a, "lid_depth"_a, "symmetry"_a, "self_term"_a, "mass"_a.none(), "cog"_a, "gyradius"_a, "near_field"_a,
        "hull_velocity"_a, "The panel method's results as xarray's Dataset.to_dict() JSON (use nami.hydro.bem).");
  m.def(
      "hemisphere_multipole",
      [](double ka, const std::string& mode, int multipoles) {
        const auto r = bem::hemisphere_multipole(ka, bem::hemisphere_mode_from_string(mode), multipoles);
        nb::dict d;
        d["added_mass"] = r.added_mass;
        d["damping"] = r.damping;
        d["damping_far_field"] = r.damping_far_field;
        d["residual"] = r.residual;
        d["multipoles"] = r.multipoles;
        return d;
      },
      "ka"_a, "mode"_a = "heave", "multipoles"_a = 32,
      "The floating hemisphere (radius a, centre on the free surface) heaving or surging in deep water by the multipole\n"
      "method of Havelock (1955) and Hulme (1982): the panel method's reference (docs/theory/hemisphere_multipole.md).\n"
      "ka: K a = omega^2 a / g [-], in [0, 20], or inf (0: rigid-lid limit; inf: phi = 0 on the free surface);\n"
      "mode: \"heave\" or \"surge\"; multipoles: wave-free multipoles N in [1, 100] (surge at ka = inf converges\n"
      "slowly: 0.27313 at N = 32, 0.27323 at N = 100, the series 0.273239; use 100 there).\n"
      "Returns a dict in Hulme's non-dimensional form: added_mass = A / (rho (2/3) pi a^3) [-], damping =\n"
      "B / (rho (2/3) pi a^3 omega) [-] from the pressure on the body, damping_far_field the same from the radiated\n"
      "wave's energy flux [-], residual (rms body-condition residual per unit normal velocity [-]), multipoles.\n"
      "Multiply by rho [kg/m^3] (2/3) pi a^3 [m^3] (and omega [rad/s]) for A [kg] and B [kg/s].\n"
      "Bad input raises nami.InvalidArgument naming the parameter.");
}

}  // namespace nami::python
