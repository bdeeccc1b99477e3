// Private helper of the JSON readers (RAO tables, scatter diagrams): parsing with errors that name
// the source.
#pragma once

#include <nlohmann/json.hpp>

#include <string_view>
#include <vector>

namespace nami::io::detail {

/// The JSON object in `text`; InvalidArgument "<source>: not valid JSON (...)" or "<source>: <what>
/// is a JSON object (docs/file_formats.md)" otherwise.
nlohmann::json parse_json_object(std::string_view text, std::string_view source, std::string_view what);

/// The numbers of the JSON array `value` (named `what`); InvalidArgument "<source>: '<what>' must be
/// an array of numbers (docs/file_formats.md)" otherwise. The numbers are not checked for finiteness.
std::vector<double> json_numbers(const nlohmann::json& value, std::string_view what, std::string_view source);

}  // namespace nami::io::detail
