// NetCDF-4 files through netCDF-C (Debian's libnetcdf-dev): a small dataset model for writing
// (dimensions, numeric and string variables, attributes; the file is written atomically), and a
// reader that addresses variables by path ("Group/var", or "var" at the root).
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace nami::io {

struct NetcdfVariable {
  std::string name;
  std::vector<std::string> dimensions;  ///< names, slowest-varying first (row-major data)
  std::vector<double> values;           ///< numeric data (empty for string variables)
  std::vector<std::string> strings;     ///< 1-D string data (a coordinate of labels), else empty
  std::map<std::string, std::string> attributes;  ///< text attributes ("units", "long_name", ...)
  std::vector<float> float_values;  ///< numeric data stored as 32-bit float (add_float_variable), else empty
};

/// A dataset to write. Complex quantities follow capytaine's layout: a trailing dimension
/// "complex" of size 2 holding (real, imaginary).
class NetcdfDataset {
 public:
  void add_dimension(const std::string& name, std::size_t size);
  /// Numeric variable (stored as double) over existing dimensions; values.size() must equal their product.
  void add_variable(const std::string& name, std::vector<std::string> dimensions, std::vector<double> values,
                    std::map<std::string, std::string> attributes = {});
  /// Numeric variable stored as 32-bit float (7 significant digits): for large arrays such as a
  /// station-year's efth (1.6 GB so, 3.2 GB in double, in memory and on disk).
  void add_float_variable(const std::string& name, std::vector<std::string> dimensions, std::vector<float> values,
                          std::map<std::string, std::string> attributes = {});
  /// 1-D string variable over an existing dimension (labels such as radiating_dof = Surge, Heave).
  void add_string_variable(const std::string& name, const std::string& dimension, std::vector<std::string> values,
                           std::map<std::string, std::string> attributes = {});
  void set_attribute(const std::string& name, const std::string& value);

  [[nodiscard]] const std::vector<std::pair<std::string, std::size_t>>& dimensions() const { return dimensions_; }
  [[nodiscard]] const std::vector<NetcdfVariable>& variables() const { return variables_; }
  [[nodiscard]] const std::map<std::string, std::string>& attributes() const { return attributes_; }
  [[nodiscard]] std::size_t dimension_size(const std::string& name) const;

 private:
  std::vector<std::pair<std::string, std::size_t>> dimensions_;
  std::vector<NetcdfVariable> variables_;
  std::map<std::string, std::string> attributes_;
};

/// Writes the dataset as NetCDF-4 to `path` (through a temporary sibling, renamed on success).
void write_netcdf(const NetcdfDataset& dataset, const std::filesystem::path& path);

/// Read access to an existing NetCDF file. Paths name a variable in a group: "Wave/Hs"; "x" is at
/// the root. Every failure is an IoError naming the file and the variable.
class NetcdfFile {
 public:
  explicit NetcdfFile(const std::filesystem::path& path);
  ~NetcdfFile();
  NetcdfFile(const NetcdfFile&) = delete;
  NetcdfFile& operator=(const NetcdfFile&) = delete;

  [[nodiscard]] bool has_variable(const std::string& path) const;
  /// Dimension names and lengths of a variable.
  [[nodiscard]] std::vector<std::pair<std::string, std::size_t>> shape(const std::string& path) const;
  /// All values converted to double (netCDF-C converts any numeric type), row-major.
  [[nodiscard]] std::vector<double> read(const std::string& path) const;
  /// The same in single precision (a float variable read without a double copy: a station-year's efth).
  [[nodiscard]] std::vector<float> read_float(const std::string& path) const;
  /// A 1-D string or char variable.
  [[nodiscard]] std::vector<std::string> read_strings(const std::string& path) const;
  /// A text or numeric attribute of a variable (numeric ones formatted), or of the file when
  /// variable_path is empty; nullopt when absent.
  [[nodiscard]] std::optional<std::string> attribute(const std::string& variable_path, const std::string& name) const;
  /// The numeric value of an attribute (e.g. _FillValue), nullopt when absent.
  [[nodiscard]] std::optional<double> numeric_attribute(const std::string& variable_path, const std::string& name) const;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  [[nodiscard]] std::size_t value_count(const std::string& path) const;
  struct Location {
    int group = 0;
    int variable = 0;
  };
  [[nodiscard]] std::optional<Location> locate(const std::string& path) const;
  [[nodiscard]] Location require(const std::string& path) const;
  /// The variable of an attribute, or the file (NC_GLOBAL) when variable_path is empty.
  [[nodiscard]] Location attribute_owner(const std::string& variable_path) const;

  std::filesystem::path path_;
  int id_ = -1;
};

}  // namespace nami::io
