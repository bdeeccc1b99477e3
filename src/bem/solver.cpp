// Assembly and solution of the panel method (include/nami/bem/solver.hpp).
#include "nami/bem/solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <thread>

#include "detail/dense_lu.hpp"
#include "detail/format.hpp"
#include "detail/rankine.hpp"
#include "detail/self_term.hpp"
#include "detail/surface_gradient.hpp"
#include "detail/symmetric_solve.hpp"
#include "detail/threads.hpp"
#include "nami/bem/body_mesh.hpp"
#include "nami/bem/kochin.hpp"
#include "nami/bem/limit_green_function.hpp"
#include "nami/bem/near_field_drift.hpp"
#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "nami/waves/dispersion.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/complex.hpp"

namespace nami::bem {

namespace solver {

using Complex = std::complex<double>;

// Generalised normals n_k, k = 1..6, at x: n and (x - c) x n.
Eigen::Matrix<double, 6, 1> generalised_normal(const Eigen::Vector3d& x, const Eigen::Vector3d& n, const Eigen::Vector3d& c) {
  Eigen::Matrix<double, 6, 1> out;
  out.head<3>() = n;
  out.tail<3>() = (x - c).cross(n);
  return out;
}

// The incident wave divided by -(i g / omega): psi = cosh(k (z + h)) / cosh(k h) exp(i k (x cos b + y sin b))
// and its gradient, written with decaying exponentials so that large k h does not overflow.
struct Incident {
  Complex psi;
  Eigen::Vector3cd gradient;
};
Incident incident(const Eigen::Vector3d& x, double k, double depth, double beta) {
  const double deep = std::exp(k * x.z());
  double vertical = deep, vertical_dz = k * deep;
  if (std::isfinite(depth)) {
    const double e = std::exp(-2.0 * k * (x.z() + depth)), eh = std::exp(-2.0 * k * depth);
    vertical = deep * (1.0 + e) / (1.0 + eh);
    vertical_dz = k * deep * (1.0 - e) / (1.0 + eh);
  }
  const Complex phase = std::exp(I * k * (x.x() * std::cos(beta) + x.y() * std::sin(beta)));
  Incident w;
  w.psi = vertical * phase;
  w.gradient = Eigen::Vector3cd(I * k * std::cos(beta) * w.psi, I * k * std::sin(beta) * w.psi, vertical_dz * phase);
  return w;
}

}  // namespace solver

std::string_view to_string(LidMode mode) {
  switch (mode) {
    case LidMode::automatic: return "auto";
    case LidMode::on: return "on";
    case LidMode::off: return "off";
  }
  return "auto";
}

LidMode lid_mode_from_string(std::string_view text) {
  if (text == "auto") return LidMode::automatic;
  if (text == "on") return LidMode::on;
  if (text == "off") return LidMode::off;
  check::fail("lid", "-", "auto, on or off", text);
}

std::string_view to_string(SelfTerm term) {
  switch (term) {
    case SelfTerm::automatic: return "auto";
    case SelfTerm::flux: return "flux";
    case SelfTerm::flat: return "flat";
  }
  return "?";
}

SelfTerm self_term_from_string(std::string_view text) {
  if (text == "auto") return SelfTerm::automatic;
  if (text == "flux") return SelfTerm::flux;
  if (text == "flat") return SelfTerm::flat;
  throw InvalidArgument("self_term must be \"auto\", \"flux\" or \"flat\", got \"" + std::string(text) + "\"");
}

std::string_view to_string(HullVelocity method) {
  switch (method) {
    case HullVelocity::automatic: return "auto";
    case HullVelocity::gradient: return "gradient";
    case HullVelocity::sources: return "sources";
  }
  return "?";
}

HullVelocity hull_velocity_from_string(std::string_view text) {
  if (text == "auto") return HullVelocity::automatic;
  if (text == "gradient") return HullVelocity::gradient;
  if (text == "sources") return HullVelocity::sources;
  throw InvalidArgument("hull_velocity must be \"auto\", \"gradient\" or \"sources\", got \"" + std::string(text) + "\"");
}

namespace solver {
// automatic -> flux or flat for this hull.
SelfTerm resolved_self_term(SelfTerm term, std::span<const Panel> hull) {
  if (term != SelfTerm::automatic) return term;
  return detail::has_sharp_concave_edge(hull) ? SelfTerm::flat : SelfTerm::flux;
}
}  // namespace solver

bool SolverOptions::IsValid(std::string* why) const {
  auto fail = [&](std::string message) {
    if (why) *why = std::move(message);
    return false;
  };
  if (!rotation_centre.allFinite()) return fail("rotation_centre [m] must be finite");
  if (threads < 0) return fail(detail::format("threads [-] must be >= 0, got {}", threads));
  if (!(lid_panel_size >= 0) || !std::isfinite(lid_panel_size))
    return fail("lid_panel_size [m] must be >= 0 (0: automatic), got " + check::format_number(lid_panel_size));
  if (!(lid_depth >= 0) || !std::isfinite(lid_depth))
    return fail("lid_depth [m] must be >= 0 (0: automatic), got " + check::format_number(lid_depth));
  if (wave_quadrature != 1 && wave_quadrature != 2) return fail(detail::format("wave_quadrature [-] must be 1 or 2, got {}", wave_quadrature));
  if (!(near_radius >= 1) || !std::isfinite(near_radius))
    return fail("near_radius [panel radii] must be >= 1, got " + check::format_number(near_radius));
  if (!(far_radius >= near_radius) || !std::isfinite(far_radius))
    return fail("far_radius [panel radii] must be >= near_radius, got " + check::format_number(far_radius));
  return true;
}

FrequencyResult solve_frequency(const Mesh& mesh, const GreenFunction& green, std::span<const double> wave_directions,
                                const Environment& env, const SolverOptions& options, std::span<const double> self_terms) {
  using namespace solver;
  std::string why;
  if (!options.IsValid(&why)) throw InvalidArgument(why);
  const auto* limit = dynamic_cast<const LimitGreenFunction*>(&green);
  const double omega = green.omega();
  const double image = limit ? limit->image_sign() : 1.0;
  const bool infinite = std::isinf(omega);

  // The lid (extended boundary integral equation): panels on z = -lid_depth inside the waterline.
  FrequencyResult result;
  result.omega = omega;
  result.wavenumber = green.wavenumber();
  const bool piercing = mesh.pierces_free_surface();
  const bool want_lid = options.lid == LidMode::on || (options.lid == LidMode::automatic && piercing && !limit);
  std::vector<Panel> lid;
  if (want_lid) {
    lid = mesh.lid_panels;
    if (lid.empty() && piercing) {
      double mean_area = 0.0;
      for (const auto& g : mesh.geometry()) mean_area += g.area;
      mean_area /= static_cast<double>(mesh.size());
      const double size = options.lid_panel_size > 0 ? options.lid_panel_size : std::sqrt(mean_area);
      const double depth = options.lid_depth > 0 ? options.lid_depth : 0.25 * size;
      lid = lid_panels(mesh, size, -depth);
    }
  }
  result.lid_used = !lid.empty();
  result.lid_panels = lid.size();

  const std::size_t nb = mesh.size(), n = nb + lid.size();
  std::vector<detail::PanelData> panels, images;
  panels.reserve(n);
  images.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Panel& p = j < nb ? mesh.panels[j] : lid[j - nb];
    panels.push_back(detail::panel_data(p));
    images.push_back(detail::panel_data(detail::mirrored_in_free_surface(p)));
  }
  std::vector<std::vector<detail::GaussPoint>> wave_points(n);
  if (!limit)
    for (std::size_t j = 0; j < n; ++j)
      wave_points[j] = options.wave_quadrature == 1 ? std::vector<detail::GaussPoint>{{panels[j].geometry.centroid, panels[j].geometry.area}}
                                                    : panels[j].gauss;

  // Right-hand sides: six radiation modes, then one diffraction problem per heading (none at omega = inf).
  const std::size_t headings = infinite ? 0 : wave_directions.size();
  const double k = result.wavenumber;
  Eigen::MatrixXcd V = Eigen::MatrixXcd::Zero(n, static_cast<Eigen::Index>(6 + headings));
  std::vector<Eigen::Matrix<double, 6, 1>> normals(nb);
  std::vector<std::vector<Incident>> waves(headings, std::vector<Incident>(nb));
  for (std::size_t i = 0; i < nb; ++i) {
    const auto& g = panels[i].geometry;
    normals[i] = generalised_normal(g.centroid, g.normal, options.rotation_centre);
    for (int m = 0; m < 6; ++m) V(static_cast<Eigen::Index>(i), m) = normals[i](m);
    for (std::size_t h = 0; h < headings; ++h) {
      waves[h][i] = incident(g.centroid, k, env.depth, wave_directions[h]);
      V(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(6 + h)) = -g.normal.cast<Complex>().dot(waves[h][i].gradient);
    }
  }
  // K sigma = V with K_ij = delta_ij / 2 - (1/4 pi) n_i . grad integral_j G; S_ij = -(1/4 pi) integral_j G,
  // solved on the planes of symmetry of hull and lid (symmetry.hpp) when there are any.
  const detail::RankineZones zones{options.near_radius, options.far_radius};
  const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const double factor = -1.0 / (4.0 * pi);
  // The hull's self terms 1/2 + c_i (SelfTerm::flux, detail/self_term.hpp); the lid is flat: c = 0 there.
  std::vector<double> self_correction(n, 0.0);
  result.self_term = resolved_self_term(options.self_term, mesh.panels);
  if (result.self_term == SelfTerm::flux) {
    if (self_terms.size() == nb)
      std::copy(self_terms.begin(), self_terms.end(), self_correction.begin());
    else
      std::ranges::copy(detail::flux_consistent_self_terms(mesh.panels, zones, threads), self_correction.begin());
  }
  // The integrals over panel j of 1/r + image/r1 and of their gradient at the centroid of panel i (exact or
  // approximated by zones, rankine.hpp).
  auto rankine_part = [&](std::size_t i, std::size_t j) {
    const Eigen::Vector3d& x = panels[i].geometry.centroid;
    const auto direct = detail::rankine(panels[j], x, zones, i == j);
    const auto mirror = detail::rankine(images[j], x, zones);
    return std::pair{Complex(direct.potential + image * mirror.potential), Eigen::Vector3cd((direct.gradient + image * mirror.gradient).cast<Complex>())};
  };
  // The integral over panel j of G and of grad_x G at the centroid of panel i.
  auto panel_integrals = [&](std::size_t i, std::size_t j) {
    auto [value, gradient] = rankine_part(i, j);
    const Eigen::Vector3d& x = panels[i].geometry.centroid;
    for (const auto& q : wave_points[j]) {
      const auto w = green.wave_part(x, q.point);
      value += q.weight * w.value;
      gradient += q.weight * w.gradient;
    }
    return std::pair{value, gradient};
  };
  // K_ij and S_ij from the integrals. The jump of dphi/dn across a source sheet: +sigma/2 on the side the normal
  // points to (the fluid, for the hull); the lid's zero normal velocity is imposed on its lower side, inside the
  // body: -sigma/2.
  auto entry = [&](std::size_t i, std::size_t j, Complex value, const Eigen::Vector3cd& gradient) {
    const double jump = i < nb ? 0.5 : -0.5;
    return detail::Influence{factor * panels[i].geometry.normal.cast<Complex>().dot(gradient) + (i == j ? jump + self_correction[i] : 0.0), factor * value};
  };
  auto influence = [&](std::size_t i, std::size_t j) {
    const auto [value, gradient] = panel_integrals(i, j);
    return entry(i, j, value, gradient);
  };
  // Reciprocity (one-point wave quadrature: the wave part at the two centroids): one Green-function evaluation for
  // K_ij, S_ij and the mirrored K_i2j2, S_i2j2 (symmetric_solve.hpp), the 1/r integrals per entry.
  auto reciprocal = [&](std::size_t i, std::size_t j, std::size_t i2, std::size_t j2, const Eigen::Vector3d& reflection) {
    auto [value, gradient] = rankine_part(i, j);
    auto [value2, gradient2] = rankine_part(i2, j2);
    const auto w = green.wave_part_pair(panels[i].geometry.centroid, panels[j].geometry.centroid);
    const double area = panels[j].geometry.area, area2 = panels[j2].geometry.area;
    value += area * w.value;
    gradient += area * w.gradient;
    value2 += area2 * w.value;
    gradient2 += area2 * (reflection.cast<Complex>().cwiseProduct(w.source_gradient));
    return std::array<detail::Influence, 2>{entry(i, j, value, gradient), entry(i2, j2, value2, gradient2)};
  };
  const bool use_reciprocity = !limit && options.wave_quadrature == 1;
  const bool use_symmetry = options.symmetry == SymmetryMode::automatic;
  const PanelSymmetry symmetry = find_symmetry(mesh.panels, lid, use_symmetry, use_symmetry);
  result.symmetry_x = symmetry.x_plane;
  result.symmetry_y = symmetry.y_plane;
  const auto solution = use_reciprocity ? detail::solve_by_symmetry(symmetry, nb, V, threads, influence, reciprocal)
                                        : detail::solve_by_symmetry(symmetry, nb, V, threads, influence);
  const Eigen::MatrixXcd& sigma = solution.sigma;
  const Eigen::MatrixXcd& phi = solution.phi;  // potentials at the hull's centroids, per unit velocity / per psi

  // With hull_flow: the fluid velocity at the hull's centroids (near-field drift). Its normal part is the boundary
  // condition V; its tangential part the least-squares gradient of the potential over each panel's neighbours
  // (detail/surface_gradient.hpp; on curved hulls the sources' principal-value velocity has a first-order error).
  // A panel without a stencil takes the sources' velocity: the principal value plus the jump (1/2 + c) sigma n,
  // from a pass of velocity integrals over its row only.
  const bool hull_flow = options.hull_flow && !limit;
  if (hull_flow) {
    const auto gradients = detail::surface_gradients(mesh.panels);
    // automatic: the potential's gradient on smooth hulls solved with the flux self term (with the flat term the
    // potential itself carries the first-order error, and the sources' velocity was measured closer).
    const bool use_gradient = options.hull_velocity == HullVelocity::gradient ||
                              (options.hull_velocity == HullVelocity::automatic && !gradients.sharp_edges && result.self_term == SelfTerm::flux);
    result.hull_velocity_method = use_gradient ? HullVelocity::gradient : HullVelocity::sources;
    result.hull_velocity = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(3 * nb), sigma.cols());
    std::vector<std::size_t> from_sources;
    for (std::size_t i = 0; i < nb; ++i) {
      const auto row = static_cast<Eigen::Index>(i);
      const auto& stencil = gradients.panels[i];
      if (!use_gradient || !stencil.valid()) {
        from_sources.push_back(i);
        continue;
      }
      auto u = result.hull_velocity.middleRows<3>(3 * row);
      u = (panels[i].geometry.normal - stencil.normal_part).cast<Complex>() * V.row(row);
      for (const auto& [j, w] : stencil.terms) u += w.cast<Complex>() * (phi.row(static_cast<Eigen::Index>(j)) - phi.row(row));
    }
    detail::run_in_threads(from_sources.size(), threads, [&](std::size_t m) {
      const std::size_t i = from_sources[m];
      Eigen::MatrixXcd integrals(3, static_cast<Eigen::Index>(n));
      for (std::size_t j = 0; j < n; ++j) integrals.col(static_cast<Eigen::Index>(j)) = factor * panel_integrals(i, j).second;
      result.hull_velocity.middleRows<3>(static_cast<Eigen::Index>(3 * i)) =
          integrals * sigma + (0.5 + self_correction[i]) * panels[i].geometry.normal.cast<Complex>() * sigma.row(static_cast<Eigen::Index>(i));
    });
    result.hull_potential = phi;
    // Diffraction columns per unit wave amplitude, with the incident wave: -(i g / omega) (psi + solved).
    const Complex scale = -I * env.g / omega;
    for (std::size_t h = 0; h < headings; ++h) {
      const auto col = static_cast<Eigen::Index>(6 + h);
      for (std::size_t i = 0; i < nb; ++i) {
        const auto row = static_cast<Eigen::Index>(i);
        result.hull_potential(row, col) = scale * (waves[h][i].psi + phi(row, col));
        result.hull_velocity.block<3, 1>(3 * row, col) = scale * (waves[h][i].gradient + result.hull_velocity.block<3, 1>(3 * row, col));
      }
    }
  }

  // Kochin functions H(theta_m) = sum_j sigma_j integral_j Z(zeta) exp(-i k (xi_x cos + xi_y sin)) dS over hull and
  // lid, with the points and weights G_wave used (so H is the exact far field of the discrete solution).
  if (!limit) {
    double radius = 0.0;
    for (const auto& p : panels) radius = std::max(radius, p.geometry.centroid.head<2>().norm() + p.geometry.radius);
    const int directions = kochin_direction_count(k, radius);
    Eigen::MatrixXcd E(directions, static_cast<Eigen::Index>(n));
    for (int m = 0; m < directions; ++m) {
      const double theta = 2.0 * pi * m / directions, c = std::cos(theta), s = std::sin(theta);
      for (std::size_t j = 0; j < n; ++j) {
        Complex e = 0.0;
        for (const auto& q : wave_points[j]) e += q.weight * std::abs(incident(q.point, k, env.depth, 0.0).psi) *
                                                  std::exp(-I * k * (q.point.x() * c + q.point.y() * s));
        E(m, static_cast<Eigen::Index>(j)) = e;
      }
    }
    result.kochin_radiation = E * sigma.leftCols(6);
    // The diffraction potential is -(i g / omega) times the solved one (per psi).
    result.kochin_diffraction = (-I * env.g / omega) * (E * sigma.rightCols(static_cast<Eigen::Index>(headings)));
  }

  // Radiation: A + i B / omega = -rho integral phi_k n_j dS.
  for (int r = 0; r < 6; ++r)
    for (int j = 0; j < 6; ++j) {
      Complex integral = 0.0;
      for (std::size_t i = 0; i < nb; ++i) integral += phi(static_cast<Eigen::Index>(i), r) * normals[i](j) * panels[i].geometry.area;
      result.added_mass(r, j) = -env.rho * integral.real();
      result.radiation_damping(r, j) = limit ? 0.0 : -env.rho * omega * integral.imag();
    }
  // Exciting forces per unit amplitude: F = -i omega rho integral phi n = -rho g integral (psi-part) n, since
  // phi_0 = -(i g / omega) psi and phi_D likewise; Haskind: F_ex = -rho g integral (psi n_j - phi_j dpsi/dn) dS.
  const auto nh = static_cast<Eigen::Index>(wave_directions.size());
  result.froude_krylov = result.diffraction = result.excitation = result.excitation_haskind = Eigen::MatrixXcd::Zero(nh, 6);
  for (std::size_t h = 0; h < headings; ++h)
    for (int j = 0; j < 6; ++j) {
      Complex fk = 0.0, diffraction = 0.0, haskind = 0.0;
      for (std::size_t i = 0; i < nb; ++i) {
        const double a = panels[i].geometry.area;
        const auto& w = waves[h][i];
        const Complex dpsi_dn = panels[i].geometry.normal.cast<Complex>().dot(w.gradient);  // Eigen conjugates the left operand
        fk += w.psi * normals[i](j) * a;
        diffraction += phi(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(6 + h)) * normals[i](j) * a;
        haskind += (w.psi * normals[i](j) - phi(static_cast<Eigen::Index>(i), j) * dpsi_dn) * a;
      }
      const auto row = static_cast<Eigen::Index>(h);
      result.froude_krylov(row, j) = -env.rho * env.g * fk;
      result.diffraction(row, j) = -env.rho * env.g * diffraction;
      result.excitation(row, j) = result.froude_krylov(row, j) + result.diffraction(row, j);
      result.excitation_haskind(row, j) = -env.rho * env.g * haskind;
    }
  if (!result.added_mass.allFinite() || !result.radiation_damping.allFinite() || !result.excitation.allFinite() ||
      !result.excitation_haskind.allFinite())
    throw NumericalError(detail::format("panel method at omega = {} rad/s: a coefficient is not finite (singular system?)", omega));
  if (!limit) {
    result.drift_force_fixed = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(headings), 3);
    for (std::size_t h = 0; h < headings; ++h)
      result.drift_force_fixed.row(static_cast<Eigen::Index>(h)) =
          far_field_drift(total_kochin(result, h, nullptr), wave_directions[h], k, omega, env, options.rotation_centre).transpose();
  }
  if (hull_flow) {
    result.drift_force_near_field_fixed = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(headings), 6);
    for (std::size_t h = 0; h < headings; ++h)
      result.drift_force_near_field_fixed.row(static_cast<Eigen::Index>(h)) =
          near_field_drift(mesh, result, h, nullptr, env, options.rotation_centre).total().transpose();
  }
  return result;
}

BemResults solve(const Mesh& mesh, std::span<const double> omegas, std::span<const double> wave_directions, const Environment& env,
                 const SolverOptions& options) {
  env.validate();
  check::not_empty(omegas.size(), "omega");
  for (double w : omegas)
    if (!(w >= 0)) check::fail("omega", "rad/s", ">= 0 (0 and inf: the exact limits)", w);
  check::all_finite(wave_directions, "wave_direction", "rad");
  std::string why;
  if (!options.IsValid(&why)) throw InvalidArgument(why);
  check_mesh(mesh);
  BemResults out;
  out.omega.assign(omegas.begin(), omegas.end());
  out.wave_directions.assign(wave_directions.begin(), wave_directions.end());
  out.environment = env;
  out.options = options;
  out.panels = mesh.size();
  for (double w : omegas)
    if ((w == 0.0 || std::isinf(w)) && !env.is_deep())
      check::fail("omega", "rad/s", "finite and > 0 in finite depth (the limits 0 and inf are deep-water only)", w);
  const int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // The self term depends on the hull alone: chosen and (flux) computed once for every frequency.
  SolverOptions resolved = options;
  resolved.self_term = solver::resolved_self_term(options.self_term, mesh.panels);
  const std::vector<double> self_terms = resolved.self_term == SelfTerm::flux
                                             ? detail::flux_consistent_self_terms(mesh.panels, {options.near_radius, options.far_radius}, threads)
                                             : std::vector<double>{};
  auto one_frequency = [&](double w, const SolverOptions& o) {
    if (w == 0.0 || std::isinf(w)) {
      const LimitGreenFunction g(w == 0.0 ? LimitGreenFunction::Limit::zero_frequency : LimitGreenFunction::Limit::infinite_frequency);
      return solve_frequency(mesh, g, wave_directions, env, o, self_terms);
    }
    const auto g = green_function(w, env);
    return solve_frequency(mesh, *g, wave_directions, env, o, self_terms);
  };
  if (threads == 1 || omegas.size() < static_cast<std::size_t>(threads)) {
    for (double w : omegas) out.frequencies.push_back(one_frequency(w, resolved));
    return out;
  }
  // At least as many frequencies as threads: the frequencies in parallel, one thread each (the same results: a
  // solve does not depend on its thread count; memory: one frequency's matrices per thread). One LAPACK thread
  // set here, around the parallel region (detail::LapackThreads), and errors carried back to this thread.
  SolverOptions single = resolved;
  single.threads = 1;
  std::vector<FrequencyResult> results(omegas.size());
  std::vector<std::exception_ptr> errors(omegas.size());
  {
    const detail::LapackThreads lapack_threads(1);
    detail::run_in_threads(omegas.size(), threads, [&](std::size_t f) {
      try {
        results[f] = one_frequency(omegas[f], single);
      } catch (...) {
        errors[f] = std::current_exception();
      }
    });
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  out.frequencies = std::move(results);
  return out;
}

}  // namespace nami::bem
