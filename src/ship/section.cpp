// Frank's (1967) close-fit method in Green's-theorem form (docs/theory/ship.md, section 1):
//   pi phi(p_i) + sum_j phi_j int_j dG/dn_q ds = sum_j V_j int_j G ds        (p_i on the contour)
//               sum_j phi_j int_j dG/dn_q ds = sum_j V_j int_j G ds        (p inside the body)
// with constant phi and V = dphi/dn on each straight panel, n out of the body into the fluid, G the
// free-surface Green function of detail/green_function_2d.hpp, and the interior rows (Ogilvie & Shin 1978)
// solved with the contour rows in least squares; they remove the irregular frequencies.
#include "nami/ship/section.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <mutex>
#include <optional>

#include "hydro/detail/edge_basis.hpp"
#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "ship/detail/finite_depth_section_green.hpp"
#include "ship/detail/green_function_2d.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/complex.hpp"
#include "nami/waves/dispersion.hpp"

namespace nami::ship {

// One straight panel of the section's contour (held by SectionSolver::Impl, hence not file-local).
namespace detail {
struct SectionPanel {
  double ay, az, by, bz;  // ends
  double my, mz;          // midpoint (collocation)
  double ny, nz;          // unit normal into the fluid
  double length;
  std::array<double, 3> n;  // generalized normals: Sway, Heave, Roll
};
}  // namespace detail

std::string_view section_dof_name(int dof) {
  static constexpr std::string_view names[] = {"Sway", "Heave", "Roll"};
  if (dof < 0 || dof > 2) throw InvalidArgument("section dof must be 0 (Sway), 1 (Heave) or 2 (Roll), got " + std::to_string(dof));
  return names[dof];
}

// --- offsets ----------------------------------------------------------------------------------------

void SectionOffsets::validate() const {
  check::same_size(y.size(), z.size(), "offsets y", "offsets z");
  if (y.size() < 2) check::fail("offsets", "-", "at least 2 points (keel and waterline)", static_cast<double>(y.size()));
  for (std::size_t i = 0; i < y.size(); ++i) {
    const std::string at = "offset " + std::to_string(i + 1);
    check::non_negative(y[i], at + " half-breadth y", "m");
    check::finite(z[i], at + " z", "m");
    if (z[i] > 0.0) check::fail(at + " z", "m", "<= 0 (below the still water line)", z[i]);
    if (i > 0 && y[i] == y[i - 1] && z[i] == z[i - 1]) check::fail(at, "m", "different from the previous point", y[i]);
  }
  if (y.front() != 0.0) check::fail("offset 1 (keel) half-breadth y", "m", "0 (on the centre plane)", y.front());
  if (z.back() != 0.0) check::fail("last offset (waterline) z", "m", "0", z.back());
  if (!(y.back() > 0.0)) check::fail("last offset (waterline) half-breadth y", "m", "> 0", y.back());
  if (!(z.front() < 0.0)) check::fail("offset 1 (keel) z", "m", "< 0", z.front());
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    if (!(y[i] > 0.0)) check::fail("offset " + std::to_string(i + 1) + " half-breadth y", "m", "> 0 between keel and waterline", y[i]);
    if (!(z[i] < 0.0)) check::fail("offset " + std::to_string(i + 1) + " z", "m", "< 0 between keel and waterline", z[i]);
  }
}

double SectionOffsets::half_beam() const { return y.back(); }
double SectionOffsets::draft() const {
  double d = 0.0;
  for (double v : z) d = std::max(d, -v);
  return d;
}
double SectionOffsets::area() const {
  // Shoelace over the starboard half closed along z = 0 and y = 0, doubled.
  double twice = 0.0;
  for (std::size_t i = 0; i + 1 < y.size(); ++i) twice += y[i] * z[i + 1] - y[i + 1] * z[i];
  return std::abs(twice);  // the closing segments (waterline to centre to keel) add nothing
}

SectionOffsets semicircle_offsets(double radius, int points) {
  check::positive(radius, "radius", "m");
  check::integer_in_range(points, 2, 100000, "points");
  SectionOffsets o;
  for (int i = 0; i <= points; ++i) {
    const double t = 0.5 * pi * i / points;  // angle from the downward vertical
    o.y.push_back(i == 0 ? 0.0 : radius * std::sin(t));
    o.z.push_back(i == points ? 0.0 : -radius * std::cos(t));
  }
  return o;
}

SectionOffsets rectangle_offsets(double half_beam, double draft, int points_bottom, int points_side) {
  check::positive(half_beam, "half_beam", "m");
  check::positive(draft, "draft", "m");
  check::integer_in_range(points_bottom, 1, 100000, "points_bottom");
  check::integer_in_range(points_side, 1, 100000, "points_side");
  SectionOffsets o;
  for (int i = 0; i <= points_bottom; ++i) {
    o.y.push_back(half_beam * i / points_bottom);
    o.z.push_back(-draft);
  }
  for (int i = 1; i <= points_side; ++i) {
    o.y.push_back(half_beam);
    o.z.push_back(i == points_side ? 0.0 : -draft * (1.0 - static_cast<double>(i) / points_side));
  }
  return o;
}

// --- Lewis forms --------------------------------------------------------------------------------------

LewisForm lewis_form(double beam, double draft, double area_coefficient) {
  check::positive(beam, "beam B", "m");
  check::positive(draft, "draft T", "m");
  check::positive(area_coefficient, "area coefficient sigma", "-");
  const double H = beam / (2.0 * draft);
  const double s = 4.0 * area_coefficient / pi;
  const double c = (H - 1.0) / (H + 1.0);
  const double C1 = (3.0 + s) + (1.0 - s) * c * c;
  const double disc = 9.0 - 2.0 * C1;
  const std::string where = " (B/2T = " + check::format_number(H) + ")";
  if (!(disc >= 0.0))
    check::fail("area coefficient sigma" + where, "-", "small enough for a real Lewis coefficient a3 (9 - 2 C1 >= 0)", area_coefficient);
  LewisForm f;
  f.a3 = (-C1 + 3.0 + std::sqrt(disc)) / C1;
  f.a1 = (1.0 + f.a3) * c;
  f.scale = beam / (2.0 * (1.0 + f.a1 + f.a3));
  // dz/dzeta = a (1 - a1 u - 3 a3 u^2), u = zeta^-2: both roots must lie outside |u| <= 1, otherwise the
  // contour loops or is re-entrant (the conventional forms; Journee & Adegeest 2003, section 3.2.3).
  const double qa = -3.0 * f.a3, qb = -f.a1;
  bool valid = true;
  if (std::abs(qa) < 1e-15) {
    valid = std::abs(f.a1) < 1.0;
  } else {
    const Complex d = std::sqrt(Complex(qb * qb - 4.0 * qa, 0.0));
    for (const Complex root : {(-qb + d) / (2.0 * qa), (-qb - d) / (2.0 * qa)})
      if (std::abs(root) <= 1.0) valid = false;
  }
  // Conventional forms also have their widest point on the waterline and their deepest on the keel: from the
  // curvature of y(t) at t = pi/2 and of z(t) at t = 0, a3 >= -(1 - |a1|) / 9 (otherwise a bulging side or a
  // hollow bottom, whose B and T are not the extreme dimensions).
  if (f.a3 < -(1.0 - std::abs(f.a1)) / 9.0) valid = false;
  if (!valid)
    check::fail("area coefficient sigma" + where, "-",
                "inside the range of conventional Lewis forms (the mapping has a singular point on or outside the unit circle: "
                "a looped or re-entrant contour, or B and T not the extreme dimensions; a1 = " + check::format_number(f.a1) + ", a3 = " + check::format_number(f.a3) + ")",
                area_coefficient);
  return f;
}

SectionOffsets lewis_offsets(const LewisForm& f, int points) {
  check::positive(f.scale, "Lewis scale a", "m");
  check::integer_in_range(points, 3, 100000, "points");
  SectionOffsets o;
  for (int i = 0; i <= points; ++i) {
    const double t = 0.5 * pi * i / points;  // 0 at the keel, pi/2 at the waterline
    o.y.push_back(i == 0 ? 0.0 : f.scale * ((1.0 + f.a1) * std::sin(t) - f.a3 * std::sin(3.0 * t)));
    o.z.push_back(i == points ? 0.0 : -f.scale * ((1.0 - f.a1) * std::cos(t) + f.a3 * std::cos(3.0 * t)));
  }
  return o;
}

double lewis_heave_added_mass_infinite(const LewisForm& f, double rho) {
  check::positive(rho, "rho", "kg/m^3");
  return 0.5 * pi * rho * f.scale * f.scale * ((1.0 + f.a1) * (1.0 + f.a1) + 3.0 * f.a3 * f.a3);
}

// --- the solver ---------------------------------------------------------------------------------------

bool SectionOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& text) {
    if (why) *why = text;
    return false;
  };
  if (min_panels < 4 || min_panels > 4000) return fail("min_panels [-] must be in [4, 4000], got " + std::to_string(min_panels));
  if (quadrature_points < 1 || quadrature_points > 16)
    return fail("quadrature_points [-] must be in [1, 16], got " + std::to_string(quadrature_points));
  if (!std::isfinite(reference_z)) return fail("reference_z [m] must be finite, got " + check::format_number(reference_z));
  return true;
}

struct SectionSolver::Impl {
  SectionOffsets offsets;
  Environment environment;
  SectionOptions options;
  std::vector<detail::SectionPanel> panels;
  std::vector<std::array<double, 2>> interior;  // points (y, z) inside the body on the inner waterline
  // The frequency-independent Rankine parts of the influence rows computed below (starboard rows only), once per
  // section: int ln r ds and int d/dn ln r ds over panel j from row point i, and the same over the image panel.
  Eigen::MatrixXd log_direct, log_image, normal_direct, normal_image;
  // The heave system's wave part as a series in K for K zeta_max <= low_frequency_limit (see heave_series()), built on
  // the first low-frequency heave_radiation() call.
  struct HeaveSeries {
    double k_max = 0.0, zeta_max = 0.0;     // [rad/m], [m]
    int terms = 0;                           // m = 0 .. terms - 1
    // Per entry (r, j) of D, column-major, the coefficients of K^m contiguous in m: of K^m (complex), of K^m ln K (real).
    std::vector<Complex> d;
    std::vector<double> d_log;
    // S enters only through the right-hand side S V, V the (frequency-free) heave normals: per row r the coefficients
    // of S V in the same layout, and its Rankine part.
    std::vector<Complex> rhs;
    std::vector<double> rhs_log;
    std::vector<double> rhs_rankine;
  };
  mutable std::once_flag heave_series_once;
  mutable HeaveSeries heave_series_data;

  [[nodiscard]] Eigen::Index rows() const { return static_cast<Eigen::Index>(panels.size() + interior.size()); }
  // Rows of the starboard half: panels 0 .. n/2 - 1 and interior points 0 .. m/2 - 1; the port rows are their mirrors.
  [[nodiscard]] bool computed_row(Eigen::Index i) const {
    const auto n = static_cast<Eigen::Index>(panels.size()), m = static_cast<Eigen::Index>(interior.size());
    return !((i < n && i >= n / 2) || (i >= n && i - n >= m / 2));
  }
  [[nodiscard]] std::array<double, 2> row_point(Eigen::Index i) const {
    const auto n = static_cast<Eigen::Index>(panels.size());
    return i < n ? std::array<double, 2>{panels[i].my, panels[i].mz} : interior[i - n];
  }

  void tabulate_rankine() {
    const auto n = static_cast<Eigen::Index>(panels.size());
    log_direct.setZero(rows(), n), log_image.setZero(rows(), n), normal_direct.setZero(rows(), n), normal_image.setZero(rows(), n);
    for (Eigen::Index i = 0; i < rows(); ++i) {
      if (!computed_row(i)) continue;
      const auto [py, pz] = row_point(i);
      for (Eigen::Index j = 0; j < n; ++j) {
        const detail::SectionPanel& q = panels[j];
        const auto direct = detail::rankine_panel(py, pz, q.ay, q.az, q.by, q.bz, q.ny, q.nz, i == j);
        // ln r' over the panel = ln r over its image (z -> -z) with the reflected normal.
        const auto image = detail::rankine_panel(py, pz, q.ay, -q.az, q.by, -q.bz, q.ny, -q.nz, false);
        log_direct(i, j) = direct.log, log_image(i, j) = image.log;
        normal_direct(i, j) = direct.normal, normal_image(i, j) = image.normal;
      }
    }
  }

  // The correction of the Green function for the finite depth at K (none in deep water or at K = inf).
  [[nodiscard]] std::optional<detail::FiniteDepthCorrection> finite_depth(double K) const {
    if (environment.is_deep() || !std::isfinite(K)) return std::nullopt;
    return detail::FiniteDepthCorrection(K, environment.depth);
  }

  // The influence coefficients of panel j at row point i for K (inf: phi = 0 on z = 0): D (dG/dn_q, with pi on the
  // diagonal) and S (G), the Rankine parts from the tables and the wave part W by Gauss-Legendre on the panel.
  // `depth`: the finite-depth correction of the Green function at this K (nullptr in deep water).
  void entry(Eigen::Index i, Eigen::Index j, const detail::WaveNumber* K, const hydro::detail::GaussRule& gauss, Complex& d, Complex& s,
             const detail::FiniteDepthCorrection* depth = nullptr) const {
    const auto [py, pz] = row_point(i);
    const detail::SectionPanel& q = panels[static_cast<std::size_t>(j)];
    const double sign = K ? 1.0 : -1.0;  // G = ln r + ln r' + W, or ln r - ln r' at K = inf
    d = normal_direct(i, j) + sign * normal_image(i, j);
    s = log_direct(i, j) + sign * log_image(i, j);
    if (K) {
      for (std::size_t g = 0; g < gauss.x.size(); ++g) {
        const double t = 0.5 * (1.0 + gauss.x[g]);
        const double qy = q.ay + t * (q.by - q.ay), qz = q.az + t * (q.bz - q.az);
        const auto W = detail::green_remainder(*K, py, pz, qy, qz);
        const double w = 0.5 * gauss.w[g] * q.length;
        s += w * W.value;
        d += w * (W.dy_q * q.ny + W.dz_q * q.nz);
      }
      if (depth) {  // the correction is smooth (away from the sea bed): two Gauss points
        const auto& two = hydro::detail::gauss_legendre(2);
        for (std::size_t g = 0; g < two.x.size(); ++g) {
          const double t = 0.5 * (1.0 + two.x[g]);
          const auto D = (*depth)(py, pz, q.ay + t * (q.by - q.ay), q.az + t * (q.bz - q.az));
          const double w = 0.5 * two.w[g] * q.length;
          s += w * D.value;
          d += w * (D.dy_q * q.ny + D.dz_q * q.nz);
        }
      }
    }
    if (i == j) d += pi;
  }

  // Influence matrices for K (inf: phi = 0 on z = 0). Rows: contour points then interior points.
  void matrices(double K, Eigen::MatrixXcd& D, Eigen::MatrixXcd& S) const {
    const auto n = static_cast<Eigen::Index>(panels.size());
    const auto m = static_cast<Eigen::Index>(interior.size());
    const std::optional<detail::WaveNumber> wave = std::isfinite(K) ? std::optional<detail::WaveNumber>(detail::WaveNumber(K)) : std::nullopt;
    D.setZero(n + m, n);
    S.setZero(n + m, n);
    const auto& gauss = hydro::detail::gauss_legendre(options.quadrature_points);
    const std::optional<detail::FiniteDepthCorrection> depth = finite_depth(K);
    // The section is symmetric: rows of the starboard half are computed, the port rows are their mirror images,
    // D(i', j') = D(i, j) with j' = n - 1 - j.
    auto mirror_row = [n, m](Eigen::Index i) { return i < n ? n - 1 - i : n + (m - 1 - (i - n)); };
    for (Eigen::Index i = 0; i < n + m; ++i) {
      if (!computed_row(i)) continue;
      const Eigen::Index im = mirror_row(i);
      for (Eigen::Index j = 0; j < n; ++j) {
        Complex d, s;
        entry(i, j, wave ? &*wave : nullptr, gauss, d, s, depth ? &*depth : nullptr);
        D(i, j) = d;
        S(i, j) = s;
        D(im, n - 1 - j) = d;
        S(im, n - 1 - j) = s;
      }
    }
  }

  // The wave part W of the heave system (the starboard rows, columns j and n - 1 - j added, as heave_potential())
  // as a power series in K (docs/theory/ship.md, "Low frequencies: the influence matrices as series in K"): with
  // w = K zeta, zeta = (z_p + z_q) + i |y_p - y_q|, ln w = ln K + ln zeta and a(x) = e^x (-gamma - S(x)) = sum alpha_m x^m,
  //   H = a(w) + (1 - e^w) ln w,  H' = a(w) - e^w ln w,  e^w = sum K^m zeta^m / m!,
  // every entry of W, dW/dy_q and dW/dz_q is sum_m K^m (u_m + v_m ln K) with u_m complex and v_m real, frequency-free
  // coefficients summed once per section. Truncated after m = low_frequency_terms for K zeta_max <= 4: the first
  // neglected terms are below 4^39 / 39! ~ 2e-23 (times ln-factors of order 1); the sums lose at most e^4 ~ 55 ulp to
  // cancellation (terms up to e^{|w|} against values of order 1).
  static constexpr double low_frequency_limit = 4.0;  // K zeta_max
  static constexpr int low_frequency_terms = 38;

  const HeaveSeries& heave_series() const {
    std::call_once(heave_series_once, [this] {
      const auto n = static_cast<Eigen::Index>(panels.size());
      const auto m = static_cast<Eigen::Index>(interior.size());
      const Eigen::Index half = n / 2, rows_half = half + m / 2;
      constexpr int M = low_frequency_terms;
      // alpha_m by the Cauchy product of e^x and -gamma - S(x), S(x) = sum_{n>=1} (-x)^n / (n n!), in long double.
      std::array<long double, M + 1> alpha{}, inv_factorial{};
      {
        std::array<long double, M + 1> series{};
        long double f = 1.0L;
        for (int k = 0; k <= M; ++k) {
          if (k > 0) f /= k;
          inv_factorial[static_cast<std::size_t>(k)] = f;
          series[static_cast<std::size_t>(k)] = k == 0 ? -0.577215664901532860606512090082402431L : -((k % 2 == 0) ? 1.0L : -1.0L) * f / k;
        }
        for (int k = 0; k <= M; ++k)
          for (int j = 0; j <= k; ++j) alpha[static_cast<std::size_t>(k)] += inv_factorial[static_cast<std::size_t>(j)] * series[static_cast<std::size_t>(k - j)];
      }
      std::array<double, M + 1> alpha_d{}, inv_factorial_d{};  // rounded once: the loops below run in double
      for (std::size_t k = 0; k <= M; ++k) alpha_d[k] = static_cast<double>(alpha[k]), inv_factorial_d[k] = static_cast<double>(inv_factorial[k]);
      HeaveSeries out;
      const std::size_t T = M + 1, entries = static_cast<std::size_t>(rows_half * half);
      out.terms = static_cast<int>(T);
      out.d.assign(entries * T, 0.0);
      out.d_log.assign(entries * T, 0.0);
      out.rhs.assign(static_cast<std::size_t>(rows_half) * T, 0.0);
      out.rhs_log.assign(static_cast<std::size_t>(rows_half) * T, 0.0);
      out.rhs_rankine.assign(static_cast<std::size_t>(rows_half), 0.0);
      const auto& gauss = hydro::detail::gauss_legendre(options.quadrature_points);
      double zeta_max = 0.0;
      for (Eigen::Index j = 0; j < half; ++j)
        for (Eigen::Index r = 0; r < rows_half; ++r) {
          const Eigen::Index i = r < half ? r : n + (r - half);
          const auto [py, pz] = row_point(i);
          const std::size_t at = static_cast<std::size_t>(j * rows_half + r) * T;
          Complex* sd = &out.d[at];
          double* sdl = &out.d_log[at];
          // S(r, j) V_j summed over j into row r (V_j = n_3 of panel j, and of its mirror)
          Complex* ss = &out.rhs[static_cast<std::size_t>(r) * T];
          double* ssl = &out.rhs_log[static_cast<std::size_t>(r) * T];
          const double normal = panels[static_cast<std::size_t>(j)].n[heave];
          const Eigen::Index jm = n - 1 - j;
          out.rhs_rankine[static_cast<std::size_t>(r)] += normal * (log_direct(i, j) + log_image(i, j) + log_direct(i, jm) + log_image(i, jm));
          for (const Eigen::Index column : {j, n - 1 - j}) {
            const detail::SectionPanel& panel = panels[static_cast<std::size_t>(column)];
            for (std::size_t g = 0; g < gauss.x.size(); ++g) {
              const double t = 0.5 * (1.0 + gauss.x[g]);
              const double qy = panel.ay + t * (panel.by - panel.ay), qz = panel.az + t * (panel.bz - panel.az);
              const double weight = 0.5 * gauss.w[g] * panel.length, weight_s = weight * normal;
              const Complex zeta(pz + qz, std::abs(py - qy));
              const double sgn = py > qy ? 1.0 : (py < qy ? -1.0 : 0.0);
              zeta_max = std::max(zeta_max, std::abs(zeta));
              const Complex log_zeta = std::log(zeta);
              const double lr = log_zeta.real(), li = log_zeta.imag(), zr = zeta.real(), zi = zeta.imag();
              const double wy = weight * panel.ny, wz = weight * panel.nz, two_pi = 2.0 * pi;
              // W = -2 Re H + 2 ln K - 2 pi i e^w; H has H' 's coefficients except at m = 0 (no e_0 ln w term).
              ss[0] += weight_s * Complex(-2.0 * alpha_d[0], -two_pi);
              ssl[0] += weight_s * 2.0;
              // One pass over m in real arithmetic: e_m = zeta^m / m!, p_m = alpha_m zeta^m - e_m ln zeta (H' = sum K^m
              // (p_m - e_m ln K)); -2 Re p_m - 2 pi i e_m is W's K^m coefficient (m >= 1) and dz_q's K^{m+1} one
              // (dz_q = dY = -2 K Re H' - 2 pi i K e^w), dy_q = -dX = -sgn (2 K Im H' + 2 pi K e^w) likewise.
              double power_r = 1.0, power_i = 0.0;
              for (int k = 0; k <= M; ++k) {
                const double f = inv_factorial_d[static_cast<std::size_t>(k)], a = alpha_d[static_cast<std::size_t>(k)];
                const double er = power_r * f, ei = power_i * f;
                const double pr = a * power_r - (er * lr - ei * li), pim = a * power_i - (er * li + ei * lr);
                const double dz_r = -2.0 * pr + two_pi * ei, dz_i = -two_pi * er;
                if (k >= 1) {
                  ss[k] += weight_s * Complex(dz_r, dz_i);
                  ssl[k] += weight_s * 2.0 * er;
                }
                if (k < M) {
                  const double dy_r = -sgn * (2.0 * pim + two_pi * er), dy_i = -sgn * two_pi * ei;
                  sd[k + 1] += Complex(wy * dy_r + wz * dz_r, wy * dy_i + wz * dz_i);
                  sdl[k + 1] += wy * sgn * 2.0 * ei + wz * 2.0 * er;
                }
                const double next_r = power_r * zr - power_i * zi;
                power_i = power_r * zi + power_i * zr;
                power_r = next_r;
              }
            }
          }
        }
      out.k_max = low_frequency_limit / zeta_max;
      out.zeta_max = zeta_max;
      heave_series_data = std::move(out);
    });
    return heave_series_data;
  }

  // Heave alone: its potential is symmetric, phi_j = phi_{n-1-j}, so the rows of the starboard half (panels 0 ..
  // n/2 - 1 and interior points 0 .. m/2 - 1) with the columns j and n - 1 - j added are the whole system (the port
  // rows repeat them); the least-squares solution is the same (its residual is half the whole one for every symmetric
  // phi). Returns the n/2 potentials of the starboard panels.
  Eigen::VectorXcd heave_potential(double K) const {
    const auto n = static_cast<Eigen::Index>(panels.size());
    const auto m = static_cast<Eigen::Index>(interior.size());
    const Eigen::Index half = n / 2, rows_half = half + m / 2;
    const detail::WaveNumber wave(K);
    const auto& gauss = hydro::detail::gauss_legendre(options.quadrature_points);
    Eigen::MatrixXcd D(rows_half, half);
    const bool series = options.low_frequency_series && environment.is_deep() && K > 0.0 && K <= heave_series().k_max;
    Eigen::VectorXcd rhs(rows_half);
    if (series) {
      // Rankine parts of both columns, then sum_m K^m (u_m + v_m ln K), for D and for the right-hand side S V.
      const HeaveSeries& hs = heave_series();
      for (Eigen::Index r = 0; r < rows_half; ++r) {
        const Eigen::Index i = r < half ? r : n + (r - half);
        for (Eigen::Index j = 0; j < half; ++j) {
          const Eigen::Index jm = n - 1 - j;
          D(r, j) = normal_direct(i, j) + normal_image(i, j) + normal_direct(i, jm) + normal_image(i, jm) + (i == j || i == jm ? pi : 0.0);
        }
      }
      // The terms of order m are bounded by (K zeta_max)^m / m! (times 1 + |ln K| and 2 pi): summed while that exceeds 1e-18.
      const double log_K = std::log(K), ratio = K * hs.zeta_max;
      std::vector<double> power;
      for (double pw = 1.0, bound = 1.0; static_cast<int>(power.size()) < hs.terms && bound * (1.0 + std::abs(log_K)) > 1e-18;
           bound *= ratio / static_cast<double>(power.size())) {
        power.push_back(pw);
        pw *= K;
      }
      const std::size_t T = static_cast<std::size_t>(hs.terms);
      auto series_sum = [&](const std::vector<Complex>& u, const std::vector<double>& v, std::size_t at) {
        Complex sum = 0.0;
        for (std::size_t k = 0; k < power.size(); ++k) sum += power[k] * (u[at + k] + log_K * v[at + k]);
        return sum;
      };
      for (Eigen::Index j = 0; j < half; ++j)
        for (Eigen::Index r = 0; r < rows_half; ++r) D(r, j) += series_sum(hs.d, hs.d_log, static_cast<std::size_t>(j * rows_half + r) * T);
      for (Eigen::Index r = 0; r < rows_half; ++r)
        rhs(r) = hs.rhs_rankine[static_cast<std::size_t>(r)] + series_sum(hs.rhs, hs.rhs_log, static_cast<std::size_t>(r) * T);
    } else {
      const std::optional<detail::FiniteDepthCorrection> depth = finite_depth(K);
      Eigen::MatrixXcd S(rows_half, half);
      for (Eigen::Index r = 0; r < rows_half; ++r) {
        const Eigen::Index i = r < half ? r : n + (r - half);
        for (Eigen::Index j = 0; j < half; ++j) {
          Complex d1, s1, d2, s2;
          entry(i, j, &wave, gauss, d1, s1, depth ? &*depth : nullptr);
          entry(i, n - 1 - j, &wave, gauss, d2, s2, depth ? &*depth : nullptr);
          D(r, j) = d1 + d2;
          S(r, j) = s1 + s2;
        }
      }
      Eigen::VectorXcd V(half);
      for (Eigen::Index j = 0; j < half; ++j) V(j) = panels[static_cast<std::size_t>(j)].n[heave];
      rhs = S * V;
    }
    if (m == 0) return D.partialPivLu().solve(rhs);
    return D.colPivHouseholderQr().solve(rhs);
  }

  // Potentials on the panels for the right-hand sides V (panels x problems).
  Eigen::MatrixXcd potentials(double K, const Eigen::MatrixXcd& V) const {
    Eigen::MatrixXcd D, S;
    matrices(K, D, S);
    const Eigen::MatrixXcd rhs = S * V;
    if (interior.empty()) return D.partialPivLu().solve(rhs);
    return D.colPivHouseholderQr().solve(rhs);
  }

  // int phi n_i ds for the columns of phi.
  Complex integral(const Eigen::MatrixXcd& phi, Eigen::Index column, int dof) const {
    Complex sum = 0.0;
    for (std::size_t j = 0; j < panels.size(); ++j) sum += phi(static_cast<Eigen::Index>(j), column) * panels[j].n[dof] * panels[j].length;
    return sum;
  }
};

SectionSolver::SectionSolver(const SectionOffsets& offsets, const Environment& environment, const SectionOptions& options) {
  offsets.validate();
  environment.validate();
  if (!environment.is_deep() && !(environment.depth > offsets.draft()))
    check::fail("depth", "m", "> the section's draft " + check::format_number(offsets.draft()) + " m (the keel above the sea bed), or inf",
                environment.depth);
  std::string why;
  if (!options.IsValid(&why)) throw InvalidArgument(why);
  auto impl = std::make_shared<Impl>();
  impl->offsets = offsets;
  impl->environment = environment;
  impl->options = options;
  // Split every segment evenly so that the half contour has at least min_panels panels.
  double perimeter = 0.0;
  for (std::size_t i = 0; i + 1 < offsets.y.size(); ++i) perimeter += std::hypot(offsets.y[i + 1] - offsets.y[i], offsets.z[i + 1] - offsets.z[i]);
  std::vector<std::array<double, 2>> half;  // starboard-to-port order is built below; here keel -> waterline on +y
  half.push_back({offsets.y[0], offsets.z[0]});
  for (std::size_t i = 0; i + 1 < offsets.y.size(); ++i) {
    const double L = std::hypot(offsets.y[i + 1] - offsets.y[i], offsets.z[i + 1] - offsets.z[i]);
    const int pieces = std::max(1, static_cast<int>(std::ceil(options.min_panels * L / perimeter - 1e-9)));
    for (int k = 1; k <= pieces; ++k) {
      // cosine spacing, finer towards both ends of a divided segment (the corners of a chine or a rectangle)
      const double t = 0.5 * (1.0 - std::cos(pi * k / pieces));
      half.push_back({offsets.y[i] + t * (offsets.y[i + 1] - offsets.y[i]), offsets.z[i] + t * (offsets.z[i + 1] - offsets.z[i])});
    }
  }
  // Whole contour from the starboard waterline (-b, 0) down to the keel and up to (b, 0): the body lies to the
  // left of the direction of travel, so the normal into the fluid is (t_z, -t_y).
  std::vector<std::array<double, 2>> contour;
  for (auto it = half.rbegin(); it != half.rend(); ++it) contour.push_back({-(*it)[0], (*it)[1]});
  for (std::size_t i = 1; i < half.size(); ++i) contour.push_back(half[i]);
  const double zr = options.reference_z;
  for (std::size_t i = 0; i + 1 < contour.size(); ++i) {
    detail::SectionPanel p;
    p.ay = contour[i][0];
    p.az = contour[i][1];
    p.by = contour[i + 1][0];
    p.bz = contour[i + 1][1];
    p.length = std::hypot(p.by - p.ay, p.bz - p.az);
    p.my = 0.5 * (p.ay + p.by);
    p.mz = 0.5 * (p.az + p.bz);
    p.ny = (p.bz - p.az) / p.length;
    p.nz = -(p.by - p.ay) / p.length;
    // Roll about (0, zr), right-handed about +x: displacement theta (-(z - zr), y), so n_4 = y n_z - (z - zr) n_y.
    p.n = {p.ny, p.nz, p.my * p.nz - (p.mz - zr) * p.ny};
    impl->panels.push_back(p);
  }
  if (options.remove_irregular_frequencies) {
    const double b = offsets.half_beam();
    for (double f : {-0.75, -0.45, -0.15, 0.15, 0.45, 0.75}) impl->interior.push_back({f * b, 0.0});
  }
  impl->tabulate_rankine();
  impl_ = std::move(impl);
}

SectionResult SectionSolver::solve(double omega) const {
  check::positive(omega, "omega", "rad/s");
  const auto& im = *impl_;
  const double g = im.environment.g, rho = im.environment.rho;
  const double K = omega * omega / g;
  const auto n = static_cast<Eigen::Index>(im.panels.size());
  // The incident wave's wavenumber k0 (k0 tanh k0 h = K; K in deep water) and its depth profile
  // cosh k0 (z + h) / cosh k0 h = e^{k0 z} (1 + e^{-2 k0 (z + h)}) / (1 + e^{-2 k0 h}) with its vertical derivative factor.
  const bool deep = im.environment.is_deep();
  const double h = im.environment.depth, k0 = deep ? K : waves::wavenumber(omega, h, g);
  // Right-hand sides: three radiation problems (unit velocity) and two diffraction problems (unit wave).
  Eigen::MatrixXcd V(n, 5);
  Eigen::MatrixXcd incident(n, 2), incident_normal(n, 2);
  for (Eigen::Index j = 0; j < n; ++j) {
    const detail::SectionPanel& p = im.panels[j];
    for (int dof = 0; dof < 3; ++dof) V(j, dof) = p.n[dof];
    for (int w = 0; w < 2; ++w) {
      const double dir = w == 0 ? 1.0 : -1.0;  // beta = +pi/2 travels to +y
      const double profile = deep ? 1.0 : (1.0 + std::exp(-2.0 * k0 * (p.mz + h))) / (1.0 + std::exp(-2.0 * k0 * h));
      const double slope = deep ? 1.0 : std::tanh(k0 * (p.mz + h));  // (d/dz cosh k0 (z + h)) / (k0 cosh k0 (z + h))
      const Complex phi0 = -I * g / omega * profile * std::exp(Complex(k0 * p.mz, dir * k0 * p.my));
      incident(j, w) = phi0;
      incident_normal(j, w) = phi0 * k0 * (I * dir * p.ny + slope * p.nz);
      V(j, 3 + w) = -incident_normal(j, w);
    }
  }
  const Eigen::MatrixXcd phi = im.potentials(K, V);
  if (!phi.allFinite()) throw NumericalError("section solver: non-finite potential at omega = " + check::format_number(omega) + " rad/s");
  SectionResult r;
  r.omega = omega;
  r.wavenumber = K;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Complex f = -rho * im.integral(phi, j, i);  // A_ij + i B_ij / omega
      r.added_mass[i][j] = f.real();
      r.radiation_damping[i][j] = omega * f.imag();
    }
  for (int w = 0; w < 2; ++w)
    for (int i = 0; i < 3; ++i) {
      Complex fk = 0.0, total = 0.0, haskind = 0.0;
      for (Eigen::Index j = 0; j < n; ++j) {
        const detail::SectionPanel& p = im.panels[j];
        fk += incident(j, w) * p.n[i] * p.length;
        total += (incident(j, w) + phi(j, 3 + w)) * p.n[i] * p.length;
        haskind += (incident(j, w) * p.n[i] - phi(j, i) * incident_normal(j, w)) * p.length;
      }
      const Complex scale = -I * omega * rho;  // F = -int p n ds, p = i omega rho phi
      r.froude_krylov[w][i] = scale * fk;
      r.excitation[w][i] = scale * total;
      r.diffraction[w][i] = r.excitation[w][i] - r.froude_krylov[w][i];
      r.haskind_excitation[w][i] = scale * haskind;
    }
  return r;
}

std::vector<SectionResult> SectionSolver::solve(std::span<const double> omega) const {
  std::vector<SectionResult> out;
  out.reserve(omega.size());
  for (double w : omega) out.push_back(solve(w));
  return out;
}

HeaveCoefficients SectionSolver::heave_radiation(double omega) const {
  check::positive(omega, "omega", "rad/s");
  const auto& im = *impl_;
  const double K = omega * omega / im.environment.g;
  const Eigen::VectorXcd phi = im.heave_potential(K);
  if (!phi.allFinite()) throw NumericalError("section solver: non-finite heave potential at omega = " + check::format_number(omega) + " rad/s");
  Complex sum = 0.0;  // int phi n_3 ds over the whole contour: twice the starboard half
  for (Eigen::Index j = 0; j < phi.size(); ++j) {
    const detail::SectionPanel& p = im.panels[static_cast<std::size_t>(j)];
    sum += phi(j) * p.n[heave] * p.length;
  }
  const Complex f = -2.0 * im.environment.rho * sum;  // A_33 + i B_33 / omega
  return {f.real(), omega * f.imag()};
}

Matrix3 SectionSolver::infinite_frequency_added_mass() const {
  const auto& im = *impl_;
  if (!im.environment.is_deep())
    check::fail("depth", "m", "inf for the infinite-frequency added mass (its Green function with the sea bed's images is not implemented)",
                im.environment.depth);
  const auto n = static_cast<Eigen::Index>(im.panels.size());
  Eigen::MatrixXcd V(n, 3);
  for (Eigen::Index j = 0; j < n; ++j)
    for (int dof = 0; dof < 3; ++dof) V(j, dof) = im.panels[j].n[dof];
  const Eigen::MatrixXcd phi = im.potentials(std::numeric_limits<double>::infinity(), V);
  Matrix3 a{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[i][j] = -im.environment.rho * im.integral(phi, j, i).real();
  return a;
}

const SectionOffsets& SectionSolver::offsets() const { return impl_->offsets; }
const Environment& SectionSolver::environment() const { return impl_->environment; }
const SectionOptions& SectionSolver::options() const { return impl_->options; }
int SectionSolver::panels() const { return static_cast<int>(impl_->panels.size()); }

SectionDataset solve_dataset(const SectionSolver& solver, std::span<const double> omega) {
  check::not_empty(omega.size(), "omega");
  SectionDataset ds;
  ds.offsets = solver.offsets();
  ds.environment = solver.environment();
  ds.options = solver.options();
  ds.panels = solver.panels();
  ds.wave_direction = {0.5 * pi, -0.5 * pi};
  ds.dofs = {"Sway", "Heave", "Roll"};
  for (double w : omega) {
    const auto r = solver.solve(w);
    ds.omega.push_back(w);
    ds.wavenumber.push_back(r.wavenumber);
    for (int j = 0; j < 3; ++j)  // (radiating_dof j, influenced_dof i)
      for (int i = 0; i < 3; ++i) {
        ds.added_mass.push_back(r.added_mass[i][j]);
        ds.radiation_damping.push_back(r.radiation_damping[i][j]);
      }
    for (int d = 0; d < 2; ++d)
      for (int i = 0; i < 3; ++i) {
        ds.excitation_force.push_back(r.excitation[d][i]);
        ds.haskind_excitation_force.push_back(r.haskind_excitation[d][i]);
        ds.Froude_Krylov_force.push_back(r.froude_krylov[d][i]);
        ds.diffraction_force.push_back(r.diffraction[d][i]);
      }
  }
  return ds;
}

}  // namespace nami::ship
