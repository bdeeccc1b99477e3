// The free-surface Green function of linear water waves: the seam between the 3-D panel solver
// (nami::bem meshes and solver) and the methods that evaluate the function (deep water, finite depth).
//
// Conventions (docs/conventions.md): time factor Re{X e^{-i omega t}}; z up, z = 0 the mean free surface,
// the fluid in -h < z < 0 (h = Environment::depth, may be +inf). With r = |x - xi| and
// r1 = |x - xi'|, xi' = (xi_x, xi_y, -xi_z) the mirror image of the source in the free surface,
//
//     G(x, xi) = 1/r + 1/r1 + G_wave(x, xi),
//
// which satisfies  -nu G + dG/dz = 0 on z = 0 (nu = omega^2 / g), dG/dz = 0 on z = -h, Laplace's equation
// away from x = xi, and outgoing waves at infinity. No -1/(4 pi) factor is included. The solver integrates
// 1/r and 1/r1 over a panel exactly; a GreenFunction gives the rest, G_wave, which is smooth except where x
// and xi both approach the free surface (a logarithmic term) and, in finite depth, the seabed.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <memory>

#include "nami/core/environment.hpp"

namespace nami::bem {

/// G_wave and its gradient with respect to the field point x [1/m^2].
struct WavePart {
  std::complex<double> value;            ///< G_wave(x, xi) [1/m]
  Eigen::Vector3cd gradient;             ///< grad_x G_wave(x, xi) [1/m^2]
};

/// G_wave with its gradients with respect to both points: by reciprocity G_wave(x, xi) = G_wave(xi, x), so one
/// evaluation gives the influence of xi at x and of x at xi (the panel solver's pairs of panels).
struct WavePartPair {
  std::complex<double> value;        ///< G_wave(x, xi) = G_wave(xi, x) [1/m]
  Eigen::Vector3cd gradient;         ///< grad_x G_wave(x, xi) [1/m^2]
  Eigen::Vector3cd source_gradient;  ///< grad_xi G_wave(x, xi), the gradient of G_wave(xi, x) in its first point [1/m^2]
};

/// One frequency's Green function (construct with green_function()). Thread-safe for concurrent calls.
class GreenFunction {
 public:
  virtual ~GreenFunction() = default;
  /// G_wave(x, xi) and grad_x G_wave; x and xi [m] in the fluid (z <= 0, z >= -h).
  [[nodiscard]] virtual WavePart wave_part(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const = 0;
  /// G_wave(x, xi) and its gradients in x and in xi at the cost of about one wave_part() (the default
  /// implementation makes two calls; the deep-water and finite-depth functions override it).
  [[nodiscard]] virtual WavePartPair wave_part_pair(const Eigen::Vector3d& x, const Eigen::Vector3d& xi) const;
  [[nodiscard]] virtual double omega() const = 0;       ///< angular frequency [rad/s]
  [[nodiscard]] virtual double wavenumber() const = 0;  ///< propagating wavenumber k0 [rad/m]
};

/// The Green function at angular frequency omega [rad/s] (> 0, finite) in the environment env (deep water
/// when env.depth is +inf, finite depth otherwise). Throws InvalidArgument naming omega or the depth.
std::unique_ptr<GreenFunction> green_function(double omega, const Environment& env);

}  // namespace nami::bem
