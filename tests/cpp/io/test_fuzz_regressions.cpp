// Regressions of the fuzzers (issue 13; tests/fuzz): every input a harness found crashing, hanging,
// leaking or escaping with a foreign exception is committed in tests/cpp/io/fuzz_inputs/<target>/
// and replayed here through the same target (tests/fuzz/fuzz_targets.hpp), which must return or
// throw one of nami's errors. The tests after the replay pin the message each fix gives.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../../fuzz/fuzz_targets.hpp"
#include "nami/bem/mesh_io.hpp"
#include "nami/io/ndbc_summary.hpp"
#include "nami/io/wamit.hpp"
#include "nami/io/netcdf.hpp"
#include "nami/io/scatter_file.hpp"
#include "nami_testing.hpp"


namespace test_fuzz_regressions {
using namespace nami;

const std::filesystem::path inputs_dir = std::filesystem::path(NAMI_REFERENCE_DIR) / ".." / "cpp" / "io" / "fuzz_inputs";

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}


TEST(FuzzRegressions, EveryCommittedInputParsesOrThrowsANamiError) {
  ASSERT_TRUE(std::filesystem::is_directory(inputs_dir)) << inputs_dir;
  std::size_t replayed = 0;
  for (const auto& folder : std::filesystem::directory_iterator(inputs_dir)) {
    if (!folder.is_directory()) continue;
    const auto target = fuzz::targets().find(folder.path().filename().string());
    ASSERT_NE(target, fuzz::targets().end()) << "no fuzz target named " << folder.path().filename();
    for (const auto& input : std::filesystem::directory_iterator(folder.path())) {
      const auto bytes = read_bytes(input.path());
      EXPECT_NO_THROW(target->second(bytes.data(), bytes.size())) << input.path();
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 0u);
}


// A CDIP file in the archive layout (variables at the root) with `count` displacement samples at
// 1 Hz from t = 1000 s and one wave record over [start, end] s.
std::filesystem::path archive_cdip(const std::string& name, std::size_t count, double start, double end,
                                   std::size_t a1_values = 1) {
  io::NetcdfDataset d;
  d.add_dimension("xyzCount", count);
  d.add_dimension("waveTime", 1);
  d.add_dimension("waveFrequency", 1);
  d.add_dimension("a1Values", a1_values);
  d.add_dimension("metaBoundsCount", 2);
  const std::vector<double> zeros(count, 0.0);
  for (const char* v : {"xyzXDisplacement", "xyzYDisplacement", "xyzZDisplacement"}) d.add_variable(v, {"xyzCount"}, zeros);
  const std::map<std::string, std::string> seconds{{"units", "seconds since 1970-01-01 00:00:00 UTC"}};
  d.add_variable("xyzStartTime", {}, {1000.0}, seconds);
  d.add_variable("xyzSampleRate", {}, {1.0});
  d.add_variable("waveFrequency", {"waveFrequency"}, {0.1});
  d.add_variable("waveBandwidth", {"waveFrequency"}, {0.01});
  d.add_variable("waveEnergyDensity", {"waveTime", "waveFrequency"}, {1.0});
  d.add_variable("waveA1Value", {"a1Values"}, std::vector<double>(a1_values, 0.5));
  for (const char* v : {"waveHs", "waveTp", "waveDp", "waveTa"}) d.add_variable(v, {"waveTime"}, {1.0});
  d.add_variable("waveTimeBounds", {"waveTime", "metaBoundsCount"}, {start, end}, seconds);
  const auto path = nami::testing::fresh_dir("nami_test_fuzz_regressions", name) / "cdip.nc";
  io::write_netcdf(d, path);
  return path;
}


// fuzz_cdip: a wave record whose interval is empty and lies past the displacement samples read one
// element beyond them (heap-buffer-overflow in cdip_record); reversed or non-finite intervals
// wrapped the sample count around. Now an IoError naming the record.
TEST(FuzzRegressions, CdipRecordOutsideTheDisplacementsIsAnIoError) {
  const auto empty_past_the_end = io::read_cdip(archive_cdip("empty", 8, 1008.0, 1008.0));
  EXPECT_THROW((void)io::cdip_record(empty_past_the_end, 0), IoError);
  const auto reversed = io::read_cdip(archive_cdip("reversed", 8, 1004.0, 1001.0));
  EXPECT_THROW((void)io::cdip_record(reversed, 0), IoError);
  const auto inside = io::read_cdip(archive_cdip("inside", 8, 1002.0, 1006.0));
  EXPECT_EQ(io::cdip_record(inside, 0).samples.front().size(), 4u);
}

// Found while fixing the above: only the energy table's size was checked, so an A1 table of another
// size was read past its end (row() of each table). Every table and series is checked now.
TEST(FuzzRegressions, CdipTablesOfInconsistentSizesAreAnIoError) {
  EXPECT_THROW((void)io::read_cdip(archive_cdip("a1", 8, 1002.0, 1006.0, 3)), IoError);
  EXPECT_NO_THROW((void)io::read_cdip(archive_cdip("a1_ok", 8, 1002.0, 1006.0, 1)));
}

// fuzz_cdip: a classic header claiming 10^9 dimensions of one variable made nc_open allocate 6.8 GB
// and run for 85 s under ASan (netCDF-C trusts the counts); nami now checks the header's counts
// against the file size first (io/detail/netcdf_classic_header.cpp). The input is committed.
TEST(FuzzRegressions, ClassicHeaderWithCountsBeyondTheFileIsRefusedAtOnce) {
  const auto input = inputs_dir / "cdip" / "classic_header_claims_1e9_dimensions.nc";
  ASSERT_TRUE(std::filesystem::exists(input));
  try {
    io::NetcdfFile file(input);
    FAIL() << "opened";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt classic header"), std::string::npos) << e.what();
  }
}

// CI's fuzz_cdip (2026-12-18): a variable of type code 12 (string, which netCDF-C accepts in a classic
// header but has no size for) made nc_open divide by its size of 0, SIGFPE in NC_check_vlen; ncdump
// crashes on the file too. The input is the classic seed with its first variable's type set to 12.
TEST(FuzzRegressions, ClassicVariableOfStringTypeIsRefusedBeforeNetcdfDividesByItsSize) {
  try {
    io::NetcdfFile file(inputs_dir / "cdip" / "classic_variable_of_string_type.nc");
    FAIL() << "opened";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("type code 12, not a type of CDF-1"), std::string::npos) << e.what();
  }
}

// fuzz_cdip: a classic file that ends inside a variable's entry (858 bytes) made nc_open take that
// variable's dimension count from beyond the end and allocate 6.7 GB (libFuzzer's malloc limit). The
// header check used to stop where the bytes ran out; inside a whole file that is now the problem named.
TEST(FuzzRegressions, ClassicHeaderEndingInsideTheFileIsRefused) {
  try {
    io::NetcdfFile file(inputs_dir / "cdip" / "classic_header_ends_inside_a_variable.nc");
    FAIL() << "opened";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("the file ends inside the header"), std::string::npos) << e.what();
  }
}

// fuzz_ndbc_summary (UBSan): a year of 7.8e53 was converted to int, undefined behaviour. Whole-number
// fields are range-checked first: an InvalidArgument naming the line and the column.
TEST(FuzzRegressions, NdbcSummaryDateFieldBeyondIntIsAnInvalidArgument) {
  const std::string text =
      "#YY  MM DD hh mm WVHT  APD\n#yr  mo dy hr mn    m  sec\n7.7777e53 06 08 03 40  1.1  4.9\n";
  try {
    (void)io::parse_ndbc_summary(text, "huge.spec");
    FAIL() << "parsed";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("line 3, column 'YY'"), std::string::npos) << e.what();
  }
}

// A unit given as a number made nlohmann's json::value() throw its own type_error (the CLI's "internal
// error"); now the InvalidArgument that names the units expected.
TEST(FuzzRegressions, ScatterJsonUnitThatIsNotAStringIsAnInvalidArgument) {
  const std::string text = R"({"units": {"hs": 1, "period": "s"}, "period_definition": "tz", "hs": [1], "period": [5], "count": [[1]]})";
  try {
    (void)io::parse_scatter_json(text, "units.json");
    FAIL() << "parsed";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("'units' must give"), std::string::npos) << e.what();
  }
}

// The classic-header check refuses nothing valid: the generated classic seed of fuzz_cdip (ncgen -k
// classic, tests/fuzz/make_seeds.py) is read whole, two wave records of three bands.
TEST(FuzzRegressions, ValidClassicFileStillOpens) {
  const auto seed = std::filesystem::path(NAMI_REFERENCE_DIR) / ".." / "fuzz" / "corpus" / "cdip" / "archive_classic.nc";
  const auto file = io::read_cdip(seed);
  ASSERT_EQ(file.waves.size(), 2u);
  EXPECT_EQ(file.frequency.size(), 3u);
  EXPECT_EQ(file.station, "998");
  EXPECT_EQ(io::cdip_record(file, 0).samples.front().size(), 6u);  // [0, 12) s at 0.5 Hz
}

// fuzz_cdip (timeout, then 2 GB): a 1.4 kB classic file declaring metaBoundsCount = 16,384,002 made
// netCDF-C read 32 million fill values for waveTimeBounds. A classic file stores its values
// uncompressed, so NetcdfFile::read refuses a variable that needs more bytes than the file has.
TEST(FuzzRegressions, ClassicVariableLargerThanTheFileIsAnIoError) {
  try {
    (void)io::read_cdip(inputs_dir / "cdip" / "classic_dimension_of_16M_in_a_1kB_file.nc");
    FAIL() << "read";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("more than the file of"), std::string::npos) << e.what();
  }
}
// fuzz_wamit: a mode column of 3.3e65 in a .1 file was cast to int before its range was checked (undefined
// behaviour, UBSan); now an InvalidArgument naming the file, the line and the value.
TEST(FuzzRegressions, WamitModeBeyondIntIsAnInvalidArgument) {
  const auto dir = nami::testing::fresh_dir("nami_test_fuzz_regressions", "wamit_mode");
  {
    std::ofstream one(dir / "big.1");
    one << "  1.0  1  333333333333333333333333333333333333333333333333333333333333333333  1.0  0.0\n";
  }
  try {
    (void)io::read_wamit((dir / "big").string(), 1.0, Environment{});
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("line 1: mode must be 1..6, got 3.3"), std::string::npos) << e.what();
  }
}

// The same kind of cast in the .gdf reader (found reading the code after the finding above): NPAN beyond size_t's
// range was cast before it was compared with the vertex count; now the comparison comes first.
TEST(FuzzRegressions, GdfPanelCountBeyondSizeTIsAnInvalidArgument) {
  const auto path = nami::testing::fresh_dir("nami_test_fuzz_regressions", "gdf_npan") / "huge.gdf";
  {
    std::ofstream gdf(path);
    gdf << "title\n1.0 9.81\n0 0\n1e300\n0 0 -1  1 0 -1  1 1 -1  0 1 -1\n";
  }
  try {
    (void)bem::read_gdf(path);
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("NPAN = 1e300 needs"), std::string::npos) << e.what();
  }
}

}  // namespace test_fuzz_regressions
