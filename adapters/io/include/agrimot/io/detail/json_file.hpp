#pragma once
/// \file
/// Whole files as text, and JSON text parsed with errors that name the file: the plumbing the
/// dataset's per-file readers and writers share.

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/io/detail/json_fields.hpp"

namespace agrimot::io::detail {

/// The bytes of the file at `path`; ParseError(path, 0, ...) when it cannot be opened or read (a
/// folder opens as a file on POSIX systems and reads as empty: rejected by name).
inline std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ParseError(path, 0, "is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ParseError(path, 0, "read error");
  return std::move(text).str();
}

/// Writes `text` to the file at `path`, replacing it; Error naming the path on failure.
inline void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot open the file for writing");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw Error(path + ": writing the file failed");
}

/// A SAX handler that only follows where the parser is, so that a syntax error can name the JSON
/// path of the value it broke off in (`frames[3].T_rob_cam[0][1]` for a NaN there).
class JsonErrorLocator {
 public:
  using json = nlohmann::json;

  bool null() { return value(); }
  bool boolean(bool /*unused*/) { return value(); }
  bool number_integer(json::number_integer_t /*unused*/) { return value(); }
  bool number_unsigned(json::number_unsigned_t /*unused*/) { return value(); }
  bool number_float(json::number_float_t /*unused*/, const json::string_t& /*unused*/) {
    return value();
  }
  bool string(json::string_t& /*unused*/) { return value(); }
  bool binary(json::binary_t& /*unused*/) { return value(); }
  bool start_object(std::size_t /*unused*/) { return open(false); }
  bool start_array(std::size_t /*unused*/) { return open(true); }
  bool key(json::string_t& k) {
    levels_.back().key = k;
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string& /*unused*/,
                   const nlohmann::detail::exception& e) {
    position_ = position;
    message_ = e.what();
    path_.clear();
    for (std::size_t i = 0; i < levels_.size(); ++i) {
      const Level& l = levels_[i];
      if (!l.array) {
        if (!l.key.empty()) path_ = member_path(path_, l.key.c_str());
      } else {
        // Deeper levels sit inside this array's last begun element; the innermost is parsing its
        // next one.
        const bool innermost = i + 1 == levels_.size();
        path_ = element_path(path_, innermost ? l.count : l.count - 1);
      }
    }
    return false;
  }

  std::size_t position() const noexcept { return position_; }
  const std::string& message() const noexcept { return message_; }
  const std::string& path() const noexcept { return path_; }

 private:
  struct Level {
    bool array = false;
    std::size_t count = 0;  ///< array elements begun
    std::string key;        ///< object member being read
  };

  bool value() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().count;
    return true;
  }
  bool open(bool array) {
    value();
    levels_.push_back({array, 0, {}});
    return true;
  }
  bool close() {
    levels_.pop_back();
    return true;
  }

  std::vector<Level> levels_;
  std::size_t position_ = 0;
  std::string message_;
  std::string path_;
};

/// `text` parsed as JSON. Malformed text (a syntax error, NaN or Infinity, a number beyond the
/// range of double) is a ParseError at the line of `file` where it was found, naming the JSON
/// path of the value being read.
inline nlohmann::json parse_json_text(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    JsonErrorLocator locator;
    nlohmann::json::sax_parse(text, &locator);
    const std::size_t end = std::min(text.size(), locator.position());
    const auto newlines =
        std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(end), '\n');
    const std::string where = locator.path().empty() ? "" : locator.path() + ": ";
    throw ParseError(file, static_cast<std::size_t>(newlines) + 1,
                     where + "invalid JSON: " + locator.message());
  }
}

/// Runs `parse` and reports the InvalidArgument("<json path>: <problem>") it throws as a
/// ParseError of `file`.
template <class Parse>
auto parse_in_file(const std::string& file, Parse&& parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const InvalidArgument& e) {
    throw ParseError(file, 0, e.what());
  }
}

/// JSON text as the dataset writes it: an object with one member per line and the elements of a
/// member that is an array of objects one per line (a frame, a detection, an object each), members
/// in insertion order, numbers in nlohmann's shortest round-trip form (a double reads back bit for
/// bit), a final newline.
inline std::string json_text(const nlohmann::ordered_json& object) {
  std::string out = "{";
  const char* separator = "\n  ";
  for (const auto& [key, value] : object.items()) {
    out += separator;
    separator = ",\n  ";
    out += nlohmann::ordered_json(key).dump() + ": ";
    const bool rows = value.is_array() && !value.empty() &&
                      std::all_of(value.begin(), value.end(),
                                  [](const nlohmann::ordered_json& e) { return e.is_object(); });
    if (!rows) {
      out += value.dump();
      continue;
    }
    out += "[";
    const char* row_separator = "\n    ";
    for (const auto& element : value) {
      out += row_separator;
      row_separator = ",\n    ";
      out += element.dump();
    }
    out += "\n  ]";
  }
  out += "\n}\n";
  return out;
}

}  // namespace agrimot::io::detail
