#include "nami/buoy/moments.hpp"

#include <Eigen/Dense>

#include <cmath>

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/direction.hpp"
#include "nami/waves/dispersion.hpp"

namespace nami::buoy {

namespace {

using complex = std::complex<double>;

bool same_point(const Channel& a, const Channel& b) { return a.x == b.x && a.y == b.y; }

bool is_curvature(ChannelKind k) {
  return k == ChannelKind::curvature_xx || k == ChannelKind::curvature_xy || k == ChannelKind::curvature_yy;
}

// Quadrature grid for integrals over the circle: the trapezoid rule is exact for the trigonometric
// polynomials of degree < 720 that products of the transfer functions are (up to a position phase).
constexpr int quadrature_points = 720;

}  // namespace

PaperCoefficients to_paper(const FourierCoefficients& c) { return {c.b1, c.a1, -c.a2, c.b2}; }
FourierCoefficients from_paper(const PaperCoefficients& c) { return {c.B1, c.A1, -c.A2, c.B2}; }

DirectionalParameters directional_parameters(const FourierCoefficients& c) {
  const double m1 = std::hypot(c.a1, c.b1), m2 = std::hypot(c.a2, c.b2);
  DirectionalParameters p;
  p.theta1 = wrap_two_pi(std::atan2(c.b1, c.a1));
  p.sigma1 = std::sqrt(std::max(0.0, 2.0 * (1.0 - m1)));
  p.theta2 = wrap_two_pi(0.5 * std::atan2(c.b2, c.a2));
  p.sigma2 = std::sqrt(std::max(0.0, 0.5 * (1.0 - m2)));
  return p;
}

NdbcParameters to_ndbc(const FourierCoefficients& c) {
  NdbcParameters p;
  p.r1 = std::hypot(c.a1, c.b1);
  p.r2 = std::hypot(c.a2, c.b2);
  p.alpha1 = wrap_two_pi(std::atan2(c.b1, c.a1));
  p.alpha2 = wrap_two_pi(0.5 * std::atan2(c.b2, c.a2));
  return p;
}

FourierCoefficients from_ndbc(const NdbcParameters& p) {
  check::in_range(p.r1, 0.0, 1.0, "r1", "-");
  check::in_range(p.r2, 0.0, 1.0, "r2", "-");
  check::finite(p.alpha1, "alpha1", "rad");
  check::finite(p.alpha2, "alpha2", "rad");
  return {p.r1 * std::cos(p.alpha1), p.r1 * std::sin(p.alpha1), p.r2 * std::cos(2.0 * p.alpha2),
          p.r2 * std::sin(2.0 * p.alpha2)};
}

std::vector<complex> to_internal(const FourierCoefficients& c) {
  // alpha = 3 pi / 2 - theta  =>  <e^{i n theta}> = (-i)^n conj(<e^{i n alpha}>).
  return {complex(0.0, -1.0) * std::conj(complex(c.a1, c.b1)), -std::conj(complex(c.a2, c.b2))};
}

FourierCoefficients from_internal(std::span<const complex> h) {
  if (h.size() < 2) throw InvalidArgument("from_internal needs the first two harmonics, got " + std::to_string(h.size()));
  // a_n + i b_n = (-i)^n conj(c_n + i s_n)
  const complex z1 = complex(0.0, -1.0) * std::conj(h[0]), z2 = -std::conj(h[1]);
  return {z1.real(), z1.imag(), z2.real(), z2.imag()};
}

std::string_view to_string(Normalisation n) { return n == Normalisation::measured ? "measured" : "dispersion"; }
Normalisation normalisation_from_string(std::string_view text) {
  if (text == "measured") return Normalisation::measured;
  if (text == "dispersion") return Normalisation::dispersion;
  check::fail("normalisation", "-", "measured or dispersion", text);
}

Triplet find_triplet(std::span<const Channel> channels) {
  const std::pair<ChannelKind, ChannelKind> pairs[] = {{ChannelKind::slope_x, ChannelKind::slope_y},
                                                       {ChannelKind::displacement_x, ChannelKind::displacement_y},
                                                       {ChannelKind::velocity_x, ChannelKind::velocity_y}};
  for (std::size_t h = 0; h < channels.size(); ++h) {
    if (!is_elevation_like(channels[h].kind)) continue;
    for (const auto& [kx, ky] : pairs)
      for (std::size_t i = 0; i < channels.size(); ++i)
        for (std::size_t j = 0; j < channels.size(); ++j)
          if (channels[i].kind == kx && channels[j].kind == ky && same_point(channels[i], channels[j]) &&
              same_point(channels[h], channels[i]) && channels[i].z == channels[j].z) {
            Triplet t{static_cast<int>(h), static_cast<int>(i), static_cast<int>(j)};
            // Only a pure triplet (no other direction-resolving channels) uses the closed forms.
            std::size_t directional = 0;
            for (const auto& c : channels)
              if (!is_elevation_like(c.kind)) ++directional;
            if (directional == 2) return t;
          }
  }
  return {};
}

std::vector<BandMoments> directional_moments(const CrossSpectra& spectra, std::span<const Channel> channels,
                                             const Environment& env, const MomentOptions& o) {
  env.validate();
  check::same_size(spectra.channels, channels.size(), "cross-spectra channels", "channels");
  check::in_range(o.minimum_gain, 0.0, 1.0, "minimum_gain", "-");
  if (o.harmonics < 0 || o.harmonics > 8) check::fail("harmonics", "-", "in [0, 8]", o.harmonics);
  for (const auto& c : channels) validate(c, env);
  bool any_elevation = false, any_curvature = false;
  for (const auto& c : channels) {
    any_elevation = any_elevation || is_elevation_like(c.kind);
    any_curvature = any_curvature || is_curvature(c.kind);
  }
  if (!any_elevation)
    throw InvalidArgument("directional analysis needs an elevation-like channel (elevation, heave_acceleration, "
                          "pressure, hung_pressure or velocity_z) to give S(omega)");
  const Triplet triplet = find_triplet(channels);
  const int N = o.harmonics > 0 ? o.harmonics : (any_curvature ? 4 : 2);
  if (triplet.found() && N > 2) throw InvalidArgument("a heave / east / north triplet resolves 2 harmonics, asked " + std::to_string(N));
  const std::size_t nc = channels.size();

  std::vector<double> theta(quadrature_points), cos_n, sin_n;
  for (int q = 0; q < quadrature_points; ++q) theta[q] = two_pi * q / quadrature_points;

  std::vector<BandMoments> out;
  for (std::size_t b = 0; b < spectra.omega.size(); ++b) {
    BandMoments m;
    m.omega = spectra.omega[b];
    m.k = waves::wavenumber(m.omega, env.depth, env.g);
    m.harmonics.assign(N, complex(0.0, 0.0));
    // S(omega) from the elevation-like channels whose gain is large enough to divide by.
    double energy = 0.0;
    int used = 0;
    std::vector<bool> usable(nc, true);
    for (std::size_t i = 0; i < nc; ++i) {
      if (!is_elevation_like(channels[i].kind)) continue;
      const double gain = elevation_gain(channels[i], env, m.omega, m.k);
      if (!(gain >= o.minimum_gain)) {
        usable[i] = false;
        m.note = std::string(to_string(channels[i].kind)) + " gain " + check::format_number(gain) + " < " +
                 check::format_number(o.minimum_gain);
        continue;
      }
      energy += spectra.at(b, i, i).real() / std::norm(transfer(channels[i], env, m.omega, m.k, 0.0));
      ++used;
    }
    if (used == 0 || (triplet.found() && !usable[triplet.heave])) {
      m.valid = false;
      m.energy = 0.0;
      out.push_back(m);
      continue;
    }
    m.energy = energy / used;
    if (!(m.energy > 0.0)) {
      m.valid = false;
      m.note = "no energy";
      out.push_back(m);
      continue;
    }

    if (triplet.found()) {
      const auto z = static_cast<std::size_t>(triplet.heave), x = static_cast<std::size_t>(triplet.east),
                 y = static_cast<std::size_t>(triplet.north);
      const complex hz = transfer(channels[z], env, m.omega, m.k, 0.0);
      const complex cx = transfer(channels[x], env, m.omega, m.k, 0.0);  // = c(omega) cos 0
      const complex u = hz * std::conj(cx) / std::abs(hz * std::conj(cx));
      const double gzz = spectra.at(b, z, z).real(), gxx = spectra.at(b, x, x).real(),
                   gyy = spectra.at(b, y, y).real(), gxy = spectra.at(b, x, y).real();
      // Divided by the unit phase u: times its conjugate.
      const double qzx = (spectra.at(b, z, x) * std::conj(u)).real(), qzy = (spectra.at(b, z, y) * std::conj(u)).real();
      const double horizontal = gxx + gyy;
      const double expected = std::norm(cx) / std::norm(hz) * gzz;
      m.check_factor = std::sqrt(horizontal / expected);
      double n1, n2;
      if (o.normalisation == Normalisation::measured) {
        n1 = std::sqrt(gzz * horizontal);
        n2 = horizontal;
      } else {
        n1 = std::sqrt(gzz * expected);
        n2 = expected;
      }
      m.harmonics[0] = complex(qzx / n1, qzy / n1);
      m.harmonics[1] = complex((gxx - gyy) / n2, 2.0 * gxy / n2);
      out.push_back(m);
      continue;
    }

    // Least squares over the pairs (i <= j) of usable channels, each equation scaled by max |H_i H_j*|.
    std::vector<Eigen::VectorXd> rows;
    std::vector<double> rhs;
    std::vector<std::vector<complex>> H(nc, std::vector<complex>(quadrature_points));
    for (std::size_t i = 0; i < nc; ++i)
      for (int q = 0; q < quadrature_points; ++q) H[i][q] = transfer(channels[i], env, m.omega, m.k, theta[q]);
    const double dtheta = two_pi / quadrature_points;
    for (std::size_t i = 0; i < nc; ++i)
      for (std::size_t j = i; j < nc; ++j) {
        if (!usable[i] || !usable[j]) continue;
        double scale = 0.0;
        for (int q = 0; q < quadrature_points; ++q) scale = std::max(scale, std::abs(H[i][q] * std::conj(H[j][q])));
        if (!(scale > 0.0)) continue;
        Eigen::VectorXcd row = Eigen::VectorXcd::Zero(2 * N);
        complex constant(0.0, 0.0);
        for (int q = 0; q < quadrature_points; ++q) {
          const complex p = H[i][q] * std::conj(H[j][q]) * dtheta / scale;
          constant += p / two_pi;
          for (int n = 1; n <= N; ++n) {
            row[2 * (n - 1)] += p * std::cos(n * theta[q]) / pi;
            row[2 * (n - 1) + 1] += p * std::sin(n * theta[q]) / pi;
          }
        }
        const complex observed = spectra.at(b, i, j) / (m.energy * scale) - constant;
        rows.push_back(row.real());
        rhs.push_back(observed.real());
        if (i != j) {
          rows.push_back(row.imag());
          rhs.push_back(observed.imag());
        }
      }
    Eigen::MatrixXd A(static_cast<Eigen::Index>(rows.size()), 2 * N);
    Eigen::VectorXd r(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t e = 0; e < rows.size(); ++e) {
      A.row(static_cast<Eigen::Index>(e)) = rows[e].transpose();
      r[static_cast<Eigen::Index>(e)] = rhs[e];
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
    qr.setThreshold(1e-9);
    if (qr.rank() < 2 * N) {
      m.valid = false;
      m.note = "the array resolves " + std::to_string(qr.rank()) + " of the " + std::to_string(2 * N) +
               " harmonic coefficients at this frequency";
      out.push_back(m);
      continue;
    }
    const Eigen::VectorXd solution = qr.solve(r);
    for (int n = 0; n < N; ++n) m.harmonics[n] = complex(solution[2 * n], solution[2 * n + 1]);
    out.push_back(m);
  }
  return out;
}

}  // namespace nami::buoy
