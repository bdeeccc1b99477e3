// Helpers shared by the buoy subcommands of the individual-wave, free-decay, response and simulate
// commands (buoy_waves_command.cpp, buoy_decay_command.cpp, buoy_response_command.cpp,
// buoy_simulate_command.cpp): the environment of a record and its JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "nami/buoy/buoy_response.hpp"
#include "nami/core/environment.hpp"
#include "nami/io/record_csv.hpp"

namespace nami::cli {

/// g, rho and depth: from the flags when given, else from the record's metadata (g_m_s2, rho_kg_m3,
/// depth_m), else nami's defaults (deep water).
Environment record_environment(const io::RecordFile& record, const std::optional<double>& depth,
                               const std::optional<double>& g);

/// A motion model as JSON with units.
nlohmann::json to_json(const buoy::BuoyMotionModel& model);

/// The response of a model at periods [s] as JSON: gain, nami phase (e^{-i omega t}) and the paper's.
nlohmann::json response_table(const buoy::BuoyMotionModel& model, const Environment& environment,
                              const std::vector<double>& periods, bool pitch);

}  // namespace nami::cli
