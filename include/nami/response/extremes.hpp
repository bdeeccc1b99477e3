// Largest values of a stationary Gaussian response (Rice 1944-45; Cartwright & Longuet-Higgins 1956).
//
// The maxima of a zero-mean Gaussian process of standard deviation sigma and spectral width
// epsilon = sqrt(1 - m2^2/(m0 m4)) have, in eta = x / sigma, the exceedance probability
//   Q(eta) = Phi_c(eta/epsilon) + sqrt(1 - epsilon^2) exp(-eta^2/2) Phi(eta sqrt(1 - epsilon^2)/epsilon)
// (Cartwright & Longuet-Higgins 1956), Rayleigh exp(-eta^2/2) for epsilon = 0, Gaussian for
// epsilon = 1; a fraction (1 - sqrt(1 - epsilon^2))/2 of the maxima is negative. The largest of n
// independent maxima has the distribution F(eta)^n, F = 1 - Q; its expected value and its mode
// (the most probable largest value) are computed here by quadrature and a one-dimensional search,
// not from the large-n asymptotes (which are given alongside):
//   E ~ sqrt(2 ln(sqrt(1-eps^2) n)) + gamma / sqrt(2 ln(sqrt(1-eps^2) n)),  mode ~ sqrt(2 ln(sqrt(1-eps^2) n)).
// A record of duration T has T/Tz zero up-crossings ("cycles", one Rayleigh amplitude each in the
// narrow-band model) and T/Tc maxima.
#pragma once

#include <optional>

#include "nami/response/short_term.hpp"

namespace nami::response {

/// Q(eta): probability that a maximum exceeds eta sigma, eta any finite value, epsilon in [0, 1].
double maxima_exceedance(double eta, double epsilon);
/// 1 - Q(eta), computed without cancellation where Q is close to 1.
double maxima_distribution(double eta, double epsilon);
/// The probability density of eta at a maximum [-].
double maxima_density(double eta, double epsilon);

struct LargestMaximum {
  double count = 0.0;          ///< number n of independent maxima (>= 1, not necessarily whole)
  double epsilon = 0.0;        ///< spectral width [-]
  double expected = 0.0;       ///< E of the largest, in units of sigma
  double most_probable = 0.0;  ///< mode of the largest's density, in units of sigma
  /// CLH's large-n forms above, where sqrt(1 - eps^2) n > e (in units of sigma).
  std::optional<double> asymptotic_expected, asymptotic_most_probable;
};

/// The largest of n maxima of width epsilon (epsilon = 0: n Rayleigh amplitudes).
LargestMaximum largest_of_maxima(double count, double epsilon);

/// Expected and most probable largest value in N response cycles (zero up-crossings):
/// `rayleigh` is the largest of N Rayleigh amplitudes (narrow band), `bandwidth_corrected` that of the
/// N / sqrt(1 - eps^2) maxima of width epsilon (Cartwright & Longuet-Higgins; epsilon < 1).
struct LargestInCycles {
  LargestMaximum rayleigh;
  std::optional<LargestMaximum> bandwidth_corrected;
};
LargestInCycles largest_in_cycles(double cycles, std::optional<double> epsilon = std::nullopt);

/// The same for a record of `duration` [s] > 0 of the response whose statistics are given, in
/// the response's units: N = duration / Tz cycles, duration / Tc maxima.
struct LargestInDuration {
  double duration = 0.0;               ///< [s]
  double cycles = 0.0;                 ///< duration / Tz
  std::optional<double> maxima;        ///< duration / Tc
  double rayleigh_expected = 0.0;      ///< [response unit]
  double rayleigh_most_probable = 0.0; ///< [response unit]
  std::optional<double> bandwidth_expected, bandwidth_most_probable;  ///< CLH [response unit]
};
LargestInDuration largest_in_duration(const ShortTermStatistics& statistics, double duration);

/// Mean of the highest `fraction` (0 < fraction <= 1) of Rayleigh amplitudes of a narrow-band response, in
/// units of sigma: x_p + sqrt(2 pi) Phi_c(x_p) / p with x_p = sqrt(-2 ln p) (Longuet-Higgins 1952):
/// 1/3 gives 2.0022 (the "significant" amplitude, 2 sigma by convention), 1/10 gives 2.5457, 1 gives
/// sqrt(pi/2).
double rayleigh_mean_of_highest(double fraction);

}  // namespace nami::response
