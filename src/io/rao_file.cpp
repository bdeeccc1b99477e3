#include "nami/io/rao_file.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "io/detail/json_text.hpp"
#include "io/detail/text_table.hpp"
#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"

namespace nami::io {

namespace {

using complex = std::complex<double>;
using detail::lower;

// Conversions of the accepted units to nami's (rad/s for frequency, rad for angles).
enum class FrequencyAxis { omega, period, frequency };

struct Axes {
  FrequencyAxis frequency = FrequencyAxis::omega;
  double heading_scale = deg_to_rad, phase_scale = deg_to_rad;
  std::string amplitude_unit;
};

[[noreturn]] void unit_error(std::string_view source, std::string_view column, std::string_view expected,
                             std::string_view got) {
  throw InvalidArgument(std::string(source) + ": column '" + std::string(column) + "' must have its unit (" +
                        std::string(expected) + ")" + (got.empty() ? std::string(", none given") : ", got '" + std::string(got) + "'") +
                        " (docs/file_formats.md)");
}

FrequencyAxis frequency_axis(const std::string& name, const std::optional<std::string>& unit, std::string_view source) {
  const std::string u = unit ? lower(*unit) : "";
  if (name == "omega") {
    if (u != "rad/s") unit_error(source, name, "omega [rad/s]", u);
    return FrequencyAxis::omega;
  }
  if (name == "period") {
    if (u != "s") unit_error(source, name, "period [s]", u);
    return FrequencyAxis::period;
  }
  if (u != "hz") unit_error(source, name, "frequency [Hz]", u);
  return FrequencyAxis::frequency;
}

double angle_scale(const std::string& column, const std::optional<std::string>& unit, std::string_view source) {
  const std::string u = unit ? lower(*unit) : "";
  if (u == "deg") return deg_to_rad;
  if (u == "rad") return 1.0;
  unit_error(source, column, "deg or rad", u);
}

double to_omega(double value, FrequencyAxis axis, std::string_view what) {
  switch (axis) {
    case FrequencyAxis::omega: return check::positive(value, std::string(what) + " omega", "rad/s");
    case FrequencyAxis::period: return two_pi / check::positive(value, std::string(what) + " period", "s");
    case FrequencyAxis::frequency: return two_pi * check::positive(value, std::string(what) + " frequency", "Hz");
  }
  return value;
}

bool plus_i_omega_t(const std::string& convention, std::string_view source) {
  std::string c;
  for (char ch : lower(convention))
    if (ch != ' ') c += ch;
  if (c.empty() || c.find("-i") != std::string::npos) return false;
  if (c.find("+i") != std::string::npos) return true;
  throw InvalidArgument(std::string(source) + ": time_convention must be 'exp(-i omega t)' or 'exp(+i omega t)', got '" +
                        convention + "'");
}

response::TableOptions table_options(const std::map<std::string, std::string>& meta, const RaoReadOptions& o) {
  response::TableOptions t;
  if (auto it = meta.find("symmetry"); it != meta.end()) t.symmetry = response::heading_symmetry_from_string(it->second);
  if (auto it = meta.find("interpolation"); it != meta.end()) t.interpolation = response::interpolation_from_string(it->second);
  if (auto it = meta.find("outside"); it != meta.end()) t.outside = response::outside_range_from_string(it->second);
  if (o.symmetry) t.symmetry = *o.symmetry;
  if (o.interpolation) t.interpolation = *o.interpolation;
  if (o.outside) t.outside = *o.outside;
  return t;
}

// Points (omega, heading, H) in any order -> a full grid; every pair exactly once.
std::shared_ptr<const response::TabulatedTransferFunction> grid_from_points(
    std::vector<double> omega, std::vector<double> heading, std::vector<complex> value, std::string_view source,
    const response::TableOptions& options, const std::string& name, const std::string& unit) {
  auto distinct = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    std::vector<double> out;
    for (double x : v)
      if (out.empty() || std::abs(x - out.back()) > 1e-12 * std::max(1.0, std::abs(x))) out.push_back(x);
    return out;
  };
  const std::vector<double> w = distinct(omega), b = distinct(heading);
  auto index = [](const std::vector<double>& axis, double x) {
    const auto it = std::lower_bound(axis.begin(), axis.end(), x - 1e-12 * std::max(1.0, std::abs(x)));
    return static_cast<std::size_t>(it - axis.begin());
  };
  std::vector<complex> grid(w.size() * b.size());
  std::vector<char> seen(grid.size(), 0);
  for (std::size_t n = 0; n < omega.size(); ++n) {
    const std::size_t k = index(w, omega[n]) * b.size() + index(b, heading[n]);
    if (seen[k])
      throw InvalidArgument(std::string(source) + ": the point omega = " + check::format_number(omega[n]) + " rad/s, heading = " +
                            check::format_number(heading[n] * rad_to_deg) + " deg is given twice");
    seen[k] = 1;
    grid[k] = value[n];
  }
  for (std::size_t k = 0; k < grid.size(); ++k)
    if (!seen[k])
      throw InvalidArgument(std::string(source) + ": the table is not a full grid: no value at omega = " +
                            check::format_number(w[k / b.size()]) + " rad/s, heading = " +
                            check::format_number(b[k % b.size()] * rad_to_deg) + " deg");
  return std::make_shared<response::TabulatedTransferFunction>(w, b, std::move(grid), options, name, unit);
}

std::string metadata(const std::map<std::string, std::string>& meta, const std::string& key, const std::string& fallback) {
  const auto it = meta.find(key);
  return it == meta.end() || it->second.empty() ? fallback : it->second;
}

}  // namespace

std::shared_ptr<const response::TabulatedTransferFunction> parse_rao_csv(std::string_view text, std::string_view source,
                                                                          const RaoReadOptions& options) {
  const auto table = detail::parse_csv(text, source);
  int f = -1, h = -1, a = -1, p = -1;
  Axes axes;
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    const auto column = detail::parse_column_name(table.header[c]);
    const int ci = static_cast<int>(c);
    if (column.name == "omega" || column.name == "period" || column.name == "frequency" || column.name == "freq") {
      axes.frequency = frequency_axis(column.name, column.unit, source);
      f = ci;
    } else if (column.name == "heading") {
      axes.heading_scale = angle_scale(column.name, column.unit, source);
      h = ci;
    } else if (column.name == "amplitude") {
      if (!column.unit) unit_error(source, column.name, "the response unit per metre of wave amplitude, e.g. amplitude [m/m]", "");
      axes.amplitude_unit = *column.unit;
      a = ci;
    } else if (column.name == "phase") {
      axes.phase_scale = angle_scale(column.name, column.unit, source);
      p = ci;
    } else {
      throw InvalidArgument(std::string(source) + ": unknown column '" + table.header[c] +
                            "' (expected omega [rad/s] | period [s] | frequency [Hz], heading [deg], amplitude [unit], phase [deg])");
    }
  }
  if (f < 0 || h < 0 || a < 0 || p < 0)
    throw InvalidArgument(std::string(source) +
                          ": a transfer-function table needs the columns omega [rad/s] (or period [s], frequency [Hz]), "
                          "heading [deg], amplitude [unit] and phase [deg]");
  if (table.rows.empty()) throw InvalidArgument(std::string(source) + ": the table has no rows");
  const bool conjugate = plus_i_omega_t(metadata(table.metadata, "time_convention", ""), source);
  std::vector<double> omega, heading;
  std::vector<complex> value;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    const std::size_t line = table.line[r];
    const std::string where = std::string(source) + " line " + std::to_string(line) + ":";
    omega.push_back(to_omega(detail::parse_number(row[f], source, line, table.header[f]), axes.frequency, where));
    heading.push_back(detail::parse_number(row[h], source, line, table.header[h]) * axes.heading_scale);
    const double amplitude = detail::parse_number(row[a], source, line, table.header[a]);
    if (!(amplitude >= 0.0)) check::fail(where + " amplitude", axes.amplitude_unit, ">= 0", amplitude);
    const double phase = detail::parse_number(row[p], source, line, table.header[p]) * axes.phase_scale;
    value.push_back(std::polar(amplitude, conjugate ? -phase : phase));
  }
  return grid_from_points(std::move(omega), std::move(heading), std::move(value), source,
                          table_options(table.metadata, options), metadata(table.metadata, "name", "response"),
                          axes.amplitude_unit);
}

std::shared_ptr<const response::TabulatedTransferFunction> parse_rao_json(std::string_view text, std::string_view source,
                                                                           const RaoReadOptions& options) {
  nlohmann::json j = detail::parse_json_object(text, source, "a transfer function");
  auto fail = [&](const std::string& what) { throw InvalidArgument(std::string(source) + ": " + what + " (docs/file_formats.md)"); };
  if (!j.contains("units") || !j["units"].is_object())
    fail("the object 'units' is missing: every quantity must carry its unit");
  const auto& units = j["units"];
  auto unit_of = [&](const char* key) -> std::optional<std::string> {
    if (!units.contains(key)) return std::nullopt;
    if (!units[key].is_string()) fail(std::string("units.") + key + " must be a string");
    return units[key].get<std::string>();
  };
  auto numbers = [&](const nlohmann::json& v, const std::string& what) {
    std::vector<double> out = detail::json_numbers(v, what, source);
    check::all_finite(out, what, "-");
    return out;
  };
  std::string axis_name;
  for (const char* key : {"omega", "period", "frequency"})
    if (j.contains(key)) axis_name = key;
  if (axis_name.empty()) fail("one of 'omega' [rad/s], 'period' [s] or 'frequency' [Hz] is needed");
  const FrequencyAxis axis = frequency_axis(axis_name, unit_of(axis_name.c_str()), source);
  const double heading_scale = angle_scale("heading", unit_of("heading"), source);
  const double phase_scale = angle_scale("phase", unit_of("phase"), source);
  const auto amplitude_unit = unit_of("amplitude");
  if (!amplitude_unit || amplitude_unit->empty())
    unit_error(source, "amplitude", "units.amplitude, e.g. \"m/m\"", "");
  for (const char* key : {"heading", "amplitude", "phase"})
    if (!j.contains(key)) fail(std::string("'") + key + "' is missing");
  const auto frequencies = numbers(j[axis_name], axis_name);
  const auto headings = numbers(j["heading"], "heading");
  const auto& amp = j["amplitude"];
  const auto& ph = j["phase"];
  if (!amp.is_array() || amp.size() != frequencies.size() || !ph.is_array() || ph.size() != frequencies.size())
    fail("'amplitude' and 'phase' must be arrays [frequency][heading] with one row per frequency (" +
         std::to_string(frequencies.size()) + ")");
  std::map<std::string, std::string> meta;
  for (const char* key : {"name", "symmetry", "interpolation", "outside", "time_convention"})
    if (j.contains(key)) {
      if (!j[key].is_string()) fail(std::string("'") + key + "' must be a string");
      meta[key] = j[key].get<std::string>();
    }
  const bool conjugate = plus_i_omega_t(metadata(meta, "time_convention", ""), source);
  std::vector<double> omega, heading;
  std::vector<complex> value;
  for (std::size_t i = 0; i < frequencies.size(); ++i) {
    const auto a_row = numbers(amp[i], "amplitude[" + std::to_string(i) + "]");
    const auto p_row = numbers(ph[i], "phase[" + std::to_string(i) + "]");
    if (a_row.size() != headings.size() || p_row.size() != headings.size())
      fail("row " + std::to_string(i) + " of 'amplitude' or 'phase' must have one value per heading (" +
           std::to_string(headings.size()) + ")");
    const double w = to_omega(frequencies[i], axis, std::string(source) + " " + axis_name + "[" + std::to_string(i) + "]:");
    for (std::size_t k = 0; k < headings.size(); ++k) {
      if (!(a_row[k] >= 0.0)) check::fail("amplitude[" + std::to_string(i) + "][" + std::to_string(k) + "]", *amplitude_unit, ">= 0", a_row[k]);
      omega.push_back(w);
      heading.push_back(headings[k] * heading_scale);
      value.push_back(std::polar(a_row[k], (conjugate ? -1.0 : 1.0) * p_row[k] * phase_scale));
    }
  }
  return grid_from_points(std::move(omega), std::move(heading), std::move(value), source, table_options(meta, options),
                          metadata(meta, "name", "response"), *amplitude_unit);
}

std::shared_ptr<const response::TabulatedTransferFunction> read_rao(const std::filesystem::path& path,
                                                                     const RaoReadOptions& options) {
  const std::string text = detail::read_text_file(path);
  const std::string extension = lower(path.extension().string());
  if (extension == ".json") return parse_rao_json(text, path.string(), options);
  if (extension == ".csv") return parse_rao_csv(text, path.string(), options);
  throw InvalidArgument("transfer-function file '" + path.string() + "' must end in .csv or .json");
}

std::string format_rao_csv(const response::TabulatedTransferFunction& rao, std::string_view comment) {
  std::string out = "# nami transfer function (docs/file_formats.md)\n";
  if (!comment.empty()) {
    std::size_t begin = 0;
    while (begin < comment.size()) {
      const auto end = std::min(comment.find('\n', begin), comment.size());
      out += "# " + std::string(comment.substr(begin, end - begin)) + "\n";
      begin = end + 1;
    }
  }
  out += "# name: " + rao.name() + "\n";
  out += "# symmetry: " + std::string(response::to_string(rao.options().symmetry)) + "\n";
  out += "# interpolation: " + std::string(response::to_string(rao.options().interpolation)) + "\n";
  out += "# outside: " + std::string(response::to_string(rao.options().outside)) + "\n";
  out += "# time_convention: exp(-i omega t)\n";
  out += "omega [rad/s],heading [deg],amplitude [" + rao.unit() + "],phase [deg]\n";
  const auto& w = rao.omega();
  const auto& b = rao.headings();
  for (std::size_t i = 0; i < w.size(); ++i)
    for (std::size_t k = 0; k < b.size(); ++k) {
      const complex h = rao.values()[i * b.size() + k];
      out += check::format_number(w[i]) + "," + check::format_number(b[k] * rad_to_deg) + "," +
             check::format_number(std::abs(h)) + "," + check::format_number(std::arg(h) * rad_to_deg) + "\n";
    }
  return out;
}

}  // namespace nami::io
