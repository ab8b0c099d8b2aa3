#pragma once
/// \file
/// Locale-independent conversion between numbers and their text (std::from_chars / to_chars), so
/// files read and write the same on every system locale and floating point round-trips exactly.

#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

namespace agrimot::io::detail {

/// The number that is exactly `text` (no surrounding blanks, no leading '+'), or nullopt. Floating
/// point accepts "nan" and "inf" with an optional '-', as printf writes them.
template <class T>
std::optional<T> parse_number(std::string_view text) noexcept {
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

/// The shortest text that parse_number<T> reads back as exactly `value`.
template <class T>
std::string format_number(T value) {
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, ec == std::errc() ? ptr : buffer);
}

}  // namespace agrimot::io::detail
