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

std::vector<double> json_numbers(const nlohmann::json& value, std::string_view what, std::string_view source) {
  auto fail = [&](const char* rule) {
    throw InvalidArgument(std::string(source) + ": '" + std::string(what) + "' must " + rule + " (docs/file_formats.md)");
  };
  if (!value.is_array()) fail("be an array of numbers");
  std::vector<double> out;
  for (const auto& x : value) {
    if (!x.is_number()) fail("contain numbers only");
    out.push_back(x.get<double>());
  }
  return out;
}

}  // namespace nami::io::detail
