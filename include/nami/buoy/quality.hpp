// Quality control of a record before analysis. Every test is run on every channel and reported;
// short gaps and isolated spikes are repaired by linear interpolation (and reported), anything
// beyond the limits fails the record, which is then reported, never silently analysed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "nami/buoy/record.hpp"

namespace nami::buoy {

struct QualityOptions {
  std::vector<double> fill_values{-999.99, -999.0, 999.0, 9999.0};  ///< samples equal to one of these are missing
  std::size_t max_gap = 4;               ///< longest run of missing samples that is interpolated [samples]
  double max_missing_fraction = 0.02;    ///< more missing (or repaired) samples than this fails [-]
  double spike_threshold = 6.0;          ///< |x - median| > threshold * 1.4826 MAD is a spike [-]
  double max_spike_fraction = 0.005;     ///< more spikes than this fails [-]
  double flat_duration = 10.0;           ///< identical consecutive samples lasting longer than this fail [s]
  double rate_threshold = 8.0;           ///< |x_{n+1} - x_n| > threshold * 1.4826 MAD of the differences fails [-]
  bool use_default_ranges = true;        ///< physical ranges by kind (elevation, displacement +-20 m, slopes +-1, ...)
};

struct QualityTest {
  std::string channel;  ///< channel name
  std::string test;     ///< "missing", "gaps", "spikes", "flat", "range", "rate"
  bool passed = true;
  std::size_t count = 0;   ///< offending samples (or runs)
  std::string detail;
};

struct QualityReport {
  bool passed = true;
  std::vector<QualityTest> tests;
  /// One line per failed test ("z: spikes: 14 samples > 0.5 % ..."), empty when passed.
  [[nodiscard]] std::string summary() const;
};

/// Runs every test on every channel of `record`, repairing short gaps and spikes in place when
/// the record passes. Fill values become NaN first.
QualityReport quality_control(Record& record, const QualityOptions& options = {});

/// The same tests without changing `record`: repaired[c] holds channel c with its gaps and spikes interpolated
/// when it needed repair, and is empty when the channel is used as recorded (the usual case: no copy is made).
QualityReport quality_check(const Record& record, const QualityOptions& options,
                            std::vector<std::vector<double>>& repaired);

}  // namespace nami::buoy
