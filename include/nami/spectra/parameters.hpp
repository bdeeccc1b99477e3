// Sea-state parameters from a spectrum (Fukuda 1966 section 2 and modern practice). Names follow
// wavespectra where it has one (hs, tp, tm01, tm02). Every period is in s, frequency in rad/s.
// A parameter whose moment diverges (m4 of an omega^-5 tail) is absent, with the reason in `notes`.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace nami::spectra {

struct SeaStateParameters {
  /// m_n for n = -1, 0, 1, 2, 3, 4 at index n + 1 [m^2 (rad/s)^n]; absent where it diverges.
  std::array<std::optional<double>, 6> moments{};
  double hs = 0.0;                   ///< Hm0 = 4 sqrt(m0) [m] (eq. 5)
  double tp = 0.0;                   ///< peak period 2 pi / omega_p [s] (parabolic refinement on tables)
  std::optional<double> tp_discrete; ///< peak period at the largest tabulated value [s] (tables only)
  std::optional<double> tm01;        ///< 2 pi m0 / m1 [s] (eq. 7)
  std::optional<double> tm02;        ///< 2 pi sqrt(m0 / m2) [s] (eq. 6)
  std::optional<double> tm_10;       ///< energy period 2 pi m_-1 / m0 [s]
  std::optional<double> epsilon;     ///< spectral width sqrt(1 - m2^2 / (m0 m4)) [-] (Cartwright & Longuet-Higgins)
  std::optional<double> delta2;      ///< (m0 m2 - m1^2) / (m0 m2) [-] (eq. 8)
  std::optional<double> nu;          ///< Longuet-Higgins width sqrt(m0 m2 / m1^2 - 1) [-]
  double qp = 0.0;                   ///< Goda's peakedness 2 / m0^2 integral of omega S^2 d omega [-]
  std::vector<std::string> notes;    ///< why any parameter above is absent

  [[nodiscard]] std::optional<double> moment(int n) const { return moments.at(static_cast<std::size_t>(n + 1)); }
  /// Sets hs and the moment periods and widths (tm01, tm02, tm_10, epsilon, delta2, nu) from
  /// `moments`, leaving absent those whose moments are absent; m0 must be present and > 0.
  void set_moment_parameters();
};

/// Parameters of a spectrum tabulated on a strictly increasing, possibly non-uniform grid omega
/// [rad/s] with densities [m^2 s/rad] >= 0, by the trapezoid rule. If tail_exponent p is given
/// (> 1), the tail S(omega_N) (omega / omega_N)^-p beyond the last point is added analytically to
/// every moment that converges; otherwise the table is taken to end where it ends.
SeaStateParameters parameters_from_table(std::span<const double> omega, std::span<const double> density,
                                         std::optional<double> tail_exponent = std::nullopt);

/// Peak of a table: index of the largest value and the parabolic-refined peak frequency [rad/s]
/// through it and its neighbours (non-uniform grids handled).
struct TabulatedPeak {
  std::size_t index = 0;
  double omega_discrete = 0.0;
  double omega_refined = 0.0;
};
TabulatedPeak find_tabulated_peak(std::span<const double> omega, std::span<const double> density);

}  // namespace nami::spectra
