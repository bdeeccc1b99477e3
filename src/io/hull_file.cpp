// The hull-loading path of `nami ship ... --hull FILE [--hull-format]` and nami.ship.read_hull: one reader per format.
#include "nami/io/hull_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "nami/io/section_offsets.hpp"

namespace nami::io {

namespace hull_file {

std::string lower_extension(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// PDStrip's first record is `ns sym T`: an integer, a Fortran logical and a number.
bool looks_like_pdstrip(std::string_view text) {
  std::istringstream in{std::string(text)};
  std::string line;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    std::string ns, sym, draft;
    if (!(fields >> ns)) continue;  // blank line
    if (!(fields >> sym >> draft)) return false;
    const bool integer = !ns.empty() && std::all_of(ns.begin(), ns.end(), [](unsigned char c) { return std::isdigit(c); });
    const std::size_t at = sym[0] == '.' ? 1 : 0;
    const char l = at < sym.size() ? static_cast<char>(std::tolower(static_cast<unsigned char>(sym[at]))) : '\0';
    return integer && (l == 't' || l == 'f');
  }
  return false;
}

}  // namespace hull_file

std::string_view to_string(HullFormat format) {
  switch (format) {
    case HullFormat::automatic: return "auto";
    case HullFormat::offsets_csv: return "csv";
    case HullFormat::pdstrip: return "pdstrip";
    case HullFormat::ghs: return "ghs";
  }
  return "auto";
}

HullFormat hull_format_from_string(std::string_view name) {
  for (HullFormat f : {HullFormat::automatic, HullFormat::offsets_csv, HullFormat::pdstrip, HullFormat::ghs})
    if (name == to_string(f)) return f;
  check::fail("hull format", "-", "auto, csv, pdstrip or ghs", name);
  return HullFormat::automatic;
}

HullFormat detect_hull_format(const std::filesystem::path& path, std::string_view text) {
  using namespace hull_file;
  const std::string e = lower_extension(path);
  if (e == ".csv") return HullFormat::offsets_csv;
  if (e == ".gf") return HullFormat::ghs;
  if (looks_like_pdstrip(text)) return HullFormat::pdstrip;
  throw InvalidArgument(path.string() + ": cannot tell the hull file's format (not .csv or .gf, and the first record is not PDStrip's "
                                        "`ns sym T`): give the hull format (--hull-format csv|pdstrip|ghs)");
}

HullFile read_hull_file(const std::filesystem::path& path, const HullFileOptions& options) {
  std::ifstream file(path);
  if (!file) throw IoError(path.string() + ": cannot open the hull file");
  std::stringstream ss;
  ss << file.rdbuf();
  const std::string text = ss.str();
  const HullFormat format = options.format == HullFormat::automatic ? detect_hull_format(path, text) : options.format;
  if (format != HullFormat::ghs && !options.component.empty())
    throw InvalidArgument("the hull's component (`" + options.component + "`) applies only to GHS geometry files, not to " + std::string(to_string(format)));
  switch (format) {
    case HullFormat::pdstrip: return parse_pdstrip_geometry(text, path.string(), options.waterline_z);
    case HullFormat::ghs: return parse_ghs_geometry(text, path.string(), options.waterline_z, options.component);
    default: break;
  }
  if (!std::isnan(options.waterline_z))
    check::fail("waterline_z (the CSV offsets table has its waterline at z = 0)", "m", "not given", options.waterline_z);
  HullFile out;
  out.hull = parse_hull_offsets(text, path.string());
  out.format = HullFormat::offsets_csv;
  out.description = path.string();
  return out;
}

}  // namespace nami::io
