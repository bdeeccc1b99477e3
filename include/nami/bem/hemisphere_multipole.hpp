// The reference for the panel method: a floating hemisphere of radius a (centre on the free surface) heaving
// or surging in deep water, by the multipole method of Havelock (1955, heave) and Hulme (1982, heave and
// surge), implemented independently of the panel method (docs/theory/hemisphere_multipole.md).
//
// Spherical coordinates about the centre: r, theta from the downward vertical, mu = cos theta, azimuth phi
// from +x. The potential per unit body velocity is a wave source at the centre (heave) or a horizontal wave
// dipole (surge, times cos phi), plus the wave-free multipoles that satisfy K phi = dphi/dz on z = 0:
//   heave: P_2n(mu) (a/r)^{2n+1} + (K a / 2n) P_{2n-1}(mu) (a/r)^{2n},
//   surge: [P^1_{2n+1}(mu) (a/r)^{2n+2} + (K a / 2n) P^1_{2n}(mu) (a/r)^{2n+1}] cos phi,      n = 1 .. N,
// with the coefficients fitted to the body condition on r = a in least squares. K a = 0 (rigid lid,
// dphi/dz = 0) and K a = inf (phi = 0 on z = 0) are solved as their own limits: the source is then 1/r
// (heave) or a plain dipole (surge), the multipoles keep only their first or second term.
// Convention: Re{X e^{-i omega t}}, K = omega^2 / g; the results are Hulme's non-dimensional coefficients.
#pragma once

#include <string_view>

namespace nami::bem {

enum class HemisphereMode { heave, surge };
std::string_view to_string(HemisphereMode mode);
/// "heave" or "surge"; InvalidArgument otherwise.
HemisphereMode hemisphere_mode_from_string(std::string_view text);

struct HemisphereMultipoleResult {
  double added_mass = 0.0;         ///< A / (rho (2/3) pi a^3) [-]
  double damping = 0.0;            ///< B / (rho (2/3) pi a^3 omega) [-], from the pressure on the body
  double damping_far_field = 0.0;  ///< the same from the radiated wave amplitude (energy flux) [-]
  double residual = 0.0;           ///< rms body-condition residual per unit normal velocity [-]
  int multipoles = 0;              ///< N, the wave-free multipoles used
};

/// The hemisphere's added mass and damping at the non-dimensional wavenumber K a = omega^2 a / g [-],
/// in [0, 20] or +inf (the two limits), with N = `multipoles` in [1, 100] wave-free multipoles;
/// InvalidArgument otherwise. About 10 ms of CPU per call at N = 32 (docs/benchmarks.md). Surge at K a = inf
/// converges slowly in N (the doubled body condition jumps at the waterline): 0.27313 at N = 32, 0.27323 at
/// N = 100 against the series' 0.273239; use N = 100 there.
HemisphereMultipoleResult hemisphere_multipole(double ka, HemisphereMode mode, int multipoles = 32);

/// The largest finite K a accepted [-]: beyond it the waterline boundary layer e^{Kz} needs more
/// multipoles than the fit resolves to 4 digits (docs/theory/hemisphere_multipole.md, section 4).
inline constexpr double hemisphere_multipole_max_ka = 20.0;

}  // namespace nami::bem
