// The nami-record CSV format: round trip of a simulated record, plain CSVs, and malformed files.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "nami/core/constants.hpp"
#include "nami/io/buoy_records_csv.hpp"
#include "nami/spectra/jonswap.hpp"
#include "nami_testing.hpp"

namespace nami::io {
namespace {

simulate::InstrumentRecord gimbal_record() {
  const spectra::JonswapSpectrum s(1.0, 6.0);
  simulate::SeaOptions so;
  so.duration = 300.0;
  so.time_step = 0.5;
  const Environment env{9.8, 1025.0, 20.0};
  const auto sea = simulate::discretise(s, 1.0, env, so);
  simulate::InstrumentOptions o;
  o.specifications = simulate::paper_table2_specifications();
  o.heave = buoy::BuoyMotionModel{1.25, 1.07, 0.35, 0.05};
  o.heading = 0.4;
  return simulate::simulate_instrument(sea, o, 600);
}

#define NAMI_EXPECT_IO_ERROR(statement, fragment)                                             \
  do {                                                                                        \
    try {                                                                                     \
      (void)(statement);                                                                      \
      ADD_FAILURE() << "expected IoError from " #statement;                                   \
    } catch (const ::nami::IoError& error) {                                                  \
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what(); \
    }                                                                                         \
  } while (0)

TEST(RecordCsv, RoundTripOfASimulatedRecord) {
  const auto r = gimbal_record();
  const std::string text = format_record_csv(r, {{"seed", "1"}, {"sea_hs_m", "1"}});
  const auto f = parse_instrument_csv(text, "gimbal.csv");
  EXPECT_EQ(f.metadata.at("format"), "nami-record 1");
  EXPECT_EQ(f.metadata.at("instrument"), "pressure-gimbal");
  EXPECT_EQ(f.metadata.at("seed"), "1");
  EXPECT_DOUBLE_EQ(f.number("depth_m"), 20.0);
  EXPECT_DOUBLE_EQ(f.number("hang_depth_m"), 2.4);
  EXPECT_NE(f.metadata.at("heave_model").find("natural_period_s=1.25"), std::string::npos);
  EXPECT_DOUBLE_EQ(f.time_step, 0.5);
  ASSERT_EQ(f.columns.size(), 5u);
  EXPECT_EQ(f.columns[0].name, "time_s");
  EXPECT_EQ(f.columns[1].name, "pressure_head_m");
  EXPECT_EQ(f.columns[1].quantity, "hung_pressure_head");
  EXPECT_DOUBLE_EQ(f.columns[1].z, -2.4);
  EXPECT_EQ(f.columns[1].attributes.at("resolution"), "0.01");
  EXPECT_EQ(f.columns[2].name, "tilt_x_deg");
  EXPECT_EQ(f.columns[2].unit, "deg");
  EXPECT_EQ(f.columns[2].attributes.at("resolution"), "0.5");
  EXPECT_EQ(f.columns[4].attributes.at("resolution"), "22.5");
  ASSERT_EQ(f.samples(), 600u);
  for (std::size_t c = 0; c < r.channels.size(); ++c) {
    const auto si = f.si_values(c + 1);
    for (std::size_t n = 0; n < 600; ++n)
      EXPECT_TRUE(testing::near_relative(si[n], r.channels[c].values[n], 1e-11, 1e-13)) << c << " " << n;
  }
  // Quantised degrees are written as such: 0.5 deg steps print as x.5 or x.
  const auto& tilt_deg = f.data[2];
  for (double v : tilt_deg) EXPECT_EQ(v * 2, std::round(v * 2));
  EXPECT_EQ(f.column_index("tilt_y"), 3u);  // by quantity
  EXPECT_EQ(f.column_index("tilt_y_deg"), 3u);
  // Through a file.
  const auto path = std::filesystem::temp_directory_path() / "nami_test_record.csv";
  write_record_csv(path, r);
  const auto g = read_instrument_csv(path);
  EXPECT_EQ(g.samples(), 600u);
  std::filesystem::remove(path);
}

TEST(RecordCsv, PlainCsvWithATimeColumn) {
  const auto f = parse_instrument_csv("time_s,heave_m,pitch_deg\n0,0.1,1\n0.25,0.2,2\n0.5,-0.1,-1\n");
  EXPECT_DOUBLE_EQ(f.time_step, 0.25);
  EXPECT_EQ(f.columns[1].quantity, "heave");
  EXPECT_EQ(f.columns[1].unit, "m");
  EXPECT_EQ(f.columns[2].unit, "deg");
  EXPECT_NEAR(f.si_values(2)[1], 2 * deg_to_rad, 1e-16);
  const auto g = parse_instrument_csv("# sample_rate_hz: 4\nz\n1\n2\n3\n");
  EXPECT_DOUBLE_EQ(g.time_step, 0.25);
  EXPECT_EQ(g.columns[0].quantity, "z");
}

TEST(RecordCsv, MalformedFiles) {
  NAMI_EXPECT_IO_ERROR(parse_instrument_csv("time_s,z\n0,1\n0.5,2\n1.0\n", "t.csv"), "t.csv:4: expected 2 fields, got 1");
  NAMI_EXPECT_IO_ERROR(parse_instrument_csv("time_s,z\n0,1\n0.5,abc\n", "t.csv"), "t.csv:3: field 2 (z) is not a number");
  NAMI_EXPECT_IO_ERROR(parse_instrument_csv("# only: metadata\n", "t.csv"), "no header row");
  NAMI_EXPECT_IO_ERROR(parse_instrument_csv("time_s,z\n0,1\n", "t.csv"), "fewer than 2 samples");
  NAMI_EXPECT_IO_ERROR(parse_instrument_csv("time_s,z\n0,1\n0.5,2\n1.5,3\n", "t.csv"), "not uniformly sampled at sample 3");
  NAMI_EXPECT_IO_ERROR(parse_instrument_csv("z\n1\n2\n", "t.csv"), "no sampling interval");
  NAMI_EXPECT_IO_ERROR(parse_instrument_csv("# time_step_s: 1\ntime_s,z\n0,1\n0.5,2\n", "t.csv"), "disagrees");
  NAMI_EXPECT_IO_ERROR(parse_instrument_csv("time_s,z\n1,1\n0,2\n", "t.csv"), "does not increase");
  NAMI_EXPECT_IO_ERROR(parse_instrument_csv("# column z: unit\nz\n", "t.csv"), "not key=value");
  NAMI_EXPECT_IO_ERROR(parse_instrument_csv("# column z: x_m=left\nz\n", "t.csv"), "x_m is not a number");
  NAMI_EXPECT_IO_ERROR(parse_instrument_csv("time_s,,z\n", "t.csv"), "empty column name");
  NAMI_EXPECT_IO_ERROR(read_instrument_csv("/nonexistent/record.csv"), "cannot open record");
  const auto f = parse_instrument_csv("time_s,z\n0,1\n0.5,2\n");
  NAMI_EXPECT_INVALID(f.column_index("heave"), "one of the record's columns (time_s, z)");
  NAMI_EXPECT_INVALID(f.number("depth_m"), "no metadata 'depth_m'");
}

}  // namespace
}  // namespace nami::io
