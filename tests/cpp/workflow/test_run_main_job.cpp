// The main job's hydrodynamics and statistics stages: every output of the default case, the summary's
// numbers against the machine-readable ones, physical identities inside the run, and the run's numbers
// against direct calls of the solver and the response module.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <unistd.h>

#include "workflow/detail/run_stages.hpp"
#include "nami/core/constants.hpp"
#include "nami/hydro/rectangle_dataset.hpp"
#include "nami/io/netcdf.hpp"
#include "nami/workflow/run.hpp"
#include "nami/response/extremes.hpp"
#include "nami/response/short_term.hpp"
#include "nami/response/slow_drift.hpp"
#include "nami/workflow/climate.hpp"
#include "nami_testing.hpp"
#include "strip_case.hpp"

namespace nami::workflow {
namespace test_run_main_job {

using testing::near_relative;
using testing::read_text;

std::filesystem::path fresh_dir(const std::string& name) { return testing::fresh_dir("nami-test-mainjob", name); }

// A CSV of numbers (comment lines '#' skipped) as rows of doubles, and its header.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  [[nodiscard]] std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw std::runtime_error("no column " + name);
  }
};
Csv read_csv(const std::filesystem::path& p) {
  Csv csv;
  std::istringstream in(read_text(p));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto cells = testing::split_csv_line(line);
    if (csv.header.empty()) {
      csv.header = cells;
      continue;
    }
    std::vector<double> row;
    for (const auto& c : cells) row.push_back(std::stod(c));
    csv.rows.push_back(row);
  }
  return csv;
}

// The rows of the Markdown table under the first line of `summary` that contains `after` and whose header
// starts with `first_header`.
std::vector<std::vector<std::string>> markdown_rows(const std::string& summary, const std::string& first_header) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(summary);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!inside) {
      if (line.rfind("| " + first_header + " |", 0) == 0) {
        inside = true;
        std::getline(in, line);  // the |---| line
      }
      continue;
    }
    if (line.empty() || line[0] != '|') break;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) {
      const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    rows.push_back(cells);
  }
  return rows;
}

// A number printed with `digits` significant digits equals `value` to half a unit of its last digit.
void expect_printed(const std::string& printed, double value, int digits, const std::string& what) {
  const double shown = std::stod(printed);
  const double unit = value == 0.0 ? 0.0 : std::pow(10.0, std::floor(std::log10(std::abs(value))) - (digits - 1));
  EXPECT_LE(std::abs(shown - value), 0.5 * unit * (1.0 + 1e-9)) << what << ": summary " << printed << ", file " << value;
}

struct DefaultRun {
  std::filesystem::path parent, out;
  RunReport report;
  std::vector<std::string> rendered;
};

const DefaultRun& default_run() {
  static const DefaultRun run = [] {
    DefaultRun r;
    r.parent = fresh_dir("default");
    r.out = r.parent / "results";
    RunOptions options{r.out, [&r](const Figure& f, const std::filesystem::path& png) {
                         r.rendered.push_back(f.file);
                         EXPECT_FALSE(f.panels.empty());
                         for (const auto& p : f.panels) EXPECT_FALSE(p.series.empty()) << f.file << ": " << p.title;
                         std::ofstream(png) << "png";
                       }};
    r.report = run_case(testing_strip::builtin_strip_case(), options);
    return r;
  }();
  return run;
}

TEST(RunMainJob, DefaultCaseProducesEveryOutput) {
  const auto& run = default_run();
  for (const char* name : {"summary.md", "results.json", "results.nc", "hydrostatics.csv", "hydrodynamics.csv",
                           "statistics.csv", "mean_drift.csv", "raos.png", "drift_coefficients.png",
                           "response_spectra.png", "hydrostatic_curves.png", "short_term_exceedance.csv",
                           "short_term_exceedance.png"})
    EXPECT_TRUE(std::filesystem::exists(run.out / name)) << name;
  std::vector<std::string> ids;
  for (const auto& s : run.report.stages) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"hydrostatics", "hydrodynamics", "statistics"}));
  ASSERT_EQ(run.report.skipped.size(), 1u);  // slow drift: the built-in case has no mooring and drift tables
  EXPECT_NE(run.report.skipped[0].second.find("no mooring"), std::string::npos);
  // The NetCDF file reads back with the documented dimensions.
  const io::NetcdfFile nc(run.out / "results.nc");
  using Shape = std::vector<std::pair<std::string, std::size_t>>;
  EXPECT_EQ(nc.shape("rao_amplitude"), (Shape{{"heading", 2}, {"omega", 36}, {"dof", 3}}));
  EXPECT_EQ(nc.shape("drift_coefficient"), (Shape{{"heading", 2}, {"omega", 36}}));
  EXPECT_EQ(nc.shape("significant_amplitude"), (Shape{{"sea_state", 5}, {"heading", 2}, {"response", 3}}));
  EXPECT_EQ(nc.shape("mean_drift_force"), (Shape{{"sea_state", 5}, {"heading", 2}}));
  EXPECT_EQ(nc.read_strings("response"), (std::vector<std::string>{"horizontal", "heave", "rotation"}));
  const auto heading = nc.read("heading"), width = nc.read("loaded_width");
  ASSERT_EQ(heading.size(), 2u);
  EXPECT_EQ(heading[0], 0.0);
  EXPECT_TRUE(near_relative(heading[1], 0.5 * pi, 1e-15));
  EXPECT_TRUE(near_relative(width[0], 130.0, 1e-14));
  EXPECT_TRUE(near_relative(width[1], 260.0, 1e-14));
  const auto period = nc.read("period");
  EXPECT_DOUBLE_EQ(period.front(), 24.0);  // along increasing omega
  EXPECT_DOUBLE_EQ(period.back(), 6.5);
  // results.json keeps working and says how the RAOs were obtained.
  const auto json = nlohmann::json::parse(read_text(run.out / "results.json"));
  EXPECT_NE(json["stages"]["hydrodynamics"]["method"].get<std::string>().find("2-D strip results applied through loaded width l"),
            std::string::npos);
  EXPECT_EQ(json["stages"]["statistics"]["responses"].size(), 5u * 2u * 3u);
  EXPECT_NE(run.report.summary_markdown.find("method = \"bem\" computes the body in 3-D"), std::string::npos);
  // The mass the sections carry is the weights' (1,071,658 t), beside what the sections displace.
  EXPECT_NE(run.report.summary_markdown.find("Mass (1071658 t; the sections displace 1.511e6 t and 1.511e6 t)"),
            std::string::npos);
  for (const char* fig : {"raos.png", "drift_coefficients.png", "response_spectra.png", "short_term_exceedance.png"})
    EXPECT_NE(std::find(run.rendered.begin(), run.rendered.end(), fig), run.rendered.end()) << fig;
}

// The short-term exceedance curves are those of Cartwright & Longuet-Higgins for each response's bandwidth: at eta = 0
// Q is the share of positive maxima, (1 + sqrt(1 - eps^2)) / 2; far out it tends to sqrt(1 - eps^2) exp(-eta^2/2).
TEST(RunMainJob, ShortTermExceedanceCurvesFollowTheMaximaDistribution) {
  const auto& run = default_run();
  const io::NetcdfFile nc(run.out / "results.nc");
  using Shape = std::vector<std::pair<std::string, std::size_t>>;
  ASSERT_EQ(nc.shape("short_term_exceedance"), (Shape{{"sea_state", 5}, {"heading", 2}, {"response", 3}, {"eta", 61}}));
  const auto q = nc.read("short_term_exceedance"), eps = nc.read("response_bandwidth"), eta = nc.read("eta");
  ASSERT_EQ(eps.size(), 30u);
  for (std::size_t r = 0; r < eps.size(); ++r) {
    ASSERT_TRUE(eps[r] >= 0.0 && eps[r] < 1.0) << r;
    const double root = std::sqrt(1.0 - eps[r] * eps[r]);
    EXPECT_NEAR(q[r * 61], 0.5 * (1.0 + root), 1e-12) << r;
    EXPECT_TRUE(near_relative(q[r * 61 + 60], root * std::exp(-0.5 * eta[60] * eta[60]), 1e-6)) << r;
    for (std::size_t j = 1; j < 61; ++j) EXPECT_LE(q[r * 61 + j], q[r * 61 + j - 1]) << r << " " << j;
  }
}

TEST(RunMainJob, SummaryNumbersAreTheMachineReadableOnes) {
  const auto& run = default_run();
  const std::string summary = read_text(run.out / "summary.md");
  const io::NetcdfFile nc(run.out / "results.nc");
  const auto period = nc.read("period"), heading = nc.read("heading");
  const auto amplitude = nc.read("rao_amplitude"), coefficient = nc.read("drift_coefficient"), drift = nc.read("drift_force");
  const std::size_t nf = period.size();
  // Hydrodynamics: | period | heading | horizontal | heave | rotation | C | D [kN/m^2] |.
  const auto hydro_rows = markdown_rows(summary, "period [s]");
  ASSERT_EQ(hydro_rows.size(), 10u);
  for (const auto& r : hydro_rows) {
    ASSERT_EQ(r.size(), 7u);
    std::size_t k = 0, h = 0;
    while (k < nf && std::abs(period[k] - std::stod(r[0])) > 1e-9) ++k;
    while (h < heading.size() && std::abs(heading[h] * rad_to_deg - std::stod(r[1])) > 1e-9) ++h;
    ASSERT_LT(k, nf);
    ASSERT_LT(h, heading.size());
    for (int dof = 0; dof < 3; ++dof)
      expect_printed(r[2 + dof], amplitude[(h * nf + k) * 3 + dof], 4, "RAO " + r[0] + " s " + r[1] + " deg");
    expect_printed(r[5], coefficient[h * nf + k], 4, "drift coefficient");
    expect_printed(r[6], drift[h * nf + k] / 1e3, 4, "drift force");
  }
  // The same values in hydrodynamics.csv.
  const Csv hydro = read_csv(run.out / "hydrodynamics.csv");
  ASSERT_EQ(hydro.rows.size(), 2 * nf);
  for (std::size_t h = 0; h < 2; ++h)
    for (std::size_t k = 0; k < nf; ++k) {
      const auto& row = hydro.rows[h * nf + k];
      EXPECT_EQ(row[hydro.column("heave_rao_m_per_m")], amplitude[(h * nf + k) * 3 + 1]);
      EXPECT_EQ(row[hydro.column("drift_coefficient")], coefficient[h * nf + k]);
    }
  // Statistics: | sea state | heading | response | significant | 1/10 | expected maximum |, against statistics.csv
  // and results.nc.
  const Csv stats = read_csv(run.out / "statistics.csv");
  const auto stat_rows = markdown_rows(summary, "sea state");
  ASSERT_EQ(stat_rows.size(), stats.rows.size());
  const auto significant = nc.read("significant_amplitude"), tenth = nc.read("one_tenth_amplitude"),
             largest = nc.read("expected_maximum");
  for (std::size_t i = 0; i < stats.rows.size(); ++i) {
    const auto& row = stats.rows[i];
    const auto& md = stat_rows[i];
    const auto s = static_cast<std::size_t>(row[0]), r = static_cast<std::size_t>(row[stats.column("response")]);
    const std::size_t h = row[stats.column("heading_deg")] == 0.0 ? 0 : 1;
    const std::size_t at = (s * 2 + h) * 3 + r;
    EXPECT_EQ(row[stats.column("significant_amplitude")], significant[at]);
    EXPECT_EQ(row[stats.column("one_tenth_amplitude")], tenth[at]);
    EXPECT_EQ(row[stats.column("expected_maximum")], largest[at]);
    expect_printed(md[3], significant[at], 4, "significant " + md[0] + " " + md[2]);
    expect_printed(md[4], tenth[at], 4, "1/10 " + md[0]);
    expect_printed(md[5], largest[at], 4, "maximum " + md[0]);
  }
  // Mean drift: the second "sea state" table of the summary is the drift one (| sea state | heading | kN | ...).
  const Csv drift_csv = read_csv(run.out / "mean_drift.csv");
  const auto mean_drift = nc.read("mean_drift_force");
  std::vector<std::vector<std::string>> drift_md;
  {
    const auto at = summary.find("| sea state | heading [deg] | mean drift force [kN]");
    ASSERT_NE(at, std::string::npos);
    drift_md = markdown_rows(summary.substr(at), "sea state");
  }
  ASSERT_EQ(drift_md.size(), drift_csv.rows.size());
  for (std::size_t i = 0; i < drift_md.size(); ++i) {
    EXPECT_EQ(drift_csv.rows[i][drift_csv.column("mean_drift_force_n")], mean_drift[i]);
    expect_printed(drift_md[i][2], mean_drift[i] / 1e3, 5, "mean drift " + drift_md[i][0]);
  }
}

// The section the stage uses for the beam-sea heading, built by hand from the case: B = 130 m along the
// waves, draft 44.7 m, loaded width 260 m, mass and KG of the weights, the roll radius of gyration.
TEST(RunMainJob, RunEqualsADirectSolverCallForTheSameSection) {
  const Case c = testing_strip::builtin_strip_case();
  const auto tables = strip_hydrodynamics(c);
  ASSERT_EQ(tables.headings.size(), 2u);
  const auto& beam = tables.headings[1];
  EXPECT_EQ(beam.dofs, (std::vector<std::string>{"sway", "heave", "roll"}));
  const auto report = hydro::hydrostatic_report(c.structure, c.environment, c.weight_tolerance);
  double mass = 0.0;
  for (const auto& w : c.structure.weights) mass += w.mass;
  const double l = 260.0;
  hydro::BodyProperties props;
  props.mass = mass / l;
  props.kg = 27.58;  // the paper's KG (section 2.3); the weights give it to 4 digits
  EXPECT_NEAR(report.stability.kg, props.kg, 0.005);
  props.kg = report.stability.kg;
  props.height = 58.0;
  props.gyradius = std::sqrt(*report.stability.inertia_roll / mass);
  const hydro::RectangleSolver solver({65.0, 44.7, 0.0, 0.0}, c.environment);
  const std::size_t k = 11;  // T = 18.5 s
  EXPECT_DOUBLE_EQ(two_pi / tables.omega[k], 18.5);
  const double omega = tables.omega[k];
  const auto ds = hydro::solve_dataset(solver, std::array<double, 1>{omega}, props);
  for (int dof = 0; dof < 3; ++dof)
    EXPECT_TRUE(near_relative(std::abs(beam.rao[dof][k]), std::abs(ds.raos[dof]), 1e-12)) << dof;
  EXPECT_TRUE(near_relative(beam.drift_force[k], ds.drift_force[0] * l, 1e-12));
  // C = D / (n rho g l).
  const double kh = ds.wavenumber[0] * 216.0;
  const double n = 0.5 * (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
  EXPECT_TRUE(near_relative(beam.drift_coefficient[k], ds.drift_force[0] / (n * 1000.0 * 9.8), 1e-12));
}

// Physical limits inside the run: long waves lift the body with the sea (heave RAO -> 1, the section's
// restoring matching its exciting force); short waves are reflected as by a fixed wall (the drift coefficient
// of the floating body -> that of the fixed body -> 1, total reflection).
TEST(RunMainJob, LongAndShortWaveLimits) {
  std::string text(testing_strip::builtin_strip_case_text());
  const std::string grid = "periods_s = \"6.5:24.0:0.5\"";
  text.replace(text.find(grid), grid.size(), "periods_s = [3.0, 4.0, 300.0, 600.0, 1200.0]");
  const Case c = parse_case(text, "limits.toml");
  const auto tables = strip_hydrodynamics(c);
  // omega increasing: 1200, 600, 300, 4, 3 s.
  for (const auto& h : tables.headings) {
    // 300, 600, 1200 s: the error falls like omega^2 (a factor 4 per halving of omega).
    const double e300 = std::abs(std::abs(h.rao[1][2]) - 1.0), e600 = std::abs(std::abs(h.rao[1][1]) - 1.0),
                 e1200 = std::abs(std::abs(h.rao[1][0]) - 1.0);
    EXPECT_NEAR(e300 / e600, 4.0, 0.2) << h.heading;
    EXPECT_NEAR(e600 / e1200, 4.0, 0.2) << h.heading;
    EXPECT_LT(e1200, 1e-5) << h.heading;
    for (std::size_t k = 3; k < 5; ++k) {
      EXPECT_NEAR(h.drift_coefficient[k], 1.0, 1e-3) << "T = " << two_pi / tables.omega[k];
      EXPECT_NEAR(h.drift_force[k] / h.drift_force_fixed[k], 1.0, 1e-3);
    }
  }
}

TEST(RunMainJob, StatisticsEqualTheResponseModule) {
  const auto& run = default_run();
  const Case c = testing_strip::builtin_strip_case();
  const auto tables = strip_hydrodynamics(c);
  const auto& head = tables.headings[0];
  response::TableOptions options;
  options.symmetry = response::HeadingSymmetry::axisymmetric;
  const response::TabulatedTransferFunction heave(tables.omega, {0.0}, head.rao[1], options, "heave", "m/m");
  const auto spectrum = spectra::make_spectrum(spectra::Family::issc, {8.0, 12.0, spectra::PeriodDefinition::mean});
  const auto lc = spectra::make_spreading("long-crested");
  response::ResponseOptions ro;
  ro.environment = c.environment;
  const auto st = response::short_term(heave, *spectrum, std::array<double, 1>{0.0}, *lc, ro).front();
  const io::NetcdfFile nc(run.out / "results.nc");
  const auto significant = nc.read("significant_amplitude"), tenth = nc.read("one_tenth_amplitude"),
             largest = nc.read("expected_maximum"), mean_drift = nc.read("mean_drift_force");
  const std::size_t s = 2;  // Hs 8 m, T1 12 s
  EXPECT_EQ(significant[(s * 2 + 0) * 3 + 1], st.significant_amplitude);
  EXPECT_EQ(tenth[(s * 2 + 0) * 3 + 1], response::rayleigh_mean_of_highest(0.1) * st.sigma);
  EXPECT_EQ(largest[(s * 2 + 0) * 3 + 1], response::largest_in_duration(st, 3 * 3600.0).rayleigh_expected);
  const auto f = response::mean_drift_force(*spectrum, response::DriftForceTransfer(tables.omega, head.drift_force));
  EXPECT_EQ(mean_drift[s * 2 + 0], f.value);
  // Rayleigh ordering: significant < 1/10 < expected maximum in 3 h.
  EXPECT_LT(significant[(s * 2 + 0) * 3 + 1], tenth[(s * 2 + 0) * 3 + 1]);
  EXPECT_LT(tenth[(s * 2 + 0) * 3 + 1], largest[(s * 2 + 0) * 3 + 1]);
}

TEST(RunMainJob, ShortCrestedSeasAndScatterDiagram) {
  std::string text(testing_strip::builtin_strip_case_text());
  const std::string lc = "spreading = \"long-crested\"";
  text.replace(text.find(lc), lc.size(),
               "spreading = \"cos2\"\nscatter_diagram_file = \"scatter_ndbc41010_2020-06.csv\"");
  const auto examples = testing::reference_dir() / ".." / ".." / "examples";
  const Case c = parse_case(text, "short.toml", examples);
  const auto parent = fresh_dir("short");
  const auto report = run_case(c, {parent / "results", {}});
  EXPECT_TRUE(std::filesystem::exists(parent / "results" / "long_term.csv"));
  const io::NetcdfFile nc(parent / "results" / "results.nc");
  EXPECT_EQ(nc.read_strings("response"), (std::vector<std::string>{"surge", "sway", "heave", "roll", "pitch"}));
  using Shape = std::vector<std::pair<std::string, std::size_t>>;
  EXPECT_EQ(nc.shape("long_term_amplitude"), (Shape{{"heading", 2}, {"response", 5}, {"probability_level", 29}}));
  const auto sig = nc.read("significant_amplitude");
  // Spreading puts energy across the body: sway in head seas and surge in beam seas are no longer zero,
  // and head-sea surge falls below its long-crested value.
  const std::size_t s = 2, head = 0, beam = 1, surge = 0, sway = 1;
  EXPECT_GT(sig[(s * 2 + head) * 5 + sway], 0.0);
  EXPECT_GT(sig[(s * 2 + beam) * 5 + surge], 0.0);
  const auto long_crested = run_case(testing_strip::builtin_strip_case(), {parent / "lc", {}});
  const io::NetcdfFile lc_nc(parent / "lc" / "results.nc");
  EXPECT_LT(sig[(s * 2 + head) * 5 + surge], lc_nc.read("significant_amplitude")[(s * 2 + head) * 3 + 0]);
  // Long-term amplitudes grow as the probability level falls.
  const auto curve = nc.read("long_term_amplitude");
  for (std::size_t i = 1; i < 29; ++i) EXPECT_GT(curve[(0 * 5 + 2) * 29 + i], curve[(0 * 5 + 2) * 29 + i - 1]);
  EXPECT_NE(report.summary_markdown.find("Long-term over the scatter diagram"), std::string::npos);
  std::filesystem::remove_all(parent);
}

TEST(RunMainJob, SlowDriftFromTheComputedDriftCoefficients) {
  std::string text(testing_strip::builtin_strip_case_text());
  text.insert(text.find("[seas]"), "[structure.mooring]\nstiffness_kn_per_m = 2000.0\ndamping_ratio = 0.05\n\n");
  const Case c = parse_case(text, "moored.toml");
  ASSERT_TRUE(c.mooring);
  ASSERT_TRUE(c.drift.empty());
  const auto parent = fresh_dir("moored");
  const auto report = run_case(c, {parent / "results", {}});
  std::vector<std::string> ids;
  for (const auto& s : report.stages) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"hydrostatics", "hydrodynamics", "slow_drift", "statistics"}));
  const auto json = nlohmann::json::parse(read_text(parent / "results" / "results.json"));
  // The slow-drift stage's mean force is the statistics stage's mean drift force (same D, same spectrum).
  const auto& slow = json["stages"]["slow_drift"]["results"];
  const auto& mean = json["stages"]["statistics"]["mean_drift"];
  ASSERT_EQ(slow.size(), mean.size());
  std::map<std::pair<double, std::string>, double> by_key;
  for (const auto& m : mean) by_key[{m["heading_deg"].get<double>(), m["sea_state"].get<std::string>()}] = m["mean_drift_force"].get<double>();
  for (const auto& s : slow)
    EXPECT_TRUE(near_relative(s["mean_force"].get<double>(),
                              by_key.at({s["heading_deg"].get<double>(), s["sea_state"].get<std::string>()}), 1e-12));
  EXPECT_NE(report.summary_markdown.find("Drift coefficients from the hydrodynamics stage"), std::string::npos);
  EXPECT_NE(report.summary_markdown.find("mooring stiffness / l"), std::string::npos);
  std::filesystem::remove_all(parent);
}

TEST(RunMainJob, HeadingsTheStripCannotTakeAreReported) {
  std::string text(testing_strip::builtin_strip_case_text());
  const std::string h = "headings_deg = [0.0, 90.0]";
  text.replace(text.find(h), h.size(), "headings_deg = [0.0, 45.0]");
  const Case c = parse_case(text, "oblique.toml");
  EXPECT_THROW((void)strip_hydrodynamics(c), InvalidArgument);
  const auto parent = fresh_dir("oblique");
  const auto report = run_case(c, {parent / "results", {}});
  ASSERT_EQ(report.stages.size(), 1u);
  EXPECT_NE(report.skipped[0].second.find("head, beam and following seas only"), std::string::npos);
  EXPECT_NE(report.skipped.back().second.find("no hydrodynamic tables"), std::string::npos);
  std::filesystem::remove_all(parent);
}


// [seas.climate] (issue 12): the committed synthetic climate (examples/climate_simulated.nc, 8 records, waves
// from about 030 deg). Every record from one direction puts the whole climate at one relative heading, so the
// climate's long-term curve is the per-heading curve of that heading (the same terms): beam seas for a bow at
// 300 deg (waves from 90 deg clockwise of the bow: starboard), head seas for a bow at 030 deg (binning only:
// one run of the main job keeps the test short).
TEST(RunMainJob, BuoyClimateAsTheSea) {
  const auto examples = testing::reference_dir() / ".." / ".." / "examples";
  const auto climate_case = [&](double bow) {
    // A coarser regular-wave grid (8 periods instead of 36) keeps the run short; the identity does not need more.
    std::string text = std::string(testing_strip::builtin_strip_case_text()) + "\n[seas.climate]\nfile = \"climate_simulated.nc\"\n" +
                       "structure_heading_deg = " + std::to_string(bow) + "\nperiod = \"tp\"\n";
    const std::string grid = "\"6.5:24.0:0.5\"";
    text.replace(text.find(grid), grid.size(), "\"6.5:24.0:2.5\"");
    return parse_case(text, "climate.toml", examples);
  };
  const Case head = climate_case(30.0);
  workflow::ClimateScatterOptions o;
  o.definition = spectra::PeriodDefinition::peak;
  o.structure_heading = head.seas.climate->structure_heading;
  o.headings = head.seas.headings;
  o.port_starboard_symmetric = true;
  EXPECT_EQ(workflow::climate_directional_scatter(workflow::read_climate(head.seas.climate->file), o, "climate")
                .heading_probability(),
            (std::vector<double>{1.0, 0.0}));

  const Case c = climate_case(300.0);
  ASSERT_EQ(c.seas.headings.size(), 2u);
  const std::size_t beam = 1;
  const auto parent = fresh_dir("climate");
  const auto report = run_case(c, {parent / "results", {}});
  EXPECT_TRUE(std::filesystem::exists(parent / "results" / "long_term_climate.csv"));
  const io::NetcdfFile nc(parent / "results" / "results.nc");
  EXPECT_EQ(nc.read("climate_heading_probability"), (std::vector<double>{0.0, 1.0}));
  const auto all = nc.read("long_term_amplitude_climate"), per_heading = nc.read("long_term_amplitude");
  const std::size_t nr = 3, nl = 29;
  ASSERT_EQ(all.size(), nr * nl);
  // The climate's table of all headings is evaluated at its node (interpolation weights 0 and 1): equal to
  // the per-heading table to rounding.
  for (std::size_t k = 0; k < nr; ++k)
    for (std::size_t j = 0; j < nl; ++j)
      EXPECT_TRUE(near_relative(all[k * nl + j], per_heading[(beam * nr + k) * nl + j], 1e-12)) << k << " " << j;
  EXPECT_NE(report.summary_markdown.find("Long-term over every (Hs, period, heading) cell of the climate"), std::string::npos);
  std::filesystem::remove_all(parent);
}

}  // namespace test_run_main_job
}  // namespace nami::workflow
