// Each subcommand file registers itself on the root app and returns what to run when selected.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace nami::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

void add_spectrum_command(CLI::App& root, std::vector<Command>& commands);
void add_report_command(CLI::App& root, std::vector<Command>& commands);
void add_hydro_command(CLI::App& root, std::vector<Command>& commands);
void add_run_command(CLI::App& root, std::vector<Command>& commands);
void add_hydrostatics_command(CLI::App& root, std::vector<Command>& commands);
void add_froude_command(CLI::App& root, std::vector<Command>& commands);
void add_model_test_command(CLI::App& root, std::vector<Command>& commands);

}  // namespace nami::cli
