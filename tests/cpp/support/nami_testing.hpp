// Test helpers: relative-error assertions with an absolute fallback at zero (as Ceres does), and
// a reader for the reference tables in tests/reference/*.csv (comment lines start with '#').
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "nami/core/error.hpp"

namespace nami::testing {

/// |actual - expected| <= rel * |expected|, or <= abs when expected is 0.
inline ::testing::AssertionResult near_relative(double actual, double expected, double rel, double abs = 0.0) {
  const double error = std::abs(actual - expected);
  const double bound = std::max(rel * std::abs(expected), abs);
  if (error <= bound) return ::testing::AssertionSuccess();
  std::ostringstream out;
  out.precision(17);
  out << "actual " << actual << " vs expected " << expected << ": error " << error << " > bound " << bound;
  return ::testing::AssertionFailure() << out.str();
}

inline std::filesystem::path reference_dir() {
  const char* dir = std::getenv("NAMI_REFERENCE_DIR");
  return dir ? std::filesystem::path(dir) : std::filesystem::path(NAMI_REFERENCE_DIR);
}

/// The shared real-data folder, or empty when it is absent (tests then GTEST_SKIP()).
inline std::filesystem::path shared_data_dir() {
  const char* dir = std::getenv("NAMI_SHARED_DATA");
  std::filesystem::path p(dir ? dir : NAMI_SHARED_DATA);
  return std::filesystem::exists(p) ? p : std::filesystem::path{};
}

/// The comma-separated fields of one CSV line (a trailing comma gives a trailing empty field).
inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

/// A whole text file.
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// An empty scratch folder <tmp>/<prefix>-<pid>/<name>, emptied if it exists.
inline std::filesystem::path fresh_dir(const std::string& prefix, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / (prefix + "-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Rows of a reference CSV as maps from column name to text.
inline std::vector<std::map<std::string, std::string>> read_reference_csv(const std::string& name) {
  std::ifstream in(reference_dir() / name);
  if (!in) throw std::runtime_error("cannot open reference table " + (reference_dir() / name).string());
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto fields = split_csv_line(line);
    if (header.empty()) {
      header = fields;
      continue;
    }
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(row);
  }
  return rows;
}

inline double number(const std::map<std::string, std::string>& row, const std::string& key) {
  return std::stod(row.at(key));
}

}  // namespace nami::testing

/// Expects InvalidArgument whose message contains `fragment`.
#define NAMI_EXPECT_INVALID(statement, fragment)                                        \
  do {                                                                                  \
    try {                                                                               \
      (void)(statement);                                                                \
      ADD_FAILURE() << "expected ::nami::InvalidArgument from " #statement;               \
    } catch (const ::nami::InvalidArgument& error) {                                      \
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)            \
          << "message '" << error.what() << "' does not mention '" << fragment << "'"; \
    }                                                                                   \
  } while (0)
