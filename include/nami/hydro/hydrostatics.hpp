// Hydrostatics of composite bodies made of rectangular boxes and vertical circular cylinders (a pontoon
// with columns and a deck, as the semi-submersible of Nagasaki 1982, section 2.3), at a given draft:
// displaced volume and mass, centre of buoyancy, waterplane area and its second moments through the
// centre of flotation, metacentric radii, GM with weight groups and the free-surface correction of
// internal liquids, the equilibrium draft for a total mass, and natural periods of heave, roll and pitch.
//
// Body frame (docs/conventions.md): x along the length (forward), y across (to port), z up from the
// baseline (the keel, z = 0). The draft T is the height of the still-water plane above the baseline.
// "Transverse" quantities (roll) are about an axis parallel to x: I_T = integral of (y - y_F)^2 dA (the
// paper's I_X, "X-X axis, transverse"); "longitudinal" quantities (pitch) are about an axis parallel
// to y: I_L = integral of (x - x_F)^2 dA (the paper's I_Y).
//
// The primitives may touch but not overlap (their volumes add). Each is a prism in z, so the
// displaced volume is piecewise linear in the draft; a primitive is cut by the waterplane when
// z_bottom <= T < z_bottom + height (the limit from above at a step of the waterplane area).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "nami/core/environment.hpp"

namespace nami::hydro {

/// A rectangular box with sides parallel to the body axes.
struct Box {
  std::string name;
  double x = 0.0;         ///< centre in plan, along the length [m]
  double y = 0.0;         ///< centre in plan, across [m]
  double z_bottom = 0.0;  ///< bottom face above the baseline [m]
  double length = 0.0;    ///< extent along x [m], > 0
  double width = 0.0;     ///< extent along y [m], > 0
  double height = 0.0;    ///< extent along z [m], > 0
};

/// A vertical circular cylinder (axis parallel to z).
struct VerticalCylinder {
  std::string name;
  double x = 0.0;         ///< axis position along the length [m]
  double y = 0.0;         ///< axis position across [m]
  double z_bottom = 0.0;  ///< bottom face above the baseline [m]
  double diameter = 0.0;  ///< [m], > 0
  double height = 0.0;    ///< [m], > 0
};

/// A body made of boxes and vertical cylinders that touch but do not overlap.
struct Body {
  std::vector<Box> boxes;
  std::vector<VerticalCylinder> cylinders;

  /// Throws InvalidArgument naming the primitive: empty body, a non-finite or non-positive dimension,
  /// or two primitives whose volumes overlap.
  void validate() const;
  /// A primitive: kind "box" or "cylinder" and its index in `boxes` or `cylinders`.
  struct PrimitiveRef {
    const char* kind;
    std::size_t index;
  };
  /// The first pair of primitives whose volumes overlap (touching faces do not count), if any.
  [[nodiscard]] std::optional<std::pair<PrimitiveRef, PrimitiveRef>> first_overlap() const;
  /// Lowest bottom and highest top of all primitives [m above the baseline].
  [[nodiscard]] double lowest_point() const;
  [[nodiscard]] double highest_point() const;
  /// Total enclosed volume [m^3] (the displacement when fully submerged).
  [[nodiscard]] double total_volume() const;
  /// Width of the body's plan seen by waves travelling in direction `travel_direction` [rad]
  /// (counter-clockwise from +x): the extent of the plan perpendicular to that direction [m]. This is
  /// the loaded width l through which the paper applies 2-D results to the 3-D body.
  [[nodiscard]] double projected_width(double travel_direction) const;
};

/// The submerged part of one primitive at a draft.
struct PartHydrostatics {
  std::string name;
  double volume = 0.0;           ///< submerged volume [m^3]
  double zb = 0.0;               ///< centroid of the submerged volume above the baseline [m] (0 if none)
  double waterplane_area = 0.0;  ///< area cut by the waterplane [m^2]
};

/// Hydrostatic properties of a body at a draft (no weights involved).
struct Hydrostatics {
  double draft = 0.0;                 ///< T [m above the baseline]
  double volume = 0.0;                ///< displaced volume V [m^3]
  double displacement = 0.0;          ///< displaced mass rho V [kg]
  double kb = 0.0;                    ///< centre of buoyancy above the baseline [m]
  double xb = 0.0, yb = 0.0;          ///< centre of buoyancy in plan [m]
  double waterplane_area = 0.0;       ///< A_WP [m^2]
  double xf = 0.0, yf = 0.0;          ///< centre of flotation (centroid of the waterplane) [m]
  double inertia_transverse = 0.0;    ///< I_T = integral of (y - yf)^2 dA [m^4] (roll; paper's I_X)
  double inertia_longitudinal = 0.0;  ///< I_L = integral of (x - xf)^2 dA [m^4] (pitch; paper's I_Y)
  double inertia_product = 0.0;       ///< integral of (x - xf)(y - yf) dA [m^4]
  double bm_transverse = 0.0;         ///< BM_T = I_T / V [m]
  double bm_longitudinal = 0.0;       ///< BM_L = I_L / V [m]
  double km_transverse = 0.0;         ///< KM_T = KB + BM_T [m]
  double km_longitudinal = 0.0;       ///< KM_L = KB + BM_L [m]
  double heave_stiffness = 0.0;       ///< C33 = rho g A_WP [N/m]
  std::vector<PartHydrostatics> parts;  ///< per primitive, boxes first then cylinders
};

/// Hydrostatics at `draft` [m]. The draft must lie above the lowest point and cut the waterplane of at
/// least one primitive (a fully submerged body has no waterplane and no metacentre).
Hydrostatics hydrostatics(const Body& body, double draft, const Environment& environment);

/// Hydrostatics at each of `drafts` [m] (hydrostatic curves).
std::vector<Hydrostatics> hydrostatic_curves(const Body& body, std::span<const double> drafts,
                                             const Environment& environment);

/// The draft [m] at which the body displaces `mass` [kg] (equilibrium in heave). The displaced volume is
/// piecewise linear in the draft, so the root is found exactly on the segment that brackets it. Throws
/// InvalidArgument when the mass is not positive or the body cannot float it (mass >= rho V_total).
double equilibrium_draft(const Body& body, double mass, const Environment& environment);

/// A weight group: a mass with the height of its centre of gravity above the baseline (KG) and, for
/// natural periods of roll and pitch, optionally its radii of gyration about its own centre of gravity.
struct WeightGroup {
  std::string name;
  double mass = 0.0;  ///< [kg], > 0
  double kg = 0.0;    ///< centre of gravity above the baseline [m]
  double x = 0.0;     ///< centre of gravity along the length [m]
  double y = 0.0;     ///< centre of gravity across [m]
  std::optional<double> radius_of_gyration_x = std::nullopt;  ///< about its own axis parallel to x [m] (roll)
  std::optional<double> radius_of_gyration_y = std::nullopt;  ///< about its own axis parallel to y [m] (pitch)
};

/// An internal liquid with a free surface: the second moments of its free surface about its own
/// centroid and the liquid's density. Its weight belongs in a WeightGroup.
struct Tank {
  std::string name;
  double liquid_density = 0.0;          ///< [kg/m^3], > 0
  double inertia_transverse = 0.0;      ///< i_T of the free surface about its axis parallel to x [m^4]
  double inertia_longitudinal = 0.0;    ///< i_L of the free surface about its axis parallel to y [m^4]

  /// A rectangular free surface of length (along x) and width (along y) [m]: i_T = l b^3 / 12.
  static Tank rectangular(std::string name, double liquid_density, double length, double width);
  /// A circular free surface of diameter d [m]: i_T = i_L = pi d^4 / 64.
  static Tank circular(std::string name, double liquid_density, double diameter);
};

/// Mass properties and metacentric heights of a loaded body.
struct Stability {
  double mass = 0.0;                  ///< total mass of the weight groups [kg]
  double kg = 0.0;                    ///< centre of gravity above the baseline [m]
  double xg = 0.0, yg = 0.0;          ///< centre of gravity in plan [m]
  double gm_transverse_solid = 0.0;   ///< KB + BM_T - KG [m]
  double gm_longitudinal_solid = 0.0; ///< KB + BM_L - KG [m]
  double free_surface_transverse = 0.0;    ///< sum of rho_liquid i_T / (rho V) [m]
  double free_surface_longitudinal = 0.0;  ///< sum of rho_liquid i_L / (rho V) [m]
  double gm_transverse = 0.0;         ///< GM_T corrected for free surfaces [m]
  double gm_longitudinal = 0.0;       ///< GM_L corrected for free surfaces [m]
  double mass_imbalance = 0.0;        ///< (mass - displacement) / displacement [-]
  double roll_stiffness = 0.0;        ///< C44 = rho g V GM_T [N m/rad]
  double pitch_stiffness = 0.0;       ///< C55 = rho g V GM_L [N m/rad]
  std::optional<double> inertia_roll;   ///< I_xx about the centre of gravity [kg m^2] if every group has k_x
  std::optional<double> inertia_pitch;  ///< I_yy about the centre of gravity [kg m^2] if every group has k_y
};

/// KG, GM (solid and corrected for free surfaces) and restoring coefficients. GM uses the displaced
/// volume V of `hydrostatics` (GM = KB + BM - KG, the paper's section 2.3); `mass_imbalance` says how far
/// the weights are from that displacement (0 at equilibrium).
Stability stability(const Hydrostatics& hydrostatics, std::span<const WeightGroup> weights,
                    std::span<const Tank> tanks, const Environment& environment);

/// Added mass (or added moment of inertia) of each mode, given by the user or a solver.
struct AddedMass {
  double heave = 0.0;  ///< A33 [kg], >= 0
  double roll = 0.0;   ///< A44 [kg m^2], >= 0
  double pitch = 0.0;  ///< A55 [kg m^2], >= 0
};

/// Undamped, uncoupled natural periods T = 2 pi sqrt((M + A) / C). Roll and pitch are absent when the
/// inertia is unknown or GM <= 0 (statically unstable: no oscillation); `notes` says why.
struct NaturalPeriods {
  double heave = 0.0;                ///< [s]
  std::optional<double> roll;        ///< [s]
  std::optional<double> pitch;       ///< [s]
  std::vector<std::string> notes;
};

/// Natural periods from the hydrostatics, the mass properties and the added masses. `inertia_roll` and
/// `inertia_pitch` [kg m^2] override the ones derived from the weight groups when given.
NaturalPeriods natural_periods(const Hydrostatics& hydrostatics, const Stability& stability,
                               const AddedMass& added_mass, const Environment& environment,
                               std::optional<double> inertia_roll = std::nullopt,
                               std::optional<double> inertia_pitch = std::nullopt);

/// A body with what it carries: the input of a hydrostatic table.
struct LoadedBody {
  Body body;
  std::vector<WeightGroup> weights;
  std::vector<Tank> tanks;
  AddedMass added_mass;
  std::optional<double> inertia_roll;   ///< overrides the weight groups' [kg m^2]
  std::optional<double> inertia_pitch;  ///< [kg m^2]
  std::optional<double> draft;          ///< [m]; absent: the equilibrium draft of the weights
};

/// The hydrostatic table of a loaded body: at the given draft (or the equilibrium draft), the hydrostatics,
/// stability and natural periods, and the equilibrium draft of the weights for comparison.
struct HydrostaticReport {
  double draft = 0.0;                  ///< the draft used [m]
  bool draft_from_weights = false;     ///< true when no draft was given
  double equilibrium_draft = 0.0;      ///< where the weights float [m]
  Hydrostatics hydrostatics;
  Stability stability;
  NaturalPeriods periods;
  std::vector<std::string> notes;
};

/// Throws InvalidArgument when a given draft and the weights disagree by more than `weight_tolerance`
/// (relative to the displacement), or when the weights cannot float.
HydrostaticReport hydrostatic_report(const LoadedBody& loaded, const Environment& environment,
                                     double weight_tolerance = 0.01);

/// The added mass that makes an oscillator of inertia M [kg or kg m^2] and stiffness C [N/m or N m/rad]
/// have the natural period T [s]: A = C (T / 2 pi)^2 - M (for example from a measured free decay).
/// Throws InvalidArgument when the period is shorter than the period without added mass.
double added_mass_from_period(double period, double inertia, double stiffness);

}  // namespace nami::hydro
