#include "nami/io/record_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "nami/core/check.hpp"
#include "nami/core/error.hpp"

namespace nami::io {

namespace {

std::string trim(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return std::string(s.substr(a, b - a + 1));
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

[[noreturn]] void fail(const std::string& source, int line, const std::string& message) {
  throw InvalidArgument(source + ":" + std::to_string(line) + ": " + message);
}

}  // namespace

const RecordColumn* Record::find(std::string_view name) const {
  for (const auto& c : columns)
    if (c.name == name) return &c;
  return nullptr;
}

Record parse_record_csv(std::string_view text, const std::string& source) {
  Record record;
  record.source = source;
  std::stringstream in{std::string(text)};
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      const auto body = t.substr(1);
      const auto eq = body.find_first_of("=:");
      if (eq != std::string::npos) record.metadata[trim(body.substr(0, eq))] = trim(body.substr(eq + 1));
      continue;
    }
    const auto fields = split(t);
    if (!header) {
      for (const auto& h : fields) {
        // The longest unit suffix that follows an underscore: "drift_n_per_m2" is n_per_m2, not m2.
        const units::Unit* best = nullptr;
        for (const auto& u : units::all_units()) {
          if (u.suffix.empty() || h.size() <= u.suffix.size() + 1) continue;
          if (h.compare(h.size() - u.suffix.size(), u.suffix.size(), u.suffix) == 0 &&
              h[h.size() - u.suffix.size() - 1] == '_' && (!best || u.suffix.size() > best->suffix.size()))
            best = &u;
        }
        if (!best)
          fail(source, number, "column '" + h + "' has no unit suffix: write it as " + h + "_<unit> (" + h +
                                   "_m, " + h + "_cm, " + h + "_deg, " + h + "_n, " + h + "_gf, ...)");
        RecordColumn column;
        column.header = h;
        column.name = h.substr(0, h.size() - best->suffix.size() - 1);
        column.unit = best;
        for (const auto& other : record.columns)
          if (other.name == column.name) fail(source, number, "column '" + column.name + "' appears twice");
        record.columns.push_back(column);
      }
      header = true;
      continue;
    }
    if (fields.size() != record.columns.size())
      fail(source, number, "row has " + std::to_string(fields.size()) + " values, the header " +
                               std::to_string(record.columns.size()) + " columns");
    for (std::size_t i = 0; i < fields.size(); ++i) {
      double value = 0.0;
      const auto& f = fields[i];
      const char* begin = f.data() + (!f.empty() && f[0] == '+' ? 1 : 0);
      const auto result = std::from_chars(begin, f.data() + f.size(), value);
      if (f.empty() || result.ec != std::errc() || result.ptr != f.data() + f.size() || !std::isfinite(value))
        fail(source, number, "column " + record.columns[i].header + ": '" + f + "' is not a finite number");
      record.columns[i].values.push_back(value * record.columns[i].unit->to_si);
    }
  }
  if (!header) throw InvalidArgument(source + ": no header line (column names with unit suffixes)");
  return record;
}

Record read_record_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read record " + path.string());
  std::stringstream text;
  text << in.rdbuf();
  return parse_record_csv(text.str(), path.string());
}

}  // namespace nami::io
