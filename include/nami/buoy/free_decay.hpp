// Free-decay analysis (Tokuda & Eguchi 1982, section 4.2, eq. 36): a buoy displaced in still water
// and released oscillates as
//   x(t) = e^{-mu t} (B cos omega1 t + C sin omega1 t) + c,  omega1 = 2 pi / T1,
// with damped period T1, logarithmic decrement r = mu T1 (the log ratio of successive crests), and
// natural period T0 from eq. 36, T1 = T0 sqrt(1 + r^2 / 4 pi^2), i.e. omega0^2 = omega1^2 + mu^2.
// The record is fitted by least squares (Levenberg-Marquardt on B, C, c, mu, omega1, started from the
// best node of a (mu, omega1) grid); the paper's own estimate (least-squares lines through the
// crossing times and through the log amplitudes of the extremes) is reported beside it. Standard errors come from the fit's covariance s^2 (J^T J)^-1 with
// s^2 the residual variance: for white noise of standard deviation sigma they are the errors the
// noise predicts.
#pragma once

#include <cstddef>
#include <limits>
#include <span>

#include "nami/buoy/buoy_response.hpp"

namespace nami::buoy {

/// eq. 36: T0 = T1 / sqrt(1 + r^2 / (4 pi^2)) from the damped period T1 [s] and log decrement r [-].
double natural_period_from_damped(double damped_period, double log_decrement);
/// The inverse: T1 = 2 pi / sqrt(omega0^2 - mu^2) for T0 [s] and mu [1/s] < omega0 (under-damped).
double damped_period_from_natural(double natural_period, double damping);

struct FreeDecayOptions {
  /// First time fitted [s from the first sample]; NaN = the sample of largest |x - c| (the release).
  double start_time = std::numeric_limits<double>::quiet_NaN();
  /// Last time fitted [s]; +inf = the end of the record (the paper stops at 2.4 s, before the tank
  /// walls' reflections return).
  double end_time = std::numeric_limits<double>::infinity();
  int max_iterations = 200;
  double tolerance = 1e-12;          ///< relative change of the residual sum of squares at convergence
  bool allow_non_convergence = false;  ///< return an unconverged fit instead of throwing NumericalError
  void validate() const;
};

struct FreeDecayFit {
  double damped_period = 0.0;    ///< T1 [s]
  double damping = 0.0;          ///< mu [1/s]
  double log_decrement = 0.0;    ///< r = mu T1 [-]
  double natural_period = 0.0;   ///< T0 (eq. 36) [s]
  double damping_ratio = 0.0;    ///< zeta = mu / omega0 [-]
  double amplitude = 0.0;        ///< sqrt(B^2 + C^2) at the start time [record unit]
  double phase = 0.0;            ///< atan2(-C, B): x - c = A e^{-mu t} cos(omega1 t + phase) [rad]
  double offset = 0.0;           ///< c, the equilibrium [record unit]
  /// Standard errors from the covariance of the fit.
  double damped_period_error = 0.0, damping_error = 0.0, log_decrement_error = 0.0, natural_period_error = 0.0;
  double residual_rms = 0.0;     ///< sqrt(RSS / (n - 5)): the noise estimate [record unit]
  double start_time = 0.0, end_time = 0.0;  ///< fitted window [s]
  std::size_t samples = 0;
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;         ///< last relative change of the residual sum of squares
  /// The paper's direct estimate (about the fitted equilibrium): least-squares lines through the
  /// crossing times and through the log extremes of the half cycles; `extrema` crossings were used.
  std::size_t extrema = 0;
  double extrema_damped_period = 0.0, extrema_log_decrement = 0.0;

  /// The motion model of eqs. 38-45 with this natural period and damping.
  [[nodiscard]] BuoyMotionModel motion_model(double added_mass_ratio, double draft = 0.0) const;
};

/// Fits a free-decay record x sampled every time_step [s]. Throws InvalidArgument for bad input or a
/// record that does not oscillate (no crossing of the equilibrium beyond the noise after the start), NumericalError when the fit does not converge (unless allowed), finds less than half a
/// cycle in the window (noise too strong), or grows (mu < 0 by more than three standard
/// errors; a negative mu within them, an undamped oscillation, is reported as 0).
FreeDecayFit analyse_free_decay(std::span<const double> record, double time_step, const FreeDecayOptions& options = {});

}  // namespace nami::buoy
