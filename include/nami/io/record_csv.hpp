// Time records of model tests as CSV: a header of column names with unit suffixes (core/units.hpp), then
// one row of numbers per sample. Comment lines start with '#'; "# key = value" comments are metadata
// (for example "# period_s = 0.90"). Values are converted to SI when read.
//
//   # period_s = 0.90
//   time_s,wave_cm,heave_cm,surge_cm,pitch_deg,force_gf
//   0.000,0.12,0.03,-1.20,0.05,480.1
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "nami/core/units.hpp"

namespace nami::io {

struct RecordColumn {
  std::string name;           ///< the header without its unit suffix ("heave")
  std::string header;         ///< as written ("heave_cm")
  const units::Unit* unit = nullptr;
  std::vector<double> values; ///< SI
};

struct Record {
  std::string source;
  std::map<std::string, std::string> metadata;  ///< from "# key = value" comments
  std::vector<RecordColumn> columns;
  /// The column of that name (without unit), or nullptr.
  [[nodiscard]] const RecordColumn* find(std::string_view name) const;
};

/// Parses CSV text; throws InvalidArgument "<source>:<line>: ..." for a column without a unit, a row of the
/// wrong length or a value that is not a finite number.
Record parse_record_csv(std::string_view text, const std::string& source);
/// Reads a record file; IoError when it cannot be read.
Record read_record_csv(const std::filesystem::path& path);

}  // namespace nami::io
