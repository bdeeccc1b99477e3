// Wave drift in irregular seas: the mean drift force in a sea state, the slowly-varying drift force
// spectrum by Newman's (1974) approximation, and the slow-drift surge of a moored structure.
//
// Conventions (one-sided spectra S(omega) [m^2 s/rad], docs/conventions.md):
//  - D(omega) [N/m^2] is the mean drift force in a regular wave per unit amplitude squared:
//    F_regular = D(omega) zeta_a^2 (Nagasaki 1982 eq. 3.5: D = n rho g C l).
//  - A sea state is a sum of components zeta_i cos(omega_i t + phi_i) with zeta_i^2 = 2 S(omega_i) d omega, so
//    the mean force is  F_mean = sum D_i zeta_i^2 = 2 integral D(omega) S(omega) d omega.
//  - The second-order force sum_ij zeta_i zeta_j T_ij cos((omega_i - omega_j) t + phi_i - phi_j) with Newman's
//    T_ij = (D_i + D_j) / 2 has the one-sided difference-frequency spectrum
//      S_F(mu) = 8 integral_0^inf S(omega) S(omega + mu) [(D(omega) + D(omega + mu)) / 2]^2 d omega  [N^2 s/rad]
//    (each pair i < j contributes a cosine of amplitude 2 zeta_i zeta_j T_ij, variance 2 zeta_i^2 zeta_j^2 T_ij^2
//    = 8 S_i S_j T_ij^2 d omega^2). Its integral over mu > 0 is the variance of the slowly-varying force; for a
//    constant D it is 4 D^2 m0^2 (the force is D times the squared envelope).
//  - Surge x'' (m + a) + b x' + k x = F(t): S_x(mu) = S_F(mu) / ((k - (m + a) mu^2)^2 + (b mu)^2), variance the
//    integral of S_x over mu > 0. For a lightly damped oscillator (damping ratio zeta) the narrow-band value is
//    sigma_x^2 ~ S_F(omega_n) pi / (2 k b) = pi S_F(omega_n) / (4 zeta (m + a)^2 omega_n^3) (with one-sided S_F;
//    the half-line integral of |H|^2 is pi / (2 k b)).
// D is given on a table and taken as 0 outside it; the results report the fraction of m0 outside the table.
#pragma once

#include <functional>
#include <span>
#include <vector>

#include "nami/spectra/spectrum.hpp"

namespace nami::response {

/// D(omega) = mean drift force per unit wave amplitude squared [N/m^2], linear between the points, 0 outside.
class DriftForceTransfer {
 public:
  /// omega [rad/s] strictly increasing, > 0, at least 2 points; values [N/m^2] finite (any sign).
  DriftForceTransfer(std::vector<double> omega, std::vector<double> values);
  /// A constant D [N/m^2] over [omega_min, omega_max] (closed-form checks, white-noise limits).
  static DriftForceTransfer constant(double value, double omega_min, double omega_max);

  [[nodiscard]] double at(double omega) const;
  [[nodiscard]] const std::vector<double>& omega() const { return omega_; }
  [[nodiscard]] const std::vector<double>& values() const { return values_; }

 private:
  std::vector<double> omega_, values_;
};

struct MeanDriftForce {
  double value = 0.0;                     ///< F_mean = 2 integral D S d omega [N]
  double energy_fraction_outside = 0.0;   ///< fraction of m0 outside the D table (where D is taken as 0) [-]
};

/// Mean drift force in a sea state [N].
MeanDriftForce mean_drift_force(const spectra::Spectrum& spectrum, const DriftForceTransfer& drift);

/// Newman's slowly-varying drift force spectrum S_F(mu) [N^2 s/rad] at difference frequencies mu [rad/s] >= 0.
std::vector<double> slow_drift_force_spectrum(const spectra::Spectrum& spectrum, const DriftForceTransfer& drift,
                                              std::span<const double> mu);
double slow_drift_force_spectrum(const spectra::Spectrum& spectrum, const DriftForceTransfer& drift, double mu);

/// A moored structure in surge: mass, added mass at low frequency, mooring stiffness, linear damping.
struct SurgeOscillator {
  double mass = 0.0;        ///< [kg], > 0
  double added_mass = 0.0;  ///< [kg], >= 0
  double stiffness = 0.0;   ///< mooring stiffness k [N/m], > 0
  double damping = 0.0;     ///< linear damping b [N s/m], > 0
  /// b from a damping ratio: b = 2 zeta sqrt(k (m + a)).
  static SurgeOscillator from_damping_ratio(double mass, double added_mass, double stiffness, double damping_ratio);
  void validate() const;
  [[nodiscard]] double natural_frequency() const;  ///< omega_n = sqrt(k / (m + a)) [rad/s]
  [[nodiscard]] double natural_period() const;     ///< [s]
  [[nodiscard]] double damping_ratio() const;      ///< b / (2 sqrt(k (m + a))) [-]
  /// |H(mu)|^2 = 1 / ((k - (m + a) mu^2)^2 + (b mu)^2) [m^2/N^2].
  [[nodiscard]] double transfer_squared(double mu) const;
};

struct ResponseVariance {
  double variance = 0.0;          ///< [m^2]
  double error_estimate = 0.0;    ///< of the quadrature [m^2]
  int evaluations = 0;
};

/// Variance of the oscillator's response to any one-sided force spectrum S_F(mu) [N^2 s/rad] over mu in
/// [0, mu_max] (mu_max may be +inf): integral S_F |H|^2 d mu, by adaptive quadrature split at the resonance.
/// Throws NumericalError when the quadrature does not converge.
ResponseVariance response_variance(const std::function<double(double)>& force_spectrum, const SurgeOscillator& oscillator,
                                   double mu_max);

struct SlowDriftResponse {
  double mean_force = 0.0;              ///< [N]
  double mean_offset = 0.0;             ///< F_mean / k [m]
  double force_variance = 0.0;          ///< integral of S_F over mu > 0 [N^2]
  double variance = 0.0;                ///< slow-drift surge variance [m^2]
  double standard_deviation = 0.0;      ///< sigma_x [m]
  double significant_amplitude = 0.0;   ///< 2 sigma_x: mean of the highest third of the amplitudes (narrow band) [m]
  double narrow_band_variance = 0.0;    ///< pi S_F(omega_n) / (2 k b) [m^2]
  double natural_period = 0.0;          ///< [s]
  double damping_ratio = 0.0;           ///< [-]
  double energy_fraction_outside = 0.0; ///< of the spectrum outside the D table [-]
};

/// Mean offset and slow-drift surge of a moored structure in a sea state.
SlowDriftResponse slow_drift_surge(const spectra::Spectrum& spectrum, const DriftForceTransfer& drift,
                                   const SurgeOscillator& oscillator);

}  // namespace nami::response
