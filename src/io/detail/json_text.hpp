// Private helper of the JSON readers (RAO tables, scatter diagrams): parsing with errors that name
// the source.
#pragma once

#include <nlohmann/json.hpp>

#include <string_view>

namespace nami::io::detail {

/// The JSON object in `text`; InvalidArgument "<source>: not valid JSON (...)" or "<source>: <what>
/// is a JSON object (docs/file_formats.md)" otherwise.
nlohmann::json parse_json_object(std::string_view text, std::string_view source, std::string_view what);

}  // namespace nami::io::detail
