// Data reduction of regular-wave model tests (Nagasaki 1982, section 4): amplitudes and phases of the
// recorded channels by least-squares fitting of a sinusoid plus a mean at the known wave frequency; the
// paper's time-shift method for the heave-surge phase difference (eq. 4.2); the drift coefficient from
// the measured mean force (eq. 4.1); the phase-difference coefficient C_S = cos^2(eps) (eq. 4.3) and the
// drift force F_S it implies (eq. 4.4); and a summary of the maxima over a series of tests (Table 10).
//
// Complex amplitudes follow nami's convention (docs/conventions.md): x(t) = mean + Re{X e^{-i omega t}}
// = mean + |X| cos(omega t - arg X). The paper writes y = y_A e^{i(omega t + eps_y)} relative to the
// incident wave zeta = zeta_A e^{i omega t}, so its eps_y is the phase lead of y over the wave:
// eps_y = arg X_wave - arg X_y (`phase_lead`). C_S depends on eps only through cos^2, so it is the same in
// either convention.
#pragma once

#include <complex>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "nami/core/environment.hpp"
#include "nami/hydro/froude_scaling.hpp"

namespace nami::hydro {

/// Least-squares fit of x(t) = mean + a cos(omega t) + b sin(omega t) = mean + Re{X e^{-i omega t}}, X = a + i b.
struct SinusoidFit {
  double omega = 0.0;                      ///< [rad/s]
  double mean = 0.0;                       ///< [unit of x]
  std::complex<double> complex_amplitude;  ///< X = a + i b [unit of x]
  double amplitude = 0.0;                  ///< |X|
  double phase = 0.0;                      ///< arg X in (-pi, pi] [rad]
  double residual_rms = 0.0;               ///< sqrt(RSS / (N - 3)) [unit of x]
  double mean_standard_error = 0.0;        ///< from the residual variance and the normal matrix
  double amplitude_standard_error = 0.0;   ///< first-order (delta method) from the covariance of a, b
  double phase_standard_error = 0.0;       ///< [rad], idem
  std::size_t samples = 0;
  double cycles = 0.0;                     ///< record length in wave periods
};

/// Fits a sinusoid at the known angular frequency omega [rad/s] to a record: time [s] strictly
/// increasing, values finite, at least 4 samples spanning at least one period.
SinusoidFit fit_sinusoid(std::span<const double> time, std::span<const double> values, double omega);

/// Phase lead [rad] of a over b, wrapped to (-pi, pi]: arg X_b - arg X_a (a reaches its crest earlier
/// by lead / omega). The paper's eps_y (heave lead over the wave) is phase_lead(X_heave, X_wave).
double phase_lead(std::complex<double> a, std::complex<double> b);

/// The paper's time-shift method (eq. 4.2): eps = 2 pi eps_1 / T, with eps_1 the average shift between
/// the zero up-crossings of two records (each about its own fitted mean), read over every wave.
struct TimeShiftPhase {
  double phase = 0.0;           ///< lead of record a over record b [rad], circular mean, in (-pi, pi]
  double time_shift = 0.0;      ///< eps_1 = phase T / (2 pi) [s]
  double phase_spread = 0.0;    ///< circular standard deviation of the per-wave phases [rad]
  int waves = 0;                ///< number of up-crossings of a that were paired
};

/// Up-crossings are counted with a hysteresis of +-`hysteresis` x the fitted amplitude about the mean
/// (default 0.1; at least 3 residual standard deviations of the fit), so that noise near the mean level
/// does not create extra crossings, and each is located by a least-squares
/// line through the samples within +-T/8 of it (as one reads a chart by eye, without the pen's jitter).
/// Each up-crossing of a is paired with the nearest up-crossing of b. Throws NumericalError when fewer
/// than 2 waves can be paired.
TimeShiftPhase time_shift_phase(std::span<const double> time, std::span<const double> a,
                                std::span<const double> b, double period, double hysteresis = 0.1);

/// n = (1 + 2 k h / sinh 2 k h) / 2 of eq. 3.7 (1/2 in deep water) for omega [rad/s].
double shallow_water_factor(double omega, const Environment& environment);

/// Drift coefficient C_D = F_D / (n rho g (H/2)^2 l) (eq. 4.1): mean force F_D [N] in a regular wave of
/// height H [m] and angular frequency omega [rad/s] on a loaded width l [m].
double drift_coefficient(double mean_force, double wave_height, double loaded_width, double omega,
                         const Environment& environment);
/// The force of a drift coefficient: F = n rho g C (H/2)^2 l (eq. 4.4 with C = C_S; inverse of eq. 4.1) [N].
double drift_force(double coefficient, double wave_height, double loaded_width, double omega,
                   const Environment& environment);
/// D = F / zeta_a^2 = n rho g l C [N/m^2]: the mean drift force per unit wave amplitude squared, the
/// transfer function that response/slow_drift.hpp integrates over a spectrum.
double drift_force_per_amplitude_squared(double coefficient, double loaded_width, double omega,
                                         const Environment& environment);
/// C_S = cos^2(eps_y - eps_x) (eqs. 3.4, 4.3) from the phase leads [rad] of heave and surge over the wave.
double phase_difference_coefficient(double heave_phase_lead, double surge_phase_lead);

/// One recorded channel of a regular-wave test.
struct Channel {
  std::string name;
  ScaledQuantity quantity = ScaledQuantity::length;  ///< what it measures (for scaling and units)
  std::vector<double> values;                        ///< SI [m, rad, N ...]
};

/// A regular-wave test: the common time base, the wave gauge and the other channels.
struct RegularWaveTest {
  std::string name;
  double period = 0.0;           ///< wave period T [s]
  std::vector<double> time;      ///< [s]
  std::vector<double> wave;      ///< incident wave elevation [m]
  std::vector<Channel> channels;
};

/// Which channels play which part, and the quantities the drift formulas need.
struct ReductionOptions {
  std::string heave;             ///< channel name of heave (for eps and C_S); empty: none
  std::string surge;             ///< channel name of surge; empty: none
  std::string drift_force;       ///< channel name of the horizontal force whose mean is F_D; empty: none
  std::optional<double> loaded_width;  ///< l [m] (eqs. 4.1, 4.4); needed for C_D and F_S
  Environment environment;       ///< g, rho, depth of the tank (or of full scale)
};

struct ChannelReduction {
  std::string name;
  ScaledQuantity quantity = ScaledQuantity::length;
  SinusoidFit fit;
  double response_amplitude_operator = 0.0;  ///< amplitude / wave amplitude [unit per m]
  double phase_lead_over_wave = 0.0;         ///< the paper's eps of this channel [rad]
};

struct RegularWaveReduction {
  std::string name;
  double period = 0.0, omega = 0.0;
  SinusoidFit wave;
  double wave_height = 0.0;  ///< H = 2 x fitted amplitude [m]
  std::vector<ChannelReduction> channels;
  std::optional<double> heave_surge_phase;        ///< eps = eps_y - eps_x by least squares [rad]
  std::optional<TimeShiftPhase> heave_surge_time_shift;  ///< the same by eq. 4.2
  std::optional<double> phase_difference_coefficient;   ///< C_S (eq. 4.3), from the least-squares eps
  std::optional<double> phase_difference_force;         ///< F_S (eq. 4.4) [N]
  std::string drift_force_channel;                      ///< name of the channel F_D comes from (empty: none)
  std::optional<double> mean_drift_force;               ///< F_D = mean of the drift-force channel [N]
  std::optional<double> mean_drift_force_standard_error;  ///< [N]
  std::optional<double> drift_coefficient;              ///< C_D (eq. 4.1)
  std::optional<double> drift_coefficient_standard_error;
  double shallow_water_factor = 0.0;                    ///< n (eq. 3.7)
  std::vector<std::string> notes;
};

/// Reduces one test: fits every channel at the wave frequency, RAOs and phases relative to the wave, the
/// heave-surge phase by both methods, C_S and F_S, the mean drift force and C_D.
RegularWaveReduction reduce_regular_wave_test(const RegularWaveTest& test, const ReductionOptions& options);

/// The largest value of a channel over a series of tests, with the wave that produced it (Table 10).
struct MaximumRow {
  std::string channel;
  ScaledQuantity quantity = ScaledQuantity::length;
  std::string measure;        ///< "amplitude" or "mean drift force"
  double value = 0.0;         ///< SI
  double wave_height = 0.0;   ///< [m]
  double period = 0.0;        ///< [s]
  std::string test;           ///< name of the test
};

/// For each channel the test with the largest amplitude, and for the drift-force channel the largest mean
/// force. Rows follow the channels' order in the first test.
std::vector<MaximumRow> maxima(std::span<const RegularWaveReduction> reductions);

/// The same rows at the other scale: value, wave height and period converted by `scaling`.
std::vector<MaximumRow> to_prototype(std::span<const MaximumRow> rows, const FroudeScaling& scaling);

}  // namespace nami::hydro
