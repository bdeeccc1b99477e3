#include "nami/core/check.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

namespace nami::check {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

namespace {
std::string describe(std::string_view name, std::string_view unit) {
  std::string text(name);
  text += " [";
  text += unit.empty() ? std::string_view("-") : unit;
  text += "]";
  return text;
}
}  // namespace

void fail(std::string_view name, std::string_view unit, std::string_view domain,
          std::string_view received) {
  std::string message = describe(name, unit);
  message += " must be ";
  message += domain;
  message += ", got ";
  message += received;
  throw InvalidArgument(message);
}

void fail(std::string_view name, std::string_view unit, std::string_view domain, double value) {
  fail(name, unit, domain, std::string_view(format_number(value)));
}

double finite(double value, std::string_view name, std::string_view unit) {
  if (!std::isfinite(value)) fail(name, unit, "finite", value);
  return value;
}

double positive(double value, std::string_view name, std::string_view unit) {
  if (!(value > 0.0) || !std::isfinite(value)) fail(name, unit, "> 0 and finite", value);
  return value;
}

double non_negative(double value, std::string_view name, std::string_view unit) {
  if (!(value >= 0.0) || !std::isfinite(value)) fail(name, unit, ">= 0 and finite", value);
  return value;
}

double positive_or_infinite(double value, std::string_view name, std::string_view unit) {
  if (!(value > 0.0)) fail(name, unit, "> 0 (or inf)", value);
  return value;
}

double greater_than(double value, double lower, std::string_view name, std::string_view unit) {
  if (!(value > lower) || !std::isfinite(value)) fail(name, unit, "> " + format_number(lower), value);
  return value;
}

double in_range(double value, double lower, double upper, std::string_view name,
                std::string_view unit) {
  if (!(value >= lower && value <= upper))
    fail(name, unit, "in [" + format_number(lower) + ", " + format_number(upper) + "]", value);
  return value;
}

int integer_in_range(long long value, long long lower, long long upper, std::string_view name) {
  if (value < lower || value > upper)
    fail(name, "-", "an integer in [" + std::to_string(lower) + ", " + std::to_string(upper) + "]",
         std::string_view(std::to_string(value)));
  return static_cast<int>(value);
}

void not_empty(std::size_t size, std::string_view name) {
  if (size == 0) fail(name, "-", "a non-empty array", std::string_view("an empty array"));
}

void all_finite(std::span<const double> values, std::string_view name, std::string_view unit) {
  // Blocks of 64 without an exit (a loop the compiler vectorises; a record is checked several times per analysis);
  // the first non-finite value is looked for only in a block that has one. |NaN| <= max is false.
  constexpr std::size_t block = 64;
  for (std::size_t start = 0; start < values.size(); start += block) {
    const std::size_t end = std::min(values.size(), start + block);
    bool finite = true;
    for (std::size_t i = start; i < end; ++i) finite &= std::abs(values[i]) <= std::numeric_limits<double>::max();
    if (finite) continue;
    for (std::size_t i = start; i < end; ++i)
      if (!std::isfinite(values[i]))
        fail(std::string(name) + "[" + std::to_string(i) + "]", unit, "finite", values[i]);
  }
}

void all_non_negative(std::span<const double> values, std::string_view name,
                      std::string_view unit) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!(values[i] >= 0.0) || !std::isfinite(values[i]))
      fail(std::string(name) + "[" + std::to_string(i) + "]", unit, ">= 0 and finite", values[i]);
}

void strictly_increasing(std::span<const double> values, std::string_view name,
                         std::string_view unit) {
  not_empty(values.size(), name);
  all_finite(values, name, unit);
  for (std::size_t i = 1; i < values.size(); ++i)
    if (!(values[i] > values[i - 1]))
      fail(std::string(name) + "[" + std::to_string(i) + "]", unit,
           "> the previous element " + format_number(values[i - 1]) + " (strictly increasing)",
           values[i]);
}

void same_size(std::size_t a, std::size_t b, std::string_view name_a, std::string_view name_b) {
  if (a != b)
    throw InvalidArgument(std::string(name_a) + " and " + std::string(name_b) +
                          " must have the same length, got " + std::to_string(a) + " and " +
                          std::to_string(b));
}

}  // namespace nami::check
