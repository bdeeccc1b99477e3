// Estimators of D(theta) on exact inputs: the closed-form shapes of the Longuet-Higgins and
// cloverleaf windows (Tokuda & Eguchi eqs. 17, 20-21), moment reproduction by MEM and EMEP, and
// MLM / IMLM on exact model cross-spectra.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "nami/buoy/estimators.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/direction.hpp"
#include "nami/spectra/spreading.hpp"
#include "nami_testing.hpp"

using complex = std::complex<double>;

namespace test_estimators {
using namespace nami;
using namespace nami::buoy;

std::vector<double> grid(int n, double start = 0.0) {
  std::vector<double> t(n);
  for (int q = 0; q < n; ++q) t[q] = start + two_pi * q / n;
  return t;
}

// Harmonics <e^{i n theta}> of cos^2s((theta - theta0)/2): W_n(s) e^{i n theta0}.
std::vector<complex> cos2s_harmonics(int s, int count, double theta0) {
  const auto w = cos2s_weights(s, count);
  std::vector<complex> h;
  for (int n = 1; n <= count; ++n) h.push_back(w[n - 1] * std::polar(1.0, n * theta0));
  return h;
}

complex harmonic_of(const std::vector<double>& d, const std::vector<double>& theta, int n) {
  complex sum(0.0, 0.0);
  for (std::size_t q = 0; q < d.size(); ++q) sum += d[q] * std::polar(1.0, n * theta[q]) * two_pi / double(d.size());
  return sum;
}

// Exact model cross-spectra G_ij / S = integral D H_i H_j* of a heave / east / north displacement
// triplet in deep water, for D = normalised cos^2s about theta0.
BandArray exact_triplet(double s, double theta0, const std::vector<double>& theta) {
  BandArray b;
  b.channels = 3;
  b.triplet = true;
  const std::size_t n = theta.size();
  b.transfer.resize(3 * n);
  spectra::Cos2sSpreading spreading(s);
  std::vector<double> fine = grid(4096);
  auto h = [](int i, double t) -> complex {
    if (i == 0) return 1.0;
    return complex(0.0, i == 1 ? std::cos(t) : std::sin(t));
  };
  for (int i = 0; i < 3; ++i)
    for (std::size_t q = 0; q < n; ++q) b.transfer[i * n + q] = h(i, theta[q]);
  b.spectra.assign(9, complex(0.0, 0.0));
  for (double t : fine) {
    const double d = spreading.density(t - theta0) * two_pi / 4096.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) b.spectra[i * 3 + j] += d * h(i, t) * std::conj(h(j, t));
  }
  return b;
}


TEST(Estimators, Cos2sWeightsAreThePapersWeights) {
  // Seeds README: W_n = (s!)^2 / ((s-n)! (s+n)!); s = 2: 2/3, 1/6 (eq. 17); s = 8: 8/9, 28/45, 56/165, 14/99 (eq. 20).
  const auto w2 = cos2s_weights(2, 3);
  EXPECT_NEAR(w2[0], 2.0 / 3.0, 1e-16);
  EXPECT_NEAR(w2[1], 1.0 / 6.0, 1e-16);
  EXPECT_EQ(w2[2], 0.0);
  const auto w8 = cos2s_weights(8, 4);
  EXPECT_NEAR(w8[0], 8.0 / 9.0, 1e-16);
  EXPECT_NEAR(w8[1], 28.0 / 45.0, 2e-16);
  EXPECT_NEAR(w8[2], 56.0 / 165.0, 2e-16);
  EXPECT_NEAR(w8[3], 14.0 / 99.0, 2e-16);
  // They are the circular moments of the normalised cos^2s(theta/2): s/(s+1), s(s-1)/((s+1)(s+2)).
  for (int s : {1, 2, 5, 8, 20}) {
    const auto w = cos2s_weights(s, 2);
    EXPECT_NEAR(w[0], s / (s + 1.0), 1e-15);
    EXPECT_NEAR(w[1], s * (s - 1.0) / ((s + 1.0) * (s + 2.0)), 1e-15);
  }
  NAMI_EXPECT_INVALID(cos2s_weights(0, 2), "s [-]");
}

TEST(Estimators, LonguetHigginsOfASingleDirectionIsExactlyCos4) {
  // A single-direction sea has c_n = e^{i n theta0}; eq. 17 then gives h_2 = (8/3) cos^4((theta - theta0)/2) / 2,
  // i.e. nami's D is the normalised cos^4 window (s = 2) centred on theta0.
  const auto theta = grid(360);
  for (double theta0 : {0.0, 0.7, 3.0, 5.5}) {
    std::vector<complex> h{std::polar(1.0, theta0), std::polar(1.0, 2.0 * theta0)};
    const auto e = fourier_estimate(h, cos2s_weights(2, 2), theta);
    spectra::Cos2sSpreading cos4(2.0);
    for (std::size_t q = 0; q < theta.size(); ++q)
      EXPECT_NEAR(e.density[q], cos4.density(theta[q] - theta0), 1e-15) << theta[q];
    // In the paper's normalisation (integral pi): h_2 = pi D = (1/2)(8/3) cos^4 -> peak 4/3.
    EXPECT_NEAR(pi * cos4.density(0.0), 4.0 / 3.0, 1e-15);
    EXPECT_NEAR(e.diagnostics.residual, 0.0, 1e-14);
  }
}

TEST(Estimators, CloverleafOfASingleDirectionIsTheFourHarmonicCos16) {
  // Eq. 20 with 8/9, 28/45, 56/165, 14/99 is exactly the first four harmonics of the normalised
  // cos^16(theta/2) (s = 8). cos^16 has eight harmonics, so eq. 21 ("~ cos^16") is an approximation:
  // the truncation leaves (1/pi) sum_{n=5}^{8} W_n cos n(theta - theta0), at most 0.0174 per rad.
  const auto theta = grid(720);
  const double theta0 = theta[137];
  std::vector<complex> h;
  for (int n = 1; n <= 4; ++n) h.push_back(std::polar(1.0, n * theta0));
  const auto e = fourier_estimate(h, cos2s_weights(8, 4), theta);
  spectra::Cos2sSpreading cos16(8.0);
  const auto w = cos2s_weights(8, 8);
  double largest = 0.0, bound = 0.0;
  for (int n = 5; n <= 8; ++n) bound += w[n - 1] / pi;
  for (std::size_t q = 0; q < theta.size(); ++q) {
    double tail = 0.0;
    for (int n = 5; n <= 8; ++n) tail += w[n - 1] * std::cos(n * (theta[q] - theta0)) / pi;
    EXPECT_NEAR(e.density[q] + tail, cos16.density(theta[q] - theta0), 1e-14);
    largest = std::max(largest, std::abs(e.density[q] - cos16.density(theta[q] - theta0)));
  }
  EXPECT_NEAR(bound, 0.0172387, 1e-7);  // 2.1 % of the cos^16 peak 0.8105 per rad
  EXPECT_LE(largest, bound + 1e-14);
  EXPECT_NEAR(largest, bound, 1e-12);  // reached at theta0, where every cos n(theta - theta0) = 1
}

TEST(Estimators, MaximumEntropyReproducesTheMoments) {
  const auto theta = grid(720, -pi);
  for (int s : {1, 3, 10, 40}) {
    const double theta0 = 2.3;
    const auto h = cos2s_harmonics(s, 2, theta0);
    const auto e = maximum_entropy(h[0], h[1], theta);
    EXPECT_LT(e.diagnostics.residual, 5e-8) << s;  // the trapezoid rule on 720 points of a rational function
    for (int n = 1; n <= 2; ++n) {
      const complex m = harmonic_of(e.density, theta, n);
      EXPECT_NEAR(m.real(), h[n - 1].real(), 2e-8) << s << " n " << n;
      EXPECT_NEAR(m.imag(), h[n - 1].imag(), 2e-8) << s << " n " << n;
    }
  }
}

TEST(Estimators, MaximumEntropySplitsBroadUnimodalPeaksSymmetrically) {
  // The Lygre & Krogstad estimate of exact cos^2s moments is symmetric about theta0 but has two
  // maxima at theta0 +- delta. delta from an independent numpy evaluation of the same closed form on
  // 7201 points (|error| < 5e-4 rad): s = 1: 0.8412, 3: 0.6432, 10: 0.4110, 40: 0.2190 rad.
  const auto theta = grid(7200, -pi);
  const double expected[] = {0.8412, 0.6432, 0.4110, 0.2190};
  int i = 0;
  for (int s : {1, 3, 10, 40}) {
    const auto h = cos2s_harmonics(s, 2, 0.0);
    const auto e = maximum_entropy(h[0], h[1], theta);
    const auto peak = std::max_element(e.density.begin(), e.density.end()) - e.density.begin();
    EXPECT_NEAR(std::abs(theta[peak]), expected[i++], 1e-3) << s;
    for (std::size_t q = 1; q < 3600; ++q) EXPECT_NEAR(e.density[3600 + q], e.density[3600 - q], 1e-12);
  }
}

TEST(Estimators, ExtendedMaximumEntropyReproducesTheMoments) {
  const auto theta = grid(360);
  for (int s : {2, 10, 30}) {
    const auto h = cos2s_harmonics(s, 2, 4.0);
    const auto e = extended_maximum_entropy(h, theta);
    EXPECT_TRUE(e.diagnostics.converged);
    EXPECT_LT(e.diagnostics.residual, 1e-7) << s;
    EXPECT_EQ(e.diagnostics.order, 2);
    for (int n = 1; n <= 2; ++n) EXPECT_LT(std::abs(harmonic_of(e.density, theta, n) - h[n - 1]), 1e-7);
  }
}

TEST(Estimators, ExtendedMaximumEntropyRecoversAnExponentialFamilyMember) {
  // D = exp(p.g) / Z with g = (cos, sin, cos 2, sin 2) is the maximum-entropy solution of its own first two
  // harmonics (unique: the dual is strictly convex), so EMEP must return it; the square order is solved by
  // Newton on the dual (a few iterations; Levenberg-Marquardt needed ~15 for this order alone).
  const auto theta = grid(180);
  const double p[4] = {1.5, -0.7, 0.4, 0.3};
  std::vector<double> d(theta.size());
  double z = 0.0;
  for (std::size_t q = 0; q < theta.size(); ++q) {
    const double t = theta[q];
    d[q] = std::exp(p[0] * std::cos(t) + p[1] * std::sin(t) + p[2] * std::cos(2 * t) + p[3] * std::sin(2 * t));
    z += d[q] * two_pi / 180.0;
  }
  for (double& v : d) v /= z;
  const std::vector<complex> h{harmonic_of(d, theta, 1), harmonic_of(d, theta, 2)};
  const auto e = extended_maximum_entropy(h, theta);
  EXPECT_TRUE(e.diagnostics.converged);
  EXPECT_EQ(e.diagnostics.order, 2);
  for (std::size_t q = 0; q < theta.size(); ++q) EXPECT_NEAR(e.density[q], d[q], 1e-9 * (1.0 + d[q]));
  EXPECT_LE(e.diagnostics.iterations, 20);  // both orders; order 2 alone took ~15 by Levenberg-Marquardt
}

TEST(Estimators, MaximumLikelihoodAndItsIterationOnExactCrossSpectra) {
  const auto theta = grid(180);
  const double theta0 = 0.9, s = 10.0;
  const BandArray b = exact_triplet(s, theta0, theta);
  const auto mlm = maximum_likelihood(b, theta);
  EstimatorOptions o;
  const auto imlm = iterated_maximum_likelihood(b, theta, o);
  EXPECT_TRUE(imlm.diagnostics.converged);
  EXPECT_LE(imlm.diagnostics.residual, o.tolerance);
  EXPECT_GT(imlm.diagnostics.iterations, 1);
  double sum = 0.0;
  for (double d : mlm.density) sum += d * two_pi / 180.0;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  // MLM of a symmetric sea peaks at its mean direction.
  const auto peak = std::max_element(mlm.density.begin(), mlm.density.end()) - mlm.density.begin();
  EXPECT_NEAR(wrap_pi(theta[peak] - theta0), 0.0, two_pi / 180.0);
  // The true D is a fixed point of the IMLM map: MLM of its own model cross-spectra is D_MLM. (The
  // fixed point is not unique for a triplet: from D_MLM the iteration reaches another one, with a
  // larger error than MLM's here; see docs/verification.md.)
  spectra::Cos2sSpreading truth(s);
  BandArray from_truth = b;
  std::fill(from_truth.spectra.begin(), from_truth.spectra.end(), complex(0.0, 0.0));
  for (std::size_t q = 0; q < theta.size(); ++q)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        from_truth.spectra[i * 3 + j] += truth.density(theta[q] - theta0) * two_pi / 180.0 * b.transfer[i * 180 + q] *
                                         std::conj(b.transfer[j * 180 + q]);
  const auto t = maximum_likelihood(from_truth, theta);
  for (std::size_t q = 0; q < theta.size(); ++q) EXPECT_NEAR(t.density[q], mlm.density[q], 1e-9);
}

// With the channels' first-order bases (H = a + b cos + s sin), Capon's h^H W h and IMLM's model matrix are
// summed in closed form; they must equal the per-direction sums over the transfer array (the path of any
// other array) to rounding, on a triplet with unequal gains and a phase (displacements in finite depth).
TEST(Estimators, ClosedFormTripletSumsEqualThePerDirectionSums) {
  const auto theta = grid(180, 0.3);
  BandArray per_direction = exact_triplet(6.0, -2.2, theta);
  const TransferBasis basis[3] = {{complex(1.0, 0.0), 0.0, 0.0}, {0.0, complex(0.0, 1.0), 0.0}, {0.0, 0.0, complex(0.0, 1.0)}};
  // The same array scaled per channel (a check-factor-like gain and a complex sensor constant).
  const complex gain[3] = {complex(1.0, 0.0), complex(1.3, 0.0), complex(0.8, 0.4)};
  for (int i = 0; i < 3; ++i)
    for (std::size_t q = 0; q < theta.size(); ++q) per_direction.transfer[i * theta.size() + q] *= gain[i];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) per_direction.spectra[i * 3 + j] *= gain[i] * std::conj(gain[j]);
  BandArray closed_form = per_direction;
  for (int i = 0; i < 3; ++i) closed_form.basis.push_back({gain[i] * basis[i].a, gain[i] * basis[i].b, gain[i] * basis[i].s});
  const DirectionGrid g(theta);
  const auto a = maximum_likelihood(per_direction, g), b = maximum_likelihood(closed_form, g);
  EstimatorOptions o;
  const auto ia = iterated_maximum_likelihood(per_direction, g, o), ib = iterated_maximum_likelihood(closed_form, g, o);
  EXPECT_EQ(ia.diagnostics.iterations, ib.diagnostics.iterations);
  const double peak = *std::max_element(a.density.begin(), a.density.end());
  for (std::size_t q = 0; q < theta.size(); ++q) {
    EXPECT_NEAR(b.density[q], a.density[q], 1e-12 * peak);
    EXPECT_NEAR(ib.density[q], ia.density[q], 1e-10 * peak);
  }
}

TEST(Estimators, InvalidInput) {
  std::vector<double> bad = grid(4);
  std::vector<complex> h{0.5, 0.2};
  NAMI_EXPECT_INVALID(fourier_estimate(h, {}, bad), "direction grid points");
  std::vector<double> uneven = grid(16);
  uneven[3] += 0.01;
  NAMI_EXPECT_INVALID(maximum_entropy(h[0], h[1], uneven), "uniformly");
  std::vector<double> nan_grid = grid(16);
  nan_grid[2] = std::nan("");
  NAMI_EXPECT_INVALID(maximum_entropy(h[0], h[1], nan_grid), "got nan");
  std::vector<double> half(16);
  for (int q = 0; q < 16; ++q) half[q] = pi * q / 16;
  NAMI_EXPECT_INVALID(maximum_entropy(h[0], h[1], half), "full circle");
  NAMI_EXPECT_INVALID(method_from_string("bogus"), "method");
  EXPECT_EQ(method_from_string("lh_weighted"), Method::lh_weighted);
  EstimatorOptions o;
  o.relaxation = std::nan("");
  NAMI_EXPECT_INVALID(iterated_maximum_likelihood(exact_triplet(5, 0, grid(36)), grid(36), o), "relaxation");
}

TEST(Estimators, NonConvergenceIsAnErrorUnlessAllowed) {
  const auto theta = grid(180);
  const BandArray b = exact_triplet(10.0, 0.3, theta);
  EstimatorOptions o;
  o.max_iterations = 2;
  o.tolerance = 1e-12;
  EXPECT_THROW(iterated_maximum_likelihood(b, theta, o), NumericalError);
  o.allow_no_convergence = true;
  const auto e = iterated_maximum_likelihood(b, theta, o);
  EXPECT_FALSE(e.diagnostics.converged);
  EXPECT_EQ(e.diagnostics.iterations, 2);
}
}  // namespace test_estimators
