// The classic-header check that runs before netCDF-C opens a file (io/detail/netcdf_classic_header.cpp).
// It must pass every header netCDF-C itself writes, in all three classic versions, and refuse every
// file cut short inside its header (netCDF-C would take counts from beyond the end).
#include <gtest/gtest.h>
#include <netcdf.h>

#include <fstream>
#include <iterator>
#include <string>

#include "io/detail/netcdf_classic_header.hpp"
#include "nami_testing.hpp"

namespace {

using nami::io::detail::classic_header_problem;

struct ClassicFile {
  std::string bytes;
  std::size_t data_size = 0;  // bytes after the header
};

// A small file in a classic format: a record dimension, global and variable attributes of several
// types, variables of zero to three dimensions, two records. Written with no free space or alignment
// padding after the header (nc__enddef), so the header is everything but the data.
ClassicFile classic_file(int format, const std::string& name) {
  const auto path = nami::testing::fresh_dir("nami_test_classic_header", name) / "x.nc";
  int id = 0, time = 0, frequency = 0, direction = 0, energy = 0, depth = 0, spread = 0;
  EXPECT_EQ(nc_create(path.c_str(), NC_CLOBBER | format, &id), NC_NOERR);
  nc_set_fill(id, NC_FILL, nullptr);
  nc_def_dim(id, "time", NC_UNLIMITED, &time);
  nc_def_dim(id, "frequency", 5, &frequency);
  nc_def_dim(id, "direction", 3, &direction);
  nc_put_att_text(id, NC_GLOBAL, "title", 7, "classic");
  const short station[3] = {4, 1, 0};
  nc_put_att_short(id, NC_GLOBAL, "station", NC_SHORT, 3, station);
  const int energy_dims[2] = {time, frequency}, spread_dims[3] = {time, frequency, direction};
  nc_def_var(id, "energy", NC_FLOAT, 2, energy_dims, &energy);
  nc_put_att_text(id, energy, "units", 6, "m^2/Hz");
  const double range[2] = {0.0, 10.0};
  nc_put_att_double(id, energy, "valid_range", NC_DOUBLE, 2, range);
  nc_def_var(id, "depth", NC_DOUBLE, 0, nullptr, &depth);
  const bool cdf5 = format == NC_64BIT_DATA;
  nc_def_var(id, "spread", cdf5 ? NC_INT64 : NC_INT, 3, spread_dims, &spread);
  EXPECT_EQ(nc__enddef(id, 0, 4, 0, 4), NC_NOERR);
  const float values[10] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const std::size_t start[2] = {0, 0}, count[2] = {2, 5};
  EXPECT_EQ(nc_put_vara_float(id, energy, start, count, values), NC_NOERR);
  const double d = 40.0;
  EXPECT_EQ(nc_put_var_double(id, depth, &d), NC_NOERR);
  EXPECT_EQ(nc_close(id), NC_NOERR);
  std::ifstream in(path, std::ios::binary);
  ClassicFile file{std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>())};
  // depth, then two records of energy (5 floats) and spread (15 ints or int64s).
  file.data_size = 8 + 2 * (5 * 4 + 15 * (cdf5 ? 8 : 4));
  return file;
}

struct Format {
  int flag;
  const char* name;
};

class ClassicHeader : public ::testing::TestWithParam<Format> {};

TEST_P(ClassicHeader, NetcdfsOwnHeaderPassesAndEveryCutInsideItIsRefused) {
  const auto file = classic_file(GetParam().flag, GetParam().name);
  ASSERT_GT(file.bytes.size(), file.data_size + 4);
  const std::size_t header_size = file.bytes.size() - file.data_size;
  EXPECT_EQ(classic_header_problem(file.bytes, file.bytes.size()), std::nullopt);
  // The same file read only in part (a longer file's first bytes): not judged beyond them.
  EXPECT_EQ(classic_header_problem(file.bytes.substr(0, header_size / 2), file.bytes.size()), std::nullopt);
  for (std::size_t cut = 4; cut < header_size; ++cut) {
    const auto problem = classic_header_problem(file.bytes.substr(0, cut), cut);
    ASSERT_TRUE(problem.has_value()) << "cut at " << cut << " of a header of " << header_size << " bytes";
  }
  // Cut in the data, the header is whole: the missing values are netCDF-C's to report.
  EXPECT_EQ(classic_header_problem(file.bytes.substr(0, header_size), header_size), std::nullopt);
}

INSTANTIATE_TEST_SUITE_P(Versions, ClassicHeader,
                         ::testing::Values(Format{0, "cdf1"}, Format{NC_64BIT_OFFSET, "cdf2"},
                                           Format{NC_64BIT_DATA, "cdf5"}),
                         [](const ::testing::TestParamInfo<Format>& format) { return std::string(format.param.name); });

TEST(ClassicHeaderCodes, TypeCodesOutsideTheVersionAreNamed) {
  auto file = classic_file(0, "codes").bytes;
  // The first global attribute's type code follows "title" (its name padded to 8 bytes).
  const auto at = file.find("title") + 8;
  ASSERT_EQ(file[at + 3], NC_CHAR);
  for (char code : {char{0}, char{7}, char{12}, char{13}}) {
    file[at + 3] = code;
    const auto problem = classic_header_problem(file, file.size());
    ASSERT_TRUE(problem.has_value()) << "type code " << int(code);
    EXPECT_NE(problem->find("type code " + std::to_string(int(code)) + ", not a type of CDF-1"), std::string::npos)
        << *problem;
  }
}

}  // namespace
