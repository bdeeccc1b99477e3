#include "nami/buoy/cross_spectra.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"

namespace nami::buoy {

namespace {

using complex = std::complex<double>;

std::vector<double> window_values(Window window, std::size_t n) {
  std::vector<double> w(n, 1.0);
  if (window == Window::rectangular) return w;
  const double a = window == Window::hann ? 0.5 : 0.54, b = 1.0 - a;
  // Periodic form for Welch; cos(2 pi i / n) = cos(2 pi (n - i) / n): each cosine serves both halves.
  for (std::size_t i = 0; 2 * i <= n; ++i) {
    const double c = std::cos(two_pi * static_cast<double>(i) / static_cast<double>(n));
    w[i] = a - b * c;
    if (i > 0) w[n - i] = w[i];
  }
  return w;
}

// Lag window w(tau / M) for tau in [0, M].
double lag_window(Window window, double ratio) {
  if (window == Window::hann) return 0.5 * (1.0 + std::cos(pi * ratio));
  if (window == Window::hamming) return 0.54 + 0.46 * std::cos(pi * ratio);
  return 1.0;
}

// The least-squares line a + b n through x: {mean of x, slope b, mean of n}.
struct Trend {
  double mean_x, slope, mean_i;
};
Trend trend_of(std::span<const double> x) {
  const double n = static_cast<double>(x.size());
  // Sums in four lanes (one accumulator would wait on every add).
  double lane_x[4] = {0.0, 0.0, 0.0, 0.0}, lane_xy[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t i = 0;
  for (; i + 4 <= x.size(); i += 4)
    for (std::size_t l = 0; l < 4; ++l) {
      lane_x[l] += x[i + l];
      lane_xy[l] += x[i + l] * static_cast<double>(i + l);
    }
  for (; i < x.size(); ++i) {
    lane_x[0] += x[i];
    lane_xy[0] += x[i] * static_cast<double>(i);
  }
  const double sx = (lane_x[0] + lane_x[1]) + (lane_x[2] + lane_x[3]);
  const double sxy = (lane_xy[0] + lane_xy[1]) + (lane_xy[2] + lane_xy[3]);
  const double mean_i = (n - 1.0) / 2.0, mean_x = sx / n;
  const double sii = n * (n * n - 1.0) / 12.0;
  return {mean_x, (sxy - n * mean_i * mean_x) / sii, mean_i};
}

// Removes the least-squares line a + b n from x.
void remove_trend(std::vector<double>& x) {
  const Trend t = trend_of(x);
  for (std::size_t j = 0; j < x.size(); ++j) x[j] -= t.mean_x + t.slope * (static_cast<double>(j) - t.mean_i);
}

// out = (x - its least-squares line, when detrend) * w: one pass from the record into the FFT's input.
void detrended_windowed(std::span<const double> x, const std::vector<double>& w, bool detrend, std::vector<double>& out) {
  const Trend t = detrend ? trend_of(x) : Trend{0.0, 0.0, 0.0};
  for (std::size_t j = 0; j < x.size(); ++j)
    out[j] = (x[j] - (t.mean_x + t.slope * (static_cast<double>(j) - t.mean_i))) * w[j];
}

void validate_channels(std::span<const std::vector<double>> channels, double time_step, std::size_t minimum) {
  check::positive(time_step, "time_step", "s");
  if (channels.empty()) throw InvalidArgument("cross-spectra need at least one channel, got none");
  for (const auto& c : channels) {
    check::same_size(c.size(), channels.front().size(), "channel samples", "first channel samples");
    check::all_finite(c, "record samples", "-");
  }
  if (channels.front().size() < minimum)
    check::fail("record samples", "-", ">= " + std::to_string(minimum), static_cast<double>(channels.front().size()));
}

// Mean of groups of `merge` neighbouring bands (the last incomplete group is dropped).
void merge_bands(CrossSpectra& s, std::size_t merge) {
  if (merge <= 1) return;
  const std::size_t n = s.channels * s.channels, bands = s.omega.size() / merge;
  CrossSpectra out = s;
  out.omega.assign(bands, 0.0);
  out.values.assign(bands * n, complex(0.0, 0.0));
  for (std::size_t b = 0; b < bands; ++b)
    for (std::size_t m = 0; m < merge; ++m) {
      out.omega[b] += s.omega[b * merge + m] / static_cast<double>(merge);
      for (std::size_t e = 0; e < n; ++e)
        out.values[b * n + e] += s.values[(b * merge + m) * n + e] / static_cast<double>(merge);
    }
  out.bandwidth = s.bandwidth * static_cast<double>(merge);
  out.degrees_of_freedom = s.degrees_of_freedom * static_cast<double>(merge);
  s = std::move(out);
}

// Regularised lower incomplete gamma P(a, x): series for x < a + 1, Lentz continued fraction for Q above.
double regularized_gamma_p(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double log_prefactor = a * std::log(x) - x - std::lgamma(a);
  if (x < a + 1.0) {
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 100000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * 1e-17) break;
    }
    return sum * std::exp(log_prefactor);
  }
  const double tiny = 1e-300;
  double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
  for (int n = 1; n < 100000; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-16) break;
  }
  return 1.0 - std::exp(log_prefactor) * h;
}

// Welch's equivalent degrees of freedom of `samples` in segments windowed by w (Welch 1967; Percival & Walden 1993).
double welch_dof(std::size_t samples, const WelchOptions& o, const std::vector<double>& w) {
  const std::size_t shift = o.segment_length - o.overlap;
  const std::size_t segments = (samples - o.overlap) / shift;
  double norm = 0.0;
  for (double v : w) norm += v * v;
  double sum = 0.0;
  for (std::size_t m = 1; m < segments; ++m) {
    if (m * shift >= o.segment_length) break;
    double rho = 0.0;
    for (std::size_t i = 0; i + m * shift < o.segment_length; ++i) rho += w[i] * w[i + m * shift];
    rho /= norm;
    sum += (1.0 - static_cast<double>(m) / static_cast<double>(segments)) * rho * rho;
  }
  return 2.0 * static_cast<double>(segments) / (1.0 + 2.0 * sum);
}

}  // namespace

std::string_view to_string(Window window) {
  switch (window) {
    case Window::rectangular: return "rectangular";
    case Window::hann: return "hann";
    case Window::hamming: return "hamming";
  }
  return "unknown";
}

Window window_from_string(std::string_view text) {
  if (text == "rectangular" || text == "boxcar" || text == "none") return Window::rectangular;
  if (text == "hann" || text == "hanning" || text == "tukey") return Window::hann;
  if (text == "hamming") return Window::hamming;
  check::fail("window", "-", "rectangular, hann or hamming", text);
}

std::vector<double> CrossSpectra::auto_spectrum(std::size_t channel) const {
  if (channel >= channels) check::fail("channel", "-", "< " + std::to_string(channels), static_cast<double>(channel));
  std::vector<double> out(omega.size());
  for (std::size_t b = 0; b < omega.size(); ++b) out[b] = at(b, channel, channel).real();
  return out;
}

CrossSpectra CrossSpectra::restricted(double omega_min, double omega_max) const {
  CrossSpectra out = *this;
  out.omega.clear();
  out.values.clear();
  const std::size_t n = channels * channels;
  for (std::size_t b = 0; b < omega.size(); ++b) {
    if (omega[b] < omega_min || omega[b] > omega_max) continue;
    out.omega.push_back(omega[b]);
    out.values.insert(out.values.end(), values.begin() + static_cast<std::ptrdiff_t>(b * n),
                      values.begin() + static_cast<std::ptrdiff_t>((b + 1) * n));
  }
  return out;
}

double welch_degrees_of_freedom(std::size_t samples, const WelchOptions& o) {
  return welch_dof(samples, o, window_values(o.window, o.segment_length));
}

CrossSpectra welch(std::span<const std::vector<double>> channels, double time_step, const WelchOptions& o) {
  if (o.segment_length < 8) check::fail("segment_length", "samples", ">= 8", static_cast<double>(o.segment_length));
  if (!(o.overlap < o.segment_length))
    check::fail("overlap", "samples", "< segment_length = " + std::to_string(o.segment_length), static_cast<double>(o.overlap));
  if (o.merge_bins < 1) check::fail("merge_bins", "-", ">= 1", static_cast<double>(o.merge_bins));
  validate_channels(channels, time_step, o.segment_length);
  const std::size_t L = o.segment_length, shift = L - o.overlap, samples = channels.front().size();
  const std::size_t segments = (samples - o.overlap) / shift, nc = channels.size();
  const auto w = window_values(o.window, L);
  double norm = 0.0;
  for (double v : w) norm += v * v;
  const std::size_t bins = L / 2;  // k = 1 .. L/2 (the Nyquist bin, for even L, counted once)
  CrossSpectra out;
  out.method = "welch";
  out.channels = nc;
  out.bandwidth = two_pi / (static_cast<double>(L) * time_step);
  out.omega.resize(bins);
  for (std::size_t k = 1; k <= bins; ++k) out.omega[k - 1] = static_cast<double>(k) * out.bandwidth;
  out.values.assign(bins * nc * nc, complex(0.0, 0.0));
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);  // bins 0 .. L/2 only: the rest are their conjugates
  std::vector<std::vector<complex>> spectra(nc);
  std::vector<double> segment(L);
  for (std::size_t s = 0; s < segments; ++s) {
    for (std::size_t c = 0; c < nc; ++c) {
      detrended_windowed(std::span<const double>(channels[c]).subspan(s * shift, L), w, o.detrend, segment);
      fft.fwd(spectra[c], segment);
    }
    // Eigen's forward FFT has kernel e^{-i omega t}: conj(F) is the e^{+i omega t} transform, which
    // is proportional to the complex amplitude X of the library's convention.
    // The upper triangle only; the matrix is Hermitian (filled below).
    for (std::size_t k = 1; k <= bins; ++k)
      for (std::size_t i = 0; i < nc; ++i)
        for (std::size_t j = i; j < nc; ++j) out.values[((k - 1) * nc + i) * nc + j] += std::conj(spectra[i][k]) * spectra[j][k];
  }
  const double scale = time_step / (pi * norm * static_cast<double>(segments));
  for (std::size_t k = 1; k <= bins; ++k) {
    const double one_sided = (L % 2 == 0 && k == L / 2) ? 0.5 : 1.0;
    complex* G = &out.values[(k - 1) * nc * nc];
    for (std::size_t i = 0; i < nc; ++i) {
      G[i * nc + i] = complex(one_sided * scale * G[i * nc + i].real(), 0.0);
      for (std::size_t j = i + 1; j < nc; ++j) {
        G[i * nc + j] *= one_sided * scale;
        G[j * nc + i] = std::conj(G[i * nc + j]);
      }
    }
  }
  out.degrees_of_freedom = welch_dof(samples, o, w);
  merge_bands(out, o.merge_bins);
  return out;
}

CrossSpectra blackman_tukey(std::span<const std::vector<double>> channels, double time_step,
                            const BlackmanTukeyOptions& o) {
  if (o.lags < 2) check::fail("lags", "-", ">= 2", static_cast<double>(o.lags));
  validate_channels(channels, time_step, o.lags + 1);
  const std::size_t N = channels.front().size(), M = o.lags, nc = channels.size();
  std::vector<std::vector<double>> x(channels.begin(), channels.end());
  if (o.detrend)
    for (auto& c : x) remove_trend(c);
  // R_ij(tau) = (1/N) sum_t x_i(t) x_j(t + tau), biased estimate, tau = -M..M.
  auto covariance = [&](std::size_t i, std::size_t j, long tau) {
    double sum = 0.0;
    const long n = static_cast<long>(N);
    for (long t = std::max(0L, -tau); t < std::min(n, n - tau); ++t) sum += x[i][t] * x[j][t + tau];
    return sum / static_cast<double>(N);
  };
  CrossSpectra out;
  out.method = "blackman-tukey";
  out.channels = nc;
  out.bandwidth = pi / (static_cast<double>(M) * time_step);
  out.omega.resize(M);
  for (std::size_t r = 1; r <= M; ++r) out.omega[r - 1] = static_cast<double>(r) * out.bandwidth;
  out.values.assign(M * nc * nc, complex(0.0, 0.0));
  double window_energy = 0.0;  // sum_{tau=-M}^{M} w^2, for the degrees of freedom
  for (long tau = -static_cast<long>(M); tau <= static_cast<long>(M); ++tau) {
    const double wt = lag_window(o.lag_window, std::abs(static_cast<double>(tau)) / static_cast<double>(M));
    window_energy += wt * wt;
  }
  for (std::size_t i = 0; i < nc; ++i)
    for (std::size_t j = 0; j < nc; ++j)
      for (long tau = -static_cast<long>(M); tau <= static_cast<long>(M); ++tau) {
        const double wt = lag_window(o.lag_window, std::abs(static_cast<double>(tau)) / static_cast<double>(M));
        if (wt == 0.0) continue;
        const double r = covariance(i, j, tau) * wt * time_step / pi;
        // G_ij(omega) = (1/pi) sum_tau dt w(tau) R_ij(tau) e^{-i omega tau dt}
        for (std::size_t b = 0; b < M; ++b) {
          const double phase = -out.omega[b] * static_cast<double>(tau) * time_step;
          out.values[(b * nc + i) * nc + j] += r * complex(std::cos(phase), std::sin(phase));
        }
      }
  // The Nyquist band omega_M holds half the density of an interior one-sided band.
  for (std::size_t e = 0; e < nc * nc; ++e) out.values[(M - 1) * nc * nc + e] *= 0.5;
  out.degrees_of_freedom = 2.0 * static_cast<double>(N) / window_energy;
  return out;
}

double chi_square_quantile(double nu, double probability) {
  check::positive(nu, "nu", "-");
  if (!(probability > 0.0 && probability < 1.0)) check::fail("probability", "-", "in (0, 1)", probability);
  const double a = 0.5 * nu, log_norm = std::lgamma(a) + a * std::log(2.0);
  // Newton on F(x) = P(a, x/2) - probability with F'(x) = x^(a-1) e^(-x/2) / (2^a Gamma(a)), the chi-square
  // density; a step leaving the bracket [lo, hi] (F(lo) < 0 <= F(hi)) bisects instead, so it cannot diverge.
  double lo = 0.0, hi = std::max(1.0, nu);
  while (regularized_gamma_p(a, 0.5 * hi) < probability) hi *= 2.0;
  double x = std::max(0.5 * (lo + hi), 1e-3 * hi);
  for (int i = 0; i < 200; ++i) {
    const double f = regularized_gamma_p(a, 0.5 * x) - probability;
    (f < 0.0 ? lo : hi) = x;
    const double density = std::exp((a - 1.0) * std::log(x) - 0.5 * x - log_norm);
    double next = x - f / density;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-15 * x || hi - lo <= 1e-15 * hi) return next;
    x = next;
  }
  return x;
}

ConfidenceFactors chi_square_confidence(double nu, double confidence) {
  check::positive(nu, "nu", "-");
  if (!(confidence > 0.0 && confidence < 1.0)) check::fail("confidence", "-", "in (0, 1)", confidence);
  return {nu / chi_square_quantile(nu, 0.5 * (1.0 + confidence)), nu / chi_square_quantile(nu, 0.5 * (1.0 - confidence))};
}

}  // namespace nami::buoy
