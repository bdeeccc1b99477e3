#include "nami/simulate/buoy_records.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include "nami/simulate/random.hpp"

#include "nami/buoy/buoy_records.hpp"
#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/direction.hpp"
#include "nami/waves/pressure_transfer.hpp"

namespace nami::simulate {

namespace {

using complex = std::complex<double>;

// A sensor whose transfer function is multiplied by the response R(omega) of the buoy carrying it.
using Response = std::complex<double> (*)(const buoy::BuoyMotionModel&, double, const Environment&);
Sensor through(Sensor sensor, const std::optional<buoy::BuoyMotionModel>& model, Response response,
               const Environment& env) {
  if (!model) return sensor;
  const buoy::BuoyMotionModel m = *model;
  auto inner = sensor.transfer;
  sensor.transfer = [inner, m, response, env](double omega, double k, double th) {
    return inner(omega, k, th) * response(m, omega, env);
  };
  return sensor;
}

// -p'/(rho g) of the hung sensor at z = Z - D: Z - K_p(-D) eta, Z = R_heave eta.
Sensor pressure_head(const Environment& env, double hang_depth, const std::optional<buoy::BuoyMotionModel>& heave) {
  const double h = env.depth;
  std::optional<buoy::BuoyMotionModel> m = heave;
  return {"pressure_head", "m", 0.0, 0.0, [=](double omega, double k, double) {
            const complex z = m ? buoy::heave_response(*m, omega, env) : complex(1.0, 0.0);
            return z - waves::pressure_response_factor(k, h, -hang_depth);
          }};
}

InstrumentChannel make_channel(std::string name, std::string unit, std::string quantity, double x, double y, double z) {
  InstrumentChannel c;
  c.name = std::move(name);
  c.unit = std::move(unit);
  c.quantity = std::move(quantity);
  c.x = x;
  c.y = y;
  c.z = z;
  return c;
}

}  // namespace

std::string_view to_string(Instrument i) {
  switch (i) {
    case Instrument::pressure_gimbal: return "pressure-gimbal";
    case Instrument::pitch_roll: return "pitch-roll";
    case Instrument::displacement: return "displacement";
    case Instrument::pressure_array: return "pressure-array";
    case Instrument::puv: return "puv";
  }
  return "pressure-gimbal";
}

Instrument instrument_from_string(std::string_view text) {
  std::string key(text);
  for (char& c : key) c = c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (key == "pressure-gimbal" || key == "gimbal") return Instrument::pressure_gimbal;
  if (key == "pitch-roll") return Instrument::pitch_roll;
  if (key == "displacement" || key == "datawell") return Instrument::displacement;
  if (key == "pressure-array" || key == "array") return Instrument::pressure_array;
  if (key == "puv") return Instrument::puv;
  check::fail("instrument", "-", "pressure-gimbal, pitch-roll, displacement, pressure-array or puv", text);
}

void ChannelSpecification::validate(std::string_view channel) const {
  const std::string name(channel);
  check::non_negative(noise, name + " noise", "channel unit");
  check::non_negative(resolution, name + " resolution", "channel unit");
  if (std::isnan(range_min) || std::isnan(range_max) || !(range_max > range_min))
    check::fail(name + " range_max", "channel unit", "> range_min = " + check::format_number(range_min), range_max);
}

std::map<std::string, ChannelSpecification> paper_table2_specifications() {
  const double deg = deg_to_rad;
  return {
      {"pressure_head", {0.0, 0.01, -2.5, 2.5}},
      {"tilt_x", {0.0, 0.5 * deg, -20.0 * deg, 20.0 * deg}},
      {"tilt_y", {0.0, 0.5 * deg, -20.0 * deg, 20.0 * deg}},
      {"heading", {0.0, 22.5 * deg, -pi, pi}},
  };
}

void InstrumentOptions::validate(const Environment& env) const {
  env.validate();
  check::finite(heading, "heading", "rad");
  check::finite(yaw_amplitude, "yaw_amplitude", "rad");
  if (yaw_amplitude != 0.0) check::positive(yaw_period, "yaw_period", "s");
  if (heave) heave->validate(env);
  if (pitch) pitch->validate(env);
  for (const auto& [name, spec] : specifications) spec.validate(name);
  if (instrument == Instrument::pressure_gimbal) waves::hung_pressure_transfer(0.1, env.depth, hang_depth);
  if (instrument == Instrument::pressure_array || instrument == Instrument::puv) {
    if (!std::isfinite(sensor_z) || !(sensor_z <= 0.0) || (!env.is_deep() && !(sensor_z >= -env.depth)))
      check::fail("sensor_z", "m", "in [-depth, 0] (below the still water level)", sensor_z);
    for (const auto& p : positions) {
      check::finite(p[0], "sensor x", "m");
      check::finite(p[1], "sensor y", "m");
    }
  }
}

const InstrumentChannel& InstrumentRecord::channel(std::string_view name) const {
  for (const auto& c : channels)
    if (c.name == name) return c;
  check::fail("channel", "-", "a channel of the " + std::string(to_string(instrument)) + " record", name);
}

InstrumentRecord simulate_instrument(const WaveComponents& sea, const InstrumentOptions& o, std::size_t samples) {
  const Environment& env = sea.environment;
  o.validate(env);
  InstrumentRecord out;
  out.instrument = o.instrument;
  out.time_step = sea.time_step;
  out.environment = env;
  out.heave = o.heave;
  out.pitch = o.pitch;

  // The linear part: sensors composed with the buoy's response.
  std::vector<Sensor> sensors;
  bool tilts = false;
  switch (o.instrument) {
    case Instrument::pressure_gimbal:
      out.hang_depth = o.hang_depth;
      sensors = {pressure_head(env, o.hang_depth, o.heave), through(slope_x(), o.pitch, buoy::pitch_response, env),
                 through(slope_y(), o.pitch, buoy::pitch_response, env)};
      out.channels = {make_channel("pressure_head", "m", "hung_pressure_head", 0, 0, -o.hang_depth)};
      tilts = true;
      break;
    case Instrument::pitch_roll:
      sensors = {through(elevation(), o.heave, buoy::heave_response, env), through(slope_x(), o.pitch, buoy::pitch_response, env), through(slope_y(), o.pitch, buoy::pitch_response, env)};
      out.channels = {make_channel("heave", "m", "heave", 0, 0, 0)};
      tilts = true;
      break;
    case Instrument::displacement:
      sensors = {through(elevation(), o.heave, buoy::heave_response, env), surface_displacement_x(env), surface_displacement_y(env)};
      out.channels = {make_channel("heave", "m", "heave", 0, 0, 0),
                      make_channel("displacement_east", "m", "displacement_east", 0, 0, 0),
                      make_channel("displacement_north", "m", "displacement_north", 0, 0, 0)};
      break;
    case Instrument::pressure_array: {
      auto positions = o.positions;
      if (positions.empty())  // equilateral triangle, 10 m sides, centred on the origin
        for (int j = 0; j < 3; ++j) {
          const double a = pi / 2 + j * two_pi / 3, r = 10.0 / std::sqrt(3.0);
          positions.push_back({r * std::cos(a), r * std::sin(a)});
        }
      for (std::size_t j = 0; j < positions.size(); ++j) {
        sensors.push_back(dynamic_pressure(env, o.sensor_z, positions[j][0], positions[j][1]));
        out.channels.push_back(make_channel("pressure_" + std::to_string(j + 1), "Pa", "dynamic_pressure",
                                            positions[j][0], positions[j][1], o.sensor_z));
      }
      break;
    }
    case Instrument::puv:
      sensors = {dynamic_pressure(env, o.sensor_z), velocity_x(env, o.sensor_z), velocity_y(env, o.sensor_z)};
      out.channels = {make_channel("pressure", "Pa", "dynamic_pressure", 0, 0, o.sensor_z),
                      make_channel("velocity_east", "m/s", "velocity_east", 0, 0, o.sensor_z),
                      make_channel("velocity_north", "m/s", "velocity_north", 0, 0, o.sensor_z)};
      break;
  }
  const Record linear = record(sea, sensors, samples);

  if (tilts) {
    // The hull's true heading, the tilts in its frame, and the compass channel.
    std::vector<double> psi(samples);
    for (std::size_t n = 0; n < samples; ++n)
      psi[n] = o.heading + (o.yaw_amplitude != 0.0 ? o.yaw_amplitude * std::sin(two_pi * linear.time[n] / o.yaw_period) : 0.0);
    const buoy::Tilts t = buoy::buoy_frame_tilts(linear.channels[1], linear.channels[2], psi);
    out.channels[0].values = linear.channels[0];
    out.channels.push_back(make_channel("tilt_x", "rad", "tilt_x", 0, 0, 0));
    out.channels.back().values = t.x;
    out.channels.push_back(make_channel("tilt_y", "rad", "tilt_y", 0, 0, 0));
    out.channels.back().values = t.y;
    out.channels.push_back(make_channel("heading", "rad", "heading", 0, 0, 0));
    out.channels.back().values = psi;
  } else {
    for (std::size_t c = 0; c < out.channels.size(); ++c) out.channels[c].values = linear.channels[c];
  }

  // Noise, range, resolution.
  for (std::size_t c = 0; c < out.channels.size(); ++c) {
    InstrumentChannel& ch = out.channels[c];
    const auto found = o.specifications.find(ch.name);
    if (found == o.specifications.end()) {
      if (ch.name == "heading")
        for (double& v : ch.values) v = wrap_pi(v);
      continue;
    }
    ch.specification = found->second;
    const ChannelSpecification& s = ch.specification;
    SeededRandom noise = SeededRandom::stream(o.noise_seed, c);
    for (double& v : ch.values) {
      if (s.noise > 0.0) v += s.noise * noise.normal();
      if (ch.name == "heading") v = wrap_pi(v);  // a compass reads within (-180, 180] deg
      if (v < s.range_min || v > s.range_max) {
        v = std::clamp(v, s.range_min, s.range_max);
        ++ch.clipped;
      }
      if (s.resolution > 0.0) v = s.resolution * std::round(v / s.resolution);
      if (ch.name == "heading") v = wrap_pi(v);
    }
  }
  return out;
}

}  // namespace nami::simulate
