// NDBC spectral wave files (https://www.ndbc.noaa.gov/measdes.shtml): the real-time files
// (<station>.data_spec, .swdir, .swdir2, .swr1, .swr2: each value followed by its frequency in
// parentheses) and the historical files (<station>{w,d,i,j,k}<year>.txt[.gz]: a header line of
// frequencies, one row per hour, with or without the minute column). Missing values (999, 999.0,
// 999.00, MM) become NaN. Historical r1 and r2 are stored multiplied by 100 and are scaled back here.
// Directions alpha1, alpha2 are coming-from, clockwise from true north [deg]; energy in m^2/Hz.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "nami/buoy/moments.hpp"

namespace nami::io {

enum class NdbcQuantity { energy, alpha1, alpha2, r1, r2 };
std::string_view to_string(NdbcQuantity q);

struct NdbcSpectralFile {
  NdbcQuantity quantity = NdbcQuantity::energy;
  bool historical = false;
  std::vector<double> frequency;                ///< band centres [Hz] (of the first row in real-time files)
  std::vector<std::string> times;               ///< "YYYY-MM-DDThh:mmZ", one per row
  std::vector<std::vector<double>> values;      ///< [row][band]; NaN = missing
  std::vector<double> separation_frequency;     ///< data_spec only: swell / wind-sea separation [Hz] (NaN if missing)
};

/// Reads one file; the quantity comes from the file name (.data_spec/.swden/w = energy, .swdir/d =
/// alpha1, .swdir2/i = alpha2, .swr1/j = r1, .swr2/k = r2) unless given. Gzip files are inflated.
/// Malformed or truncated rows throw IoError naming the file and line.
NdbcSpectralFile read_ndbc_spectral(const std::filesystem::path& path, std::optional<NdbcQuantity> quantity = {});

/// The five files of one station combined on their common times: energy and the directional
/// coefficients (a1, b1, a2, b2 rebuilt from r1, r2, alpha1, alpha2).
struct NdbcDirectionalSpectra {
  std::vector<double> frequency;  ///< [Hz]
  std::vector<std::string> times;
  std::vector<std::vector<double>> energy;                         ///< [time][band] m^2/Hz
  std::vector<std::vector<buoy::NdbcParameters>> parameters;       ///< alpha in rad (coming-from, cw from N)
  std::vector<std::vector<buoy::FourierCoefficients>> coefficients;  ///< a1..b2
  std::vector<std::vector<bool>> valid;                            ///< false where any of the five is missing
};
NdbcDirectionalSpectra combine_ndbc(const NdbcSpectralFile& energy, const NdbcSpectralFile& alpha1,
                                    const NdbcSpectralFile& alpha2, const NdbcSpectralFile& r1,
                                    const NdbcSpectralFile& r2);

}  // namespace nami::io
