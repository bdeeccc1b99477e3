#include "nami/buoy/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "nami/core/check.hpp"
#include "nami/core/selection.hpp"

namespace nami::buoy {

namespace {

std::string num(double v) { return check::format_number(v); }
std::string num(std::size_t v) { return std::to_string(v); }
std::string pct(double fraction) { return check::format_number(std::round(fraction * 1e5) / 1e3) + " %"; }


// Robust standard deviation 1.4826 MAD of finite values, the deviations formed in `scratch` (one buffer for every
// channel instead of one allocation per call).
double robust_sigma(std::span<const double> finite, double centre, std::vector<double>& scratch) {
  scratch.resize(finite.size());
  for (std::size_t i = 0; i < finite.size(); ++i) scratch[i] = std::abs(finite[i] - centre);
  return 1.4826 * upper_median(scratch);
}

// Fills NaN runs by linear interpolation between their finite neighbours (or the nearest one at the ends).
void interpolate_missing(std::vector<double>& x) {
  const std::size_t n = x.size();
  for (std::size_t i = 0; i < n;) {
    if (std::isfinite(x[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && !std::isfinite(x[j])) ++j;
    const bool has_left = i > 0, has_right = j < n;
    for (std::size_t m = i; m < j; ++m) {
      if (has_left && has_right) {
        const double t = static_cast<double>(m - i + 1) / static_cast<double>(j - i + 1);
        x[m] = x[i - 1] + t * (x[j] - x[i - 1]);
      } else {
        x[m] = has_left ? x[i - 1] : (has_right ? x[j] : 0.0);
      }
    }
    i = j;
  }
}

std::pair<double, double> default_range(ChannelKind kind) {
  const double inf = std::numeric_limits<double>::infinity();
  switch (kind) {
    case ChannelKind::elevation:
    case ChannelKind::displacement_x:
    case ChannelKind::displacement_y: return {-20.0, 20.0};
    case ChannelKind::slope_x:
    case ChannelKind::slope_y: return {-1.0, 1.0};
    case ChannelKind::heave_acceleration: return {-19.6, 19.6};
    default: return {-inf, inf};
  }
}

}  // namespace

std::string QualityReport::summary() const {
  std::string out;
  for (const auto& t : tests)
    if (!t.passed) out += (out.empty() ? "" : "; ") + t.channel + ": " + t.test + ": " + t.detail;
  return out;
}

QualityReport quality_check(const Record& record, const QualityOptions& o, std::vector<std::vector<double>>& repaired) {
  record.validate();
  check::in_range(o.max_missing_fraction, 0.0, 1.0, "max_missing_fraction", "-");
  check::in_range(o.max_spike_fraction, 0.0, 1.0, "max_spike_fraction", "-");
  check::positive(o.spike_threshold, "spike_threshold", "-");
  check::positive(o.rate_threshold, "rate_threshold", "-");
  check::positive(o.flat_duration, "flat_duration", "s");
  QualityReport report;
  const std::size_t n = record.size();
  auto add = [&](const std::string& channel, const std::string& test, bool passed, std::size_t count, std::string detail) {
    report.tests.push_back({channel, test, passed, count, std::move(detail)});
    report.passed = report.passed && passed;
  };
  repaired.assign(record.channels.size(), {});
  // Samples smaller in magnitude than every fill value are finite and cannot be one: a branch the predictor always
  // gets right, instead of a finiteness test and a search of the fill values per sample.
  double fill_floor = std::numeric_limits<double>::infinity();
  for (double f : o.fill_values) fill_floor = std::min(fill_floor, std::abs(f));
  auto is_missing = [&](double v) {
    return !(std::abs(v) < fill_floor) &&
           (!std::isfinite(v) || std::find(o.fill_values.begin(), o.fill_values.end(), v) != o.fill_values.end());
  };
  std::vector<double> finite, differences, scratch;
  for (std::size_t c = 0; c < record.channels.size(); ++c) {
    const std::string name = record.channels[c].name.empty() ? std::string(to_string(record.channels[c].kind))
                                                             : record.channels[c].name;
    // The channel as recorded until a repair is needed; then its copy in repaired[c] (fill values and spikes NaN).
    std::vector<double>& copy = repaired[c];
    const std::vector<double>* x = &record.samples[c];
    auto repair = [&]() -> std::vector<double>& {
      if (copy.empty()) copy = *x;
      x = &copy;
      return copy;
    };
    // Missing samples and gaps.
    std::size_t missing = 0, longest = 0, run = 0;
    for (double v : *x) {
      if (is_missing(v)) {
        ++missing;
        longest = std::max(longest, ++run);
      } else {
        run = 0;
      }
    }
    if (missing > 0)
      for (double& v : repair())
        if (is_missing(v)) v = std::nan("");
    const double missing_fraction = static_cast<double>(missing) / static_cast<double>(n);
    add(name, "missing", missing_fraction <= o.max_missing_fraction, missing,
        num(missing) + " of " + num(n) + " samples missing or fill-valued (" + pct(missing_fraction) + ", limit " +
            pct(o.max_missing_fraction) + ")");
    add(name, "gaps", longest <= o.max_gap, longest,
        "longest gap " + num(longest) + " samples (limit " + num(o.max_gap) + "; shorter gaps are interpolated)");
    if (missing == n) continue;
    // Spikes: robust outliers from the median of the finite samples (every sample in the usual record).
    std::span<const double> finite_values(*x);
    if (missing > 0) {
      finite.clear();
      for (double v : *x)
        if (std::isfinite(v)) finite.push_back(v);
      finite_values = finite;
    }
    const double centre = upper_median(finite_values), sigma = robust_sigma(finite_values, centre, scratch);
    const auto [lo, hi] = o.use_default_ranges ? default_range(record.channels[c].kind)
                                                : std::pair{-std::numeric_limits<double>::infinity(),
                                                            std::numeric_limits<double>::infinity()};
    const double spike_limit = sigma > 0.0 ? o.spike_threshold * sigma : std::numeric_limits<double>::infinity();
    // A NaN compares false: no spike, out of range, flat run or difference is counted from a missing sample. The
    // range test is of the despiked samples: a spike is not also out of range.
    std::size_t spikes = 0, out_of_range = 0;
    for (double v : *x) {
      const bool spike = std::abs(v - centre) > spike_limit;
      spikes += static_cast<std::size_t>(spike);
      out_of_range += static_cast<std::size_t>(!spike && ((v < lo) | (v > hi)));
    }
    if (spikes > 0)
      for (double& v : repair())
        if (std::abs(v - centre) > spike_limit) v = std::nan("");
    // Flat lines (identical consecutive finite samples), the range and the first differences of the despiked
    // samples; without missing samples or spikes every sample is finite and the loops need no test per sample.
    const std::vector<double>& y = *x;
    std::size_t flat = 1, longest_flat = 1;
    differences.clear();
    if (missing == 0 && spikes == 0) {
      differences.resize(n - 1);
      for (std::size_t i = 1; i < n; ++i) {
        flat = y[i] == y[i - 1] ? flat + 1 : 1;
        longest_flat = std::max(longest_flat, flat);
        differences[i - 1] = y[i] - y[i - 1];
      }
    } else {
      for (std::size_t i = 1; i < n; ++i) {
        flat = y[i] == y[i - 1] ? flat + 1 : 1;
        longest_flat = std::max(longest_flat, flat);
        if (std::isfinite(y[i]) && std::isfinite(y[i - 1])) differences.push_back(y[i] - y[i - 1]);
      }
    }
    const double spike_fraction = static_cast<double>(spikes) / static_cast<double>(n);
    add(name, "spikes", spike_fraction <= o.max_spike_fraction, spikes,
        num(spikes) + " samples beyond " + num(o.spike_threshold) + " robust sigmas (" + pct(spike_fraction) + ", limit " +
            pct(o.max_spike_fraction) + "; replaced by interpolation)");
    const double flat_seconds = static_cast<double>(longest_flat - 1) * record.time_step;
    add(name, "flat", flat_seconds <= o.flat_duration && sigma > 0.0, longest_flat,
        sigma > 0.0 ? "longest run of identical samples " + num(flat_seconds) + " s (limit " + num(o.flat_duration) + " s)"
                    : std::string("the channel is constant"));
    add(name, "range", out_of_range == 0, out_of_range,
        num(out_of_range) + " samples outside [" + num(lo) + ", " + num(hi) + "] " + std::string(unit_of(record.channels[c].kind)));
    // Rate of change: robust outliers of the first differences.
    const double dsigma = differences.empty() ? 0.0 : robust_sigma(differences, upper_median(differences), scratch);
    std::size_t jumps = 0;
    if (dsigma > 0.0)
      for (double d : differences) jumps += static_cast<std::size_t>(std::abs(d) > o.rate_threshold * dsigma);
    add(name, "rate", jumps == 0, jumps,
        num(jumps) + " steps faster than " + num(o.rate_threshold) + " robust sigmas of the differences (" +
            num(o.rate_threshold * dsigma / record.time_step) + " " + std::string(unit_of(record.channels[c].kind)) + "/s)");
    const std::size_t repaired_count = missing + spikes;
    if (static_cast<double>(repaired_count) / static_cast<double>(n) > o.max_missing_fraction)
      add(name, "repaired", false, repaired_count,
          num(repaired_count) + " samples would need repair (limit " + pct(o.max_missing_fraction) + ")");
    if (!copy.empty()) interpolate_missing(copy);
  }
  return report;
}

QualityReport quality_control(Record& record, const QualityOptions& o) {
  std::vector<std::vector<double>> repaired;
  QualityReport report = quality_check(record, o, repaired);
  if (report.passed)
    for (std::size_t c = 0; c < repaired.size(); ++c)
      if (!repaired[c].empty()) record.samples[c] = std::move(repaired[c]);
  return report;
}

}  // namespace nami::buoy
