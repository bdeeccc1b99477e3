#include "nami/io/netcdf.hpp"

#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/detail/netcdf_classic_header.hpp"
#include "nami/core/check.hpp"
#include "nami/core/error.hpp"

namespace nami::io {

namespace {
void check_nc(int status, const std::string& what, const std::filesystem::path& path) {
  if (status != NC_NOERR) throw IoError("NetCDF: " + what + " (" + path.string() + "): " + nc_strerror(status));
}

std::size_t product(const std::vector<std::size_t>& sizes) {
  std::size_t n = 1;
  for (auto s : sizes) n *= s;
  return n;
}
}  // namespace

void NetcdfDataset::add_dimension(const std::string& name, std::size_t size) {
  for (const auto& [existing, n] : dimensions_)
    if (existing == name) throw InvalidArgument("NetCDF dimension '" + name + "' defined twice");
  dimensions_.emplace_back(name, size);
}

std::size_t NetcdfDataset::dimension_size(const std::string& name) const {
  for (const auto& [existing, n] : dimensions_)
    if (existing == name) return n;
  throw InvalidArgument("NetCDF dimension '" + name + "' is not defined");
}

void NetcdfDataset::add_variable(const std::string& name, std::vector<std::string> dimensions,
                                 std::vector<double> values, std::map<std::string, std::string> attributes) {
  std::vector<std::size_t> sizes;
  for (const auto& d : dimensions) sizes.push_back(dimension_size(d));
  if (product(sizes) != values.size())
    throw InvalidArgument("NetCDF variable '" + name + "' has " + std::to_string(values.size()) +
                          " values for dimensions of total size " + std::to_string(product(sizes)));
  variables_.push_back({name, std::move(dimensions), std::move(values), {}, std::move(attributes), {}});
}

void NetcdfDataset::add_float_variable(const std::string& name, std::vector<std::string> dimensions,
                                       std::vector<float> values, std::map<std::string, std::string> attributes) {
  std::vector<std::size_t> sizes;
  for (const auto& d : dimensions) sizes.push_back(dimension_size(d));
  if (product(sizes) != values.size())
    throw InvalidArgument("NetCDF variable '" + name + "' has " + std::to_string(values.size()) +
                          " values for dimensions of total size " + std::to_string(product(sizes)));
  variables_.push_back({name, std::move(dimensions), {}, {}, std::move(attributes), std::move(values)});
}

void NetcdfDataset::add_string_variable(const std::string& name, const std::string& dimension,
                                        std::vector<std::string> values, std::map<std::string, std::string> attributes) {
  if (dimension_size(dimension) != values.size())
    throw InvalidArgument("NetCDF string variable '" + name + "' does not match dimension '" + dimension + "'");
  variables_.push_back({name, {dimension}, {}, std::move(values), std::move(attributes), {}});
}

void NetcdfDataset::set_attribute(const std::string& name, const std::string& value) { attributes_[name] = value; }

void write_netcdf(const NetcdfDataset& dataset, const std::filesystem::path& path) {
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  int id = -1;
  check_nc(nc_create(temporary.c_str(), NC_CLOBBER | NC_NETCDF4, &id), "cannot create", temporary);
  auto fail = [&](int status, const std::string& what) {
    if (status != NC_NOERR) {
      nc_close(id);
      std::filesystem::remove(temporary);
      check_nc(status, what, path);
    }
  };
  std::map<std::string, int> dim_ids;
  for (const auto& [name, size] : dataset.dimensions()) {
    int dim = 0;
    fail(nc_def_dim(id, name.c_str(), size, &dim), "defining dimension " + name);
    dim_ids[name] = dim;
  }
  for (const auto& [name, value] : dataset.attributes())
    fail(nc_put_att_text(id, NC_GLOBAL, name.c_str(), value.size(), value.c_str()), "attribute " + name);
  std::vector<int> var_ids;
  for (const auto& v : dataset.variables()) {
    std::vector<int> dims;
    for (const auto& d : v.dimensions) dims.push_back(dim_ids.at(d));
    int var = 0;
    const nc_type type = !v.strings.empty() ? NC_STRING : (!v.float_values.empty() ? NC_FLOAT : NC_DOUBLE);
    fail(nc_def_var(id, v.name.c_str(), type, static_cast<int>(dims.size()), dims.data(), &var),
         "defining variable " + v.name);
    // Every numeric variable is written whole below: no fill values first (HDF5 would write them all).
    if (!v.values.empty() || !v.float_values.empty()) fail(nc_def_var_fill(id, var, NC_NOFILL, nullptr), "fill mode of " + v.name);
    for (const auto& [name, value] : v.attributes)
      fail(nc_put_att_text(id, var, name.c_str(), value.size(), value.c_str()), "attribute " + v.name + ":" + name);
    var_ids.push_back(var);
  }
  fail(nc_enddef(id), "ending definitions");
  for (std::size_t i = 0; i < dataset.variables().size(); ++i) {
    const auto& v = dataset.variables()[i];
    if (!v.strings.empty()) {
      std::vector<const char*> pointers;
      for (const auto& s : v.strings) pointers.push_back(s.c_str());
      fail(nc_put_var_string(id, var_ids[i], pointers.data()), "writing " + v.name);
    } else if (!v.values.empty()) {
      fail(nc_put_var_double(id, var_ids[i], v.values.data()), "writing " + v.name);
    } else if (!v.float_values.empty()) {
      fail(nc_put_var_float(id, var_ids[i], v.float_values.data()), "writing " + v.name);
    }
  }
  fail(nc_close(id), "closing");
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw IoError("cannot move " + temporary.string() + " to " + path.string() + ": " + error.message());
}

NetcdfFile::NetcdfFile(const std::filesystem::path& path) : path_(path) {
  if (!std::filesystem::exists(path)) throw IoError("NetCDF file not found: " + path.string());
  // A classic-format header whose counts exceed the file is refused before netCDF-C allocates for them.
  std::error_code error;
  const auto file_size = std::filesystem::file_size(path, error);
  if (!error) {
    std::string header(static_cast<std::size_t>(std::min<std::uintmax_t>(file_size, 1u << 20)), '\0');
    std::ifstream(path, std::ios::binary).read(header.data(), static_cast<std::streamsize>(header.size()));
    if (const auto problem = detail::classic_header_problem(header, static_cast<std::size_t>(file_size)))
      throw IoError("NetCDF: cannot open (" + path.string() + "): corrupt classic header: " + *problem);
  }
  check_nc(nc_open(path.c_str(), NC_NOWRITE, &id_), "cannot open", path);
}

NetcdfFile::~NetcdfFile() {
  if (id_ >= 0) nc_close(id_);
}

std::optional<NetcdfFile::Location> NetcdfFile::locate(const std::string& path) const {
  int group = id_;
  std::string rest = path;
  std::size_t slash = 0;
  while ((slash = rest.find('/')) != std::string::npos) {
    const std::string name = rest.substr(0, slash);
    int child = 0;
    if (nc_inq_ncid(group, name.c_str(), &child) != NC_NOERR) return std::nullopt;
    group = child;
    rest = rest.substr(slash + 1);
  }
  int variable = 0;
  if (nc_inq_varid(group, rest.c_str(), &variable) != NC_NOERR) return std::nullopt;
  return Location{group, variable};
}

NetcdfFile::Location NetcdfFile::require(const std::string& path) const {
  const auto location = locate(path);
  if (!location) throw IoError("NetCDF variable '" + path + "' not found in " + path_.string());
  return *location;
}

bool NetcdfFile::has_variable(const std::string& path) const { return locate(path).has_value(); }

std::vector<std::pair<std::string, std::size_t>> NetcdfFile::shape(const std::string& path) const {
  const Location at = require(path);
  int ndims = 0;
  check_nc(nc_inq_varndims(at.group, at.variable, &ndims), "dimensions of " + path, path_);
  std::vector<int> dims(static_cast<std::size_t>(ndims));
  check_nc(nc_inq_vardimid(at.group, at.variable, dims.data()), "dimensions of " + path, path_);
  std::vector<std::pair<std::string, std::size_t>> out;
  for (int d : dims) {
    char name[NC_MAX_NAME + 1] = {};
    std::size_t length = 0;
    check_nc(nc_inq_dim(at.group, d, name, &length), "dimension of " + path, path_);
    out.emplace_back(name, length);
  }
  return out;
}

std::size_t NetcdfFile::value_count(const std::string& path) const {
  const Location at = require(path);
  std::size_t n = 1;
  for (const auto& [name, length] : shape(path)) {
    if (length != 0 && n > std::numeric_limits<std::size_t>::max() / length)
      throw IoError("NetCDF variable '" + path + "' in " + path_.string() + ": its dimensions overflow");
    n *= length;
  }
  // A classic-format file stores its values uncompressed, so a variable cannot hold more values than
  // the file has bytes for; a corrupted dimension length (a 1.4 kB file declaring 32 million bounds,
  // found by tests/fuzz/fuzz_cdip) would otherwise be read as fill values into gigabytes. NetCDF-4
  // files compress, so there the check is left to netCDF-C.
  int format = 0;
  nc_type type = 0;
  std::size_t type_size = 0;
  std::error_code error;
  const auto file_size = std::filesystem::file_size(path_, error);
  if (!error && nc_inq_format(at.group, &format) == NC_NOERR && format != NC_FORMAT_NETCDF4 &&
      format != NC_FORMAT_NETCDF4_CLASSIC && nc_inq_vartype(at.group, at.variable, &type) == NC_NOERR &&
      nc_inq_type(at.group, type, nullptr, &type_size) == NC_NOERR && type_size > 0 && n > file_size / type_size)
    throw IoError("NetCDF variable '" + path + "' in " + path_.string() + " declares " + std::to_string(n) +
                  " values, more than the file of " + std::to_string(file_size) + " bytes holds (a corrupt file)");
  return n;
}

std::vector<double> NetcdfFile::read(const std::string& path) const {
  std::vector<double> values(value_count(path));
  const Location at = require(path);
  if (!values.empty()) check_nc(nc_get_var_double(at.group, at.variable, values.data()), "reading " + path, path_);
  return values;
}

std::vector<float> NetcdfFile::read_float(const std::string& path) const {
  std::vector<float> values(value_count(path));
  const Location at = require(path);
  if (!values.empty()) check_nc(nc_get_var_float(at.group, at.variable, values.data()), "reading " + path, path_);
  return values;
}

std::vector<std::string> NetcdfFile::read_strings(const std::string& path) const {
  const Location at = require(path);
  nc_type type = 0;
  check_nc(nc_inq_vartype(at.group, at.variable, &type), "type of " + path, path_);
  const auto dims = shape(path);
  if (type == NC_STRING) {
    std::size_t n = 1;
    for (const auto& [name, length] : dims) n *= length;
    std::vector<char*> raw(n, nullptr);
    check_nc(nc_get_var_string(at.group, at.variable, raw.data()), "reading " + path, path_);
    std::vector<std::string> out(raw.begin(), raw.end());
    nc_free_string(n, raw.data());
    return out;
  }
  if (type == NC_CHAR) {
    const std::size_t width = dims.empty() ? 1 : dims.back().second;
    const std::size_t count = dims.size() <= 1 ? 1 : dims.front().second;
    std::vector<char> raw(width * count);
    check_nc(nc_get_var_text(at.group, at.variable, raw.data()), "reading " + path, path_);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < count; ++i) {
      std::string s(raw.data() + i * width, width);
      s.erase(s.find_last_not_of(std::string("\0 ", 2)) + 1);
      out.push_back(s);
    }
    return out;
  }
  throw IoError("NetCDF variable '" + path + "' in " + path_.string() + " is not text");
}

NetcdfFile::Location NetcdfFile::attribute_owner(const std::string& variable_path) const {
  return variable_path.empty() ? Location{id_, NC_GLOBAL} : require(variable_path);
}

std::optional<std::string> NetcdfFile::attribute(const std::string& variable_path, const std::string& name) const {
  const auto [group, variable] = attribute_owner(variable_path);
  nc_type type = 0;
  std::size_t length = 0;
  if (nc_inq_att(group, variable, name.c_str(), &type, &length) != NC_NOERR) return std::nullopt;
  if (type == NC_CHAR) {
    std::string text(length, '\0');
    check_nc(nc_get_att_text(group, variable, name.c_str(), text.data()), "attribute " + name, path_);
    return text;
  }
  if (type == NC_STRING) {
    std::vector<char*> raw(length, nullptr);
    check_nc(nc_get_att_string(group, variable, name.c_str(), raw.data()), "attribute " + name, path_);
    std::string text = length ? raw[0] : "";
    nc_free_string(length, raw.data());
    return text;
  }
  const auto value = numeric_attribute(variable_path, name);
  if (!value) return std::nullopt;
  return check::format_number(*value);
}

std::optional<double> NetcdfFile::numeric_attribute(const std::string& variable_path, const std::string& name) const {
  const auto [group, variable] = attribute_owner(variable_path);
  nc_type type = 0;
  std::size_t length = 0;
  if (nc_inq_att(group, variable, name.c_str(), &type, &length) != NC_NOERR) return std::nullopt;
  if (type == NC_CHAR || type == NC_STRING || length == 0) return std::nullopt;
  std::vector<double> values(length);
  check_nc(nc_get_att_double(group, variable, name.c_str(), values.data()), "attribute " + name, path_);
  return values.front();
}

}  // namespace nami::io
