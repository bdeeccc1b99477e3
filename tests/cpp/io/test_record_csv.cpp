// Model-test records as CSV with unit-suffixed columns.
#include "nami/io/record_csv.hpp"
#include "nami_testing.hpp"

namespace nami::io {
namespace {

TEST(RecordCsv, UnitsMetadataAndColumns) {
  const auto r = parse_record_csv(
      "# a model test\n# period_s = 0.90\n# wave height: 3 cm\ntime_s,wave_cm,pitch_deg,force_gf,drift_n_per_m2\n"
      "0.0,1.5,+0.5,505,2\n0.01,-1.5,-0.5,500,2\n",
      "rec.csv");
  EXPECT_EQ(r.metadata.at("period_s"), "0.90");
  EXPECT_EQ(r.metadata.at("wave height"), "3 cm");
  ASSERT_EQ(r.columns.size(), 5u);
  EXPECT_EQ(r.columns[1].name, "wave");
  EXPECT_EQ(r.columns[1].values[0], 0.015);
  EXPECT_TRUE(testing::near_relative(r.find("pitch")->values[0], 0.5 * 3.14159265358979323846 / 180, 1e-15));
  EXPECT_TRUE(testing::near_relative(r.find("force")->values[0], 505 * 9.80665e-3, 1e-15));
  // The longest unit suffix wins: drift_n_per_m2 is "drift" in N/m^2, not "drift_n_per" in m^2.
  EXPECT_EQ(r.find("drift")->unit->symbol, "N/m^2");
  EXPECT_EQ(r.find("heave"), nullptr);
}

TEST(RecordCsv, InvalidInput) {
  NAMI_EXPECT_INVALID(parse_record_csv("time_s,heave\n0,1\n", "r.csv"), "r.csv:1: column 'heave' has no unit suffix");
  NAMI_EXPECT_INVALID(parse_record_csv("time_s,heave_m\n0,1\n0.1\n", "r.csv"), "r.csv:3: row has 1 values, the header 2");
  NAMI_EXPECT_INVALID(parse_record_csv("time_s,heave_m\n0,nan\n", "r.csv"), "r.csv:2: column heave_m: 'nan' is not a finite number");
  NAMI_EXPECT_INVALID(parse_record_csv("time_s,heave_m\n0,1e999\n", "r.csv"), "is not a finite number");
  NAMI_EXPECT_INVALID(parse_record_csv("time_s,heave_m\n0,\n", "r.csv"), "'' is not a finite number");
  NAMI_EXPECT_INVALID(parse_record_csv("time_s,heave_m,heave_cm\n", "r.csv"), "column 'heave' appears twice");
  NAMI_EXPECT_INVALID(parse_record_csv("# only comments\n", "r.csv"), "no header line");
  EXPECT_THROW(read_record_csv("/no/such/record.csv"), IoError);
}

}  // namespace
}  // namespace nami::io
