// Simulated instrument records: a known (directional) sea seen through the sensors of a wave
// instrument, with the buoy's own response, sensor noise, resolution and range (Tokuda & Eguchi
// 1982, Table 2, for their pressure-gimbal buoy). The sea comes from nami::simulate::discretise; each
// channel is a linear sensor of it (sea.hpp) composed with the buoy's response (buoy_response.hpp),
// then, sample by sample: the rotation into the buoy's frame by its (yawing) heading and the tilt
// angle atan(slope) (buoy_records.hpp in nami::buoy), white Gaussian noise, clipping to the range
// and quantisation to the resolution, in that order.
//
// Instruments and their channels (units inside nami: m, rad, Pa, m/s; files write degrees):
//   pressure-gimbal  pressure_head [m] = Z - K_p(D) eta   (-p'/(rho g) of the hung sensor, eqs. 22-25;
//                                                          = Tr eta when the buoy follows the surface)
//                    tilt_x, tilt_y [rad] (buoy frame), heading [rad] (compass)
//   pitch-roll       heave [m] = Z, tilt_x, tilt_y [rad], heading [rad]
//   displacement     heave [m] = Z, displacement_east, displacement_north [m] (Datawell-type, surface particle)
//   pressure-array   pressure_1 .. pressure_n [Pa], dynamic pressure at (x_i, y_i, z) fixed to the bed
//   puv              pressure [Pa], velocity_east, velocity_north [m/s] at (0, 0, z)
// Z = R_heave(omega) eta is the buoy's heave (1 without a heave model); the tilts see R_pitch(omega)
// times the surface slope.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "nami/buoy/buoy_response.hpp"
#include "nami/simulate/sea.hpp"

namespace nami::simulate {

enum class Instrument { pressure_gimbal, pitch_roll, displacement, pressure_array, puv };
std::string_view to_string(Instrument instrument);
/// Accepts pressure-gimbal, pitch-roll, displacement (datawell), pressure-array (array), puv.
Instrument instrument_from_string(std::string_view text);

/// Imperfections of one channel, in the channel's unit (rad for angles).
struct ChannelSpecification {
  double noise = 0.0;        ///< standard deviation of white Gaussian noise, >= 0
  double resolution = 0.0;   ///< quantisation step, >= 0 (0: none)
  double range_min = -std::numeric_limits<double>::infinity();  ///< clipped below
  double range_max = std::numeric_limits<double>::infinity();   ///< clipped above
  void validate(std::string_view channel) const;
};

/// Tokuda & Eguchi (1982) Table 2, the pressure-gimbal buoy: wave height (pressure gauge) 0 ~ +-2.5 m,
/// resolution 1 cm (0.2 %); gimbal tilt 0 ~ +-20 deg, resolution 0.5 deg (1.3 %); compass +-180 deg,
/// resolution one of 16 points, 22.5 deg (6.25 %). Noise is not in the table (0 here).
std::map<std::string, ChannelSpecification> paper_table2_specifications();

struct InstrumentOptions {
  Instrument instrument = Instrument::pressure_gimbal;
  double hang_depth = 2.4;  ///< pressure-gimbal: D [m] (the paper's tank test: 2.4 m in 3 m of water)
  std::optional<buoy::BuoyMotionModel> heave;  ///< buoy heave response; none: the buoy follows the surface
  std::optional<buoy::BuoyMotionModel> pitch;  ///< buoy tilt response to the slope; none: follows it
  double heading = 0.0;         ///< mean heading psi: azimuth of the buoy's +y axis, clockwise from north [rad]
  double yaw_amplitude = 0.0;   ///< psi(t) = heading + yaw_amplitude sin(2 pi t / yaw_period) [rad]
  double yaw_period = 0.0;      ///< [s], > 0 when yaw_amplitude != 0
  /// pressure-array: sensor positions (x east, y north) [m]; empty = an equilateral triangle of 10 m
  /// sides centred on the origin.
  std::vector<std::array<double, 2>> positions;
  double sensor_z = std::numeric_limits<double>::quiet_NaN();  ///< array, puv: z [m], -depth <= z <= 0
  std::map<std::string, ChannelSpecification> specifications;  ///< by channel name; absent = ideal
  std::uint64_t noise_seed = 1;  ///< seed of the sensor noise (the sea has its own)

  void validate(const Environment& environment) const;
};

struct InstrumentChannel {
  std::string name;      ///< e.g. "pressure_head", "tilt_x"
  std::string unit;      ///< SI unit inside nami: m, rad, Pa, m/s
  std::string quantity;  ///< what it measures (docs/file_formats.md): hung_pressure_head, tilt_x, ...
  double x = 0.0, y = 0.0, z = 0.0;  ///< position [m] (z: the sensor's mean depth coordinate)
  ChannelSpecification specification;
  std::size_t clipped = 0;  ///< samples clipped to the range
  std::vector<double> values;
};

struct InstrumentRecord {
  Instrument instrument = Instrument::pressure_gimbal;
  double time_step = 0.0;  ///< [s]
  Environment environment;
  double hang_depth = 0.0;  ///< pressure-gimbal only [m]
  std::optional<buoy::BuoyMotionModel> heave, pitch;
  std::vector<InstrumentChannel> channels;
  [[nodiscard]] const InstrumentChannel& channel(std::string_view name) const;  ///< throws InvalidArgument
};

/// `samples` samples of the instrument in the sea (samples <= sea.fft_size).
InstrumentRecord simulate_instrument(const WaveComponents& sea, const InstrumentOptions& options, std::size_t samples);

}  // namespace nami::simulate
