// nami.buoy: directional buoy analysis (thin bindings; the pure-Python side adds xarray output).
#include <nanobind/stl/complex.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "common.hpp"
#include "nami/buoy/analysis.hpp"
#include "nami/buoy/preprocess.hpp"
#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/io/buoy_records.hpp"
#include "nami/io/ndbc_spectral.hpp"
#include "nami/buoy/qartod.hpp"
#include "nami/workflow/buoy_batch.hpp"

namespace nami::python {

namespace bind_buoy_helpers {
using namespace nami::buoy;

// A record from a dict {time_step [s], channels: [(kind, x, y, z, hang_depth) or kind], samples [channel, sample]}.
Record record_from(const nb::dict& d) {
  Record r;
  r.time_step = nb::cast<double>(d["time_step"]);
  for (nb::handle c : nb::cast<nb::list>(d["channels"])) {
    Channel ch;
    if (nb::isinstance<nb::str>(c)) {
      ch.kind = channel_kind_from_string(nb::cast<std::string>(c));
    } else {
      const auto items = nb::cast<std::vector<nb::object>>(c);
      if (items.empty()) throw InvalidArgument("a channel is a kind or a tuple (kind, x, y, z, hang_depth)");
      ch.kind = channel_kind_from_string(nb::cast<std::string>(items[0]));
      if (items.size() > 1) ch.x = nb::cast<double>(items[1]);
      if (items.size() > 2) ch.y = nb::cast<double>(items[2]);
      if (items.size() > 3) ch.z = nb::cast<double>(items[3]);
      if (items.size() > 4) ch.hang_depth = nb::cast<double>(items[4]);
    }
    ch.name = std::string(to_string(ch.kind));
    r.channels.push_back(ch);
  }
  const ArrayIn samples = as_array(d["samples"]);
  if (samples.ndim() != 2 || samples.shape(0) != r.channels.size())
    throw InvalidArgument("samples must be a 2-D array [channel, sample] with one row per channel");
  const std::size_t n = samples.shape(1);
  for (std::size_t c = 0; c < r.channels.size(); ++c)
    r.samples.emplace_back(samples.data() + c * n, samples.data() + (c + 1) * n);
  if (d.contains("auxiliary"))
    for (auto [key, value] : nb::cast<nb::dict>(d["auxiliary"])) r.auxiliary[nb::cast<std::string>(key)] = to_vector(value);
  return r;
}

nb::dict record_to(const Record& r) {
  nb::dict d;
  d["time_step"] = r.time_step;
  nb::list channels;
  for (const auto& ch : r.channels)
    channels.append(nb::make_tuple(std::string(to_string(ch.kind)), ch.x, ch.y, ch.z, ch.hang_depth));
  d["channels"] = channels;
  d["samples"] = rows_to_numpy(r.samples);
  d["start_time"] = r.start_time;
  d["metadata"] = r.metadata;
  nb::dict aux;
  for (const auto& [k, v] : r.auxiliary) aux[k.c_str()] = to_numpy(v);
  d["auxiliary"] = aux;
  return d;
}

nb::dict spectra_to(const CrossSpectra& s) {
  nb::dict d;
  std::vector<double> re, im;
  for (const auto& v : s.values) {
    re.push_back(v.real());
    im.push_back(v.imag());
  }
  const std::vector<std::size_t> shape{s.omega.size(), s.channels, s.channels};
  d["omega"] = to_numpy(s.omega);
  d["real"] = to_numpy(std::move(re), shape);
  d["imag"] = to_numpy(std::move(im), shape);
  d["bandwidth"] = s.bandwidth;
  d["degrees_of_freedom"] = s.degrees_of_freedom;
  d["method"] = s.method;
  return d;
}

std::vector<std::vector<double>> rows_of(nb::handle channels) {
  const ArrayIn a = as_array(channels);
  if (a.ndim() == 1) return {std::vector<double>(a.data(), a.data() + a.size())};
  if (a.ndim() != 2) throw InvalidArgument("channels must be a 1-D or 2-D array [channel, sample]");
  std::vector<std::vector<double>> out;
  for (std::size_t c = 0; c < a.shape(0); ++c) out.emplace_back(a.data() + c * a.shape(1), a.data() + (c + 1) * a.shape(1));
  return out;
}

nb::dict quality_to(const QualityReport& q) {
  nb::dict d;
  d["passed"] = q.passed;
  nb::list tests;
  for (const auto& t : q.tests) {
    nb::dict e;
    e["channel"] = t.channel;
    e["test"] = t.test;
    e["passed"] = t.passed;
    e["count"] = t.count;
    e["detail"] = t.detail;
    tests.append(e);
  }
  d["tests"] = tests;
  return d;
}

nb::list qartod_to(const qartod::Report& r) {
  nb::list out;
  for (const auto& t : r.tests) {
    nb::dict e;
    e["test"] = t.test;
    e["flag"] = static_cast<int>(t.flag);
    e["detail"] = t.detail;
    out.append(e);
  }
  return out;
}

nb::dict analysis_to(const DirectionalAnalysis& a) {
  nb::dict d;
  d["analysed"] = a.analysed;
  d["quality"] = quality_to(a.quality);
  d["method"] = a.method;
  d["spectral_method"] = a.spectral_method;
  d["freq"] = to_numpy(a.frequency);
  d["dir"] = to_numpy(a.direction);
  d["energy"] = to_numpy(a.energy);
  d["energy_lower"] = to_numpy(a.energy_lower);
  d["energy_upper"] = to_numpy(a.energy_upper);
  d["efth"] = to_numpy(a.efth(), {a.frequency.size(), a.direction.size()});
  d["distribution"] = to_numpy(a.distribution, {a.frequency.size(), a.direction.size()});
  std::vector<double> a1, b1, a2, b2, valid, converged, iterations, residual;
  for (std::size_t b = 0; b < a.frequency.size(); ++b) {
    a1.push_back(a.coefficients[b].a1);
    b1.push_back(a.coefficients[b].b1);
    a2.push_back(a.coefficients[b].a2);
    b2.push_back(a.coefficients[b].b2);
    valid.push_back(a.valid[b] ? 1.0 : 0.0);
    converged.push_back(a.diagnostics[b].converged ? 1.0 : 0.0);
    iterations.push_back(a.diagnostics[b].iterations);
    residual.push_back(a.diagnostics[b].residual);
  }
  d["a1"] = to_numpy(a1);
  d["b1"] = to_numpy(b1);
  d["a2"] = to_numpy(a2);
  d["b2"] = to_numpy(b2);
  d["valid"] = to_numpy(valid);
  d["converged"] = to_numpy(converged);
  d["iterations"] = to_numpy(iterations);
  d["residual"] = to_numpy(residual);
  d["check_factor"] = to_numpy(a.check_factor);
  d["notes"] = a.notes;
  d["degrees_of_freedom"] = a.degrees_of_freedom;
  d["bandwidth"] = a.bandwidth;
  d["hm0"] = a.hm0;
  d["tp"] = a.tp;
  d["dp"] = a.dp;
  d["peak_direction"] = a.peak_direction;
  return d;
}

}  // namespace bind_buoy_helpers

void bind_buoy(nb::module_& m) {
  using namespace bind_buoy_helpers;
  m.def(
      "welch",
      [](nb::handle channels, double time_step, std::size_t segment_length, std::size_t overlap, const std::string& window,
         std::size_t merge_bins, bool detrend) {
        const auto rows = rows_of(channels);
        WelchOptions o{segment_length, overlap, window_from_string(window), detrend, merge_bins};
        return spectra_to(welch(rows, time_step, o));
      },
      "channels"_a, "time_step"_a, "segment_length"_a = 256, "overlap"_a = 128, "window"_a = "hann", "merge_bins"_a = 1,
      "detrend"_a = true,
      "Welch cross-spectra of records [channel, sample] sampled every time_step [s].\n"
      "Returns omega [rad/s], real and imag of G_ij [band, i, j] (one-sided, unit_i unit_j s/rad; library convention\n"
      "x(t) = Re{X exp(-i omega t)}, G_ij ~ X_i conj(X_j)), bandwidth [rad/s], degrees_of_freedom.");
  m.def(
      "blackman_tukey",
      [](nb::handle channels, double time_step, std::size_t lags, const std::string& window, bool detrend) {
        return spectra_to(blackman_tukey(rows_of(channels), time_step, {lags, window_from_string(window), detrend}));
      },
      "channels"_a, "time_step"_a, "lags"_a = 60, "window"_a = "hann", "detrend"_a = true,
      "Blackman-Tukey cross-spectra with M = lags (delta omega = pi / (M dt)) [rad/s]; same output as welch().");
  m.def("chi_square_quantile", &chi_square_quantile, "nu"_a, "probability"_a, "Chi-square quantile x with P(X <= x) = probability.");
  m.def(
      "chi_square_confidence",
      [](double nu, double confidence) {
        const auto f = chi_square_confidence(nu, confidence);
        return nb::make_tuple(f.lower, f.upper);
      },
      "nu"_a, "confidence"_a = 0.95, "(lower, upper) factors of a spectral estimate with nu degrees of freedom.");
  m.def(
      "directional_parameters",
      [](double a1, double b1, double a2, double b2) {
        const auto p = directional_parameters({a1, b1, a2, b2});
        nb::dict d;
        d["theta1"] = p.theta1;
        d["sigma1"] = p.sigma1;
        d["theta2"] = p.theta2;
        d["sigma2"] = p.sigma2;
        return d;
      },
      "a1"_a, "b1"_a, "a2"_a, "b2"_a,
      "Mean direction theta1 and spread sigma1, principal direction theta2 and spread sigma2 [rad] (Kuik et al. 1988)\n"
      "from NDBC/CDIP a1, b1, a2, b2 (coming from, clockwise from north).");
  m.def(
      "to_ndbc",
      [](double a1, double b1, double a2, double b2) {
        const auto p = to_ndbc({a1, b1, a2, b2});
        return nb::make_tuple(p.r1, p.r2, p.alpha1, p.alpha2);
      },
      "a1"_a, "b1"_a, "a2"_a, "b2"_a, "(r1, r2, alpha1 [rad], alpha2 [rad]) of NDBC's files from a1..b2.");
  m.def(
      "from_ndbc",
      [](double r1, double r2, double alpha1, double alpha2) {
        const auto c = from_ndbc({r1, r2, alpha1, alpha2});
        return nb::make_tuple(c.a1, c.b1, c.a2, c.b2);
      },
      "r1"_a, "r2"_a, "alpha1"_a, "alpha2"_a, "(a1, b1, a2, b2) from NDBC's r1, r2, alpha1 [rad], alpha2 [rad].");
  m.def(
      "to_paper",
      [](double a1, double b1, double a2, double b2) {
        const auto p = to_paper({a1, b1, a2, b2});
        return nb::make_tuple(p.A1, p.B1, p.A2, p.B2);
      },
      "a1"_a, "b1"_a, "a2"_a, "b2"_a, "Tokuda & Eguchi (1982) A1, B1, A2, B2 (eq. 10) from NDBC/CDIP a1..b2.");
  m.def("cos2s_weights", &cos2s_weights, "s"_a, "harmonics"_a,
        "W_n = (s!)^2 / ((s-n)! (s+n)!): s = 2 gives 2/3, 1/6 (eq. 17); s = 8 gives 8/9, 28/45, 56/165, 14/99 (eq. 20).");
  m.def(
      "fourier_estimate",
      [](std::vector<std::complex<double>> harmonics, std::vector<double> weights, nb::handle theta) {
        return to_numpy(fourier_estimate(harmonics, weights, to_vector(theta)).density);
      },
      "harmonics"_a, "weights"_a, "theta"_a,
      "Weighted Fourier series D(theta) [1/rad] from harmonics c_n + i s_n = <exp(i n theta)> on a uniform full-circle\n"
      "grid theta [rad] (going-to, counter-clockwise from east); weights [] = truncated series.");
  m.def(
      "maximum_entropy",
      [](std::complex<double> c1, std::complex<double> c2, nb::handle theta) {
        return to_numpy(maximum_entropy(c1, c2, to_vector(theta)).density);
      },
      "c1"_a, "c2"_a, "theta"_a, "Lygre & Krogstad (1986) maximum entropy D(theta) [1/rad] from c1, c2 = <exp(i n theta)>.");
  m.def(
      "analyze",
      [](const nb::dict& record, const std::string& method, double depth, double g, double rho, const std::string& spectral,
         std::size_t segment_length, std::size_t overlap, const std::string& window, std::size_t lags,
         const std::string& normalisation, double direction_step_deg, double freq_min_hz, double freq_max_hz,
         double high_pass_hz, bool allow_no_convergence, double gain_a, double offset_a, double gain_b, double offset_b,
         double declination_deg, int emep_max_order, bool quality_control) {
        AnalysisOptions o;
        o.run_quality_control = quality_control;
        o.environment = {g, rho, depth};
        o.method = method_from_string(method);
        o.spectral = spectral_method_from_string(spectral);
        o.welch.segment_length = segment_length;
        o.welch.overlap = overlap;
        o.welch.window = window_from_string(window);
        o.blackman_tukey.lags = lags;
        o.moments.normalisation = normalisation_from_string(normalisation);
        o.direction_step_deg = direction_step_deg;
        o.freq_min_hz = freq_min_hz;
        o.freq_max_hz = freq_max_hz;
        o.high_pass_hz = high_pass_hz;
        o.estimator.allow_no_convergence = allow_no_convergence;
        if (emep_max_order < 0) check::fail("emep_max_order", "-", ">= 0 (0: as many as the equations allow)", emep_max_order);
        o.estimator.emep_max_order = emep_max_order;
        Record r = record_from(record);
        if (r.auxiliary.count("gimbal_a")) apply_gimbal(r, {gain_a, offset_a, gain_b, offset_b, declination_deg * deg_to_rad});
        return analysis_to(analyze(r, o));
      },
      "record"_a, "method"_a = "mem", "depth"_a = infinite_depth, "g"_a = standard_gravity, "rho"_a = sea_water_density,
      "spectral"_a = "welch", "segment_length"_a = 256, "overlap"_a = 128, "window"_a = "hann", "lags"_a = 60,
      "normalisation"_a = "measured", "direction_step_deg"_a = 2.0, "freq_min_hz"_a = 0.0, "freq_max_hz"_a = 0.0,
      "high_pass_hz"_a = 0.03, "allow_no_convergence"_a = false, "gimbal_gain_a"_a = 1.0, "gimbal_offset_a"_a = 0.0,
      "gimbal_gain_b"_a = 1.0, "gimbal_offset_b"_a = 0.0, "declination_deg"_a = 0.0, "emep_max_order"_a = 0,
      "quality_control"_a = true,
      "Directional analysis of a record dict {time_step [s], channels [kind or (kind, x [m], y [m], z [m], hang_depth [m])],\n"
      "samples [channel, sample], optional auxiliary {gimbal_a, gimbal_b [V], heading_deg [deg]}}: quality control, cross-spectra, a1..b2 and D(f, dir) by method\n"
      "(mem | mlm | imlm | emep | lh-weighted | fourier | cloverleaf). depth [m], g [m/s^2], rho [kg/m^3].\n"
      "Returns a dict: freq [Hz], dir [deg, coming from, clockwise from north], energy [m^2/Hz], efth [m^2/Hz/deg],\n"
      "distribution [1/deg], a1, b1, a2, b2, valid, converged, hm0 [m], tp [s], dp [deg], quality.\n"
      "Gimbal series become slopes with angle = gimbal_gain (v - gimbal_offset) [rad] rotated by the heading + declination_deg.\n"
      "emep_max_order [-]: EMEP's largest number of harmonics N (0: as many as the equations allow, at most 8).\n"
      "quality_control: run the record's quality-control tests first (default); False analyses the record as given\n"
      "(every sample must then be finite), for records already checked, e.g. by nami.buoy.qartod_time_series.");
  m.def(
      "quality_control",
      [](const nb::dict& record) {
        Record r = record_from(record);
        return quality_to(quality_control(r));
      },
      "record"_a, "Quality-control tests (missing, gaps, spikes, flat, range, rate) of every channel of a record dict.");
  m.def(
      "integrate_heave_acceleration",
      [](nb::handle acceleration, double time_step, double cutoff_hz) {
        return to_numpy(integrate_heave_acceleration(to_vector(acceleration), time_step, cutoff_hz));
      },
      "acceleration"_a, "time_step"_a, "cutoff_hz"_a,
      "Heave [m] from heave acceleration [m/s^2] by double integration in the frequency domain (eqs. 6-8), high-pass at cutoff_hz [Hz].");
  m.def(
      "gimbal_slopes",
      [](nb::handle a, nb::handle b, nb::handle heading, double gain_a, double offset_a, double gain_b, double offset_b,
         double declination) {
        const auto s = gimbal_slopes(to_vector(a), to_vector(b), to_vector(heading), {gain_a, offset_a, gain_b, offset_b, declination});
        return nb::make_tuple(to_numpy(s.east), to_numpy(s.north));
      },
      "potentiometer_a"_a, "potentiometer_b"_a, "heading"_a, "gain_a"_a = 1.0, "offset_a"_a = 0.0, "gain_b"_a = 1.0,
      "offset_b"_a = 0.0, "declination"_a = 0.0,
      "(east, north) slopes from the gimbal potentiometers (angle = gain (v - offset) [rad]) and the compass heading [rad,\n"
      "clockwise from magnetic north] of the buoy's +y axis; declination [rad], east positive.");
  m.def(
      "read_cdip",
      [](const std::string& path, std::size_t wave_record) { return record_to(io::cdip_record(io::read_cdip(path), wave_record)); },
      "path"_a, "wave_record"_a = 0,
      "The displacement record of one CDIP wave record (x north, y west, magnetic in the file; returned as elevation,\n"
      "displacement_x east and displacement_y north, true north).");
  m.def(
      "read_cdip_spectra",
      [](const std::string& path) {
        const auto f = io::read_cdip(path);
        nb::dict d;
        d["freq"] = to_numpy(f.frequency);
        d["bandwidth"] = to_numpy(f.bandwidth);
        d["depth"] = f.depth;
        d["declination"] = f.declination;
        nb::list waves;
        for (const auto& w : f.waves) {
          nb::dict e;
          e["hs"] = w.hs;
          e["tp"] = w.tp;
          e["dp"] = w.dp;
          e["energy"] = to_numpy(w.energy);
          e["a1"] = to_numpy(w.a1);
          e["b1"] = to_numpy(w.b1);
          e["a2"] = to_numpy(w.a2);
          e["b2"] = to_numpy(w.b2);
          waves.append(e);
        }
        d["waves"] = waves;
        return d;
      },
      "path"_a, "CDIP's own spectra: freq [Hz], and per wave record hs [m], tp [s], dp [deg], energy [m^2/Hz], a1..b2.");
  m.def("read_datawell_raw", [](const std::string& path, double rate) { return record_to(io::read_datawell_raw(path, rate)); },
        "path"_a, "sample_rate_hz"_a = 1.28, "Datawell RAW record (heave, north, west [cm]) as elevation, displacement_x, displacement_y [m].");
  m.def("read_csv_record", [](const std::string& path) { return record_to(io::read_csv_record(path)); }, "path"_a,
        "nami record CSV (docs/file_formats.md; as written by simulate_instrument(path=...) and `nami buoy simulate`)\n"
        "as an analysis record: channel-kind or record-quantity columns (tilts and heading become slopes), SI units.");
  m.def(
      "read_ndbc_spectral",
      [](const std::string& path) {
        const auto f = io::read_ndbc_spectral(path);
        nb::dict d;
        d["quantity"] = std::string(io::to_string(f.quantity));
        d["historical"] = f.historical;
        d["freq"] = to_numpy(f.frequency);
        d["times"] = f.times;
        d["values"] = rows_to_numpy(f.values, f.frequency.size());
        return d;
      },
      "path"_a,
      "An NDBC spectral file (real-time .data_spec/.swdir/.swdir2/.swr1/.swr2 or historical w/d/i/j/k, .gz allowed):\n"
      "freq [Hz], times, values [time, band] (NaN = missing; energy m^2/Hz, alpha deg, r scaled to [0, 1]).");
  m.def(
      "qartod_time_series",
      [](const nb::dict& record) { return qartod_to(qartod::time_series_tests(record_from(record))); }, "record"_a,
      "QARTOD (U.S. IOOS 2019, v2.1) time-series tests of a raw record dict: gap, spike, range [+-20 m], segment shift,\n"
      "acceleration [0.5 g]. Returns a list of {test, flag (1 pass, 2 not evaluated, 3 suspect, 4 fail, 9 missing), detail}.");
  m.def(
      "list_records",
      [](const std::vector<std::string>& inputs) {
        std::vector<std::filesystem::path> paths(inputs.begin(), inputs.end());
        std::vector<std::string> ids;
        for (const auto& s : workflow::list_records(paths)) ids.push_back(s.id);
        return ids;
      },
      "inputs"_a, "The ids ('<file>#<index>' for CDIP, '<file>' otherwise) of every wave record of the inputs (files or folders).");
  m.def(
      "batch_local",
      [](const std::vector<std::string>& inputs, const std::string& output, const std::string& method, std::size_t threads,
         std::optional<double> depth, double direction_step_deg, double freq_min_hz, double freq_max_hz,
         const std::vector<std::string>& only) {
        workflow::BatchOptions o;
        o.analysis.method = method_from_string(method);
        o.analysis.direction_step_deg = direction_step_deg;
        o.analysis.freq_min_hz = freq_min_hz;
        o.analysis.freq_max_hz = freq_max_hz;
        o.analysis.environment.depth = depth ? *depth : infinite_depth;
        o.depth_from_options = depth.has_value();
        o.threads = threads;
        o.only = only;
        std::vector<std::filesystem::path> paths(inputs.begin(), inputs.end());
        workflow::BatchSummary s;
        {
          nb::gil_scoped_release release;
          s = workflow::run_batch(paths, output, o);
        }
        nb::dict d;
        d["records"] = s.records;
        d["skipped"] = s.skipped;
        d["analysed"] = s.analysed;
        d["declined"] = s.declined;
        d["failed"] = s.failed;
        d["seconds"] = s.seconds;
        nb::list problems;
        for (const auto& [id, reason] : s.problems) problems.append(nb::make_tuple(id, reason));
        d["problems"] = problems;
        return d;
      },
      "inputs"_a, "output"_a, "method"_a = "mem", "threads"_a = 1, "depth"_a = nb::none(), "direction_step_deg"_a = 2.0,
      "freq_min_hz"_a = 0.0, "freq_max_hz"_a = 0.0, "only"_a = std::vector<std::string>{},
      "The compiled batch (what `nami buoy batch` runs): inputs (files or folders) -> the climate NetCDF output.\n"
      "depth [m] for every record (None: each file's, deep water when none), direction_step_deg [deg], freq_*_hz [Hz];\n"
      "only: the record ids to analyse (empty: all). Returns a summary dict; see nami.buoy.batch.");
  m.def(
      "merge_climates",
      [](const std::vector<std::string>& parts, const std::string& output) {
        std::vector<std::filesystem::path> paths(parts.begin(), parts.end());
        nb::gil_scoped_release release;
        workflow::merge_climates(paths, output);
      },
      "parts"_a, "output"_a, "Climate files of disjoint records into one (the QARTOD sequence tests re-run on the whole).");
}

}  // namespace nami::python
