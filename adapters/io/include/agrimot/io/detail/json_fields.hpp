#pragma once
/// \file
/// Reading typed fields out of parsed JSON. Every check throws InvalidArgument("<path>: <problem>")
/// with the JSON path of the offending value (`frames[3].T_rob_cam[1][2]`); the caller that knows
/// the file turns it into a ParseError.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "agrimot/core/error.hpp"

namespace agrimot::io::detail {

/// Throws InvalidArgument("<path>: <problem>") unless `ok`.
inline void require(bool ok, const std::string& path, const std::string& problem) {
  if (!ok) throw InvalidArgument(path + ": " + problem);
}

/// The path of member `key` of the value at `path` ("" is the document).
inline std::string member_path(const std::string& path, const char* key) {
  return path.empty() ? std::string(key) : path + "." + key;
}

/// The path of element `i` of the array at `path`.
inline std::string element_path(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

/// Member `key` of `object` (the value at `path`); "missing" when absent.
inline const nlohmann::json& field(const nlohmann::json& object, const char* key,
                                   const std::string& path) {
  const auto it = object.find(key);
  require(it != object.end(), member_path(path, key), "missing");
  return *it;
}

/// Member `key` of `object`, or null when it has none.
inline const nlohmann::json* optional_field(const nlohmann::json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

/// Throws unless `value` is a JSON object.
inline const nlohmann::json& object(const nlohmann::json& value, const std::string& path) {
  require(value.is_object(), path.empty() ? "document" : path, "must be an object");
  return value;
}

/// Throws unless `value` is a JSON array.
inline const nlohmann::json& array(const nlohmann::json& value, const std::string& path) {
  require(value.is_array(), path, "must be an array");
  return value;
}

/// A JSON number as a double (integers convert exactly up to 2^53).
inline double number(const nlohmann::json& value, const std::string& path) {
  require(value.is_number(), path, "must be a number");
  return value.get<double>();
}

/// A JSON number that is finite: JSON has no NaN or infinity, but an overflowing literal such as
/// 1e999 parses to infinity.
inline double finite_number(const nlohmann::json& value, const std::string& path) {
  const double v = number(value, path);
  require(std::isfinite(v), path, "must be a finite number");
  return v;
}

/// Reads an array of exactly `n` numbers into out[0..n).
inline void numbers(const nlohmann::json& value, std::size_t n, const std::string& path,
                    double* out) {
  require(value.is_array() && value.size() == n, path,
          "must be an array of " + std::to_string(n) + " numbers");
  for (std::size_t i = 0; i < n; ++i) out[i] = number(value[i], element_path(path, i));
}

/// Reads an array of exactly `n` finite numbers into out[0..n).
inline void finite_numbers(const nlohmann::json& value, std::size_t n, const std::string& path,
                           double* out) {
  require(value.is_array() && value.size() == n, path,
          "must be an array of " + std::to_string(n) + " numbers");
  for (std::size_t i = 0; i < n; ++i) out[i] = finite_number(value[i], element_path(path, i));
}

/// A JSON integer (not 1.0, not 1e3) in [low, high].
template <class Int>
Int integer(const nlohmann::json& value, const std::string& path,
            Int low = std::numeric_limits<Int>::min(), Int high = std::numeric_limits<Int>::max()) {
  require(value.is_number_integer(), path, "must be an integer");
  const std::string range = "must be an integer in [" + std::to_string(low) + ", " +
                            std::to_string(high) + "], is " + value.dump();
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    require(v <= static_cast<std::uint64_t>(high), path, range);
    const auto out = static_cast<Int>(v);
    require(out >= low, path, range);
    return out;
  }
  const auto v = value.get<std::int64_t>();
  require(v >= static_cast<std::int64_t>(low) && v <= static_cast<std::int64_t>(high), path, range);
  return static_cast<Int>(v);
}

/// A JSON string.
inline const std::string& string(const nlohmann::json& value, const std::string& path) {
  require(value.is_string(), path, "must be a string");
  return value.get_ref<const std::string&>();
}

/// A JSON boolean.
inline bool boolean(const nlohmann::json& value, const std::string& path) {
  require(value.is_boolean(), path, "must be true or false");
  return value.get<bool>();
}

}  // namespace agrimot::io::detail
