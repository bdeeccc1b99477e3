// Instrument records as CSV with a metadata header (docs/file_formats.md, "nami-record 1"):
//
//   # format: nami-record 1
//   # instrument: pressure-gimbal
//   # time_step_s: 0.5
//   # sample_rate_hz: 2
//   # depth_m: 20
//   # column pressure_head_m: quantity=hung_pressure_head, unit=m, x_m=0, y_m=0, z_m=-2.4, ...
//   # ...
//   time_s,pressure_head_m,tilt_x_deg,tilt_y_deg,heading_deg
//   0,0.12,1.5,-0.5,22.5
//
// Lines starting with '#' before the header row are metadata "key: value"; "column <name>" lines
// describe one column (quantity, unit, position in m, and any other key=value). Angles are written in
// degrees; inside nami they are radians (InstrumentRecordFile::si_values converts). A plain CSV (a header row
// and numbers, no metadata) is read too when it has a time_s column.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "nami/simulate/buoy_records.hpp"

namespace nami::io {

struct InstrumentColumn {
  std::string name;      ///< header name, e.g. "tilt_x_deg"
  std::string quantity;  ///< what it measures, e.g. "tilt_x" (the name without its unit suffix if not given)
  std::string unit;      ///< unit in the file: m, deg, rad, Pa, m/s, s, - ...
  double x = 0.0, y = 0.0, z = 0.0;  ///< position [m]
  std::map<std::string, std::string> attributes;  ///< the other key=value of its "column" line
};

struct InstrumentRecordFile {
  std::map<std::string, std::string> metadata;  ///< "key: value" lines other than columns
  std::vector<InstrumentColumn> columns;            ///< every column of the header row, in order
  std::vector<std::vector<double>> data;        ///< [column][sample], in the file's units
  double time_step = 0.0;                       ///< [s]

  [[nodiscard]] std::size_t samples() const { return data.empty() ? 0 : data.front().size(); }
  /// Index of the column with this header name or quantity; throws InvalidArgument naming the choices.
  [[nodiscard]] std::size_t column_index(std::string_view name_or_quantity) const;
  /// True when a column has this name or quantity.
  [[nodiscard]] bool has_column(std::string_view name_or_quantity) const;
  /// The column's values in nami's units (deg -> rad, cm -> m; the others unchanged).
  [[nodiscard]] std::vector<double> si_values(std::size_t column) const;
  /// A metadata number (throws InvalidArgument when absent or not a number).
  [[nodiscard]] double number(const std::string& key) const;
};

/// Parses a record from text; `source` names it in error messages (IoError "<source>:<line>: ...").
/// At least 2 samples and a uniform sampling interval (time_step_s, sample_rate_hz or a time column).
InstrumentRecordFile parse_instrument_csv(std::string_view text, std::string_view source = "record");
/// Reads a record file (IoError when unreadable or malformed).
InstrumentRecordFile read_instrument_csv(const std::filesystem::path& path);
/// The same format as a plain table of numbers (a spectrum, a response): no sampling interval
/// (time_step stays 0), any number of rows.
InstrumentRecordFile parse_table_csv(std::string_view text, std::string_view source = "table");
InstrumentRecordFile read_table_csv(const std::filesystem::path& path);

/// The CSV text of a simulated instrument record; `metadata` adds or overrides "key: value" lines
/// (the sea it was drawn from, the seed, the command).
std::string format_record_csv(const simulate::InstrumentRecord& record,
                              const std::map<std::string, std::string>& metadata = {});
/// Writes it atomically.
void write_record_csv(const std::filesystem::path& path, const simulate::InstrumentRecord& record,
                      const std::map<std::string, std::string>& metadata = {});

}  // namespace nami::io
