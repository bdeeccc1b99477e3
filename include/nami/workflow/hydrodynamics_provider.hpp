// Where the hydrodynamics stage of `nami run` takes its tables from: one interface, one provider per method
// ([hydrodynamics] method in the case file, docs/case_files.md).
//
//   strip   the 2-D region-matching section along the waves applied through the loaded width l (Nagasaki 1982
//           eqs. 3.4-3.5, 5.1): the paper's method, head, beam and following seas only, finite depth only;
//   bem     the 3-D panel solver (nami::bem) on the wetted surface of the same body description as the
//           hydrostatics (bem::mesh_body), any headings;
//   import  added mass, damping and exciting forces from a capytaine NetCDF file (io::read_bem_netcdf);
//   wamit   added mass, damping and exciting forces from WAMIT output files PREFIX.1 and .3 (or .2)
//           (io::read_wamit), about the case's hydrodynamics.reference_point_m, with the same 3-D step.
//
// Every provider yields HydrodynamicTables: per relative heading (0 head seas, pi/2 beam seas from starboard)
// the RAOs, the mean drift along the wave travel and the six-dof coefficients behind them, on one frequency
// grid. The 3-D providers share one step (tables_from_coefficients): the equations of motion of the freely
// floating body with the case's mass properties and the mesh's restoring (bem/post_processing.hpp).
//
// Frames: the body's hydrostatic frame (x forward, y to port, z up from the keel) shifted down by the draft
// (z = 0 the free surface, bem/mesh.hpp). A relative heading chi (waves coming from ahead at chi = 0, from
// starboard at pi/2) is the wave direction beta = pi - chi (going-to, counter-clockwise from +x).
// Time convention Re{X e^{-i omega t}}.
#pragma once

#include <optional>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "nami/bem/body_mesh.hpp"
#include "nami/bem/mesh.hpp"
#include "nami/bem/post_processing.hpp"
#include "nami/bem/solver.hpp"
#include "nami/workflow/case_file.hpp"
#include "nami/workflow/run.hpp"

namespace nami::workflow {

class HydrodynamicsProvider {
 public:
  virtual ~HydrodynamicsProvider() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  /// Empty when the provider applies to the case; otherwise why not (the stage is then skipped).
  [[nodiscard]] virtual std::string skip_reason(const Case& c) const = 0;
  /// The checks the computation would make, without computing (InvalidArgument naming the case's keys).
  virtual void validate(const Case& c) const = 0;
  /// The tables at the case's headings.
  [[nodiscard]] virtual HydrodynamicTables tables(const Case& c) const = 0;
};
using HydrodynamicsProviderPtr = std::unique_ptr<const HydrodynamicsProvider>;

HydrodynamicsProviderPtr strip_provider();
HydrodynamicsProviderPtr bem_provider();
HydrodynamicsProviderPtr import_provider();
HydrodynamicsProviderPtr wamit_provider();
/// By name (bem, strip, import, wamit); InvalidArgument naming hydrodynamics.method otherwise.
HydrodynamicsProviderPtr make_hydrodynamics_provider(std::string_view method);

/// The wave direction [rad, going-to, counter-clockwise from +x] of a relative heading chi [rad]: pi - chi.
double wave_direction(double relative_heading);

/// The case's body as a panel mesh at its draft (mesh frame), panels of hydrodynamics.panel_size [m]
/// (0: the largest box or cylinder extent / 20), the same mesh as `nami hydro bem --case`.
/// panel_size [m] > 0 overrides the case's (the CLI's --panel-size); edge_grading [-] in [0, 1] (bem::MeshOptions)
/// overrides the case's hydrodynamics.edge_grading.
bem::Mesh case_mesh(const Case& c, double panel_size = 0.0, std::optional<double> edge_grading = std::nullopt);

/// The case's panel-solver options: the lid (hydrodynamics.lid, lid_depth_m), the self term (self_term) and the
/// rotation centre at the case's centre of gravity (as the main job solves; `nami hydro bem --case` too unless
/// --rotation-centre is given); the rest bem::SolverOptions' defaults.
bem::SolverOptions case_solver_options(const Case& c);
/// The case's centre of gravity G in the mesh frame [m]: (xg, yg, KG - draft), z up from the still water line.
Eigen::Vector3d case_centre_of_gravity(const Case& c);
/// The case's mass properties in the mesh frame: mass, centre of gravity, inertia about G with the roll and
/// pitch inertia of the hydrostatics and yaw taken as their sum (a flat body's, stated in the outputs), the
/// mooring stiffness in surge and sway when the case has one. Throws InvalidArgument when the hydrostatics
/// give no inertia (no radii of gyration).
bem::RigidBody case_rigid_body(const Case& c);
/// The same, or nothing when the hydrostatics give no inertia (`nami hydro bem --case` then writes no RAOs).
std::optional<bem::RigidBody> case_rigid_body_if_known(const Case& c);

/// The 3-D providers' common step: RAOs of the freely floating body (mass about the results' rotation centre,
/// restoring from `mesh`'s hydrostatics) and the far-field drift where the results have Kochin functions,
/// turned into one table per relative heading of the case. `results` must hold the wave direction of every
/// case heading (InvalidArgument otherwise, naming the heading).
HydrodynamicTables tables_from_coefficients(const Case& c, bem::BemResults results, const bem::Mesh& mesh,
                                            std::string provider, std::string method);

/// A natural period in water, T = 2 pi sqrt((M_jj + A_jj(2 pi / T)) / C_jj), solved by fixed-point iteration
/// with A interpolated linearly in omega on the tables' grid (clamped at its ends: `within_grid` false).
struct NaturalPeriod {
  std::string mode;           ///< "heave", "roll", "pitch"
  double period = 0.0;        ///< [s]; NaN when C_jj <= 0 (no restoring)
  double mass = 0.0;          ///< M_jj [kg or kg m^2]
  double added_mass = 0.0;    ///< A_jj at the natural frequency [kg or kg m^2]
  double stiffness = 0.0;     ///< C_jj [N/m or N m/rad]
  bool within_grid = true;
};
/// Heave, roll and pitch from the first heading's coefficients and the tables' mass and restoring.
std::vector<NaturalPeriod> natural_periods(const HydrodynamicTables& tables);

}  // namespace nami::workflow
