// nami run: the main job. Runs a case file (or the built-in semi-submersible of Nagasaki 1982) through its
// stages and writes the results folder atomically: summary.md (read it first), results.json, CSV files
// and plots.
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "nami/workflow/case_file.hpp"
#include "nami/workflow/run.hpp"
#include "plot.hpp"

namespace nami::cli {

namespace run_command {

struct Options {
  std::string case_file, out;
  bool no_plots = false, check_only = false, show_builtin = false, force = false;
};

void render(const workflow::Figure& figure, const std::filesystem::path& png) {
  std::vector<Panel> panels;
  for (const auto& p : figure.panels) {
    Panel panel{p.title, p.x_label, p.y_label, {}, false, p.log_y};
    for (const auto& s : p.series) panel.series.push_back({s.title, s.x, s.y, false});
    panels.push_back(panel);
  }
  write_png(png, panels, 1, 900, 420, figure.title);
}

int run(const Options& o) {
  if (o.show_builtin) {
    std::cout << workflow::builtin_case_text();
    return 0;
  }
  workflow::Case c = o.case_file.empty() ? workflow::builtin_case() : workflow::read_case_file(o.case_file);
  if (o.no_plots) c.outputs.plots = false;
  workflow::RunOptions options;
  options.out = o.out;
  options.force = o.force;
  if (o.check_only) {
    workflow::validate_run(c, options);  // the same checks as the run, before it computes
    std::cout << fmt::format("{}: case '{}' is valid: {} boxes, {} cylinders, {} weight groups, {} tanks, {} headings, "
                             "{} regular-wave periods, {} sea states\n",
                             c.source, c.name, c.structure.body.boxes.size(), c.structure.body.cylinders.size(),
                             c.structure.weights.size(), c.structure.tanks.size(), c.seas.headings.size(),
                             c.seas.regular_periods.size(), c.seas.sea_states.size());
    return 0;
  }
  if (c.outputs.plots) options.render = render;
  const auto report = workflow::run_case(c, options);
  for (const auto& w : report.warnings) std::cerr << "nami: warning: " << w << "\n";
  std::cout << fmt::format("{}: results in {}/ (read summary.md first)\n", c.name, report.folder.string());
  for (const auto& s : report.stages) std::cout << fmt::format("  done     {}\n", s.title);
  for (const auto& [title, reason] : report.skipped) std::cout << fmt::format("  skipped  {}: {}\n", title, reason);
  return 0;
}

}  // namespace run_command

void add_run_command(CLI::App& root, std::vector<Command>& commands) {
  using namespace run_command;
  auto o = std::make_shared<Options>();
  auto* app = root.add_subcommand(
      "run",
      "Run a case file (docs/case_files.md): validates it, then writes the results folder (summary.md, report.html: the "
      "summary with its plots in one page, results.json, results.nc, CSV, plots) atomically. Without a case: the built-in default case, Nagasaki's (1982) "
      "semi-submersible at full scale (examples/semisub.toml). Stages: (1) hydrostatics: displacement, KB, KG, BM, GM "
      "about both axes, natural periods; (2) hydrodynamics: RAOs (surge/sway, heave, pitch/roll per unit wave "
      "amplitude, m/m and rad/m, with phases) and mean drift coefficients over the regular-wave periods [s] at the "
      "case's headings, from the provider [hydrodynamics] method names: bem (the 3-D panel method, the built-in case's; "
      "the strip results beside it), strip (the 2-D region-matching solver through the loaded width l [m], Nagasaki "
      "1982), import (a capytaine NetCDF) or wamit (WAMIT output files); (3) slow drift: with a mooring, from the case's drift tables or the hydrodynamics stage's; "
      "(4) statistics: significant, 1/10 and expected-maximum amplitudes [m, rad] and mean drift force [N] in each "
      "sea state (long- or short-crested), long-term exceedance over a scatter diagram.");
  app->add_option("case", o->case_file, "case file (TOML); none: the built-in semi-submersible");
  app->add_option("--out", o->out,
                  "results folder (default: the case's outputs.directory); an existing one is replaced only if nami wrote "
                  "it (it holds the marker file .nami-results)");
  app->add_flag("--force", o->force, "replace an existing --out file or folder even if nami did not write it");
  app->add_flag("--no-plots", o->no_plots, "do not render plots (no gnuplot needed)");
  app->add_flag("--check", o->check_only, "only validate the case (every check the run makes, the results folder included) and print what it contains");
  app->add_flag("--show-builtin", o->show_builtin, "print the built-in case file (a template for your own) and exit");
  commands.push_back({app, [o]() { return run(*o); }});
}

}  // namespace nami::cli
