// The buoy's own response to the waves (Tokuda & Eguchi 1982, section 4.3, after Yamanouchi 1971
// and Mitsuyasu et al. 1973). Heave Z and pitch theta of a shallow-draft buoy obey, with the
// coefficients of the buoy in still water (eqs. 38-41, 46-47),
//   Z'' + 2 mu Z' + omega0^2 Z = alpha Y'' + 2 mu Y' + omega0^2 Y,
// where Y is the forcing: the vertical water displacement (heave) or the slope (pitch), mu = N/(2M)
// the damping rate [1/s], omega0 = sqrt(K/M) = 2 pi / T0, alpha = m/M the added-mass ratio (M the
// buoy's mass plus its added mass m; for pitch I2 / I). Evaluated at the buoy's draft d (eqs. 42-44)
// the forcing of a wave of amplitude a is (F_r + i F_i) a e^{i omega t} (paper, e^{+i omega t}):
//   F_r = omega0^2 cosh k(h - d)/cosh kh - alpha omega^2 sinh k(h - d)/sinh kh      (eq. 44; printed
//   F_i = 2 mu omega sinh k(h - d)/sinh kh                                            "sin" is sinh)
// so that the heave per unit elevation is (eq. 45)
//   H(omega)/2a = (F_r + i F_i) / (omega0^2 - omega^2 + 2 i mu omega),
// and the pitch per unit wave slope ak has the same form with the pitch coefficients (eqs. 48-50;
// eq. 50's factor e^{i pi/2} is the slope's own quarter-period lead over the elevation).
//
// nami's complex convention is x(t) = Re{X e^{-i omega t}} (docs/conventions.md): every response
// here is the complex conjugate of the paper's expression. |R| is the same in both; the argument
// changes sign: the paper's phase eps_z = Arg(H/2a) (a lead when > 0) is -arg R in nami.
// Deep water (h = +inf) takes the depth ratios as e^{-kd}.
#pragma once

#include <complex>
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "nami/core/environment.hpp"

namespace nami::buoy {

/// The still-water coefficients of one mode of motion (heave or pitch).
struct BuoyMotionModel {
  double natural_period = 0.0;    ///< T0 = 2 pi / omega0 [s], > 0
  double damping = 0.0;           ///< mu [1/s], >= 0: free oscillations decay as e^{-mu t}
  double added_mass_ratio = 0.0;  ///< alpha = m / M (heave) or I2 / I (pitch) [-], in [0, 1]
  double draft = 0.0;             ///< d [m], >= 0 and < depth: where the forcing is evaluated

  /// Throws InvalidArgument naming the first field outside its domain (against env.depth).
  void validate(const Environment& environment) const;
  [[nodiscard]] double natural_frequency() const;  ///< omega0 [rad/s]
  [[nodiscard]] double damping_ratio() const;      ///< zeta = mu / omega0 [-]
};

/// Heave of the buoy per unit surface elevation, Z / eta (eq. 45), in nami's e^{-i omega t}
/// convention. omega [rad/s] >= 0; env gives g and depth.
std::complex<double> heave_response(const BuoyMotionModel& model, double omega, const Environment& environment);
/// Tilt of the buoy per unit surface slope, theta / (d eta/dx) (eqs. 49-50), same convention.
std::complex<double> pitch_response(const BuoyMotionModel& model, double omega, const Environment& environment);
/// The ratio (F_r + i F_i) / (omega0^2 - omega^2 + 2 i mu omega) of eqs. 45 and 50 in the paper's own
/// e^{+i omega t} convention (the complex conjugate of heave_response and pitch_response).
std::complex<double> paper_response(const BuoyMotionModel& model, double omega, const Environment& environment);

/// A measured spectrum divided by the squared gain of the response it went through.
struct SpectrumCorrection {
  std::vector<double> density;  ///< S_measured / |R|^2 where |R| >= min_gain; 0 where flagged [as input]
  std::vector<double> gain;     ///< |R(omega)| [-]
  std::vector<bool> flagged;    ///< |R| < min_gain: not divided (it would amplify noise), set to 0
  std::size_t flagged_count = 0;
};
/// Corrects a spectrum S(omega) [any density unit] tabulated on omega [rad/s] (>= 0, increasing)
/// for a linear response R(omega) (e.g. heave_response, or a sensor's composite transfer
/// function); bands where |R| < min_gain (> 0) are flagged and zeroed, not amplified.
SpectrumCorrection correct_spectrum(std::span<const double> omega, std::span<const double> density,
                                    const std::function<std::complex<double>(double)>& response,
                                    double min_gain);

}  // namespace nami::buoy
