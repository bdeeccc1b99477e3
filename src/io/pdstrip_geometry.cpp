// PDStrip's section offset file (Soding & Bertram 2009, "Program PDSTRIP: Public Domain Strip Method", ch. 21.2 "Input
// data contained in the section offset file"; ch. 21: all input is read with Fortran's list-directed `*` format):
//   ns sym T                        number of sections, .true. if only one half is given, reference draft
//   x nk ngap [gap(1:ngap)]         per section: its x, number of offset points, number of gaps in the contour
//   y(1:nk) z(1:nk)                 half: from the base (y = 0) to the waterline on the port side; both sides: from the
//                                   waterline on starboard (y < 0) to the waterline on port
// Every read starts on a new line and may continue over several; what follows its last value on that line is ignored
// (PDStrip's files carry comments there); values are separated by blanks or commas, `r*c` repeats c r times.
// Frame: x forward, y to port, z up from PDStrip's origin K; the last point of every surface-piercing section lies on
// the waterline z_wl (PDStrip stops with "Last z must be equal to zwl" when it is more than 0.001 away).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "nami/core/check.hpp"
#include "nami/core/error.hpp"
#include "nami/io/hull_file.hpp"

namespace nami::io {

namespace pdstrip_geometry {

// PDStrip's tolerance on the waterline (pdstrip.f90 checks |z_last - zwl| > 0.001), also used for the mirror symmetry of
// sections given on both sides [m].
constexpr double waterline_tolerance = 1e-3;
// The largest repeat count r*c read: the longest record (2 nk values, nk <= 100000), so that no input expands beyond it.
constexpr int max_repeat = 200000;

struct Token {
  std::string text;
  std::size_t line = 0;  // 1-based
};

// Fortran list-directed records over the lines of the file.
class ListDirectedReader {
 public:
  ListDirectedReader(std::string_view text, std::string_view source) : source_(source) {
    std::istringstream in{std::string(text)};
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
  }

  // A new record: the values left on the line the last record ended on are dropped.
  void begin_record() { pending_.clear(); }

  // The next value of the current record (continuing on the next lines); `what` names it in the error at the end of the file.
  Token next(const std::string& what) {
    while (pending_.empty()) {
      if (next_line_ >= lines_.size())
        throw IoError(source_ + ": the file ends before " + what + " (line " + std::to_string(lines_.size()) + " is the last)");
      split(next_line_++);
    }
    Token t = pending_.front();
    pending_.erase(pending_.begin());
    if (t.text == "/") throw IoError(where(t) + "`/` ends the record before " + what);
    return t;
  }

  [[nodiscard]] std::string where(const Token& t) const { return source_ + ":" + std::to_string(t.line) + ": "; }

 private:
  // Tokens of one line: blanks and commas separate, `/` ends the record (kept as a token), r*c expands.
  void split(std::size_t index) {
    const std::string& line = lines_[index];
    std::string current;
    auto flush = [&] {
      if (current.empty()) return;
      const auto star = current.find('*');
      if (star != std::string::npos) {
        int repeat = 0;
        const auto [end, ec] = std::from_chars(current.data(), current.data() + star, repeat);
        if (ec != std::errc() || end != current.data() + star || repeat < 1 || repeat > max_repeat || star + 1 == current.size())
          throw IoError(source_ + ":" + std::to_string(index + 1) + ": `" + current + "` is not a repeat count r*c (1 <= r <= " +
                        std::to_string(max_repeat) + ", c a value)");
        for (int k = 0; k < repeat; ++k) pending_.push_back({current.substr(star + 1), index + 1});
      } else {
        pending_.push_back({current, index + 1});
      }
      current.clear();
    };
    for (char c : line) {
      if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
        flush();
      } else if (c == '/') {
        flush();
        pending_.push_back({"/", index + 1});
        return;
      } else {
        current += c;
      }
    }
    flush();
  }

  std::string source_;
  std::vector<std::string> lines_;
  std::vector<Token> pending_;
  std::size_t next_line_ = 0;  // the next line to split
};

long long integer_value(const ListDirectedReader& in, const Token& t, const std::string& what) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
  if (ec != std::errc() || end != t.text.data() + t.text.size()) throw IoError(in.where(t) + what + " must be an integer, got `" + t.text + "`");
  return v;
}

double real_value(const ListDirectedReader& in, const Token& t, const std::string& what) {
  std::string s = t.text;
  std::replace(s.begin(), s.end(), 'd', 'e');  // Fortran's double-precision exponent 1.0d3
  std::replace(s.begin(), s.end(), 'D', 'e');
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
    throw IoError(in.where(t) + what + " must be a finite number, got `" + t.text + "`");
  return v;
}

bool logical_value(const ListDirectedReader& in, const Token& t, const std::string& what) {
  // Fortran: optional '.', then T or F, anything after (.true., .F.).
  const std::size_t at = !t.text.empty() && t.text[0] == '.' ? 1 : 0;
  const char c = at < t.text.size() ? static_cast<char>(std::tolower(static_cast<unsigned char>(t.text[at]))) : '\0';
  if (c == 't') return true;
  if (c == 'f') return false;
  throw IoError(in.where(t) + what + " must be a Fortran logical (T, F, .true., .false.), got `" + t.text + "`");
}

struct RawSection {
  double x = 0.0;
  std::size_t line = 0;  // the line of its `x nk ngap` record
  std::vector<double> y, z;
};

// The port half from the keel (y = 0) up, of a section given on both sides (starboard waterline -> port waterline):
// it must be its own mirror image within the tolerance; a centre point is added where the keel segment crosses y = 0.
void port_half(RawSection& s, const std::string& where) {
  const std::size_t n = s.y.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = n - 1 - i;
    if (!(std::abs(s.y[i] + s.y[j]) <= waterline_tolerance && std::abs(s.z[i] - s.z[j]) <= waterline_tolerance))
      throw InvalidArgument(where + "offset point " + std::to_string(i + 1) + " (y = " + check::format_number(s.y[i]) + " m, z = " +
                            check::format_number(s.z[i]) + " m) is not the mirror image of point " + std::to_string(j + 1) + " (y = " +
                            check::format_number(s.y[j]) + " m, z = " + check::format_number(s.z[j]) +
                            " m) within 0.001 m: nami's sections are symmetric about y = 0");
  }
  std::vector<double> y, z;
  if (n % 2 == 1) {
    y.push_back(0.0);
    z.push_back(s.z[n / 2]);
  } else {
    y.push_back(0.0);
    z.push_back(0.5 * (s.z[n / 2 - 1] + s.z[n / 2]));
  }
  for (std::size_t i = n / 2 + (n % 2); i < n; ++i) {
    y.push_back(s.y[i]);
    z.push_back(s.z[i]);
  }
  s.y = std::move(y);
  s.z = std::move(z);
}

}  // namespace pdstrip_geometry

HullFile parse_pdstrip_geometry(std::string_view text, std::string_view source_view, double waterline_z) {
  using namespace pdstrip_geometry;
  const std::string source(source_view);
  ListDirectedReader in(text, source);
  in.begin_record();
  const Token ns_token = in.next("the number of sections ns");
  const long long ns = integer_value(in, ns_token, "the number of sections ns");
  if (ns < 3 || ns > 100000)
    throw IoError(in.where(ns_token) + "the number of sections ns [-] must be in [3, 100000] (nami needs 3 stations), got " + std::to_string(ns));
  const bool symmetric = logical_value(in, in.next("the symmetry flag sym"), "the symmetry flag sym");
  const Token draft_token = in.next("the reference draft T");
  const double reference_draft = real_value(in, draft_token, "the reference draft T [m]");
  if (!(reference_draft > 0.0)) throw IoError(in.where(draft_token) + "the reference draft T [m] must be > 0, got " + draft_token.text);

  std::vector<RawSection> raw(static_cast<std::size_t>(ns));
  for (std::size_t k = 0; k < raw.size(); ++k) {
    const std::string name = "section " + std::to_string(k + 1);
    RawSection& s = raw[k];
    in.begin_record();
    const Token x_token = in.next("the x [m] of " + name);
    s.line = x_token.line;
    s.x = real_value(in, x_token, "the x [m] of " + name);
    const Token nk_token = in.next("the number of offset points nk of " + name);
    const long long nk = integer_value(in, nk_token, "the number of offset points nk of " + name);
    if (nk < 2 || nk > 100000) throw IoError(in.where(nk_token) + "the number of offset points nk of " + name + " must be in [2, 100000], got " + nk_token.text);
    const Token gap_token = in.next("the number of gaps ngap of " + name);
    const long long ngap = integer_value(in, gap_token, "the number of gaps ngap of " + name);
    if (ngap != 0)
      throw InvalidArgument(in.where(gap_token) + name + " has ngap = " + gap_token.text +
                            " gaps (a contour of several parts, e.g. a catamaran's): nami's sections are single contours, ngap must be 0");
    in.begin_record();
    for (const char* coordinate : {"y", "z"})
      for (long long i = 0; i < nk; ++i) {
        const std::string what = std::string(coordinate) + " [m] of offset point " + std::to_string(i + 1) + " of " + name + " (" +
                                 std::to_string(nk) + " y then " + std::to_string(nk) + " z)";
        (coordinate[0] == 'y' ? s.y : s.z).push_back(real_value(in, in.next(what), what));
      }
  }

  // The waterline: every surface-piercing section ends on it.
  const bool inferred = std::isnan(waterline_z);
  if (!inferred) check::finite(waterline_z, "waterline_z", "m");
  for (const RawSection& s : raw) {
    const bool zero = std::all_of(s.y.begin(), s.y.end(), [](double v) { return v == 0.0; });
    if (zero) continue;
    if (inferred && std::isnan(waterline_z)) waterline_z = s.z.back();
  }
  if (std::isnan(waterline_z)) throw InvalidArgument(source + ": every section has zero breadth: no immersed hull");

  HullFile out;
  out.format = HullFormat::pdstrip;
  out.waterline_z = waterline_z;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    RawSection& s = raw[k];
    const std::string where = source + ":" + std::to_string(s.line) + ": section " + std::to_string(k + 1) + " (x = " + check::format_number(s.x) + " m): ";
    out.hull.x.push_back(s.x);
    ship::SectionOffsets offsets;
    if (std::all_of(s.y.begin(), s.y.end(), [](double v) { return v == 0.0; })) {
      out.hull.sections.push_back(offsets);  // a pointed end
      continue;
    }
    if (symmetric) {
      if (s.y.front() != 0.0) throw InvalidArgument(where + "the first y must be 0 for a symmetric body (sym = T; PDStrip's own rule), got " + check::format_number(s.y.front()) + " m");
    } else {
      if (!(std::abs(s.z.front() - waterline_z) <= waterline_tolerance))
        throw InvalidArgument(where + "the first z [m] of a section given on both sides must be the waterline z = " + check::format_number(waterline_z) +
                              " within 0.001 m, got " + check::format_number(s.z.front()));
      port_half(s, where);
    }
    if (!(std::abs(s.y.back()) > waterline_tolerance))
      throw InvalidArgument(where + "the last half-breadth is " + check::format_number(s.y.back()) +
                            " m: a fully submerged section (PDStrip's `subm`) is not supported by nami's surface-piercing sections");
    if (!(std::abs(s.z.back() - waterline_z) <= waterline_tolerance))
      throw InvalidArgument(where + "the last z [m] must be the waterline z = " + check::format_number(waterline_z) + (inferred ? " (the last z of the first section)" : "") +
                            " within 0.001 m (PDStrip's rule), got " + check::format_number(s.z.back()));
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      offsets.y.push_back(std::abs(s.y[i]));  // the port half: y >= 0 already; -0 from mirrored input
      offsets.z.push_back(i + 1 == s.y.size() ? 0.0 : s.z[i] - waterline_z);
    }
    try {
      offsets.validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(where + e.what());
    }
    out.hull.sections.push_back(std::move(offsets));
  }
  out.hull.validate();
  out.description = "PDStrip section offset file " + source + ": " + std::to_string(ns) + " sections, " +
                    (symmetric ? "one half given (sym = T)" : "both sides given (sym = F), symmetric") + ", reference draft T = " +
                    check::format_number(reference_draft) + " m, waterline z = " + check::format_number(waterline_z) + " m" +
                    (inferred ? " (the sections' last points)" : "") + "; lengths read as metres";
  return out;
}

}  // namespace nami::io
