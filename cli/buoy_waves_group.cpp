// The `nami buoy` group for the individual-wave, free-decay, response and simulation commands.
// Temporary: at merge these four commands join the buoy group of cli/buoy_command.cpp (one call each)
// and this file goes.
#include "command.hpp"

namespace nami::cli {

void add_buoy_waves_group(CLI::App& root, std::vector<Command>& commands) {
  auto* buoy = root.add_subcommand("buoy", "Directional wave-buoy analysis and simulation");
  buoy->require_subcommand(1);
  add_buoy_waves_command(*buoy, commands);
  add_buoy_decay_command(*buoy, commands);
  add_buoy_response_command(*buoy, commands);
  add_buoy_simulate_command(*buoy, commands);
}

}  // namespace nami::cli
