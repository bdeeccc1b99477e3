// Case files: the built-in semi-submersible case, and every kind of bad input named with its key and line.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "nami/core/constants.hpp"
#include "nami/workflow/case_file.hpp"
#include "nami/workflow/hydrodynamics_provider.hpp"
#include "nami/waves/dispersion.hpp"
#include "nami_testing.hpp"

namespace nami::workflow {
namespace test_case_file {

using testing::near_relative;

TEST(CaseFile, BuiltinSemisubIsNagasakisStructure) {
  const Case c = builtin_case();
  EXPECT_EQ(c.source, "built-in:semisub");
  EXPECT_NE(c.name.find("Nagasaki 1982"), std::string::npos);
  EXPECT_EQ(c.environment.g, 9.8);
  EXPECT_EQ(c.environment.rho, 1000.0);
  EXPECT_EQ(c.environment.depth, 216.0);
  const auto& s = c.structure;
  ASSERT_EQ(s.body.boxes.size(), 2u);
  ASSERT_EQ(s.body.cylinders.size(), 8u);
  EXPECT_EQ(s.body.boxes[0].length, 260.0);
  EXPECT_EQ(s.body.cylinders[7].x, -97.5);
  ASSERT_EQ(s.weights.size(), 5u);
  EXPECT_EQ(s.weights[0].mass, 83730e3);  // mass_t converted to kg
  EXPECT_EQ(s.weights[3].kg, 58.10);
  ASSERT_EQ(s.tanks.size(), 8u);          // count = 8
  EXPECT_TRUE(near_relative(s.tanks[0].inertia_transverse, pi * std::pow(51.0, 4) / 64, 1e-15));
  ASSERT_TRUE(s.draft);
  EXPECT_EQ(*s.draft, 44.70);
  // Section 2.3 through the case (the same numbers as tests/cpp/hydro/test_nagasaki_hydrostatics.cpp).
  const auto r = hydro::hydrostatic_report(s, c.environment, c.weight_tolerance);
  EXPECT_NEAR(r.hydrostatics.displacement / 1e3, 1071497, 0.5);
  EXPECT_NEAR(r.hydrostatics.kb, 19.27, 0.005);
  EXPECT_NEAR(r.stability.kg, 27.58, 0.005);
  EXPECT_NEAR(r.stability.gm_transverse_solid, 13.78, 0.015);
  EXPECT_NEAR(r.stability.gm_longitudinal_solid, 88.75, 0.057);
  // Eight independent circular free surfaces of 51 m: 8 pi 51^4 / 64 / V = 2.479 m on both axes.
  EXPECT_TRUE(near_relative(r.stability.free_surface_transverse,
                            8 * pi * std::pow(51.0, 4) / 64 / r.hydrostatics.volume, 1e-14));
  EXPECT_NEAR(r.stability.gm_transverse, 13.787 - 2.479, 0.001);
  EXPECT_NEAR(r.equilibrium_draft, 44.7085, 1e-4);
  ASSERT_TRUE(r.periods.roll && r.periods.pitch);
  // Seas: 24 headings every 15 deg, loaded widths from the geometry (head 130 m, beam 260 m), the model tests'
  // period range at full scale extended to 36 s (6-36 s every 1.25 s); the 3-D panel solver.
  ASSERT_EQ(c.seas.headings.size(), 24u);
  EXPECT_NEAR(c.seas.headings[6], pi / 2, 1e-15);
  EXPECT_NEAR(c.seas.headings[23], 345.0 * pi / 180.0, 1e-14);
  EXPECT_TRUE(near_relative(c.seas.loaded_widths[0], 130.0, 1e-14));
  EXPECT_TRUE(near_relative(c.seas.loaded_widths[6], 260.0, 1e-14));
  ASSERT_EQ(c.seas.regular_periods.size(), 25u);
  EXPECT_EQ(c.seas.regular_periods.front(), 6.0);
  EXPECT_NEAR(c.seas.regular_periods.back(), 36.0, 1e-12);
  EXPECT_EQ(c.hydrodynamics.method, "bem");
  EXPECT_EQ(c.hydrodynamics.panel_size, 26.0);
  EXPECT_FALSE(c.hydrodynamics.deep_water);  // the built-in case solves in its 216 m (Table 1)
  EXPECT_EQ(c.seas.family, spectra::Family::issc);
  EXPECT_EQ(c.seas.sea_states.size(), 5u);
  EXPECT_EQ(c.outputs.directory, "nami-results");
  EXPECT_FALSE(c.notes.empty());
}

TEST(CaseFile, ExampleFileIsTheEmbeddedCase) {
  const auto path = testing::reference_dir() / ".." / ".." / "examples" / "semisub.toml";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), std::string(builtin_case_text()));
  const Case c = read_case_file(path);
  EXPECT_EQ(c.structure.weights.size(), 5u);
  EXPECT_NE(c.source.find("semisub.toml"), std::string::npos);
}

// A small valid case; each test edits one line. Line numbers matter: keep them stable.
const char* minimal = R"(# line 1
[case]
schema = 1
name = "barge"
[environment]
depth_m = 50.0
g_m_per_s2 = 9.81
rho_kg_per_m3 = 1025.0
[structure]
draft_m = 4.0
[[structure.box]]
name = "hull"
length_m = 80.0
width_m = 20.0
height_m = 10.0
[[structure.weight]]
name = "lightship"
mass_t = 6560.0
kg_m = 5.0
)";

std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("test text has no '" + from + "'");
  return text.replace(at, from.size(), to);
}

TEST(CaseFile, MinimalCaseAndUnits) {
  const Case c = parse_case(minimal, "case.toml");
  EXPECT_EQ(c.name, "barge");
  EXPECT_EQ(c.structure.weights[0].mass, 6560e3);
  EXPECT_EQ(c.seas.headings, std::vector<double>{0.0});
  EXPECT_TRUE(c.seas.sea_states.empty());
  EXPECT_TRUE(c.seas.regular_periods.empty());
  // Other units of the same quantity, converted to SI.
  const Case d = parse_case(edit(edit(minimal, "length_m = 80.0", "length_cm = 8000.0"), "mass_t = 6560.0", "mass_kg = 6.56e6"),
                            "case.toml");
  EXPECT_EQ(d.structure.body.boxes[0].length, 80.0);
  EXPECT_EQ(d.structure.weights[0].mass, 6.56e6);
  // Infinite depth is a TOML float.
  EXPECT_TRUE(parse_case(edit(minimal, "depth_m = 50.0", "depth_m = inf"), "case.toml").environment.is_deep());
  // Without a draft the weights set it.
  const Case e = parse_case(edit(minimal, "draft_m = 4.0\n", ""), "case.toml");
  EXPECT_FALSE(e.structure.draft);
  EXPECT_TRUE(near_relative(hydro::hydrostatic_report(e.structure, e.environment).draft, 6560e3 / (1025.0 * 1600), 1e-14));
}

// Expects InvalidArgument whose message starts with "case.toml:<line>:" and contains `fragment`.
void expect_error(const std::string& text, int line, const std::string& fragment) {
  try {
    parse_case(text, "case.toml");
    ADD_FAILURE() << "expected InvalidArgument mentioning '" << fragment << "'";
  } catch (const InvalidArgument& e) {
    const std::string message = e.what();
    const std::string prefix = "case.toml:" + std::to_string(line) + ":";
    EXPECT_EQ(message.rfind(prefix, 0), 0u) << "message '" << message << "' does not start with '" << prefix << "'";
    EXPECT_NE(message.find(fragment), std::string::npos) << "message '" << message << "' lacks '" << fragment << "'";
  }
}

// [seas.climate] (issue 12): a `nami buoy batch` climate as the case's long-term sea; every key checked.
TEST(CaseFile, SeasClimate) {
  const auto examples = testing::reference_dir() / ".." / ".." / "examples";
  const std::string climate = "[seas]\nheadings_deg = [0.0, 90.0]\n[seas.climate]\nfile = \"climate_simulated.nc\"\n"
                              "structure_heading_deg = 300.0\nperiod = \"tp\"\nhs_bin_m = 0.25\n";
  const Case c = parse_case(std::string(minimal) + climate, "case.toml", examples);
  ASSERT_TRUE(c.seas.climate.has_value());
  EXPECT_EQ(c.seas.climate->file, examples / "climate_simulated.nc");
  EXPECT_TRUE(near_relative(c.seas.climate->structure_heading, 300.0 * deg_to_rad, 1e-15));
  EXPECT_EQ(c.seas.climate->period_definition, spectra::PeriodDefinition::peak);
  EXPECT_EQ(c.seas.climate->hs_bin, 0.25);
  EXPECT_EQ(c.seas.climate->period_bin, 1.0);
  // Lines: [seas] 20, [seas.climate] 22, file 23, structure_heading_deg 24, period 25, hs_bin_m 26.
  expect_error(std::string(minimal) + climate, 23, "seas.climate.file: file climate_simulated.nc does not exist");
  expect_error(std::string(minimal) + edit(climate, "\"tp\"", "\"t1\""), 25, "seas.climate.period [-] must be tz");
  expect_error(std::string(minimal) + edit(climate, "hs_bin_m = 0.25", "hs_bin_m = -1.0"), 26,
               "seas.climate.hs_bin_m [m] must be > 0 and finite, got -1");
  expect_error(std::string(minimal) + edit(climate, "structure_heading_deg = 300.0\n", ""), 22,
               "seas.climate.structure_heading_rad is required (units:");
  expect_error(std::string(minimal) + edit(climate, "structure_heading_deg", "structure_heading"), 24,
               "seas.climate.structure_heading needs a unit");
  expect_error(std::string(minimal) + edit(climate, "hs_bin_m", "hs_bins_m"), 26, "unknown key seas.climate.hs_bins_m");
  expect_error(std::string(minimal) + edit(climate, "[seas.climate]", "scatter_diagram_file = \"x.csv\"\n[seas.climate]"), 23,
               "seas.climate and seas.scatter_diagram_file both give the long-term climate");
}

TEST(CaseFile, UnknownKeysAndMissingUnits) {
  // A required key missing is reported at its table's header.
  // Issue 13: a misspelt key is reported as unknown, on its own line, with the key it was probably meant to be.
  expect_error(edit(minimal, "length_m = 80.0", "lenght_m = 80.0"), 13, "unknown key structure.box[0].lenght_m (did you mean length_m?)");
  expect_error(edit(minimal, "name = \"hull\"", "name = \"hull\"\ncolour = \"red\""), 13,
               "unknown key structure.box[0].colour (known keys here:");
  expect_error(edit(minimal, "draft_m = 4.0", "draft = 4.0"), 10, "structure.draft needs a unit: write draft_m");
  expect_error(edit(minimal, "draft_m = 4.0", "draft_ft = 4.0"), 10, "'ft' is not a unit for draft (units: m, cm, mm, km)");
  expect_error(edit(minimal, "draft_m = 4.0", "draft_kg = 4.0"), 10, "'kg' is not a unit for draft");
  expect_error(edit(minimal, "mass_t = 6560.0", "mass = 6560.0"), 18, "structure.weight[0].mass needs a unit: write mass_kg");
  expect_error(edit(minimal, "mass_t = 6560.0", "mass_t = 6560.0\nmass_kg = 6.56e6"), 18,
               "structure.weight[0].mass_t and structure.weight[0].mass_kg give mass twice");
  expect_error(edit(minimal, "[environment]", "[enviroment]"), 5, "unknown key enviroment (did you mean environment?)");
  expect_error(edit(minimal, "g_m_per_s2 = 9.81\n", ""), 5, "environment.g_m_per_s2 is required");
}

TEST(CaseFile, OutOfRangeValuesAndTypes) {
  expect_error(edit(minimal, "height_m = 10.0", "height_m = -10.0"), 15,
               "structure.box[0].height_m [m] must be > 0 and finite, got -10");
  expect_error(edit(minimal, "height_m = 10.0", "height_m = nan"), 15, "got nan");
  expect_error(edit(minimal, "length_m = 80.0", "length_cm = -1"), 13, "structure.box[0].length_cm [cm] must be > 0");
  expect_error(edit(minimal, "mass_t = 6560.0", "mass_t = \"6560\""), 18, "must be a number, got a string");
  expect_error(edit(minimal, "rho_kg_per_m3 = 1025.0", "rho_kg_per_m3 = 0"), 8, "environment.rho_kg_per_m3 [kg/m^3] must be > 0");
  expect_error(edit(minimal, "depth_m = 50.0", "depth_m = -inf"), 6, "environment.depth_m [m] must be > 0 (or inf)");
  expect_error(edit(minimal, "schema = 1", "schema = 2"), 3, "case.schema [-] must be 1, got 2");
  expect_error(edit(minimal, "name = \"barge\"", "name = 7"), 4, "case.name must be a string, got an integer");
  expect_error(edit(minimal, "kg_m = 5.0", "kg_m = 5.0\nx_m = [1]"), 20, "must be a number, got an array");
}

TEST(CaseFile, InconsistentGeometryAndWeights) {
  // Two overlapping boxes: both are named with their lines.
  expect_error(std::string(minimal) + "[[structure.box]]\nname = \"house\"\nz_bottom_m = 9.0\nlength_m = 10.0\nwidth_m = 10.0\nheight_m = 3.0\n",
               11, "inconsistent geometry: structure.box[0] 'hull' (line 11) and structure.box[1] 'house' (line 20) overlap");
  // The same house on the deck is fine.
  EXPECT_NO_THROW(parse_case(std::string(minimal) +
                                 "[[structure.box]]\nname = \"house\"\nz_bottom_m = 10.0\nlength_m = 10.0\nwidth_m = 10.0\nheight_m = 3.0\n",
                             "case.toml"));
  // Weights that cannot float.
  expect_error(edit(minimal, "mass_t = 6560.0", "mass_t = 20000.0"), 16, "cannot float");
  // A draft that disagrees with the weights.
  expect_error(edit(minimal, "draft_m = 4.0", "draft_m = 3.0"), 10, "the equilibrium draft is 4 m");
  // ... within the tolerance it is accepted.
  EXPECT_NO_THROW(parse_case(edit(minimal, "draft_m = 4.0", "draft_m = 4.02"), "case.toml"));
  expect_error(edit(minimal, "draft_m = 4.0", "draft_m = 12.0"), 10, "below the top 10");
  expect_error(edit(minimal, "[[structure.weight]]\nname = \"lightship\"\nmass_t = 6560.0\nkg_m = 5.0\n", ""), 9,
               "structure.weight is required");
}

TEST(CaseFile, TanksAddedMassMooringAndDrift) {
  const std::string tank = "[[structure.tank]]\nname = \"ballast\"\ncount = 2\nlength_m = 10.0\nwidth_m = 8.0\nliquid_density_t_per_m3 = 1.025\n";
  const Case c = parse_case(std::string(minimal) + tank, "case.toml");
  ASSERT_EQ(c.structure.tanks.size(), 2u);
  EXPECT_TRUE(near_relative(c.structure.tanks[1].inertia_transverse, 10 * 512.0 / 12, 1e-15));
  EXPECT_EQ(c.structure.tanks[1].liquid_density, 1025.0);
  expect_error(std::string(minimal) + edit(tank, "length_m = 10.0", "diameter_m = 4.0\nlength_m = 10.0"), 20,
               "must give its free surface one way");
  expect_error(std::string(minimal) + edit(tank, "width_m = 8.0\n", ""), 20, "must give its free surface one way");
  expect_error(std::string(minimal) + edit(tank, "count = 2", "count = 0"), 22, "structure.tank[0].count [-] must be an integer in [1, 100000]");

  const std::string added = "[structure.added_mass]\nheave_t = 5000.0\nroll_t_m2 = 1e5\n";
  const Case a = parse_case(std::string(minimal) + added, "case.toml");
  EXPECT_EQ(a.structure.added_mass.heave, 5e6);
  EXPECT_EQ(a.structure.added_mass.roll, 1e8);
  expect_error(std::string(minimal) + edit(added, "heave_t = 5000.0", "heave_t = -1.0"), 21, "heave_t [t] must be >= 0");

  const std::string mooring = "[structure.mooring]\nstiffness_kn_per_m = 500.0\ndamping_ratio = 0.05\n";
  const Case m = parse_case(std::string(minimal) + mooring, "case.toml");
  ASSERT_TRUE(m.mooring);
  EXPECT_EQ(m.mooring->stiffness, 5e5);
  EXPECT_TRUE(near_relative(m.mooring->damping, 2 * 0.05 * std::sqrt(5e5 * 6560e3), 1e-15));
  expect_error(std::string(minimal) + mooring + "damping_n_s_per_m = 1e5\n", 20, "exactly one of damping_n_s_per_m and damping_ratio");

  // Drift coefficients C (eq. 4.1) over periods become D = n rho g l C over increasing frequencies.
  const std::string drift = "[[structure.drift]]\nheading_deg = 0.0\nperiods_s = [6.0, 8.0, 10.0]\ncoefficient = [1.0, 0.8, 0.5]\n";
  const Case d = parse_case(std::string(minimal) + drift, "case.toml");
  ASSERT_EQ(d.drift.size(), 1u);
  const auto& t = d.drift[0];
  EXPECT_TRUE(near_relative(t.loaded_width, 20.0, 1e-14));  // head seas: the beam
  ASSERT_EQ(t.omega.size(), 3u);
  EXPECT_TRUE(near_relative(t.omega[0], two_pi / 10.0, 1e-15));
  const double k = waves::wavenumber(two_pi / 10.0, 50.0, 9.81);
  const double n = 0.5 * (1 + 2 * k * 50.0 / std::sinh(2 * k * 50.0));
  EXPECT_TRUE(near_relative(t.force_per_amplitude_squared[0], n * 1025.0 * 9.81 * 20.0 * 0.5, 1e-12));
  expect_error(std::string(minimal) + edit(drift, "coefficient = [1.0, 0.8, 0.5]", "coefficient = [1.0, 0.8]"), 20,
               "must have the same length");
  expect_error(std::string(minimal) + edit(drift, "periods_s", "omega_rad_per_s = [0.5, 0.6, 0.7]\nperiods_s"), 20,
               "exactly one of periods_s and omega_rad_per_s");
  expect_error(std::string(minimal) + edit(drift, "heading_deg = 0.0", "heading_deg = 270.0"), 21, "heading_deg [deg] must be in [0, 180], got 270");
}

TEST(CaseFile, Seas) {
  const std::string seas = R"([seas]
headings_deg = [0.0, 45.0, 90.0]
spectrum = "jonswap"
period_definition = "peak"
gamma = 2.0
spreading = "cos2s"
spreading_parameter = 10.0
[seas.regular]
periods_s = [5.0, 7.5, 10.0]
[[seas.sea_state]]
hs_m = 3.0
period_s = 9.0
)";
  const Case c = parse_case(std::string(minimal) + seas, "case.toml");
  EXPECT_EQ(c.seas.family, spectra::Family::jonswap);
  EXPECT_EQ(c.seas.family_options.gamma, 2.0);
  EXPECT_EQ(c.seas.period_definition, spectra::PeriodDefinition::peak);
  EXPECT_TRUE(near_relative(c.seas.loaded_widths[1], (80.0 + 20.0) / std::sqrt(2.0), 1e-14));
  EXPECT_EQ(c.seas.regular_periods, (std::vector<double>{5.0, 7.5, 10.0}));
  ASSERT_EQ(c.seas.sea_states.size(), 1u);
  EXPECT_EQ(c.seas.sea_states[0].name, "Hs 3 m, T 9 s");
  // Grid strings, errors named with their lines.
  EXPECT_EQ(parse_case(std::string(minimal) + edit(seas, "[5.0, 7.5, 10.0]", "\"5:10:2.5\""), "case.toml").seas.regular_periods,
            (std::vector<double>{5.0, 7.5, 10.0}));
  expect_error(std::string(minimal) + edit(seas, "[5.0, 7.5, 10.0]", "[5.0, 4.0]"), 28, "periods_s[1] [s] must be > the previous");
  expect_error(std::string(minimal) + edit(seas, "\"jonswap\"", "\"bogus\""), 22, "family [-] must be one of");
  expect_error(std::string(minimal) + edit(seas, "\"cos2s\"", "\"fan\""), 25, "spreading");
  expect_error(std::string(minimal) + edit(seas, "[0.0, 45.0, 90.0]", "[0.0, 400.0]"), 21, "seas.headings_deg[1] [deg] must be in [0, 360], got 400");
  expect_error(std::string(minimal) + edit(seas, "hs_m = 3.0", "hs_m = 0.0"), 30, "seas.sea_state[0].hs_m [m] must be > 0");
  expect_error(std::string(minimal) + edit(seas, "hs_m = 3.0", "hs = 3.0"), 30, "needs a unit: write hs_m");
  expect_error(std::string(minimal) + edit(seas, "headings_deg", "loaded_widths_m = [10.0]\nheadings_deg"), 21,
               "must have the same length");
  expect_error(std::string(minimal) + "[seas]\nscatter_diagram_file = \"no-such-file.csv\"\n", 21, "does not exist");
  expect_error(std::string(minimal) + "[outputs]\nformats = [\"csv\", \"xlsx\"]\n", 21, "must be a list of csv, json, netcdf, got xlsx");
}

TEST(CaseFile, HydrodynamicsAndStatisticsKeys) {
  // Defaults when absent.
  const Case d = parse_case(minimal, "case.toml");
  EXPECT_EQ(d.hydrodynamics.method, "strip");  // a case without [hydrodynamics] keeps the strip
  EXPECT_EQ(d.hydrodynamics.matching, "galerkin");
  EXPECT_EQ(d.hydrodynamics.modes, 0);
  EXPECT_EQ(d.hydrodynamics.tolerance, 1e-6);
  EXPECT_EQ(d.seas.storm_duration, 3.0 * 3600.0);
  EXPECT_TRUE(d.outputs.netcdf);
  // Given values, in any unit of the right kind.
  const std::string hydro = "[hydrodynamics]\nmethod = \"classical\"\nmodes = 12\ntolerance = 1e-4\n";
  const Case c = parse_case(std::string(minimal) + "[seas]\nstorm_duration_min = 90.0\n" + hydro, "case.toml");
  EXPECT_EQ(c.hydrodynamics.method, "strip");  // method = "classical" (before the providers): the strip, classical matching
  EXPECT_EQ(c.hydrodynamics.matching, "classical");
  EXPECT_EQ(c.hydrodynamics.modes, 12);
  EXPECT_EQ(c.hydrodynamics.tolerance, 1e-4);
  EXPECT_EQ(c.seas.storm_duration, 5400.0);
  EXPECT_FALSE(parse_case(std::string(minimal) + "[outputs]\nformats = [\"csv\"]\n", "case.toml").outputs.netcdf);
  // The panel solver's mesh grading and lid (bem defaults when absent: cosine grading, automatic lid).
  EXPECT_EQ(d.hydrodynamics.edge_grading, 1.0);
  EXPECT_EQ(d.hydrodynamics.lid, "auto");
  EXPECT_EQ(d.hydrodynamics.lid_depth, 0.0);
  const Case b = parse_case(std::string(minimal) + "[hydrodynamics]\nmethod = \"bem\"\nedge_grading = 0.5\nlid = \"off\"\nlid_depth_cm = 25.0\n",
                            "case.toml");
  EXPECT_EQ(b.hydrodynamics.edge_grading, 0.5);
  EXPECT_EQ(b.hydrodynamics.lid, "off");
  EXPECT_NEAR(b.hydrodynamics.lid_depth, 0.25, 1e-15);
  EXPECT_EQ(d.hydrodynamics.self_term, "auto");
  EXPECT_EQ(parse_case(std::string(minimal) + "[hydrodynamics]\nmethod = \"bem\"\nself_term = \"flat\"\n", "case.toml").hydrodynamics.self_term, "flat");
  // Every new key: unknown, wrong type, missing unit, out of range, NaN; each names the key and its line.
  const std::string m(minimal);
  expect_error(m + edit(hydro, "\"classical\"", "\"fem\""), 21, "hydrodynamics.method [-] must be bem, strip, import or wamit (or galerkin or classical: the strip), got fem");
  expect_error(m + "[hydrodynamics]\nmethod = \"strip\"\nmatching = \"fem\"\n", 22, "hydrodynamics.matching [-] must be galerkin or classical, got fem");
  expect_error(m + "[hydrodynamics]\nmethod = \"import\"\n", 21, "hydrodynamics.method = \"import\" needs hydrodynamics.file");
  expect_error(m + "[hydrodynamics]\nmethod = \"import\"\nfile = \"no_such_file.nc\"\n", 22, "hydrodynamics.file: file no_such_file.nc does not exist");
  expect_error(m + "[hydrodynamics]\nmethod = \"bem\"\npanel_size_m = -2.0\n", 22, "hydrodynamics.panel_size_m [m] must be > 0 and finite, got -2");
  expect_error(m + "[hydrodynamics]\nmethod = \"bem\"\npanel_size_m = nan\n", 22, "hydrodynamics.panel_size_m [m] must be > 0 and finite, got nan");
  expect_error(m + "[hydrodynamics]\nmethod = \"bem\"\npanel_size = 2.0\n", 22, "hydrodynamics.panel_size needs a unit");
  expect_error(m + "[hydrodynamics]\nmethod = \"bem\"\nedge_grading = 1.5\n", 22, "hydrodynamics.edge_grading [-] must be in [0, 1]");
  expect_error(m + "[hydrodynamics]\nmethod = \"bem\"\nedge_grading = nan\n", 22, "hydrodynamics.edge_grading [-] must be in [0, 1]");
  expect_error(m + "[hydrodynamics]\nmethod = \"bem\"\nlid = \"maybe\"\n", 22, "hydrodynamics.lid [-] must be auto, on or off, got maybe");
  expect_error(m + "[hydrodynamics]\nmethod = \"bem\"\nlid_depth_m = -1.0\n", 22, "hydrodynamics.lid_depth_m [m] must be >= 0");
  expect_error(m + "[hydrodynamics]\nmethod = \"bem\"\nself_term = \"curved\"\n", 22, "hydrodynamics.self_term [-] must be auto, flux or flat, got curved");
  expect_error(m + edit(hydro, "modes = 12", "modes = -1"), 22, "hydrodynamics.modes [-] must be an integer in [0, 96], got -1");
  expect_error(m + edit(hydro, "modes = 12", "modes = 200"), 22, "hydrodynamics.modes [-] must be an integer in [0, 96]");
  expect_error(m + edit(hydro, "modes = 12", "modes = 2.5"), 22, "hydrodynamics.modes must be an integer, got a number");
  expect_error(m + edit(hydro, "tolerance = 1e-4", "tolerance = 0.5"), 23, "hydrodynamics.tolerance [-] must be in");
  expect_error(m + edit(hydro, "tolerance = 1e-4", "tolerance = nan"), 23, "hydrodynamics.tolerance [-] must be in");
  expect_error(m + edit(hydro, "modes = 12", "modez = 12"), 22, "unknown key hydrodynamics.modez");
  expect_error(m + "[seas]\nstorm_duration = 3.0\n", 21, "seas.storm_duration needs a unit: write storm_duration_s");
  expect_error(m + "[seas]\nstorm_duration_h = -3.0\n", 21, "seas.storm_duration_h [h] must be > 0");
  expect_error(m + "[seas]\nstorm_duration_h = nan\n", 21, "seas.storm_duration_h [h] must be > 0");
  expect_error(m + "[seas]\nstorm_duration_days = 1.0\n", 21, "'days' is not a unit for storm_duration");
}

// The case's grading and lid reach the panel solver's mesh and options (and so `nami run` and `nami hydro bem --case`).
TEST(CaseFile, PanelSolverKeysReachTheMeshAndTheSolver) {
  const auto mesh_of = [](const std::string& extra, std::optional<double> grading = std::nullopt) {
    return case_mesh(parse_case(std::string(minimal) + "[hydrodynamics]\nmethod = \"bem\"\n" + extra, "case.toml"), 0.0, grading);
  };
  const auto same = [](const bem::Mesh& a, const bem::Mesh& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (int k = 0; k < 4; ++k)
        if ((a.panels[i].vertices[k] - b.panels[i].vertices[k]).norm() > 1e-12) return false;
    return true;
  };
  const bem::Mesh equal_panels = mesh_of("edge_grading = 0.0\n");
  EXPECT_TRUE(same(equal_panels, mesh_of("", 0.0)));
  EXPECT_FALSE(same(equal_panels, mesh_of("")));          // the default grades the panels (edge_grading 1)
  EXPECT_TRUE(same(mesh_of("edge_grading = 0.0\n", 1.0), mesh_of("")));  // a given grading overrides the case's
  const Case c = parse_case(std::string(minimal) + "[hydrodynamics]\nmethod = \"bem\"\nlid = \"on\"\nlid_depth_m = 0.3\n", "case.toml");
  const bem::SolverOptions options = case_solver_options(c);
  EXPECT_EQ(options.lid, bem::LidMode::on);
  EXPECT_EQ(options.lid_depth, 0.3);
  EXPECT_EQ(case_solver_options(parse_case(minimal, "case.toml")).lid, bem::LidMode::automatic);
  EXPECT_EQ(case_solver_options(parse_case(minimal, "case.toml")).self_term, bem::SelfTerm::automatic);
  EXPECT_EQ(case_solver_options(parse_case(std::string(minimal) + "[hydrodynamics]\nmethod = \"bem\"\nself_term = \"flat\"\n", "case.toml")).self_term,
            bem::SelfTerm::flat);
}

TEST(CaseFile, SyntaxErrorsAndFiles) {
  expect_error(edit(minimal, "height_m = 10.0", "height_m = = 10.0"), 15, "TOML syntax error");
  EXPECT_THROW(read_case_file("/no/such/case.toml"), IoError);
}

}  // namespace test_case_file
}  // namespace nami::workflow
