// nami's one CSV format for time records and tables ("nami-record 1", docs/file_formats.md): written
// by `nami buoy simulate`, read by `nami buoy analyze`, `nami buoy waves`, `nami buoy decay`,
// `nami buoy response` and `nami model-test`.
//
//   # format: nami-record 1
//   # instrument: pressure-gimbal
//   # time_step_s: 0.5
//   # depth_m: 20
//   # period_s = 0.90
//   # column pressure_head_m: quantity=hung_pressure_head, unit=m, x_m=0, y_m=0, z_m=-2.4, ...
//   time_s,pressure_head_m,tilt_x_deg,tilt_y_deg,heading_deg
//   0,0.12,1.5,-0.5,22.5
//
// Lines starting with '#' before the header row are metadata "key: value" or "key = value" (split at
// the first ':' or '='); "column <name>" lines describe one column (quantity, unit, position in m,
// and any other key=value); '#' lines without a separator, and any after the header row, are
// comments. Column names end in their unit as a suffix of core/units.hpp ("heave_cm", "force_gf",
// "drift_n_per_m2": the longest suffix after an underscore wins); a "column" line's unit= overrides
// it. A name without a unit suffix is taken as SI. Every field is a number ("nan" and "inf" parse as
// such: the analyses reject non-finite samples by name). Errors are IoError "<file>:<line>: ..."
// naming the column.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "nami/core/units.hpp"
#include "nami/simulate/buoy_records.hpp"

namespace nami::io {

struct RecordColumn {
  std::string name;      ///< header name as written, e.g. "tilt_x_deg"
  std::string quantity;  ///< what it measures, e.g. "tilt_x" (the name without its unit suffix if not given)
  std::string unit;      ///< unit symbol in the file ("m", "deg", "Pa", "m/s", "gf"); empty: none given (SI)
  const units::Unit* si_unit = nullptr;  ///< that unit in core/units.hpp; nullptr when none or unknown
  double x = 0.0, y = 0.0, z = 0.0;      ///< position [m]
  std::map<std::string, std::string> attributes;  ///< the other key=value of its "column" line
};

struct RecordFile {
  std::string source;                           ///< file name (or the text's label) for messages
  std::map<std::string, std::string> metadata;  ///< "key: value" lines other than columns
  std::vector<RecordColumn> columns;            ///< every column of the header row, in order
  std::vector<std::vector<double>> data;        ///< [column][sample], in the file's units
  std::size_t header_line = 0;                  ///< line number of the header row (1-based)
  std::vector<std::size_t> lines;               ///< line number of each sample row (1-based)
  double time_step = 0.0;                       ///< [s]; 0 for a table

  [[nodiscard]] std::size_t samples() const { return data.empty() ? 0 : data.front().size(); }
  /// Index of the column with this header name or quantity; throws InvalidArgument naming the choices.
  [[nodiscard]] std::size_t column_index(std::string_view name_or_quantity) const;
  /// True when a column has this name or quantity.
  [[nodiscard]] bool has_column(std::string_view name_or_quantity) const;
  /// The column's values in SI units and radians (core/units.hpp); a column without a unit is
  /// returned as it is; InvalidArgument for a unit core/units.hpp does not know.
  [[nodiscard]] std::vector<double> si_values(std::size_t column) const;
  /// A metadata number (throws InvalidArgument when absent or not a number).
  [[nodiscard]] double number(const std::string& key) const;
};

/// Parses a time record from text; `source` names it in error messages (IoError "<source>:<line>: ...").
/// At least 2 samples and a uniform sampling interval (time_step_s, sample_rate_hz or a time column;
/// when both are given they must agree).
RecordFile parse_record_csv(std::string_view text, std::string_view source = "record");
/// Reads a record file (IoError when unreadable or malformed).
RecordFile read_record_csv(const std::filesystem::path& path);
/// The same format as a plain table of numbers (a spectrum, a model test's samples): no sampling
/// interval required (time_step stays 0), any number of rows.
RecordFile parse_table_csv(std::string_view text, std::string_view source = "table");
RecordFile read_table_csv(const std::filesystem::path& path);

/// For records whose every column is converted (model tests): every column has a unit suffix of
/// core/units.hpp, no two columns measure the same quantity and every sample is finite; otherwise
/// InvalidArgument "<source>:<line>: column ...".
void require_units_and_finite_values(const RecordFile& record);

/// The CSV text of a simulated instrument record; `metadata` adds or overrides "key: value" lines
/// (the sea it was drawn from, the seed, the command). Angles are written in degrees.
std::string format_record_csv(const simulate::InstrumentRecord& record,
                              const std::map<std::string, std::string>& metadata = {});
/// Writes it atomically.
void write_record_csv(const std::filesystem::path& path, const simulate::InstrumentRecord& record,
                      const std::map<std::string, std::string>& metadata = {});

}  // namespace nami::io
