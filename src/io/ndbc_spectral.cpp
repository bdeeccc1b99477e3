#include "nami/io/ndbc_spectral.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "io/detail/text_table.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/error.hpp"

namespace nami::io {

namespace {

[[noreturn]] void malformed(const std::filesystem::path& path, std::size_t line, const std::string& what) {
  throw IoError("NDBC file " + path.string() + " line " + std::to_string(line) + ": " + what);
}

// A frequency or other plain number.
double parse_number(const std::string& token, const std::filesystem::path& path, std::size_t line) {
  const auto v = detail::to_number(token);
  if (!v || !std::isfinite(*v)) malformed(path, line, "'" + token + "' is not a number");
  return *v;
}

// A data value: NaN when missing ("MM", 999, 999.0, 999.00).
double parse_value(const std::string& token, const std::filesystem::path& path, std::size_t line) {
  const auto field = detail::ndbc_field(token, 999.0);
  if (field.kind == detail::NdbcField::malformed) malformed(path, line, "'" + token + "' is not a number");
  return field.number;
}

NdbcQuantity quantity_from_name(const std::filesystem::path& path) {
  const std::string name = path.filename().string(), ext = path.extension().string();
  if (ext == ".data_spec" || ext == ".swden") return NdbcQuantity::energy;
  if (ext == ".swdir") return NdbcQuantity::alpha1;
  if (ext == ".swdir2") return NdbcQuantity::alpha2;
  if (ext == ".swr1") return NdbcQuantity::r1;
  if (ext == ".swr2") return NdbcQuantity::r2;
  // Historical: 5-character station id followed by the file letter.
  if (name.size() > 5) {
    switch (name[5]) {
      case 'w': return NdbcQuantity::energy;
      case 'd': return NdbcQuantity::alpha1;
      case 'i': return NdbcQuantity::alpha2;
      case 'j': return NdbcQuantity::r1;
      case 'k': return NdbcQuantity::r2;
      default: break;
    }
  }
  throw IoError("cannot tell the NDBC quantity of " + path.string() +
                " from its name (.data_spec, .swdir, .swdir2, .swr1, .swr2, or <station>{w,d,i,j,k}<year>.txt); give it");
}

std::string iso_time(const std::vector<std::string>& t, bool minutes, const std::filesystem::path& path, std::size_t line) {
  for (std::size_t i = 0; i < (minutes ? 5u : 4u); ++i)
    for (char c : t[i])
      if (c < '0' || c > '9') malformed(path, line, "bad date field '" + t[i] + "'");
  std::string year = t[0].size() == 2 ? "19" + t[0] : t[0];
  return year + "-" + t[1] + "-" + t[2] + "T" + t[3] + ":" + (minutes ? t[4] : std::string("00")) + "Z";
}

}  // namespace

std::string_view to_string(NdbcQuantity q) {
  switch (q) {
    case NdbcQuantity::energy: return "energy";
    case NdbcQuantity::alpha1: return "alpha1";
    case NdbcQuantity::alpha2: return "alpha2";
    case NdbcQuantity::r1: return "r1";
    case NdbcQuantity::r2: return "r2";
  }
  return "unknown";
}

NdbcSpectralFile read_ndbc_spectral(const std::filesystem::path& path, std::optional<NdbcQuantity> quantity) {
  NdbcSpectralFile f;
  f.quantity = quantity ? *quantity : quantity_from_name(path);
  std::istringstream in(detail::read_text_file(path, "NDBC file"));
  std::string line;
  std::size_t number = 0;
  bool header_seen = false, minutes = true, real_time = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto tokens = detail::whitespace_tokens(line);
    if (tokens.empty()) continue;
    const bool header = tokens[0][0] == '#' || tokens[0] == "YYYY" || tokens[0] == "YY";
    if (header) {
      if (header_seen && !f.frequency.empty()) continue;  // a second header line (units)
      header_seen = true;
      real_time = line.find("(freq_1)") != std::string::npos;
      const auto names = detail::ndbc_header_tokens(line);
      minutes = std::find(names.begin(), names.end(), "mm") != names.end();
      if (!real_time) {
        for (std::size_t i = minutes ? 5 : 4; i < names.size(); ++i) f.frequency.push_back(parse_number(names[i], path, number));
        if (f.frequency.empty()) malformed(path, number, "the header lists no frequencies");
      }
      continue;
    }
    if (!header_seen) malformed(path, number, "data before the header line");
    const std::size_t date_fields = minutes ? 5 : 4;
    if (tokens.size() <= date_fields) malformed(path, number, "truncated row (" + std::to_string(tokens.size()) + " fields)");
    f.times.push_back(iso_time(tokens, minutes, path, number));
    std::vector<double> row;
    std::size_t i = date_fields;
    if (real_time) {
      if (f.quantity == NdbcQuantity::energy) {
        f.separation_frequency.push_back(parse_value(tokens[i], path, number));
        ++i;
      }
      std::vector<double> freq;
      for (; i + 1 < tokens.size(); i += 2) {
        const double v = parse_value(tokens[i], path, number);
        const std::string& fr = tokens[i + 1];
        if (fr.size() < 3 || fr.front() != '(' || fr.back() != ')') malformed(path, number, "expected '(frequency)', got '" + fr + "'");
        freq.push_back(parse_number(fr.substr(1, fr.size() - 2), path, number));
        row.push_back(v);
      }
      if (i != tokens.size()) malformed(path, number, "a value without its frequency (truncated row)");
      if (f.frequency.empty()) f.frequency = freq;
      else if (freq.size() != f.frequency.size())
        malformed(path, number, std::to_string(freq.size()) + " bands, the first row has " + std::to_string(f.frequency.size()));
    } else {
      for (; i < tokens.size(); ++i) row.push_back(parse_value(tokens[i], path, number));
      if (row.size() != f.frequency.size())
        malformed(path, number, std::to_string(row.size()) + " values for " + std::to_string(f.frequency.size()) + " frequencies");
      // Historical r1, r2 are stored x 100 (NDBC measurement descriptions).
      if (f.quantity == NdbcQuantity::r1 || f.quantity == NdbcQuantity::r2)
        for (double& v : row) v /= 100.0;
    }
    f.values.push_back(std::move(row));
  }
  if (!header_seen) throw IoError("NDBC file " + path.string() + " has no header line");
  if (f.values.empty()) throw IoError("NDBC file " + path.string() + " has no data rows");
  f.historical = !real_time;
  return f;
}

NdbcDirectionalSpectra combine_ndbc(const NdbcSpectralFile& e, const NdbcSpectralFile& a1, const NdbcSpectralFile& a2,
                                    const NdbcSpectralFile& r1, const NdbcSpectralFile& r2) {
  const NdbcSpectralFile* files[] = {&e, &a1, &a2, &r1, &r2};
  const NdbcQuantity expected[] = {NdbcQuantity::energy, NdbcQuantity::alpha1, NdbcQuantity::alpha2, NdbcQuantity::r1,
                                   NdbcQuantity::r2};
  for (int k = 0; k < 5; ++k) {
    if (files[k]->quantity != expected[k])
      throw InvalidArgument("combine_ndbc: file " + std::to_string(k + 1) + " must hold " +
                            std::string(to_string(expected[k])) + ", got " + std::string(to_string(files[k]->quantity)));
    if (files[k]->frequency.size() != e.frequency.size())
      throw InvalidArgument("combine_ndbc: the files have different frequency bands");
    for (std::size_t b = 0; b < e.frequency.size(); ++b)
      if (std::abs(files[k]->frequency[b] - e.frequency[b]) > 1e-6)
        throw InvalidArgument("combine_ndbc: the files have different frequency bands");
  }
  std::map<std::string, std::size_t> index[5];
  for (int k = 0; k < 5; ++k)
    for (std::size_t t = 0; t < files[k]->times.size(); ++t) index[k][files[k]->times[t]] = t;
  NdbcDirectionalSpectra out;
  out.frequency = e.frequency;
  for (std::size_t t = 0; t < e.times.size(); ++t) {
    const std::string& time = e.times[t];
    std::size_t row[5];
    bool everywhere = true;
    for (int k = 0; k < 5; ++k) {
      const auto it = index[k].find(time);
      if (it == index[k].end()) everywhere = false;
      else row[k] = it->second;
    }
    if (!everywhere) continue;
    out.times.push_back(time);
    std::vector<double> energy;
    std::vector<buoy::NdbcParameters> params;
    std::vector<buoy::FourierCoefficients> coefs;
    std::vector<bool> valid;
    for (std::size_t b = 0; b < e.frequency.size(); ++b) {
      buoy::NdbcParameters p{r1.values[row[3]][b], r2.values[row[4]][b], a1.values[row[1]][b] * deg_to_rad,
                             a2.values[row[2]][b] * deg_to_rad};
      const double s = e.values[row[0]][b];
      const bool ok = std::isfinite(s) && std::isfinite(p.r1) && std::isfinite(p.r2) && std::isfinite(p.alpha1) &&
                      std::isfinite(p.alpha2) && p.r1 >= 0.0 && p.r1 <= 1.0 && p.r2 >= 0.0 && p.r2 <= 1.0;
      energy.push_back(std::isfinite(s) ? s : 0.0);
      params.push_back(p);
      coefs.push_back(ok ? buoy::from_ndbc(p) : buoy::FourierCoefficients{});
      valid.push_back(ok);
    }
    out.energy.push_back(std::move(energy));
    out.parameters.push_back(std::move(params));
    out.coefficients.push_back(std::move(coefs));
    out.valid.push_back(std::move(valid));
  }
  return out;
}

}  // namespace nami::io
