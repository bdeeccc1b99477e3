#include "nami/buoy/analysis.hpp"

#include <algorithm>
#include <cmath>

#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"

namespace nami::buoy {

std::string_view to_string(SpectralMethod m) { return m == SpectralMethod::welch ? "welch" : "blackman-tukey"; }
SpectralMethod spectral_method_from_string(std::string_view text) {
  if (text == "welch") return SpectralMethod::welch;
  if (text == "blackman-tukey" || text == "blackman_tukey" || text == "bt") return SpectralMethod::blackman_tukey;
  check::fail("spectral method", "-", "welch or blackman-tukey", text);
}

std::vector<double> DirectionalAnalysis::efth() const {
  std::vector<double> out(distribution.size());
  const std::size_t nd = direction.size();
  for (std::size_t b = 0; b < frequency.size(); ++b)
    for (std::size_t j = 0; j < nd; ++j) out[b * nd + j] = energy[b] * distribution[b * nd + j];
  return out;
}

SeaState sea_state(const DirectionalAnalysis& a) {
  SeaState s;
  if (!a.analysed) return s;
  double m0 = 0.0, m1 = 0.0, m2 = 0.0, a1 = 0.0, b1 = 0.0, peak_energy = -1.0;
  std::size_t peak = 0;
  for (std::size_t b = 0; b < a.frequency.size(); ++b) {
    if (!a.valid[b]) continue;
    const double e = a.energy[b] * a.bandwidth, f = a.frequency[b];
    m0 += e;
    m1 += f * e;
    m2 += f * f * e;
    a1 += a.coefficients[b].a1 * e;
    b1 += a.coefficients[b].b1 * e;
    if (a.energy[b] > peak_energy) {
      peak_energy = a.energy[b];
      peak = b;
    }
  }
  if (!(m0 > 0.0)) return s;
  s.hm0 = a.hm0;
  s.tp = a.tp;
  s.tm01 = m0 / m1;
  s.tm02 = std::sqrt(m0 / m2);
  if (a1 == 0.0 && b1 == 0.0) return s;  // no directional channels: directions stay NaN
  s.dp = a.dp;
  const FourierCoefficients mean{a1 / m0, b1 / m0, 0.0, 0.0};
  const auto p = directional_parameters(mean);
  s.mean_direction = p.theta1 * rad_to_deg;
  s.spread = p.sigma1 * rad_to_deg;
  s.peak_spread = directional_parameters(a.coefficients[peak]).sigma1 * rad_to_deg;
  return s;
}

DirectionalAnalysis analyze(const Record& input, const AnalysisOptions& o) {
  input.validate();
  o.environment.validate();
  check::positive(o.direction_step_deg, "direction_step_deg", "deg");
  const double count = 360.0 / o.direction_step_deg;
  if (!(std::abs(count - std::round(count)) < 1e-9 && count >= 8.0))
    check::fail("direction_step_deg", "deg", "a divisor of 360 giving >= 8 directions", o.direction_step_deg);
  check::non_negative(o.freq_min_hz, "freq_min_hz", "Hz");
  check::non_negative(o.freq_max_hz, "freq_max_hz", "Hz");
  check::non_negative(o.high_pass_hz, "high_pass_hz", "Hz");
  if (!(o.confidence > 0.0 && o.confidence < 1.0)) check::fail("confidence", "-", "in (0, 1)", o.confidence);
  for (const auto& c : input.channels) validate(c, o.environment);

  DirectionalAnalysis out;
  out.method = std::string(to_string(o.method));
  out.spectral_method = std::string(to_string(o.spectral));
  // The record as given unless quality control repaired a channel (then a copy holds the repaired samples).
  Record repaired_record;
  const Record* analysed = &input;
  if (o.run_quality_control) {
    std::vector<std::vector<double>> repaired;
    out.quality = quality_check(input, o.quality, repaired);
    if (!out.quality.passed) return out;
    if (std::any_of(repaired.begin(), repaired.end(), [](const auto& r) { return !r.empty(); })) {
      repaired_record = input;
      for (std::size_t c = 0; c < repaired.size(); ++c)
        if (!repaired[c].empty()) repaired_record.samples[c] = std::move(repaired[c]);
      analysed = &repaired_record;
    }
  } else {
    for (const auto& s : input.samples) check::all_finite(s, "record samples", "-");
  }
  const Record& record = *analysed;

  CrossSpectra spectra = o.spectral == SpectralMethod::welch
                             ? welch(record.samples, record.time_step, o.welch)
                             : blackman_tukey(record.samples, record.time_step, o.blackman_tukey);
  const double fmax = o.freq_max_hz > 0.0 ? o.freq_max_hz : 1e300;
  spectra = spectra.restricted(two_pi * o.freq_min_hz, two_pi * fmax);
  if (spectra.omega.empty()) throw InvalidArgument("no frequency band lies between freq_min_hz and freq_max_hz");
  auto moments = directional_moments(spectra, record.channels, o.environment, o.moments);

  const std::size_t nd = static_cast<std::size_t>(std::lround(count));
  out.direction.resize(nd);
  std::vector<double> theta(nd);
  for (std::size_t j = 0; j < nd; ++j) {
    out.direction[j] = static_cast<double>(j) * o.direction_step_deg;
    theta[j] = (270.0 - out.direction[j]) * deg_to_rad;  // going-to, CCW from east (uniform, descending)
  }
  const DirectionGrid grid(theta);
  const bool triplet = find_triplet(record.channels).found();
  const bool needs_array = uses_band_array(o.method, triplet);
  const bool has_acceleration = record.find(ChannelKind::heave_acceleration) >= 0;
  const ConfidenceFactors ci = chi_square_confidence(spectra.degrees_of_freedom, o.confidence);
  out.degrees_of_freedom = spectra.degrees_of_freedom;
  out.confidence = o.confidence;
  out.bandwidth = spectra.bandwidth / two_pi;
  out.distribution.assign(moments.size() * nd, 0.0);
  for (std::size_t b = 0; b < moments.size(); ++b) {
    BandMoments& m = moments[b];
    const double f = m.omega / two_pi;
    if (has_acceleration && f < o.high_pass_hz) {
      m.valid = false;
      m.note = "below the heave-acceleration high-pass " + check::format_number(o.high_pass_hz) + " Hz";
    }
    out.frequency.push_back(f);
    const double s_f = m.valid ? m.energy * two_pi : 0.0;
    out.energy.push_back(s_f);
    out.energy_lower.push_back(s_f * ci.lower);
    out.energy_upper.push_back(s_f * ci.upper);
    out.check_factor.push_back(m.check_factor);
    out.coefficients.push_back(m.valid && m.harmonics.size() >= 2 ? from_internal(m.harmonics) : FourierCoefficients{});
    EstimatorDiagnostics diagnostics;
    if (m.valid) {
      BandArray array;  // only the array estimators read the transfer functions (uses_band_array)
      array.triplet = triplet;
      if (needs_array)
        array = band_array(spectra, b, m, record.channels, o.environment, grid, o.moments.normalisation,
                           /*with_transfer=*/o.method == Method::emep);
      BandEstimate e = estimate(o.method, m, array, grid, o.estimator);
      for (std::size_t j = 0; j < nd; ++j) out.distribution[b * nd + j] = e.density[j] * deg_to_rad;
      diagnostics = e.diagnostics;
      if (!e.diagnostics.converged) {
        m.valid = false;
        m.note = out.method + " did not converge";
      }
    }
    out.valid.push_back(m.valid);
    out.notes.push_back(m.note);
    out.diagnostics.push_back(diagnostics);
  }
  // Sea-state parameters over the valid bands.
  double m0 = 0.0;
  std::size_t peak = 0;
  for (std::size_t b = 0; b < out.frequency.size(); ++b) {
    if (!out.valid[b]) continue;
    m0 += out.energy[b] * out.bandwidth;
    if (out.energy[b] > out.energy[peak] || !out.valid[peak]) peak = b;
  }
  if (!(m0 > 0.0)) throw NumericalError("the record has no wave energy in the valid bands");
  out.hm0 = 4.0 * std::sqrt(m0);
  out.tp = 1.0 / out.frequency[peak];
  out.dp = directional_parameters(out.coefficients[peak]).theta1 * rad_to_deg;
  const auto first = out.distribution.begin() + static_cast<std::ptrdiff_t>(peak * nd);
  out.peak_direction = out.direction[static_cast<std::size_t>(std::max_element(first, first + static_cast<std::ptrdiff_t>(nd)) - first)];
  out.analysed = true;
  return out;
}

}  // namespace nami::buoy
