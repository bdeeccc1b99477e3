// Hull geometry files other programs write, read into nami's Hull (stations of starboard half-breadths from the keel to
// the still water line, x forward, z up from the waterline; include/nami/ship/hull.hpp), and the one entry point that
// chooses the reader (nami ship ... --hull FILE --hull-format, nami.ship.read_hull):
//   - nami's offsets table (CSV, `x [m],z [m],y [m]`; io/section_offsets.hpp);
//   - PDStrip's section offset file (Soding & Bertram, "Program PDSTRIP: Public Domain Strip Method", 2009, ch. 21.2):
//     Fortran list-directed records `ns sym T`, then per section `x nk ngap [gap(1:ngap)]`, `y(1:nk) z(1:nk)`; frame x
//     forward, y to port, z up from the program's origin K; the waterline z_wl is not in the file (pdstrip.inp gives it)
//     but every surface-piercing section must end on it (PDStrip stops otherwise), so it is inferred from the sections;
//   - GHS's Geometry File (.gf; Creative Systems, "GHS Geometry File Format", GHS manual appendix A, 1997-1999): shapes of
//     sections (closed curves, counter-clockwise with starboard to the right, half curves implied symmetric), components
//     placing a shape, parts collecting components; always in feet, longitudinal coordinates increasing AFT, transverse
//     to starboard, vertical up from any origin; no waterline in the file (the user gives it).
// Malformed files: IoError "<source>:<line>: ..."; geometry nami cannot take (gaps, asymmetric sections, several
// crossings of the waterline): InvalidArgument naming the line and the section.
#pragma once

#include <filesystem>
#include <limits>
#include <string>
#include <string_view>

#include "nami/ship/hull.hpp"

namespace nami::io {

enum class HullFormat { automatic, offsets_csv, pdstrip, ghs };
/// "auto", "csv", "pdstrip", "ghs".
std::string_view to_string(HullFormat format);
/// Inverse of to_string; InvalidArgument naming the allowed names otherwise.
HullFormat hull_format_from_string(std::string_view name);

struct HullFileOptions {
  HullFormat format = HullFormat::automatic;  ///< automatic: .csv -> csv, .gf -> ghs, else PDStrip if the first record is `ns sym T`
  /// Height of the still water line in the file's frame [m] (GHS: after the conversion from feet). NaN: PDStrip infers it
  /// from the sections' last points; GHS requires it; the CSV table has its waterline at z = 0 and rejects it.
  double waterline_z = std::numeric_limits<double>::quiet_NaN();
  /// GHS: the component whose shape is the hull (empty: the only component of the only displacement part).
  std::string component;
};

struct HullFile {
  ship::Hull hull;
  HullFormat format = HullFormat::offsets_csv;
  double waterline_z = 0.0;  ///< the still water line in the file's frame [m]
  std::string description;   ///< what was read, for the echo (file, format, sections, symmetry, waterline)
};

/// PDStrip's section offset file; lengths in metres. waterline_z [m] NaN: the last z of the surface-piercing sections
/// (they must agree within PDStrip's 1 mm; the last point of each is then put on the waterline).
HullFile parse_pdstrip_geometry(std::string_view text, std::string_view source = "PDStrip geometry",
                                double waterline_z = std::numeric_limits<double>::quiet_NaN());
/// GHS Geometry File; waterline_z [m] (the vertical coordinate of the still water line in the vessel's frame, converted
/// from feet) is required.
HullFile parse_ghs_geometry(std::string_view text, std::string_view source, double waterline_z, std::string_view component = {});

/// The format a file has: options.format, or by its extension and first record when automatic.
HullFormat detect_hull_format(const std::filesystem::path& path, std::string_view text);
HullFile read_hull_file(const std::filesystem::path& path, const HullFileOptions& options = {});

}  // namespace nami::io
