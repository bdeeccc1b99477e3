#include "io/detail/json_text.hpp"

#include <string>

#include "nami/core/error.hpp"

namespace nami::io::detail {

nlohmann::json parse_json_object(std::string_view text, std::string_view source, std::string_view what) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(std::string(source) + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object())
    throw InvalidArgument(std::string(source) + ": " + std::string(what) + " is a JSON object (docs/file_formats.md)");
  return j;
}

}  // namespace nami::io::detail
