#include "io/detail/netcdf_classic_header.hpp"

#include <cstdint>

namespace nami::io::detail {

namespace {

// Thrown when the header goes on beyond the bytes read of a file larger than them: stop checking.
struct BeyondTheBytesRead {};

// A cursor over the header: big-endian integers, counts checked against the bytes left in the file.
struct Header {
  std::string_view bytes;
  std::size_t file_size = 0;
  std::size_t at = 0;
  int version = 1;  // 1 (CDF-1), 2 (CDF-2: 64-bit offsets), 5 (CDF-5: 64-bit counts and sizes)

  // The header's problem, or nullopt; `problem` is set by the first check that fails.
  std::optional<std::string> problem;

  bool failed(std::string what) {
    problem = std::move(what) + " at byte " + std::to_string(at);
    return true;
  }
  // Reads `width` bytes; false (with the problem set) where the file ends first.
  bool integer(std::size_t width, std::uint64_t& v, const char* what) {
    if (at + width > bytes.size()) {
      if (bytes.size() < file_size) throw BeyondTheBytesRead{};
      return !failed(std::string("the file ends inside the header (") + what + ")");
    }
    v = 0;
    for (std::size_t i = 0; i < width; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    at += width;
    return true;
  }
  bool count(std::uint64_t& v, const char* what) { return integer(version == 5 ? 8 : 4, v, what); }
  std::size_t left() const { return file_size > at ? file_size - at : 0; }
  // True when `n` items of at least `each` bytes fit in the rest of the file.
  bool fits(std::uint64_t n, std::size_t each, const std::string& what) {
    if (n == 0 || n <= left() / each) return true;
    return !failed(what + " " + std::to_string(n) + " needs at least " + std::to_string(each) +
                   " bytes each, the file has " + std::to_string(left()) + " left");
  }
  bool skip(std::uint64_t n) {
    if (n > left()) return !failed("the file ends inside the header");
    at += static_cast<std::size_t>(n);
    return true;
  }
};

// Bytes per value of an external type; 0 for a code that is not a type of this format version
// (the classic types 1-6; CDF-5 adds 7-11: ubyte, ushort, uint, int64, uint64).
std::size_t type_size(std::uint64_t type, int version) {
  if (type > 6 && version != 5) return 0;
  switch (type) {
    case 1: case 2: case 7: return 1;   // byte, char, ubyte
    case 3: case 8: return 2;           // short, ushort
    case 4: case 5: case 9: return 4;   // int, float, uint
    case 6: case 10: case 11: return 8;  // double, int64, uint64
    default: return 0;
  }
}

std::uint64_t padded(std::uint64_t n) { return (n + 3) / 4 * 4; }

bool type(Header& h, const std::string& owner, std::size_t& size) {
  std::uint64_t code = 0;
  if (!h.integer(4, code, "a type")) return false;
  size = type_size(code, h.version);
  return size != 0 || !h.failed(owner + " has type code " + std::to_string(code) + ", not a type of CDF-" +
                                 std::to_string(h.version) + (h.version == 5 ? " (1-11)" : " (1-6)"));
}

bool name(Header& h, const std::string& what) {
  std::uint64_t length = 0;
  if (!h.count(length, "a name's length")) return false;
  return h.fits(length, 1, what + " name length") && h.skip(padded(length));
}

// A list's tag and element count: (0, 0) is ABSENT; `tag` otherwise.
bool list(Header& h, std::uint32_t tag, std::size_t each, const std::string& what, std::uint64_t& n) {
  std::uint64_t found = 0;
  if (!h.integer(4, found, "a list's tag") || !h.count(n, "a list's count")) return false;
  if (found == 0 && n != 0) return !h.failed(what + " list is ABSENT but counts " + std::to_string(n));
  if (found != 0 && found != tag) return !h.failed(what + " list has tag " + std::to_string(found) + ", not " + std::to_string(tag));
  return h.fits(n, each, what + " count");
}

bool attributes(Header& h, const std::string& owner) {
  std::uint64_t n = 0;
  if (!list(h, 0x0C, 12, owner + " attribute", n)) return false;
  for (std::uint64_t i = 0; i < n; ++i) {
    std::size_t size = 0;
    std::uint64_t values = 0;
    if (!name(h, owner + " attribute") || !type(h, owner + " attribute", size) ||
        !h.count(values, "an attribute's value count") || !h.fits(values, size, "attribute value count") ||
        !h.skip(padded(values * size)))
      return false;
  }
  return true;
}

bool header(Header& h) {
  std::uint64_t numrecs = 0, n_dimensions = 0, n = 0;
  if (!h.count(numrecs, "the record count") || !list(h, 0x0A, 12, "dimension", n_dimensions)) return false;
  for (std::uint64_t i = 0; i < n_dimensions; ++i) {
    std::uint64_t length = 0;
    if (!name(h, "dimension") || !h.count(length, "a dimension's length")) return false;
  }
  if (!attributes(h, "global") || !list(h, 0x0B, 24, "variable", n)) return false;
  const std::size_t dimension_id = h.version == 5 ? 8 : 4, offset = h.version == 1 ? 4 : 8;
  for (std::uint64_t i = 0; i < n; ++i) {
    std::uint64_t dimensions = 0, id = 0, skipped = 0;
    std::size_t size = 0;
    if (!name(h, "variable") || !h.count(dimensions, "a variable's dimension count") ||
        !h.fits(dimensions, dimension_id, "variable dimension count"))
      return false;
    for (std::uint64_t d = 0; d < dimensions; ++d) {
      if (!h.count(id, "a dimension id")) return false;
      if (id >= n_dimensions)
        return !h.failed("a variable names dimension " + std::to_string(id) + " of " + std::to_string(n_dimensions));
    }
    if (!attributes(h, "variable") || !type(h, "a variable", size) || !h.count(skipped, "vsize") ||
        !h.integer(offset, skipped, "begin"))
      return false;
  }
  return true;
}

}  // namespace

std::optional<std::string> classic_header_problem(std::string_view bytes, std::size_t file_size) {
  if (bytes.size() < 4 || bytes.substr(0, 3) != "CDF") return std::nullopt;
  Header h{bytes, file_size, 4, bytes[3], std::nullopt};
  if (h.version != 1 && h.version != 2 && h.version != 5) return std::nullopt;
  try {
    if (!header(h)) return h.problem;
  } catch (const BeyondTheBytesRead&) {
  }
  return std::nullopt;
}

}  // namespace nami::io::detail
