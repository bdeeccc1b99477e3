// Estimators of the directional distribution D(theta) of one frequency band, normalised so that
// the integral over the circle is 1, evaluated on a uniform full-circle direction grid (internal
// convention: going-to, counter-clockwise from east, radians; ascending or descending).
//
//  fourier      truncated Fourier series 1/(2pi) + (1/pi) sum_n (c_n cos n theta + s_n sin n theta)
//  lh-weighted  Longuet-Higgins et al. (1963) positive estimate, weights 2/3, 1/6 (Tokuda & Eguchi
//               eq. 17): the sea's D convolved with the cos^4(theta/2) window of s = 2
//  cloverleaf   Cartwright & Smith (1964) four harmonics, weights 8/9, 28/45, 56/165, 14/99
//               (eq. 20): the first four harmonics of the cos^16(theta/2) window of s = 8
//  mem          maximum entropy, Lygre & Krogstad (1986), closed form from c1, c2
//  mlm          maximum likelihood (Capon 1969; Isobe et al. 1984) for any array
//  imlm         iterated MLM (Pawka 1983; Krogstad et al. 1988) for any array
//  emep         extended maximum entropy principle (Hashimoto et al. 1994): D = exp(sum of N
//               harmonics), fitted by Levenberg-Marquardt, order N chosen by AIC among the orders
//               whose fit converged (increasing N stops at the first AIC rise or failed fit)
// Each returns its diagnostics; an iterative method that does not converge throws NumericalError
// unless EstimatorOptions::allow_no_convergence is set, in which case the band is flagged.
#pragma once

#include <complex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "nami/buoy/cross_spectra.hpp"
#include "nami/buoy/moments.hpp"
#include "nami/buoy/sensor.hpp"

namespace nami::buoy {

enum class Method { fourier, lh_weighted, cloverleaf, mem, mlm, imlm, emep };
std::string_view to_string(Method method);
/// "fourier", "lh-weighted", "cloverleaf", "mem", "mlm", "imlm", "emep" (underscores also accepted).
Method method_from_string(std::string_view text);

struct EstimatorOptions {
  int max_iterations = 200;       ///< IMLM iterations; EMEP Levenberg-Marquardt iterations per order
  double tolerance = 5e-3;        ///< IMLM: max |D_MLM - T(D_i)| / max D_MLM; EMEP: relative step size
  double relaxation = 0.5;        ///< IMLM gain gamma of D_{i+1} = max(0, D_i + gamma (D_MLM - T(D_i)));
                                  ///< 1 oscillates on a triplet, 0.5 converges in ~30 iterations;
                                  ///< halved when the residual grows, regrown by 1.5 while it falls
  int emep_max_order = 0;         ///< EMEP largest order N; 0 = as many as the equations allow (<= 8)
  bool allow_no_convergence = false;  ///< flag the band instead of throwing NumericalError
};

struct EstimatorDiagnostics {
  bool converged = true;
  int iterations = 0;     ///< 0 for closed forms
  double residual = 0.0;  ///< method-specific (header comment of each function)
  int order = 0;          ///< EMEP: chosen number of harmonics; Fourier-type: harmonics used
  std::string note;
};

struct BandEstimate {
  std::vector<double> density;  ///< D(theta_q) [1/rad], sum D dtheta = 1
  EstimatorDiagnostics diagnostics;
};

/// A uniform full-circle direction grid with the cosines and sines of theta and 2 theta, computed once:
/// an analysis evaluates every band (~100) on one grid, and the trigonometric functions were most of
/// its cost when each band evaluated them again.
struct DirectionGrid {
  /// Checks the grid (check_direction_grid) and tabulates its trigonometric functions; theta [rad].
  explicit DirectionGrid(std::span<const double> theta);
  std::vector<double> theta, cos1, sin1, cos2, sin2;  ///< theta_q [rad], cos theta_q, ..., sin 2 theta_q
  [[nodiscard]] std::size_t size() const { return theta.size(); }
  [[nodiscard]] double cell() const;  ///< the grid step 2 pi / n [rad]
};

/// W_n = (s!)^2 / ((s - n)! (s + n)!), the Fourier coefficients of the normalised cos^2s(theta/2)
/// relative to the uniform part: s = 2 gives 2/3, 1/6; s = 8 gives 8/9, 28/45, 56/165, 14/99, ...
std::vector<double> cos2s_weights(int s, int harmonics);

/// Weighted Fourier series 1/(2pi) + (1/pi) sum_n W_n (c_n cos n theta + s_n sin n theta);
/// weights empty = all 1 (the truncated series). Residual: integral - 1 (exactly 0 analytically).
BandEstimate fourier_estimate(std::span<const std::complex<double>> harmonics, std::span<const double> weights,
                              std::span<const double> theta);
BandEstimate fourier_estimate(std::span<const std::complex<double>> harmonics, std::span<const double> weights,
                              const DirectionGrid& grid);

/// Lygre & Krogstad (1986): D = (1/2pi) (1 - phi1 c1* - phi2 c2*) / |1 - phi1 e^{-i theta} - phi2 e^{-2 i theta}|^2,
/// phi1 = (c1 - c2 c1*) / (1 - |c1|^2), phi2 = c2 - c1 phi1 (c_n = <e^{i n theta}>).
/// Residual: |integral - 1| on the grid before the final normalisation.
BandEstimate maximum_entropy(std::complex<double> c1, std::complex<double> c2, std::span<const double> theta);
BandEstimate maximum_entropy(std::complex<double> c1, std::complex<double> c2, const DirectionGrid& grid);

/// One band of an array: the cross-spectral matrix divided by S(omega), and the channels' transfer
/// functions on the direction grid (rows: channels; horizontal channels of a triplet scaled by the
/// check factor when the moments are normalised as measured).
struct BandArray {
  std::size_t channels = 0;
  bool triplet = false;                        ///< a heave / east / north triplet (EMEP then fits c1, c2)
  std::vector<std::complex<double>> spectra;   ///< G_ij / S, [i][j]
  std::vector<std::complex<double>> transfer;  ///< H_i(theta_q), [i][q] (empty when not asked for and basis is set)
  /// [i] when every channel is of first order at the reference point (transfer_basis): h^H W h and the model
  /// matrix are then trigonometric polynomials of order 2 in theta, summed in closed form per band.
  std::vector<TransferBasis> basis;
};
BandArray band_array(const CrossSpectra& spectra, std::size_t band, const BandMoments& moments,
                     std::span<const Channel> channels, const Environment& environment, std::span<const double> theta,
                     Normalisation normalisation);
/// with_transfer = false leaves the transfer array empty when the basis is set (MLM and IMLM read only the basis).
BandArray band_array(const CrossSpectra& spectra, std::size_t band, const BandMoments& moments,
                     std::span<const Channel> channels, const Environment& environment, const DirectionGrid& grid,
                     Normalisation normalisation, bool with_transfer = true);

/// MLM: D proportional to 1 / (h^H G^{-1} h). Residual: the relative diagonal loading used (0 when none).
BandEstimate maximum_likelihood(const BandArray& band, std::span<const double> theta);
BandEstimate maximum_likelihood(const BandArray& band, const DirectionGrid& grid);
/// IMLM. Residual: max |D_MLM - T(D)| / max D_MLM at the last iteration. Converged when it is
/// <= tolerance, or when the iteration is stationary (max change < 1e-2 tolerance: clipping at 0 active).
BandEstimate iterated_maximum_likelihood(const BandArray& band, std::span<const double> theta,
                                         const EstimatorOptions& options = {});
BandEstimate iterated_maximum_likelihood(const BandArray& band, const DirectionGrid& grid,
                                         const EstimatorOptions& options = {});
/// EMEP on the equations of the cross-spectra (any array). Residual: rms of the scaled equations.
BandEstimate extended_maximum_entropy(const BandArray& band, std::span<const double> theta,
                                      const EstimatorOptions& options = {});
BandEstimate extended_maximum_entropy(const BandArray& band, const DirectionGrid& grid,
                                      const EstimatorOptions& options = {});
/// EMEP (Kobune & Hashimoto's MEP with AIC order choice) on known harmonics c_n (triplets).
BandEstimate extended_maximum_entropy(std::span<const std::complex<double>> harmonics, std::span<const double> theta,
                                      const EstimatorOptions& options = {});
BandEstimate extended_maximum_entropy(std::span<const std::complex<double>> harmonics, const DirectionGrid& grid,
                                      const EstimatorOptions& options = {});

/// The chosen method on one band.
BandEstimate estimate(Method method, const BandMoments& moments, const BandArray& band, std::span<const double> theta,
                      const EstimatorOptions& options = {});
BandEstimate estimate(Method method, const BandMoments& moments, const BandArray& band, const DirectionGrid& grid,
                      const EstimatorOptions& options = {});
/// Whether `method` reads the band's array (MLM, IMLM, and EMEP of an array that is not a heave / east /
/// north triplet); the others need only the moments' harmonics, and `estimate` ignores the array.
bool uses_band_array(Method method, bool triplet);

/// A uniform full-circle grid check: n >= 8 equally spaced values spanning 2 pi (either order).
void check_direction_grid(std::span<const double> theta);

}  // namespace nami::buoy
