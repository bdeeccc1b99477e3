#include "nami/workflow/buoy_batch.hpp"

#include "nami/core/interrupt.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "nami/buoy/estimators.hpp"
#include "nami/core/constants.hpp"
#include "nami/io/buoy_records.hpp"
#include "nami/io/ndbc_spectral.hpp"
#include "nami/io/netcdf.hpp"

namespace nami::workflow {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
const char* const time_units = "seconds since 1970-01-01 00:00:00";

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// "YYYY-MM-DDThh:mm[:ss[.frac]][Z]" -> seconds since 1970 (NaN when it does not parse).
double parse_iso(const std::string& text) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0;
  double s = 0.0;
  if (std::sscanf(text.c_str(), "%d-%d-%dT%d:%d:%lf", &y, &mo, &d, &h, &mi, &s) < 5) return nan;
  using namespace std::chrono;
  const auto days = sys_days{year{y} / month{static_cast<unsigned>(mo)} / day{static_cast<unsigned>(d)}}.time_since_epoch().count();
  return static_cast<double>(days) * 86400.0 + h * 3600.0 + mi * 60.0 + s;
}

// The directional siblings of an NDBC energy file (empty when it is not one): real-time
// <station>.data_spec -> .swdir, .swdir2, .swr1, .swr2; historical <station>w<rest> -> d, i, j, k.
std::vector<std::filesystem::path> ndbc_siblings(const std::filesystem::path& p) {
  const std::string name = p.filename().string();
  if (p.extension() == ".data_spec") {
    std::vector<std::filesystem::path> out;
    for (const char* ext : {".swdir", ".swdir2", ".swr1", ".swr2"}) out.push_back(std::filesystem::path(p).replace_extension(ext));
    return out;
  }
  const bool text = name.size() > 4 && (name.ends_with(".txt") || name.ends_with(".txt.gz"));
  if (!text || name.size() < 7 || name[5] != 'w') return {};
  std::vector<std::filesystem::path> out;
  for (char c : {'d', 'i', 'j', 'k'}) {
    std::string sibling = name;
    sibling[5] = c;
    out.push_back(p.parent_path() / sibling);
  }
  return out;
}

void add_ndbc(const std::filesystem::path& p, const std::vector<std::filesystem::path>& siblings,
              std::vector<RecordSource>& out) {
  for (const auto& s : siblings)
    if (!std::filesystem::exists(s))
      throw InvalidArgument("NDBC energy file " + p.string() + ": its directional sibling " + s.string() +
                            " (alpha1, alpha2, r1, r2 are all needed) does not exist");
  auto combined = std::make_shared<io::NdbcDirectionalSpectra>(io::combine_ndbc(
      io::read_ndbc_spectral(p, io::NdbcQuantity::energy), io::read_ndbc_spectral(siblings[0], io::NdbcQuantity::alpha1),
      io::read_ndbc_spectral(siblings[1], io::NdbcQuantity::alpha2), io::read_ndbc_spectral(siblings[2], io::NdbcQuantity::r1),
      io::read_ndbc_spectral(siblings[3], io::NdbcQuantity::r2)));
  const std::string name = p.filename().string();
  for (std::size_t i = 0; i < combined->times.size(); ++i)
    out.push_back({name + "#" + combined->times[i], p, "ndbc", i, parse_iso(combined->times[i]), nullptr, combined});
}

void add_file(const std::filesystem::path& p, std::vector<RecordSource>& out) {
  const std::string ext = lower_extension(p);
  const std::string name = p.filename().string();
  if (const auto siblings = ndbc_siblings(p); !siblings.empty()) {
    add_ndbc(p, siblings, out);
  } else if (ext == ".nc") {
    auto file = std::make_shared<io::CdipFile>(io::read_cdip(p));
    for (std::size_t i = 0; i < file->waves.size(); ++i)
      out.push_back({name + "#" + std::to_string(i), p, "cdip", i, file->waves[i].start, file, nullptr});
  } else if (ext == ".raw") {
    out.push_back({name, p, "datawell-raw", 0, nan, nullptr, nullptr});
  } else if (ext == ".csv") {
    out.push_back({name, p, "csv", 0, nan, nullptr, nullptr});
  } else {
    check::fail("batch input", "-",
                "a CDIP .nc, a Datawell .raw, a nami record .csv, an NDBC energy file (.data_spec, <station>w<year>.txt[.gz]) or a folder of them",
                p.string());
  }
}

std::vector<double> column(const std::vector<buoy::FourierCoefficients>& c, double buoy::FourierCoefficients::*member,
                           const std::vector<bool>& valid) {
  std::vector<double> out;
  for (std::size_t b = 0; b < c.size(); ++b) out.push_back(valid[b] ? c[b].*member : nan);
  return out;
}

ClimateRecord failed(const RecordSource& s, const std::string& status, const std::string& reason) {
  ClimateRecord r;
  r.id = s.id;
  r.time = s.time;
  r.status = status;
  r.reason = reason;
  return r;
}

// Linear interpolation of a per-band series onto another frequency grid (NaN outside).
template <typename Value>
std::vector<double> regrid(const std::vector<double>& f, const std::vector<Value>& v, const std::vector<double>& to,
                           std::size_t stride = 1, std::size_t offset = 0) {
  std::vector<double> out(to.size(), nan);
  for (std::size_t i = 0; i < to.size(); ++i) {
    const auto hi = std::lower_bound(f.begin(), f.end(), to[i]);
    if (hi == f.end()) continue;
    const std::size_t k = static_cast<std::size_t>(hi - f.begin());
    if (f[k] == to[i]) {
      out[i] = v[k * stride + offset];
    } else if (k > 0) {
      const double t = (to[i] - f[k - 1]) / (f[k] - f[k - 1]);
      out[i] = (1.0 - t) * v[(k - 1) * stride + offset] + t * v[k * stride + offset];
    }
  }
  return out;
}

bool same_grid(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > 1e-9 * std::max(1.0, std::abs(a[i]))) return false;
  return true;
}

const std::set<std::string>& sequence_test_names() {
  static const std::set<std::string> names{"mean_n_sigma", "flat_line", "rate_of_change"};
  return names;
}

// One NDBC row: S(f) and a1..b2 as published; D(f, dir) by maximum entropy (Lygre & Krogstad 1986) from
// c1 = a1 + i b1, c2 = a2 + i b2 on the nautical angle; bands of unequal width (NDBC: 0.005 Hz below
// 0.1 Hz, 0.01 Hz above) weighted by the half-distance to their neighbours.
ClimateRecord ndbc_record(const RecordSource& s, const BatchOptions& o) {
  const auto& n = *s.ndbc;
  const std::size_t row = s.index, nb = n.frequency.size();
  ClimateRecord out;
  out.id = s.id;
  out.time = s.time;
  const double step = o.analysis.direction_step_deg;
  const std::size_t nd = static_cast<std::size_t>(std::lround(360.0 / step));
  std::vector<double> phi(nd);
  for (std::size_t j = 0; j < nd; ++j) {
    out.direction.push_back(static_cast<double>(j) * step);
    phi[j] = out.direction[j] * deg_to_rad;
  }
  buoy::DirectionalAnalysis a;  // for the spectral QARTOD tests
  a.analysed = true;
  a.frequency = n.frequency;
  a.direction = out.direction;
  a.bandwidth = nb > 1 ? (n.frequency.back() - n.frequency.front()) / static_cast<double>(nb - 1) : 0.0;
  out.frequency = n.frequency;
  out.efth.assign(nb * nd, std::numeric_limits<float>::quiet_NaN());
  double m0 = 0.0, m1 = 0.0, m2 = 0.0, a1 = 0.0, b1 = 0.0, peak = -1.0;
  std::size_t ip = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const bool valid = n.valid[row][b] && std::isfinite(n.energy[row][b]);
    const auto& c = n.coefficients[row][b];
    const double e = valid ? n.energy[row][b] : nan;
    out.energy.push_back(e);
    out.a1.push_back(valid ? c.a1 : nan);
    out.b1.push_back(valid ? c.b1 : nan);
    out.a2.push_back(valid ? c.a2 : nan);
    out.b2.push_back(valid ? c.b2 : nan);
    a.energy.push_back(valid ? e : 0.0);
    a.valid.push_back(valid);
    a.coefficients.push_back(valid ? c : buoy::FourierCoefficients{});
    a.check_factor.push_back(nan);
    if (!valid) continue;
    const double df = 0.5 * (n.frequency[std::min(b + 1, nb - 1)] - n.frequency[b > 0 ? b - 1 : 0]) *
                      (b == 0 || b + 1 == nb ? 2.0 : 1.0);
    const double f = n.frequency[b];
    m0 += e * df;
    m1 += f * e * df;
    m2 += f * f * e * df;
    a1 += c.a1 * e * df;
    b1 += c.b1 * e * df;
    if (e > peak) {
      peak = e;
      ip = b;
    }
    const auto d = buoy::maximum_entropy({c.a1, c.b1}, {c.a2, c.b2}, phi);
    for (std::size_t j = 0; j < nd; ++j) out.efth[b * nd + j] = static_cast<float>(e * d.density[j] * deg_to_rad);
  }
  if (!(m0 > 0.0)) {
    out.status = "declined";
    out.reason = "no band with energy and all four directional parameters";
    out.frequency.clear();
    out.qartod = buoy::qartod::spectral_tests(buoy::DirectionalAnalysis{}, o.qartod.spectral);
    return out;
  }
  out.status = "analysed";
  auto& sea = out.sea;
  sea.hm0 = a.hm0 = 4.0 * std::sqrt(m0);
  sea.tp = a.tp = 1.0 / n.frequency[ip];
  sea.tm01 = m0 / m1;
  sea.tm02 = std::sqrt(m0 / m2);
  const auto at_peak = buoy::directional_parameters(n.coefficients[row][ip]);
  sea.dp = a.dp = at_peak.theta1 * rad_to_deg;
  sea.peak_spread = at_peak.sigma1 * rad_to_deg;
  const auto mean = buoy::directional_parameters({a1 / m0, b1 / m0, 0.0, 0.0});
  sea.mean_direction = mean.theta1 * rad_to_deg;
  sea.spread = mean.sigma1 * rad_to_deg;
  for (const auto& name : {"gap", "spike", "range", "segment_shift", "acceleration"})
    out.qartod.tests.push_back({name, buoy::qartod::Flag::not_evaluated, "an NDBC spectrum carries no time series"});
  out.qartod.merge(buoy::qartod::spectral_tests(a, o.qartod.spectral));
  return out;
}

}  // namespace

std::vector<RecordSource> list_records(const std::vector<std::filesystem::path>& inputs) {
  if (inputs.empty()) throw InvalidArgument("batch inputs: at least one file or folder is needed, got none");
  std::vector<RecordSource> out;
  for (const auto& input : inputs) {
    if (std::filesystem::is_directory(input)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(input)) {
        const std::string ext = lower_extension(e.path());
        if (e.is_regular_file() && (ext == ".raw" || ext == ".nc" || ext == ".csv" || !ndbc_siblings(e.path()).empty()))
          files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
      for (const auto& f : files) add_file(f, out);
    } else if (std::filesystem::exists(input)) {
      add_file(input, out);
    } else {
      check::fail("batch input", "-", "an existing file or folder", input.string());
    }
  }
  std::set<std::string> ids;
  for (const auto& s : out)
    if (!ids.insert(s.id).second) throw InvalidArgument("batch inputs: record " + s.id + " is given twice");
  return out;
}

ClimateRecord analyse_record(const RecordSource& s, const BatchOptions& o) {
  try {
    if (s.kind == "ndbc") return ndbc_record(s, o);
    buoy::Record record;
    std::optional<double> depth;
    if (s.kind == "cdip") {
      record = io::cdip_record(*s.cdip, s.index);
      if (std::isfinite(s.cdip->depth)) depth = s.cdip->depth;
    } else if (s.kind == "datawell-raw") {
      record = io::read_datawell_raw(s.path);
    } else {
      record = io::read_csv_record(s.path);
      if (record.metadata.count("depth_m")) depth = std::stod(record.metadata.at("depth_m"));
    }
    buoy::AnalysisOptions a = o.analysis;
    if (depth && !o.depth_from_options) a.environment.depth = *depth;
    ClimateRecord out;
    out.id = s.id;
    out.time = std::isfinite(s.time) ? s.time : parse_iso(record.start_time);
    out.qartod = buoy::qartod::time_series_tests(record, o.qartod.time_series);
    const auto analysis = buoy::analyze(record, a);
    out.qartod.merge(buoy::qartod::spectral_tests(analysis, o.qartod.spectral));
    const bool qartod_failed = out.qartod.flag("gap") == buoy::qartod::Flag::fail ||
                               out.qartod.flag("range") == buoy::qartod::Flag::fail ||
                               out.qartod.flag("spike") == buoy::qartod::Flag::fail ||
                               out.qartod.flag("segment_shift") == buoy::qartod::Flag::fail ||
                               out.qartod.flag("acceleration") == buoy::qartod::Flag::fail;
    if (!analysis.analysed || qartod_failed) {
      out.status = "declined";
      out.reason = analysis.analysed ? "QARTOD: " + out.qartod.summary() : analysis.quality.summary();
      return out;
    }
    out.status = "analysed";
    out.frequency = analysis.frequency;
    out.direction = analysis.direction;
    out.energy = analysis.energy;
    for (std::size_t b = 0; b < out.energy.size(); ++b)
      if (!analysis.valid[b]) out.energy[b] = nan;
    out.a1 = column(analysis.coefficients, &buoy::FourierCoefficients::a1, analysis.valid);
    out.b1 = column(analysis.coefficients, &buoy::FourierCoefficients::b1, analysis.valid);
    out.a2 = column(analysis.coefficients, &buoy::FourierCoefficients::a2, analysis.valid);
    out.b2 = column(analysis.coefficients, &buoy::FourierCoefficients::b2, analysis.valid);
    const auto efth = analysis.efth();
    out.efth.assign(efth.begin(), efth.end());
    out.sea = buoy::sea_state(analysis);
    return out;
  } catch (const std::exception& e) {
    return failed(s, "failed", e.what());
  }
}

void write_climate(std::vector<ClimateRecord> records, const std::filesystem::path& path,
                   const buoy::qartod::SequenceOptions& sequence) {
  std::stable_sort(records.begin(), records.end(), [](const ClimateRecord& a, const ClimateRecord& b) {
    const bool a_nan = std::isnan(a.time), b_nan = std::isnan(b.time);
    if (a_nan != b_nan) return b_nan;                      // records without a time last
    if (!a_nan && a.time != b.time) return a.time < b.time;
    return a.id < b.id;                                    // then by id (NaN != NaN would leave input order)
  });
  // The grid of the first analysed record; others are interpolated onto it (linear in f, NaN outside).
  std::vector<double> freq, dir;
  for (const auto& r : records)
    if (!r.frequency.empty()) {
      freq = r.frequency;
      dir = r.direction;
      break;
    }
  // Sequence tests over the time-ordered records.
  std::vector<buoy::qartod::BulkSample> bulk;
  for (const auto& r : records) bulk.push_back({r.time, r.sea.hm0});
  const auto seq = buoy::qartod::sequence_tests(bulk, sequence);
  const std::size_t nt = records.size(), nf = freq.size(), nd = dir.size();
  io::NetcdfDataset ds;
  ds.add_dimension("time", nt);
  ds.add_dimension("freq", nf);
  ds.add_dimension("dir", nd);
  std::vector<double> time(nt);
  std::vector<std::string> ids(nt), status(nt), reason(nt);
  std::vector<float> efth(nt * nf * nd, std::numeric_limits<float>::quiet_NaN());
  std::vector<double> energy(nt * nf, nan), a1(nt * nf, nan), b1(nt * nf, nan),
      a2(nt * nf, nan), b2(nt * nf, nan);
  std::map<std::string, std::vector<double>> scalars;
  const std::vector<std::string> names = buoy::qartod::test_names();
  std::map<std::string, std::vector<double>> flags;
  for (const auto& n : names) flags[n].assign(nt, static_cast<double>(buoy::qartod::Flag::missing));
  std::vector<double> aggregate(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    auto& r = records[t];
    time[t] = r.time;
    ids[t] = r.id;
    status[t] = r.status;
    reason[t] = r.reason;
    const auto& sea = r.sea;
    for (const auto& [name, value] : std::initializer_list<std::pair<const char*, double>>{
             {"hm0", sea.hm0}, {"tp", sea.tp}, {"tm01", sea.tm01}, {"tm02", sea.tm02}, {"dp", sea.dp},
             {"dpm", sea.mean_direction}, {"dspr", sea.spread}})
      scalars[name].push_back(value);
    std::erase_if(r.qartod.tests, [](const buoy::qartod::TestResult& x) { return sequence_test_names().count(x.test) > 0; });
    r.qartod.merge(seq[t]);
    for (const auto& test : r.qartod.tests) flags[test.test][t] = static_cast<double>(test.flag);
    aggregate[t] = static_cast<double>(r.qartod.aggregate());
    if (r.frequency.empty()) continue;
    if (r.direction.size() != nd)
      throw InvalidArgument("record " + r.id + " has " + std::to_string(r.direction.size()) + " directions, the climate " +
                            std::to_string(nd) + ": use one --dir-step-deg for a whole batch");
    const bool same = same_grid(r.frequency, freq);
    auto put = [&](std::vector<double>& to, const std::vector<double>& from) {
      const auto v = same ? from : regrid(r.frequency, from, freq);
      std::copy(v.begin(), v.end(), to.begin() + static_cast<std::ptrdiff_t>(t * nf));
    };
    put(energy, r.energy);
    put(a1, r.a1);
    put(b1, r.b1);
    put(a2, r.a2);
    put(b2, r.b2);
    for (std::size_t j = 0; j < nd; ++j) {
      const auto v = same ? std::vector<double>() : regrid(r.frequency, r.efth, freq, nd, j);
      for (std::size_t b = 0; b < nf; ++b) efth[(t * nf + b) * nd + j] = same ? r.efth[b * nd + j] : static_cast<float>(v[b]);
    }
    for (std::size_t b = 0; b < nf; ++b)
      if (std::isnan(energy[t * nf + b]))
        for (std::size_t j = 0; j < nd; ++j) efth[(t * nf + b) * nd + j] = std::numeric_limits<float>::quiet_NaN();
    std::vector<float>().swap(r.efth);  // copied: a station-year's efth (1.6 GB) is held once
  }
  ds.add_variable("time", {"time"}, time, {{"units", time_units}, {"calendar", "standard"}, {"standard_name", "time"},
                                           {"long_name", "start of the wave record"}});
  ds.add_variable("freq", {"freq"}, freq, {{"units", "Hz"}, {"standard_name", "sea_surface_wave_frequency"}});
  ds.add_variable("dir", {"dir"}, dir,
                  {{"units", "degree"}, {"standard_name", "sea_surface_wave_from_direction"},
                   {"long_name", "direction waves come from, clockwise from true north"}});
  ds.add_string_variable("record_id", "time", ids, {{"long_name", "input file and wave record index"}});
  ds.add_string_variable("status", "time", status, {{"long_name", "analysed, declined (quality control) or failed"}});
  ds.add_string_variable("reason", "time", reason, {{"long_name", "why the record was declined or failed"}});
  // float32, as wavespectra stores efth: 7 digits are far below a 30-min record's sampling error (~20 % per band).
  ds.add_float_variable("efth", {"time", "freq", "dir"}, std::move(efth),
                        {{"units", "m2/Hz/deg"}, {"standard_name", "sea_surface_wave_directional_variance_spectral_density"}});
  ds.add_variable("energy", {"time", "freq"}, std::move(energy),
                  {{"units", "m2/Hz"}, {"standard_name", "sea_surface_wave_variance_spectral_density"}});
  for (const auto& [name, v] : {std::pair{"a1", &a1}, std::pair{"b1", &b1}, std::pair{"a2", &a2}, std::pair{"b2", &b2}})
    ds.add_variable(name, {"time", "freq"}, *v, {{"units", "1"}, {"long_name", std::string(name) + " (NDBC/CDIP, nautical)"}});
  const std::map<std::string, std::map<std::string, std::string>> scalar_attributes{
      {"hm0", {{"units", "m"}, {"standard_name", "sea_surface_wave_significant_height"}, {"long_name", "4 sqrt(m0)"}}},
      {"tp", {{"units", "s"}, {"standard_name", "sea_surface_wave_period_at_variance_spectral_density_maximum"}}},
      {"tm01", {{"units", "s"}, {"standard_name", "sea_surface_wave_mean_period_from_variance_spectral_density_first_frequency_moment"}}},
      {"tm02", {{"units", "s"}, {"standard_name", "sea_surface_wave_mean_period_from_variance_spectral_density_second_frequency_moment"}}},
      {"dp", {{"units", "degree"}, {"standard_name", "sea_surface_wave_from_direction_at_variance_spectral_density_maximum"}}},
      {"dpm", {{"units", "degree"}, {"standard_name", "sea_surface_wave_from_direction"}, {"long_name", "mean direction of the energy-weighted a1, b1"}}},
      {"dspr", {{"units", "degree"}, {"standard_name", "sea_surface_wave_directional_spread"}}}};
  for (const auto& [name, attributes] : scalar_attributes) ds.add_variable(name, {"time"}, scalars[name], attributes);
  const std::map<std::string, std::string> flag_attributes{
      {"flag_values", "1 2 3 4 9"}, {"flag_meanings", "pass not_evaluated suspect fail missing"},
      {"references", "U.S. IOOS QARTOD, Manual for Real-Time Quality Control of In-Situ Surface Wave Data, v2.1 (2019)"}};
  for (const auto& n : names) {
    auto attributes = flag_attributes;
    attributes["long_name"] = "QARTOD " + n + " test flag";
    ds.add_variable("qc_" + n, {"time"}, flags[n], attributes);
  }
  auto attributes = flag_attributes;
  attributes["long_name"] = "QARTOD aggregate flag (the worst of the tests)";
  ds.add_variable("qc_flag", {"time"}, aggregate, attributes);
  ds.set_attribute("Conventions", "CF-1.8");
  ds.set_attribute("title", "wave climate from buoy records (nami buoy batch)");
  ds.set_attribute("source", "nami");
  ds.set_attribute("directions", "coming from, clockwise from true north");
  io::write_netcdf(ds, path);
}

std::vector<ClimateRecord> read_climate(const std::filesystem::path& path) {
  io::NetcdfFile nc(path);
  const auto time = nc.read("time");
  if (time.empty()) return {};  // a run stopped before any record: no string entries were written
  const auto freq = nc.read("freq"), dir = nc.read("dir");
  const auto ids = nc.read_strings("record_id"), status = nc.read_strings("status"), reason = nc.read_strings("reason");
  const std::size_t nt = time.size(), nf = freq.size(), nd = dir.size();
  if (ids.size() != nt || status.size() != nt || reason.size() != nt)
    throw IoError(path.string() + ": record_id, status and reason must have one entry per time");
  const auto efth = nc.read_float("efth");  // float32 in the file: no double copy of a year's spectra (2.4 GB)
  const auto energy = nc.read("energy"), a1 = nc.read("a1"), b1 = nc.read("b1"), a2 = nc.read("a2"),
             b2 = nc.read("b2");
  std::map<std::string, std::vector<double>> v;
  for (const char* name : {"hm0", "tp", "tm01", "tm02", "dp", "dpm", "dspr"}) v[name] = nc.read(name);
  std::map<std::string, std::vector<double>> flags;
  for (const auto& n : buoy::qartod::test_names())
    if (nc.has_variable("qc_" + n)) flags[n] = nc.read("qc_" + n);
  std::vector<ClimateRecord> out(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    auto& r = out[t];
    r.id = ids[t];
    r.time = time[t];
    r.status = status[t];
    r.reason = reason[t];
    r.sea.hm0 = v["hm0"][t];
    r.sea.tp = v["tp"][t];
    r.sea.tm01 = v["tm01"][t];
    r.sea.tm02 = v["tm02"][t];
    r.sea.dp = v["dp"][t];
    r.sea.mean_direction = v["dpm"][t];
    r.sea.spread = v["dspr"][t];
    for (const auto& [name, values] : flags)
      r.qartod.tests.push_back({name, static_cast<buoy::qartod::Flag>(static_cast<int>(values[t])), ""});
    if (r.status != "analysed") continue;
    r.frequency = freq;
    r.direction = dir;
    auto slice = [&](const std::vector<double>& x) {
      return std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(t * nf), x.begin() + static_cast<std::ptrdiff_t>((t + 1) * nf));
    };
    r.energy = slice(energy);
    r.a1 = slice(a1);
    r.b1 = slice(b1);
    r.a2 = slice(a2);
    r.b2 = slice(b2);
    r.efth.assign(efth.begin() + static_cast<std::ptrdiff_t>(t * nf * nd), efth.begin() + static_cast<std::ptrdiff_t>((t + 1) * nf * nd));
  }
  return out;
}

void merge_climates(const std::vector<std::filesystem::path>& parts, const std::filesystem::path& output,
                    const buoy::qartod::SequenceOptions& sequence) {
  std::vector<ClimateRecord> all;
  std::set<std::string> ids;
  for (const auto& p : parts)
    for (auto& r : read_climate(p)) {
      if (!ids.insert(r.id).second) throw InvalidArgument("merge_climates: record " + r.id + " is in two files");
      all.push_back(std::move(r));
    }
  write_climate(std::move(all), output, sequence);
}

BatchSummary run_batch(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& output,
                       const BatchOptions& o) {
  if (o.threads < 1) check::fail("threads", "-", ">= 1", static_cast<double>(o.threads));
  o.qartod.validate();
  auto sources = list_records(inputs);
  BatchSummary summary;
  summary.records = sources.size();
  std::vector<ClimateRecord> done;
  if (std::filesystem::exists(output)) done = read_climate(output);
  std::set<std::string> finished;
  for (const auto& r : done) finished.insert(r.id);
  const std::set<std::string> only(o.only.begin(), o.only.end());
  for (const auto& id : only)
    if (std::none_of(sources.begin(), sources.end(), [&](const RecordSource& s) { return s.id == id; }))
      throw InvalidArgument("batch: record " + id + " (of the records to analyse) is not in the inputs");
  std::vector<RecordSource*> todo;
  for (auto& s : sources) {
    if (!only.empty() && !only.count(s.id)) continue;
    if (finished.count(s.id)) ++summary.skipped;
    else todo.push_back(&s);
  }
  summary.records = only.empty() ? sources.size() : only.size();
  // The thread pool: each worker takes the next record until none is left or a stop is requested.
  std::vector<ClimateRecord> results(todo.size());
  std::atomic<std::size_t> next{0}, count{0};
  const auto start = std::chrono::steady_clock::now();
  std::vector<char> completed_flags(todo.size(), 0);
  auto worker = [&]() {
    for (;;) {
      // A stop request of the caller, or SIGINT/SIGTERM/SIGHUP recorded by the CLI's handlers
      // (core/interrupt): no record is started any more, the finished ones are written.
      if ((o.stop && o.stop->load()) || interrupt::pending() != 0) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      // Taken, not copied: a CDIP file's samples (100 MB a month) are freed once its last record is analysed.
      const RecordSource source = std::move(*todo[i]);
      results[i] = analyse_record(source, o);
      completed_flags[i] = 1;  // one element per record (char, not vector<bool>): no data race
      const std::size_t n = count.fetch_add(1) + 1;
      if (o.progress) o.progress(n, todo.size());
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < std::min(o.threads, std::max<std::size_t>(todo.size(), 1)); ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (std::size_t i = 0; i < todo.size(); ++i) {
    if (!completed_flags[i]) {
      ++summary.not_started;
      continue;
    }
    auto& r = results[i];
    if (r.status == "analysed") ++summary.analysed;
    else if (r.status == "declined") ++summary.declined;
    else ++summary.failed;
    if (r.status != "analysed") summary.problems.emplace_back(r.id, r.reason);
    done.push_back(std::move(r));
  }
  summary.interrupted = summary.not_started > 0;
  write_climate(std::move(done), output, o.qartod.sequence);
  return summary;
}

}  // namespace nami::workflow
