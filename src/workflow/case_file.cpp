#include "nami/workflow/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <span>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "nami/bem/solver.hpp"
#include "nami/core/check.hpp"
#include "nami/core/constants.hpp"
#include "nami/core/grid.hpp"
#include "nami/core/units.hpp"
#include "nami/hydro/model_test.hpp"
#include "nami/hydro/rectangle.hpp"
#include "nami/spectra/spreading.hpp"
#include "nami_builtin_case.hpp"  // generated from examples/semisub.toml (src/CMakeLists.txt)

namespace nami::workflow {

namespace {

using units::Dimension;

// Dimensions of the case file's quantities (mass, length, time, angle).
constexpr Dimension length{0, 1, 0, 0}, mass{1, 0, 0, 0}, time_d{0, 0, 1, 0}, angle{0, 0, 0, 1},
    acceleration{0, 1, -2, 0}, density{1, -3, 0, 0}, inertia{1, 2, 0, 0}, stiffness{1, 0, -2, 0},
    damping{1, 0, -1, 0}, frequency{0, 0, -1, 1}, fourth{0, 4, 0, 0}, per_area_force{1, -1, -2, 0};

std::string suffix_list(const Dimension& d) {
  std::string out;
  for (const auto& u : units::all_units())
    if (u.dimension == d && !u.suffix.empty()) out += std::string(out.empty() ? "" : ", ") + std::string(u.suffix);
  return out;
}

std::string si_suffix(const Dimension& d) {
  for (const auto& u : units::all_units())
    if (u.dimension == d && u.to_si == 1.0 && !u.suffix.empty()) return std::string(u.suffix);
  return "si";
}

int line_of(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

// Levenshtein distance, for "did you mean" (keys are short).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// " (did you mean X?)" for the nearest of `names` within two edits, else "".
std::string did_you_mean(std::string_view key, const std::set<std::string>& names) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& n : names) {
    const std::size_t d = edit_distance(key, n);
    if (d < best_distance) best = n, best_distance = d;
  }
  return best.empty() ? std::string() : " (did you mean " + best + "?)";
}

// Where an error is: the source name and a line (0: unknown).
struct Location {
  const std::string* source;
  int line;
};

[[noreturn]] void fail_at(const Location& where, const std::string& message) {
  std::string text = *where.source;
  if (where.line > 0) text += ":" + std::to_string(where.line);
  throw InvalidArgument(text + ": " + message);
}

// Runs f; an InvalidArgument from it gets the location prefixed.
template <class F>
auto located(const Location& where, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InvalidArgument& e) {
    fail_at(where, e.what());
  }
}

// The allowed values of a quantity, checked in the unit the file gives (so the message shows the number
// as written).
enum class Domain { finite, positive, non_negative, positive_or_infinite };

void check_domain(double value, Domain domain, const std::string& name, std::string_view unit) {
  switch (domain) {
    case Domain::finite: check::finite(value, name, unit); break;
    case Domain::positive: check::positive(value, name, unit); break;
    case Domain::non_negative: check::non_negative(value, name, unit); break;
    case Domain::positive_or_infinite: check::positive_or_infinite(value, name, unit); break;
  }
}

// One TOML table of the schema. Each accessor consumes its key; finish() rejects the keys nobody asked for.
class Section {
 public:
  Section(const toml::table& table, std::string path, const std::string& source, int line)
      : table_(&table), path_(std::move(path)), source_(&source), line_(line > 0 ? line : line_of(table)) {}

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string key_path(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  [[nodiscard]] Location where() const { return {source_, line_}; }
  [[nodiscard]] Location where(std::string_view key) const {
    if (const toml::node* n = table_->get(key)) return {source_, line_of(*n)};
    return where();
  }
  [[nodiscard]] const std::string& source() const { return *source_; }

  // A number with a unit suffix: base_<unit>. Returns it in SI.
  std::optional<double> quantity(std::string_view base, const Dimension& dimension, bool required = false,
                                 Domain domain = Domain::finite) {
    const auto key = find_unit_key(base, dimension, required);
    if (!key) return std::nullopt;
    const double raw = number_at(key->first, 1.0);
    located(where(key->first), [&] {
      check_domain(raw, domain, key_path(key->first), key->second->symbol);
      check_si_finite(raw, *key->second, key_path(key->first));
      return 0;
    });
    return raw * key->second->to_si;
  }
  // An array of numbers with a unit suffix (or, with `grid`, a "start:stop:step" string).
  std::optional<std::vector<double>> quantity_array(std::string_view base, const Dimension& dimension,
                                                    bool required = false, Domain domain = Domain::finite,
                                                    bool grid = false) {
    const auto key = find_unit_key(base, dimension, required);
    if (!key) return std::nullopt;
    const toml::node& node = *table_->get(key->first);
    const double factor = key->second->to_si;
    const std::string name = key_path(key->first);
    std::vector<double> values;
    if (grid && node.is_string()) {
      values = located(where(key->first), [&] {
        return parse_grid(node.as_string()->get(), name, std::string(key->second->symbol));
      });
    } else {
      const toml::array* array = node.as_array();
      if (!array)
        fail_at(where(key->first), name + " must be an array of numbers" +
                                       (grid ? " or a \"start:stop:step\" grid" : "") + ", got " + type_name(node));
      for (std::size_t i = 0; i < array->size(); ++i)
        values.push_back(as_number((*array)[i], name + "[" + std::to_string(i) + "]"));
    }
    located(where(key->first), [&] {
      check::not_empty(values.size(), name);
      for (std::size_t i = 0; i < values.size(); ++i) {
        check_domain(values[i], domain, name + "[" + std::to_string(i) + "]", key->second->symbol);
        check_si_finite(values[i], *key->second, name + "[" + std::to_string(i) + "]");
      }
      return 0;
    });
    for (double& v : values) v *= factor;
    return values;
  }
  // A quantity read from key base_<unit> must lie in [lower, upper] (SI); checked and reported in the unit
  // the file uses ("seas.headings_deg[1] [deg] must be in [0, 180], got 270").
  void check_in_range(std::string_view base, std::span<const double> si_values, double lower, double upper,
                      bool indexed) const {
    const auto it = used_.find(std::string(base));
    if (it == used_.end()) return;
    const units::Unit& unit = *used_units_.at(std::string(base));
    located(where(it->second), [&] {
      for (std::size_t i = 0; i < si_values.size(); ++i)
        check::in_range(si_values[i] / unit.to_si, lower / unit.to_si, upper / unit.to_si,
                        key_path(it->second) + (indexed ? "[" + std::to_string(i) + "]" : std::string()), unit.symbol);
      return 0;
    });
  }
  // The key a quantity was read from ("mass_t"), or base_<SI suffix> when it was absent.
  [[nodiscard]] std::string key_of(std::string_view base) const {
    const auto it = used_.find(std::string(base));
    return it != used_.end() ? it->second : std::string(base);
  }
  // A dimensionless number (no unit suffix).
  std::optional<double> number(std::string_view key, bool required = false) {
    if (!take(key, required)) return std::nullopt;
    return number_at(std::string(key), 1.0);
  }
  std::optional<std::vector<double>> number_array(std::string_view key, bool required = false) {
    if (!take(key, required)) return std::nullopt;
    const toml::node& node = *table_->get(key);
    const toml::array* array = node.as_array();
    if (!array) fail_at(where(key), key_path(key) + " must be an array of numbers, got " + type_name(node));
    std::vector<double> values;
    for (std::size_t i = 0; i < array->size(); ++i)
      values.push_back(as_number((*array)[i], key_path(key) + "[" + std::to_string(i) + "]"));
    return values;
  }
  std::optional<long long> integer(std::string_view key, bool required = false) {
    if (!take(key, required)) return std::nullopt;
    const toml::node& node = *table_->get(key);
    if (!node.is_integer()) fail_at(where(key), key_path(key) + " must be an integer, got " + type_name(node));
    return node.as_integer()->get();
  }
  std::optional<std::string> string(std::string_view key, bool required = false) {
    if (!take(key, required)) return std::nullopt;
    const toml::node& node = *table_->get(key);
    if (!node.is_string()) fail_at(where(key), key_path(key) + " must be a string, got " + type_name(node));
    return node.as_string()->get();
  }
  std::optional<std::vector<std::string>> strings(std::string_view key) {
    if (!take(key, false)) return std::nullopt;
    const toml::node& node = *table_->get(key);
    const toml::array* array = node.as_array();
    if (!array) fail_at(where(key), key_path(key) + " must be an array of strings, got " + type_name(node));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < array->size(); ++i) {
      if (!(*array)[i].is_string())
        fail_at({source_, line_of((*array)[i])},
                key_path(key) + "[" + std::to_string(i) + "] must be a string, got " + type_name((*array)[i]));
      out.push_back((*array)[i].as_string()->get());
    }
    return out;
  }
  std::optional<bool> boolean(std::string_view key) {
    if (!take(key, false)) return std::nullopt;
    const toml::node& node = *table_->get(key);
    if (!node.is_boolean()) fail_at(where(key), key_path(key) + " must be true or false, got " + type_name(node));
    return node.as_boolean()->get();
  }
  std::optional<Section> table(std::string_view key, bool required = false) {
    if (!take(key, required)) return std::nullopt;
    const toml::node& node = *table_->get(key);
    if (!node.is_table()) fail_at(where(key), key_path(key) + " must be a table, got " + type_name(node));
    return Section(*node.as_table(), key_path(key), *source_, line_of(node));
  }
  std::vector<Section> tables(std::string_view key, bool required = false) {
    std::vector<Section> out;
    if (!take(key, required)) return out;
    const toml::node& node = *table_->get(key);
    const toml::array* array = node.as_array();
    if (!array || !array->is_array_of_tables())
      fail_at(where(key), key_path(key) + " must be an array of tables ([[" + key_path(key) + "]]), got " +
                              type_name(node));
    for (std::size_t i = 0; i < array->size(); ++i)
      out.emplace_back(*(*array)[i].as_table(), key_path(key) + "[" + std::to_string(i) + "]", *source_,
                       line_of((*array)[i]));
    return out;
  }

  // Every key not asked for is an error (a typo, or a quantity without its unit).
  void finish() const {
    for (auto&& [key, node] : *table_) {
      const std::string k(key.str());
      if (consumed_.count(k)) continue;
      const Location at{source_, static_cast<int>(key.source().begin.line) > 0 ? static_cast<int>(key.source().begin.line)
                                                                                : line_of(node)};
      for (const auto& [base, dimension] : unit_bases_) {
        if (k == base)
          fail_at(at, key_path(k) + " needs a unit: write " + base + "_" + si_suffix(dimension) + " (units: " +
                          suffix_list(dimension) + ")");
        if (k.rfind(base + "_", 0) == 0)
          fail_at(at, key_path(k) + ": '" + k.substr(base.size() + 1) + "' is not a unit for " + base +
                          " (units: " + suffix_list(dimension) + ")");
      }
      std::string known;
      for (const auto& name : known_) known += std::string(known.empty() ? "" : ", ") + name;
      const std::string hint = did_you_mean(k, known_);
      fail_at(at, "unknown key " + key_path(k) +
                      (!hint.empty() ? hint : known.empty() ? "" : " (known keys here: " + known + ")"));
    }
  }

  [[noreturn]] void fail(std::string_view key, const std::string& message) const { fail_at(where(key), message); }

 private:
  static std::string type_name(const toml::node& node) {
    switch (node.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a number";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      default: return "a date or time";
    }
  }
  double as_number(const toml::node& node, const std::string& name) const {
    if (const auto* f = node.as_floating_point()) return f->get();
    if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
    fail_at({source_, line_of(node)}, name + " must be a number, got " + type_name(node));
  }
  double number_at(const std::string& key, double factor) const {
    return factor * as_number(*table_->get(key), key_path(key));
  }
  bool take(std::string_view key, bool required) {
    known_.insert(std::string(key));
    if (table_->contains(key)) {
      consumed_.insert(std::string(key));
      return true;
    }
    if (required) fail_at(where(), key_path(key) + " is required");
    return false;
  }
  // The key base_<unit> with a unit of this dimension, if present; a second one is an error.
  std::optional<std::pair<std::string, const units::Unit*>> find_unit_key(std::string_view base,
                                                                          const Dimension& dimension, bool required) {
    const std::string b(base);
    unit_bases_[b] = dimension;
    known_.insert(b + "_" + si_suffix(dimension));
    std::optional<std::pair<std::string, const units::Unit*>> found;
    for (auto&& [key, node] : *table_) {
      const std::string k(key.str());
      if (k.rfind(b + "_", 0) != 0) continue;
      const std::string suffix = k.substr(b.size() + 1);
      const units::Unit* unit = nullptr;
      for (const auto& u : units::all_units())
        if (u.suffix == suffix && u.dimension == dimension) unit = &u;
      if (!unit) continue;
      if (found) fail_at({source_, line_of(node)}, key_path(k) + " and " + key_path(found->first) + " give " + b + " twice");
      found = std::pair{k, unit};
      consumed_.insert(k);
    }
    if (found) used_[b] = found->first, used_units_[b] = found->second;
    if (!found && required) {
      for (auto&& [key, node] : *table_) {
        const std::string k(key.str());
        if (k == b)
          fail_at({source_, line_of(node)}, key_path(k) + " needs a unit: write " + b + "_" + si_suffix(dimension) +
                                                " (units: " + suffix_list(dimension) + ")");
        if (k.rfind(b + "_", 0) == 0)
          fail_at({source_, line_of(node)}, key_path(k) + ": '" + k.substr(b.size() + 1) + "' is not a unit for " + b +
                                                " (units: " + suffix_list(dimension) + ")");
      }
      // A misspelt key is reported as what it is, not as the key it was meant to be.
      for (auto&& [key, node] : *table_) {
        const std::string k(key.str());
        if (consumed_.count(k)) continue;
        for (const auto& u : units::all_units()) {
          const std::string tail = "_" + std::string(u.suffix);
          if (u.dimension != dimension || u.suffix.empty() || k.size() <= tail.size() ||
              k.compare(k.size() - tail.size(), tail.size(), tail) != 0)
            continue;
          if (edit_distance(k.substr(0, k.size() - tail.size()), b) <= 2)
            fail_at({source_, line_of(node)}, "unknown key " + key_path(k) + " (did you mean " + b + tail + "?)");
        }
      }
      fail_at(where(), key_path(b + "_" + si_suffix(dimension)) + " is required (units: " + suffix_list(dimension) + ")");
    }
    return found;
  }

  const toml::table* table_;
  std::string path_;
  const std::string* source_;
  int line_;
  std::set<std::string> consumed_, known_;
  std::map<std::string, Dimension> unit_bases_;
  std::map<std::string, std::string> used_;
  std::map<std::string, const units::Unit*> used_units_;

  // A value finite in the file's unit can overflow in SI (storm_duration_h = 1e308 is inf seconds).
  static void check_si_finite(double raw, const units::Unit& unit, const std::string& name) {
    if (std::isfinite(raw) && !std::isfinite(raw * unit.to_si))
      check::fail(name, unit.symbol, "at most " + check::format_number(std::numeric_limits<double>::max() / unit.to_si) +
                                         " (finite in SI units)", raw);
  }
};

template <class F>
auto checked(const Section& s, std::string_view key, F&& f) -> decltype(f()) {
  return located(s.where(key), std::forward<F>(f));
}

hydro::Box read_box(Section& s, int& line) {
  line = s.where().line;
  hydro::Box b;
  b.name = s.string("name").value_or("");
  b.x = s.quantity("x", length).value_or(0.0);
  b.y = s.quantity("y", length).value_or(0.0);
  b.z_bottom = s.quantity("z_bottom", length).value_or(0.0);
  b.length = *s.quantity("length", length, true, Domain::positive);
  b.width = *s.quantity("width", length, true, Domain::positive);
  b.height = *s.quantity("height", length, true, Domain::positive);
  s.finish();
  return b;
}

hydro::VerticalCylinder read_cylinder(Section& s, int& line) {
  line = s.where().line;
  hydro::VerticalCylinder c;
  c.name = s.string("name").value_or("");
  c.x = s.quantity("x", length).value_or(0.0);
  c.y = s.quantity("y", length).value_or(0.0);
  c.z_bottom = s.quantity("z_bottom", length).value_or(0.0);
  c.diameter = *s.quantity("diameter", length, true, Domain::positive);
  c.height = *s.quantity("height", length, true, Domain::positive);
  s.finish();
  return c;
}

hydro::WeightGroup read_weight(Section& s) {
  hydro::WeightGroup w;
  w.name = s.string("name").value_or("");
  w.mass = *s.quantity("mass", mass, true, Domain::positive);
  w.kg = *s.quantity("kg", length, true);
  w.x = s.quantity("x", length).value_or(0.0);
  w.y = s.quantity("y", length).value_or(0.0);
  w.radius_of_gyration_x = s.quantity("radius_of_gyration_x", length, false, Domain::non_negative);
  w.radius_of_gyration_y = s.quantity("radius_of_gyration_y", length, false, Domain::non_negative);
  s.finish();
  return w;
}

void read_tank(Section& s, std::vector<hydro::Tank>& tanks) {
  const std::string name = s.string("name").value_or("");
  const auto count = s.integer("count").value_or(1);
  const double rho = *s.quantity("liquid_density", density, true, Domain::positive);
  const auto diameter = s.quantity("diameter", length, false, Domain::positive);
  const auto tank_length = s.quantity("length", length, false, Domain::positive);
  const auto tank_width = s.quantity("width", length, false, Domain::positive);
  const auto it = s.quantity("free_surface_inertia_transverse", fourth, false, Domain::non_negative);
  const auto il = s.quantity("free_surface_inertia_longitudinal", fourth, false, Domain::non_negative);
  s.finish();
  checked(s, "count", [&] { return check::integer_in_range(count, 1, 100000, s.key_path("count")); });
  const int forms = (diameter ? 1 : 0) + (tank_length || tank_width ? 1 : 0) + (it || il ? 1 : 0);
  if (forms != 1 || (tank_length.has_value() != tank_width.has_value()) || (it.has_value() != il.has_value()))
    fail_at(s.where(), s.path() + " must give its free surface one way: diameter_m (circular), length_m and width_m "
                                  "(rectangular), or free_surface_inertia_transverse_m4 and "
                                  "free_surface_inertia_longitudinal_m4");
  const hydro::Tank tank = diameter       ? hydro::Tank::circular(name, rho, *diameter)
                           : tank_length ? hydro::Tank::rectangular(name, rho, *tank_length, *tank_width)
                                         : hydro::Tank{name, rho, *it, *il};
  for (long long i = 0; i < count; ++i) tanks.push_back(tank);
}

void read_environment(Section& s, Environment& env) {
  env.depth = *s.quantity("depth", length, true, Domain::positive_or_infinite);
  env.g = *s.quantity("g", acceleration, true, Domain::positive);
  env.rho = *s.quantity("rho", density, true, Domain::positive);
  s.finish();
}

CaseMooring read_mooring(Section& s, double total_mass) {
  CaseMooring m;
  m.stiffness = *s.quantity("stiffness", stiffness, true, Domain::positive);
  const auto b = s.quantity("damping", damping, false, Domain::positive);
  const auto ratio = s.number("damping_ratio");
  m.added_mass = s.quantity("added_mass", mass, false, Domain::non_negative).value_or(0.0);
  s.finish();
  if (b.has_value() == ratio.has_value())
    fail_at(s.where(), s.path() + " must give exactly one of damping_n_s_per_m and damping_ratio");
  if (b) {
    m.damping = *b;
  } else {
    checked(s, "damping_ratio", [&] { return check::in_range(*ratio, 1e-6, 1.0, s.key_path("damping_ratio"), "-"); });
    m.damping = 2.0 * *ratio * std::sqrt(m.stiffness * (total_mass + m.added_mass));
  }
  return m;
}

CaseDrift read_drift(Section& s, const Case& c) {
  CaseDrift d;
  d.line = s.where().line;
  const auto heading = s.quantity("heading", angle, true);
  const auto width = s.quantity("loaded_width", length, false, Domain::positive);
  const auto periods = s.quantity_array("periods", time_d, false, Domain::positive);
  const auto omega = s.quantity_array("omega", frequency, false, Domain::positive);
  const auto coefficient = s.number_array("coefficient");
  const auto force = s.quantity_array("force_per_amplitude_squared", per_area_force);
  s.finish();
  s.check_in_range("heading", std::span<const double>(&*heading, 1), 0.0, pi, false);
  d.heading = *heading;
  if (periods.has_value() == omega.has_value())
    fail_at(s.where(), s.path() + " must give exactly one of periods_s and omega_rad_per_s");
  if (coefficient.has_value() == force.has_value())
    fail_at(s.where(), s.path() + " must give exactly one of coefficient (C_D, eq. 4.1) and force_per_amplitude_squared_n_per_m2");
  std::vector<double> w = omega ? *omega : *periods;
  if (periods)
    for (double& x : w) x = two_pi / x;
  std::vector<double> values = coefficient ? *coefficient : *force;
  checked(s, "", [&] {
    check::same_size(w.size(), values.size(), s.key_path(s.key_of(periods ? "periods" : "omega")),
                     s.key_path(coefficient ? "coefficient" : s.key_of("force_per_amplitude_squared")));
    return 0;
  });
  // Ascending in frequency (periods are usually listed ascending, which is descending in omega).
  std::vector<std::size_t> order(w.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return w[a] < w[b]; });
  d.loaded_width = width ? *width : c.structure.body.projected_width(pi - d.heading);
  for (std::size_t i : order) {
    d.omega.push_back(w[i]);
    d.force_per_amplitude_squared.push_back(
        coefficient ? checked(s, "coefficient", [&] {
          return hydro::drift_force_per_amplitude_squared(values[i], d.loaded_width, w[i], c.environment);
        })
                    : values[i]);
  }
  checked(s, s.key_of(periods ? "periods" : "omega"), [&] {
    check::strictly_increasing(d.omega, s.key_path(s.key_of(periods ? "periods" : "omega")) + " as frequencies", "rad/s");
    return 0;
  });
  return d;
}

void read_seas(Section& s, Case& c) {
  auto& seas = c.seas;
  seas.headings = s.quantity_array("headings", angle).value_or(std::vector<double>{0.0});
  const auto widths = s.quantity_array("loaded_widths", length, false, Domain::positive);
  auto regular = s.table("regular");
  const std::string family = s.string("spectrum").value_or("issc");
  const std::string definition = s.string("period_definition").value_or("mean");
  auto& o = seas.family_options;
  o.gamma = s.number("gamma").value_or(o.gamma);
  o.sigma_a = s.number("sigma_a").value_or(o.sigma_a);
  o.sigma_b = s.number("sigma_b").value_or(o.sigma_b);
  o.p = s.number("p").value_or(o.p);
  o.q = s.number("q").value_or(o.q);
  o.swell_sigma = s.quantity("swell_sigma", frequency, false, Domain::positive).value_or(o.swell_sigma);
  const std::string normalisation = s.string("normalisation").value_or("exact");
  const auto lambda = s.number_array("lambda");
  o.second_peak_hs = s.quantity("second_peak_hs", length, false, Domain::non_negative).value_or(0.0);
  o.second_peak_tp = s.quantity("second_peak_period", time_d, false, Domain::positive).value_or(0.0);
  seas.spreading = s.string("spreading").value_or("long-crested");
  seas.spreading_parameter = s.number("spreading_parameter").value_or(0.0);
  auto states = s.tables("sea_state");
  const auto scatter = s.string("scatter_diagram_file");
  auto climate = s.table("climate");
  seas.storm_duration = s.quantity("storm_duration", time_d, false, Domain::positive).value_or(seas.storm_duration);
  s.finish();

  s.check_in_range("headings", seas.headings, 0.0, two_pi, true);
  if (widths) {
    checked(s, s.key_of("loaded_widths"), [&] {
      check::same_size(widths->size(), seas.headings.size(), s.key_path(s.key_of("loaded_widths")),
                       s.key_path(s.key_of("headings")));
      return 0;
    });
    seas.loaded_widths = *widths;
  } else {
    // The width across the waves: relative heading mu means waves travelling towards pi - mu in the body frame.
    for (double h : seas.headings) seas.loaded_widths.push_back(c.structure.body.projected_width(pi - h));
  }
  if (regular) {
    seas.regular_periods = regular->quantity_array("periods", time_d, true, Domain::positive, true).value();
    regular->finish();
    checked(*regular, regular->key_of("periods"), [&] {
      check::strictly_increasing(seas.regular_periods, regular->key_path(regular->key_of("periods")), "s");
      return 0;
    });
  }
  seas.family = checked(s, "spectrum", [&] { return spectra::family_from_string(family); });
  seas.period_definition = checked(s, "period_definition", [&] { return spectra::period_definition_from_string(definition); });
  o.normalisation = checked(s, "normalisation", [&] { return spectra::jonswap_normalisation_from_string(normalisation); });
  if (lambda) {
    checked(s, "lambda", [&] {
      if (lambda->empty() || lambda->size() > 2)
        check::fail("seas.lambda length", "-", "1 or 2 (one per Ochi-Hubble peak)", static_cast<double>(lambda->size()));
      for (std::size_t i = 0; i < lambda->size(); ++i) check::positive((*lambda)[i], "seas.lambda[" + std::to_string(i) + "]", "-");
      return 0;
    });
    o.lambda = {(*lambda)[0], lambda->size() > 1 ? (*lambda)[1] : 1.0};
  }
  checked(s, "spreading", [&] {
    // Mitsuyasu needs the peak frequency of each sea state; a placeholder checks the name and s_max here.
    return spectra::make_spreading(seas.spreading, seas.spreading_parameter, 1.0);
  });
  if (seas.family == spectra::Family::tma) o.depth = c.environment.depth;
  o.g = c.environment.g;
  for (auto& st : states) {
    CaseSeaState state;
    state.name = st.string("name").value_or("");
    state.hs = *st.quantity("hs", length, true, Domain::positive);
    state.period = *st.quantity("period", time_d, true, Domain::positive);
    st.finish();
    // The spectrum must exist for this family and period definition.
    checked(st, "", [&] { return spectra::make_spectrum(seas.family, {state.hs, state.period, seas.period_definition}, o); });
    if (state.name.empty())
      state.name = "Hs " + check::format_number(state.hs) + " m, T " + check::format_number(state.period) + " s";
    seas.sea_states.push_back(state);
  }
  if (climate && scatter)
    s.fail("climate", s.key_path("climate") + " and " + s.key_path("scatter_diagram_file") +
                          " both give the long-term climate: keep one");
  if (scatter) {
    std::filesystem::path p(*scatter);
    if (p.is_relative()) p = c.base_directory / p;
    if (std::filesystem::is_directory(p))
      s.fail("scatter_diagram_file", s.key_path("scatter_diagram_file") + ": " + p.string() + " is a folder, not a file");
    if (!std::filesystem::is_regular_file(p))
      s.fail("scatter_diagram_file", s.key_path("scatter_diagram_file") + ": file " + p.string() + " does not exist");
    seas.scatter_diagram_file = p;
  }
  if (climate) {
    CaseClimate cl;
    cl.line = climate->where().line;
    const std::string file = climate->string("file", true).value();
    const std::string period = climate->string("period").value_or("tz");
    cl.hs_bin = climate->quantity("hs_bin", length, false, Domain::positive).value_or(cl.hs_bin);
    cl.period_bin = climate->quantity("period_bin", time_d, false, Domain::positive).value_or(cl.period_bin);
    cl.structure_heading = climate->quantity("structure_heading", angle, true).value();
    climate->finish();
    if (period != "tz" && period != "tp")
      climate->fail("period", climate->key_path("period") + " [-] must be tz (zero-crossing, tm02) or tp (peak), got " + period);
    cl.period_definition = period == "tp" ? spectra::PeriodDefinition::peak : spectra::PeriodDefinition::zero_crossing;
    std::filesystem::path p(file);
    if (p.is_relative()) p = c.base_directory / p;
    if (!std::filesystem::is_regular_file(p))
      climate->fail("file", climate->key_path("file") + ": file " + p.string() + " does not exist (a `nami buoy batch` climate)");
    cl.file = p;
    seas.climate = cl;
  }
}

void read_hydrodynamics(Section& s, CaseHydrodynamics& h, const std::filesystem::path& base) {
  h.method = s.string("method").value_or(h.method);
  h.matching = s.string("matching").value_or(h.matching);
  const auto modes = s.integer("modes");
  h.tolerance = s.number("tolerance").value_or(h.tolerance);
  const auto panel = s.quantity("panel_size", length, false, Domain::positive);
  h.edge_grading = s.number("edge_grading").value_or(h.edge_grading);
  h.lid = s.string("lid").value_or(h.lid);
  const auto lid_depth = s.quantity("lid_depth", length, false, Domain::non_negative);
  h.self_term = s.string("self_term").value_or(h.self_term);
  h.deep_water = s.boolean("deep_water").value_or(h.deep_water);
  h.strip_beside = s.boolean("strip_beside").value_or(h.strip_beside);
  const auto file = s.string("file");
  const auto ulen = s.quantity("wamit_ulen", length, false, Domain::positive);
  const auto reference = s.quantity_array("reference_point", length);
  s.finish();
  // Cases written before the providers: method named the strip's matching.
  if (h.method == "galerkin" || h.method == "classical") {
    h.matching = h.method;
    h.method = "strip";
  }
  if (h.method != "bem" && h.method != "strip" && h.method != "import" && h.method != "wamit")
    s.fail("method", s.key_path("method") + " [-] must be bem, strip, import or wamit (or galerkin or classical: the strip), got " +
                         h.method);
  if (ulen) h.wamit_ulen = *ulen;
  if (reference) {
    if (reference->size() != 3)
      s.fail("reference_point_m", s.key_path("reference_point_m") + " [m] must be 3 numbers x, y, z (mesh frame), got " +
                                      std::to_string(reference->size()));
    h.reference_point = *reference;
  }
  checked(s, "matching", [&] {
    try {
      return hydro::matching_method_from_string(h.matching);
    } catch (const InvalidArgument&) {
      throw InvalidArgument(s.key_path("matching") + " [-] must be galerkin or classical, got " + h.matching);
    }
  });
  if (modes) {
    h.modes = checked(s, "modes", [&] { return check::integer_in_range(*modes, 0, 96, s.key_path("modes")); });
  }
  checked(s, "tolerance", [&] { return check::in_range(h.tolerance, 1e-12, 0.1, s.key_path("tolerance"), "-"); });
  if (panel) h.panel_size = *panel;
  checked(s, "edge_grading", [&] { return check::in_range(h.edge_grading, 0.0, 1.0, s.key_path("edge_grading"), "-"); });
  checked(s, "lid", [&] {
    try {
      return bem::lid_mode_from_string(h.lid);
    } catch (const InvalidArgument&) {
      throw InvalidArgument(s.key_path("lid") + " [-] must be auto, on or off, got " + h.lid);
    }
  });
  if (lid_depth) h.lid_depth = *lid_depth;
  checked(s, "self_term", [&] {
    try {
      return bem::self_term_from_string(h.self_term);
    } catch (const InvalidArgument&) {
      throw InvalidArgument(s.key_path("self_term") + " [-] must be auto, flux or flat, got " + h.self_term);
    }
  });
  if (file) {
    const bool wamit = h.method == "wamit";
    if (file->empty())
      s.fail("file", s.key_path("file") + (wamit ? " must name the WAMIT files' prefix" : " must name a capytaine NetCDF file") +
                         ", got an empty string");
    std::filesystem::path p(*file);
    if (p.is_relative()) p = base / p;
    const std::filesystem::path required = wamit ? std::filesystem::path(p.string() + ".1") : p;
    if (!std::filesystem::is_regular_file(required))
      s.fail("file", s.key_path("file") + ": file " + required.string() + " does not exist");
    h.file = p;
  }
  if (h.method == "import" && h.file.empty())
    s.fail("method", s.key_path("method") + " = \"import\" needs " + s.key_path("file") + " (a capytaine NetCDF file)");
  if (h.method == "wamit" && h.file.empty())
    s.fail("method", s.key_path("method") + " = \"wamit\" needs " + s.key_path("file") + " (the prefix of the WAMIT files)");
}

void read_outputs(Section& s, CaseOutputs& out) {
  out.directory = s.string("directory").value_or("nami-results");
  const auto formats = s.strings("formats");
  out.plots = s.boolean("plots").value_or(true);
  s.finish();
  if (out.directory.empty()) s.fail("directory", s.key_path("directory") + " must not be empty");
  if (formats) {
    out.csv = out.json = out.netcdf = false;
    for (const auto& f : *formats) {
      if (f == "csv") out.csv = true;
      else if (f == "json") out.json = true;
      else if (f == "netcdf") out.netcdf = true;
      else s.fail("formats", s.key_path("formats") + " [-] must be a list of csv, json, netcdf, got " + f);
    }
  }
}

Case read(const toml::table& root, const std::string& source, const std::filesystem::path& base) {
  Case c;
  c.source = source;
  c.base_directory = base;
  Section top(root, "", source, 1);
  auto header = top.table("case");
  auto environment = top.table("environment");
  auto structure = top.table("structure");
  auto seas = top.table("seas");
  auto hydrodynamics = top.table("hydrodynamics");
  auto outputs = top.table("outputs");
  top.finish();  // a misspelt table first, then what is missing
  if (!environment) fail_at(top.where(), "[environment] is required (depth_m, g_m_per_s2, rho_kg_per_m3)");
  if (!structure) fail_at(top.where(), "[structure] is required");

  if (header) {
    const auto schema = header->integer("schema");
    c.name = header->string("name").value_or("");
    c.description = header->string("description").value_or("");
    c.notes = header->strings("notes").value_or(std::vector<std::string>{});
    header->finish();
    if (schema && *schema != case_schema_version)
      header->fail("schema", "case.schema [-] must be " + std::to_string(case_schema_version) + ", got " +
                                 std::to_string(*schema));
  }
  if (c.name.empty()) c.name = std::filesystem::path(source).stem().string();
  read_environment(*environment, c.environment);

  // Structure: geometry, weights, tanks, added masses, mooring, drift.
  Section& st = *structure;
  auto& loaded = c.structure;
  loaded.draft = st.quantity("draft", length, false, Domain::positive);
  c.weight_tolerance = st.number("weight_tolerance").value_or(c.weight_tolerance);
  std::vector<int> box_lines, cylinder_lines;
  for (auto& b : st.tables("box")) {
    int line = 0;
    loaded.body.boxes.push_back(read_box(b, line));
    box_lines.push_back(line);
  }
  for (auto& cy : st.tables("cylinder")) {
    int line = 0;
    loaded.body.cylinders.push_back(read_cylinder(cy, line));
    cylinder_lines.push_back(line);
  }
  auto weights = st.tables("weight", true);
  for (auto& w : weights) loaded.weights.push_back(read_weight(w));
  for (auto& t : st.tables("tank")) read_tank(t, loaded.tanks);
  if (auto added = st.table("added_mass")) {
    loaded.added_mass.heave = added->quantity("heave", mass, false, Domain::non_negative).value_or(0.0);
    loaded.added_mass.roll = added->quantity("roll", inertia, false, Domain::non_negative).value_or(0.0);
    loaded.added_mass.pitch = added->quantity("pitch", inertia, false, Domain::non_negative).value_or(0.0);
    added->finish();
  }
  loaded.inertia_roll = st.quantity("roll_inertia", inertia, false, Domain::positive);
  loaded.inertia_pitch = st.quantity("pitch_inertia", inertia, false, Domain::positive);
  auto mooring = st.table("mooring");
  auto drift = st.tables("drift");
  st.finish();
  if (loaded.body.boxes.empty() && loaded.body.cylinders.empty())
    st.fail("", "structure needs at least one [[structure.box]] or [[structure.cylinder]]");
  if (loaded.weights.empty()) st.fail("weight", "structure needs at least one [[structure.weight]]");
  checked(st, "weight_tolerance",
          [&] { return check::in_range(c.weight_tolerance, 1e-9, 0.5, st.key_path("weight_tolerance"), "-"); });

  // Inconsistent geometry: overlapping primitives, named with both lines.
  if (const auto pair = loaded.body.first_overlap()) {
    auto describe = [&](const hydro::Body::PrimitiveRef& p) {
      const bool box = std::string(p.kind) == "box";
      const std::string& name = box ? loaded.body.boxes[p.index].name : loaded.body.cylinders[p.index].name;
      const int line = box ? box_lines[p.index] : cylinder_lines[p.index];
      return "structure." + std::string(p.kind) + "[" + std::to_string(p.index) + "]" +
             (name.empty() ? "" : " '" + name + "'") + " (line " + std::to_string(line) + ")";
    };
    const bool box = std::string(pair->first.kind) == "box";
    fail_at({&c.source, box ? box_lines[pair->first.index] : cylinder_lines[pair->first.index]},
            "inconsistent geometry: " + describe(pair->first) + " and " + describe(pair->second) +
                " overlap (primitives may touch but not overlap: their volumes are added)");
  }
  // Physically impossible loads: a centre of gravity outside the structure's height (KG = -1000 m, a KG
  // above the deck), free surfaces larger than the structure's plan (they cannot fit inside it). Each tank's
  // own-axis inertia is at most that of the bounding rectangle of the plan (parallel-axis theorem), so the
  // sum over the tanks must be too.
  // The centre of gravity of all the weights (one group may stand above the deck: Nagasaki's facilities,
  // KG 58.1 m on a 58 m structure).
  const double keel = loaded.body.lowest_point(), top_of_body = loaded.body.highest_point();
  double moment = 0.0, weight_total = 0.0;
  for (const auto& w : loaded.weights) moment += w.mass * w.kg, weight_total += w.mass;
  const double kg_total = moment / weight_total;
  if (!(kg_total >= keel && kg_total <= top_of_body))
    weights.front().fail(weights.front().key_of("kg"),
                         "structure.weight: the weights' KG [m] (from their kg_m) must lie within the structure, in [" +
                             check::format_number(keel) + ", " + check::format_number(top_of_body) +
                             "] m (keel to the top of its highest primitive), got " + check::format_number(kg_total) + " m");
  if (!loaded.tanks.empty()) {
    const double lx = loaded.body.projected_width(0.5 * pi), ly = loaded.body.projected_width(0.0);
    const double limit_t = lx * ly * ly * ly / 12.0, limit_l = ly * lx * lx * lx / 12.0;
    double it = 0.0, il = 0.0;
    for (const auto& t : loaded.tanks) it += t.inertia_transverse, il += t.inertia_longitudinal;
    if (!(it <= limit_t && il <= limit_l))
      st.fail("tank", "structure.tank: the free surfaces (i_T " + check::format_number(it) + " m^4, i_L " +
                          check::format_number(il) + " m^4 in all) are larger than the structure: tanks inside its " +
                          check::format_number(lx) + " x " + check::format_number(ly) +
                          " m plan have at most i_T = " + check::format_number(limit_t) + " m^4 and i_L = " +
                          check::format_number(limit_l) + " m^4");
  }
  // The weights must float, and agree with a given draft: the hydrostatic table is computed here, before
  // anything runs.
  double total_mass = 0.0;
  for (const auto& w : loaded.weights) total_mass += w.mass;
  checked(weights.front(), "", [&] {
    try {
      return hydro::equilibrium_draft(loaded.body, total_mass, c.environment);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("structure.weight: the total mass " + check::format_number(total_mass) +
                            " kg cannot float: " + e.what());
    }
  });
  if (loaded.draft)
    checked(st, st.key_of("draft"), [&] { return hydro::hydrostatic_report(loaded, c.environment, c.weight_tolerance); });
  else hydro::hydrostatic_report(loaded, c.environment, c.weight_tolerance);

  if (mooring) c.mooring = read_mooring(*mooring, total_mass);
  for (auto& d : drift) c.drift.push_back(read_drift(d, c));
  if (seas) {
    read_seas(*seas, c);
  } else {
    c.seas.headings = {0.0};
    c.seas.loaded_widths = {c.structure.body.projected_width(pi)};
  }
  if (hydrodynamics) read_hydrodynamics(*hydrodynamics, c.hydrodynamics, base);
  if (outputs) read_outputs(*outputs, c.outputs);
  return c;
}

}  // namespace

Case parse_case(std::string_view text, const std::string& source_name, const std::filesystem::path& base_directory) {
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    throw InvalidArgument(source_name + ":" + std::to_string(begin.line) + ":" + std::to_string(begin.column) +
                          ": TOML syntax error: " + std::string(e.description()));
  }
  return read(root, source_name, base_directory);
}

Case read_case_file(const std::filesystem::path& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status)) throw IoError("cannot read case file " + path.string() + ": it is a folder, not a file");
  if (!std::filesystem::exists(status)) throw IoError("cannot read case file " + path.string() + ": it does not exist");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read case file " + path.string());
  std::stringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw IoError("reading case file " + path.string() + " failed");
  return parse_case(text.str(), path.string(), path.has_parent_path() ? path.parent_path() : std::filesystem::path("."));
}

std::string_view builtin_case_text() { return detail::builtin_semisub_case; }

Case builtin_case() { return parse_case(builtin_case_text(), "built-in:semisub", std::filesystem::current_path()); }

}  // namespace nami::workflow
