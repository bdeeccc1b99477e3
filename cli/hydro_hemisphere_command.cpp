// nami hydro hemisphere: the floating hemisphere in deep water by multipoles (Havelock 1955, Hulme 1982;
// docs/theory/hemisphere_multipole.md), the panel method's reference: heave and surge added mass and damping in
// Hulme's non-dimensional form on a list of K a.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command.hpp"
#include "nami/bem/hemisphere_multipole.hpp"
#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "nami/core/grid.hpp"
#include "output.hpp"

namespace nami::cli {
namespace hydro_hemisphere_command {

struct HemisphereOptions {
  std::string ka, mode = "both", format = "text", output;
  int multipoles = 32;
};

// "start:stop:step" (nami::parse_grid) or a comma list in which "inf" is the phi = 0 limit
std::vector<double> parse_ka(const std::string& text) {
  if (text.find(':') != std::string::npos) return parse_grid(text, "--ka", "-");
  std::vector<double> out;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find(',', begin), text.size());
    const std::string token = text.substr(begin, end - begin);
    if (token == "inf") {
      out.push_back(std::numeric_limits<double>::infinity());
    } else {
      std::size_t used = 0;
      double value = std::numeric_limits<double>::quiet_NaN();
      try {
        value = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != token.size()) check::fail("--ka", "-", "numbers (or inf) separated by commas, or start:stop:step", token);
      out.push_back(value);
    }
    begin = end + 1;
  }
  return out;
}

int run_hemisphere(const HemisphereOptions& o) {
  if (o.format != "text" && o.format != "csv" && o.format != "json")
    throw InvalidArgument("--format must be text, csv or json, got '" + o.format + "'");
  std::vector<bem::HemisphereMode> modes;
  if (o.mode == "both")
    modes = {bem::HemisphereMode::heave, bem::HemisphereMode::surge};
  else
    modes = {bem::hemisphere_mode_from_string(o.mode)};
  const std::vector<double> kas = parse_ka(o.ka);
  struct Row {
    double ka;
    bem::HemisphereMode mode;
    bem::HemisphereMultipoleResult r;
  };
  std::vector<Row> rows;
  for (double ka : kas)
    for (auto mode : modes) rows.push_back({ka, mode, bem::hemisphere_multipole(ka, mode, o.multipoles)});
  std::string text;
  if (o.format == "json") {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& row : rows)
      j.push_back({{"ka", std::isinf(row.ka) ? nlohmann::json("inf") : nlohmann::json(row.ka)},
                   {"mode", std::string(bem::to_string(row.mode))},
                   {"added_mass", row.r.added_mass},
                   {"damping", row.r.damping},
                   {"damping_far_field", row.r.damping_far_field},
                   {"residual", row.r.residual},
                   {"multipoles", row.r.multipoles}});
    text = nlohmann::json{{"units", {{"ka", "K a = omega^2 a / g [-]"}, {"added_mass", "A / (rho (2/3) pi a^3) [-]"},
                                     {"damping", "B / (rho (2/3) pi a^3 omega) [-]"}}},
                          {"rows", j}}
               .dump(1) +
           "\n";
  } else {
    const bool csv = o.format == "csv";
    text = fmt::format("# nami hydro hemisphere: multipoles N = {} (Havelock 1955, Hulme 1982); A / (rho (2/3) pi a^3), "
                       "B / (rho (2/3) pi a^3 omega) [-] against K a = omega^2 a / g [-]\n",
                       o.multipoles);
    text += csv ? "ka,mode,added_mass,damping,damping_far_field,residual\n"
                : fmt::format("{:>8} {:>6} {:>10} {:>10} {:>12} {:>9}\n", "K a", "mode", "A/(rho V)", "B/(rhoVw)", "B far field", "residual");
    for (const auto& row : rows) {
      const std::string ka = check::format_number(row.ka);
      text += csv ? fmt::format("{},{},{},{},{},{}\n", ka, bem::to_string(row.mode), row.r.added_mass, row.r.damping, row.r.damping_far_field,
                                row.r.residual)
                  : fmt::format("{:>8} {:>6} {:10.6f} {:10.6f} {:12.6f} {:9.1e}\n", ka, bem::to_string(row.mode), row.r.added_mass,
                                row.r.damping, row.r.damping_far_field, row.r.residual);
    }
  }
  emit(text, o.output);
  return 0;
}

}  // namespace hydro_hemisphere_command

void add_hydro_hemisphere_command(CLI::App& hydro, std::vector<Command>& commands) {
  using namespace hydro_hemisphere_command;
  auto o = std::make_shared<HemisphereOptions>();
  auto* app = hydro.add_subcommand(
      "hemisphere",
      "The floating hemisphere (radius a, centre on the free surface) heaving and surging in deep water by the multipole "
      "method of Havelock (1955) and Hulme (1982), the panel method's reference: added mass A / (rho (2/3) pi a^3) and "
      "damping B / (rho (2/3) pi a^3 omega) [-], from the body pressure and from the radiated wave's energy flux.");
  app->add_option("--ka", o->ka, "K a = omega^2 a / g [-], in [0, 20] or inf: a,b,c or start:stop:step (0: rigid lid; inf: phi = 0 on z = 0)")
      ->required();
  app->add_option("--mode", o->mode, "heave | surge | both")->capture_default_str();
  app->add_option("--multipoles", o->multipoles, "wave-free multipoles N [-], 1..100 (surge at K a = inf needs 100 for 4 digits)")->capture_default_str();
  app->add_option("--format", o->format, "text | csv | json")->capture_default_str();
  app->add_option("-o,--output", o->output, "write to this file (atomically) instead of stdout");
  commands.push_back({app, [o]() { return run_hemisphere(*o); }});
}

}  // namespace nami::cli
