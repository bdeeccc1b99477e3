// Free motions of the floating rectangle in regular waves (per unit length, 2-D), about the section's
// reference point, with capytaine's complex convention Re{X e^{-i omega t}} (rectangle.hpp):
//   [-omega^2 (M + A) - i omega (B + B_ext) + C + K] xi = F_exc,
// M the rigid-body mass matrix, C the hydrostatic restoring, K a linear mooring stiffness, B_ext an
// external linear damping. xi per unit incident wave amplitude: m/m (Surge, Heave), rad/m (Pitch).
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include "nami/core/environment.hpp"
#include "nami/hydro/rectangle.hpp"

namespace nami::hydro {

/// Mass properties of the section per unit length. NaN fields are taken from a uniform body: a
/// homogeneous rectangle 2b wide and `height` high, keel at the draft, floating freely.
struct BodyProperties {
  double mass = std::numeric_limits<double>::quiet_NaN();      ///< [kg/m]; NaN: rho 2 b d (free floating)
  double kg = std::numeric_limits<double>::quiet_NaN();        ///< centre of gravity above the keel [m]; NaN: height/2
  double gyradius = std::numeric_limits<double>::quiet_NaN();  ///< radius of gyration about the centre of gravity [m]; NaN: uniform body
  double height = std::numeric_limits<double>::quiet_NaN();    ///< total height of the uniform body [m] >= draft; NaN: the draft
  double cog_x = 0.0;                 ///< x of the centre of gravity [m]
  Matrix3 mooring{};                  ///< linear stiffness about the reference point [N/m/m, N/m, N m/m]
  Matrix3 external_damping{};         ///< linear damping about the reference point [N s/m/m, ...]
};

/// The mass properties actually used (NaNs resolved, validated).
struct ResolvedBody {
  double mass = 0, cog_x = 0, cog_y = 0, inertia = 0;  ///< [kg/m], [m], [m] (y up, 0 at the waterline), [kg m^2/m] about the CoG
};
/// InvalidArgument for a non-positive mass, height < draft, non-finite fields.
ResolvedBody resolve_body(const Rectangle& body, const Environment& environment, const BodyProperties& properties);

/// Rigid-body mass matrix about the reference point [kg/m, kg m/m, kg m^2/m].
Matrix3 mass_matrix(const Rectangle& body, const ResolvedBody& resolved);
/// Hydrostatic restoring about the reference point: C_22 = rho g 2b, C_23 = C_32 = rho g 2b x_r,
/// C_33 = rho g (2b^3/3 + 2b x_r^2) + rho g 2bd (y_B - y_r) - m g (y_G - y_r) (= rho g V GM for a free
/// floating body about the waterline centre).
Matrix3 hydrostatic_stiffness(const Rectangle& body, const Environment& environment, const ResolvedBody& resolved);

struct MotionResult {
  /// Motion per unit wave amplitude for wave direction 0 (beta = 0) and 1 (beta = pi).
  std::array<ComplexVector3, 2> rao{};
  /// Total reflected and transmitted wave of the floating body (diffraction plus the waves radiated by
  /// the motions), referenced to x = 0, per wave direction.
  std::array<Complex, 2> reflection{}, transmission{};
  Matrix3 mass{}, hydrostatic{};
};

/// RAOs and the floating body's waves at one frequency. NumericalError if the motion equations are singular.
MotionResult motions(const FrequencyResult& result, const Rectangle& body, const Environment& environment,
                     const BodyProperties& properties);

}  // namespace nami::hydro
