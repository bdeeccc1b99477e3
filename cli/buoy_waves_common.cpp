#include "buoy_waves_common.hpp"

#include <cmath>
#include <complex>

#include "nami/core/constants.hpp"

namespace nami::cli {

Environment record_environment(const io::RecordFile& record, const std::optional<double>& depth,
                               const std::optional<double>& g) {
  Environment env;
  if (record.metadata.count("g_m_s2")) env.g = record.number("g_m_s2");
  if (record.metadata.count("rho_kg_m3")) env.rho = record.number("rho_kg_m3");
  if (record.metadata.count("depth_m")) env.depth = record.number("depth_m");
  if (depth) env.depth = *depth;
  if (g) env.g = *g;
  env.validate();
  return env;
}

nlohmann::json to_json(const buoy::BuoyMotionModel& m) {
  return {{"natural_period_s", m.natural_period},
          {"damping_1_s", m.damping},
          {"added_mass_ratio", m.added_mass_ratio},
          {"draft_m", m.draft},
          {"damping_ratio", m.damping_ratio()}};
}

nlohmann::json response_table(const buoy::BuoyMotionModel& m, const Environment& env, const std::vector<double>& periods,
                              bool pitch) {
  nlohmann::json gain = nlohmann::json::array(), phase = nlohmann::json::array(), paper = nlohmann::json::array();
  for (double t : periods) {
    const double omega = two_pi / t;
    const std::complex<double> r = pitch ? buoy::pitch_response(m, omega, env) : buoy::heave_response(m, omega, env);
    gain.push_back(std::abs(r));
    phase.push_back(std::arg(r) * rad_to_deg);
    paper.push_back(-std::arg(r) * rad_to_deg);
  }
  return {{"mode", pitch ? "pitch (tilt per unit slope, eqs. 49-50)" : "heave (per unit elevation, eq. 45)"},
          {"period_s", periods},
          {"gain", gain},
          {"phase_deg", phase},
          {"paper_phase_deg", paper},
          {"conventions",
           "phase_deg: arg R in nami's x = Re{X e^{-i omega t}}; paper_phase_deg: the paper's eps = Arg(H/2a) "
           "(e^{+i omega t}, a lead when > 0)"}};
}

}  // namespace nami::cli
