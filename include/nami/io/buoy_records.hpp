// Readers of real buoy records and spectra into nami's types.
//
// CDIP NetCDF (Datawell DWR-M3 buoys). Both the repackaged layout with groups (XYZ/z, Wave/A1,
// Meta/Declination) and CDIP's archive layout at the root (xyzZDisplacement, waveA1Value,
// metaDeclination) are read. Conventions, established from the shared file (067, 2020-12-25) by
// comparing the raw displacements' first moments with CDIP's own A1, B1 (tests/cpp/io/test_buoy_readers.cpp,
// docs/verification.md):
//  - xyzXDisplacement is north, xyzYDisplacement is WEST (y = east gives b1 of the wrong sign), z up;
//    this is Datawell's north / west / up frame, as in Datawell RAW files;
//  - the raw displacements are in the magnetic frame: rotating them by Meta/Declination (east
//    positive) to true north reduces the rms difference of b1 from CDIP's values; CDIP's spectra,
//    A1..B2, Dp and MeanDirection are relative to true north, coming-from;
//  - the displacement time stamps lead the spectra by xyzFilterDelay: the samples of the spectrum
//    with TimeBounds [t0, t1] start at t0 + FilterDelay (best agreement at the documented delay).
// Fill values -999.99 (and _FillValue, NaN) become NaN samples; quality control flags them.
//
// Datawell RAW: rows "status, heave, north, west" in cm at 1.28 Hz; rows with status != 0 are NaN.
// Datawell SPT: 12 header lines (transmission index, Hm0 [cm], Tz [s], Smax [m^2/Hz], temperatures,
// battery, accelerometer offsets, heading, inclination) then rows f [Hz], S/Smax, direction [deg,
// coming-from, clockwise from north], spread [deg], skewness, kurtosis.
// CSV records: nami's record format (io/record_csv.hpp, docs/file_formats.md), as written by `nami buoy
// simulate` or by hand: columns of channel kinds ("elevation", "slope_x", "hung_pressure"; "elevation@2"
// for a second gauge) or of the format's quantities (heave, hung_pressure_head [m] -> hung_pressure
// [Pa] by -rho g, dynamic_pressure, displacement_east/north, velocity_east/north, slope_east/north;
// tilt_x, tilt_y with heading -> slope_x, slope_y by buoy::earth_frame_slopes), the auxiliary gimbal_a,
// gimbal_b, heading_deg of a gimbal buoy; positions from the "column" lines or metadata
// "<column>.x_m", ".y_m", ".z_m", ".hang_depth_m"; optional depth_m, start_time.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "nami/buoy/record.hpp"
#include "nami/io/record_csv.hpp"

namespace nami::io {

struct CdipWaveRecord {
  double start = 0.0, end = 0.0;  ///< seconds since 1970-01-01T00:00:00Z of the analysed interval
  double hs = 0.0, tp = 0.0, dp = 0.0, ta = 0.0;  ///< m, s, deg (coming-from, true north), s; NaN if missing
  std::vector<double> energy, a1, b1, a2, b2, check_factor;  ///< per band, m^2/Hz and -
};

struct CdipFile {
  std::string station;
  double depth = 0.0;         ///< [m] (NaN when absent)
  double declination = 0.0;   ///< magnetic declination [deg], east positive (0 when absent)
  double sample_rate = 0.0;   ///< [Hz]
  double filter_delay = 0.0;  ///< [s]
  std::vector<double> time;   ///< displacement sample times, seconds since 1970 (not delay-corrected)
  std::vector<double> north, west, up;  ///< displacements [m], NaN where missing
  std::vector<double> frequency, bandwidth;  ///< [Hz]
  std::vector<CdipWaveRecord> waves;
};

CdipFile read_cdip(const std::filesystem::path& path);

/// The displacement record of CDIP's wave record `index`: the samples of [start, end) shifted by
/// the filter delay, as channels elevation, displacement_x (east, true north frame after the
/// declination) and displacement_y (north).
buoy::Record cdip_record(const CdipFile& file, std::size_t index);

/// Datawell RAW: elevation, displacement_x (east = -west), displacement_y (north), in m.
buoy::Record read_datawell_raw(const std::filesystem::path& path, double sample_rate_hz = 1.28);

struct DatawellSpectrum {
  double transmission_index = 0.0, hm0 = 0.0, tz = 0.0, smax = 0.0;  ///< hm0 [m] (the file's cm / 100), tz [s], smax [m^2/Hz]
  double heading = 0.0, inclination = 0.0;                          ///< [deg]
  std::vector<double> frequency, energy, direction, spread, skewness, kurtosis;  ///< Hz, m^2/Hz, deg, deg, -, -
};
DatawellSpectrum read_datawell_spt(const std::filesystem::path& path);

/// A buoy record from a record file (see above); InvalidArgument for a column that is not a channel.
buoy::Record buoy_record(const RecordFile& file);
buoy::Record read_csv_record(const std::filesystem::path& path);

}  // namespace nami::io
