// Private helper of io/netcdf.cpp: a bounds check of a classic-format NetCDF header (CDF-1, CDF-2,
// CDF-5; "The NetCDF Classic Format Specification", NetCDF Users Guide appendix) before netCDF-C
// reads it. netCDF-C trusts the element counts of the header and allocates for them, so a corrupted
// file that claims 10^9 dimensions of one variable makes nc_open grow to gigabytes for a minute
// (found by tests/fuzz/fuzz_cdip, docs/verification.md "Issue 13: fuzzing"). It also reads the header
// on past the end of a truncated file (the bytes it finds there become counts), and divides by a
// type's size of 0 for a type code it accepts but classic files do not have (12, string): SIGFPE.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace nami::io::detail {

/// Why `header` (the first bytes of a file of `file_size` bytes) cannot be a classic NetCDF header:
/// a count (dimensions, attributes, variables, a name's length, an attribute's values, a variable's
/// dimensions) that needs more bytes than the file has left; a file that ends inside its header; a
/// list tag, a type code or a dimension id that the format does not have. nullopt when the header is
/// sound, when the file is not in a classic format (NetCDF-4/HDF5 is left to netCDF-C), or when the
/// header runs past `header` in a longer file.
std::optional<std::string> classic_header_problem(std::string_view header, std::size_t file_size);

}  // namespace nami::io::detail
