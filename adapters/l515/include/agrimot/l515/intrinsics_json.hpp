#pragma once
/// \file
/// Intrinsics as JSON: the rs2_intrinsics fields that scripts dump from the SDK (pyrealsense2's
/// intrinsics, rs-enumerate-devices values) and the per-camera blocks of OAK / DepthAI configs
/// such as "color_int".
///
/// An object holds width, height, fx, fy, ppx (or cx), ppy (or cy) and optionally:
///   model        a name — "Brown Conrady" as the SDK prints it, "brown_conrady", or
///                pyrealsense2's "distortion.brown_conrady" — or the rs2_distortion number;
///                absent means none, which then needs coeffs absent or all zero;
///   coeffs       5 numbers k1 k2 p1 p2 k3;
///   depth_scale  metres per depth count ("DepthScale" also read); default_depth_scale if absent.
/// DepthAI's "coefs" (14 coefficients of OpenCV's rational model, which no SDK model matches) are
/// an error unless ForeignDistortion::ignore says to read the block as a plain pinhole.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

#include <nlohmann/json.hpp>

#include "agrimot/core/error.hpp"
#include "agrimot/l515/intrinsics.hpp"

namespace agrimot::l515 {

/// What to do with distortion coefficients of a model the SDK does not have (DepthAI "coefs").
enum class ForeignDistortion {
  reject,  ///< throw ParseError when any is non-zero
  ignore,  ///< read the block as a pinhole (model none), as DepthAI demos that skip them do
};

namespace detail {

/// "Brown Conrady", "brown-conrady", "distortion.brown_conrady", "RS2_DISTORTION_BROWN_CONRADY"
/// all become "brown_conrady".
inline std::string model_key(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) {
    return c == ' ' || c == '-' ? '_' : static_cast<char>(std::tolower(c));
  });
  for (const std::string prefix : {"distortion.", "rs2_distortion_"}) {
    if (name.rfind(prefix, 0) == 0) name.erase(0, prefix.size());
  }
  return name;
}

class JsonFields {
 public:
  JsonFields(const nlohmann::json& j, std::string source, std::string where)
      : j_(j), source_(std::move(source)), where_(std::move(where)) {
    if (!j_.is_object()) fail(where_.empty() ? "the document" : where_, "is not an object");
  }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw ParseError(source_, 0, field + ": " + what);
  }
  std::string path(const std::string& key) const { return where_ + "/" + key; }
  bool has(const char* key) const { return j_.contains(key); }
  const nlohmann::json& at(const char* key) const { return j_.at(key); }

  /// The first of `keys` present, as a finite number.
  double number(std::initializer_list<const char*> keys) const {
    for (const char* key : keys) {
      if (!has(key)) continue;
      const auto& v = at(key);
      if (!v.is_number()) fail(path(key), "expected a number, found " + std::string(v.type_name()));
      const double d = v.get<double>();
      if (!std::isfinite(d)) fail(path(key), "is not finite");
      return d;
    }
    fail(path(*keys.begin()), "missing");
  }

  int integer(const char* key) const {
    if (!has(key)) fail(path(key), "missing");
    const auto& v = at(key);
    if (!v.is_number_integer() || v.get<long long>() <= 0 || v.get<long long>() > 1 << 30) {
      fail(path(key), "expected a positive integer, found " + v.dump());
    }
    return v.get<int>();
  }

 private:
  const nlohmann::json& j_;
  std::string source_;
  std::string where_;
};

inline DistortionModel parse_model(const JsonFields& f, const nlohmann::json& v) {
  const std::string field = f.path("model");
  if (v.is_number_integer()) {
    const long long n = v.get<long long>();
    if (n == 0 || n == 2 || n == 4) return static_cast<DistortionModel>(n);
    f.fail(field, "rs2_distortion " + v.dump() +
                      " is not one of none (0), inverse_brown_conrady (2), brown_conrady (4)");
  }
  if (!v.is_string()) f.fail(field, "expected a name or an rs2_distortion number");
  const std::string key = model_key(v.get<std::string>());
  if (key == "none") return DistortionModel::none;
  if (key == "brown_conrady") return DistortionModel::brown_conrady;
  if (key == "inverse_brown_conrady") return DistortionModel::inverse_brown_conrady;
  f.fail(field, "'" + v.get<std::string>() +
                    "' is not one of None, Brown Conrady, Inverse Brown Conrady (the models "
                    "deprojection supports)");
}

}  // namespace detail

/// Intrinsics from a JSON object laid out as this file's comment says. `source` names the file in
/// errors, `where` the object's place in it (a JSON pointer, "" for the document). Throws
/// ParseError naming the offending field.
inline Intrinsics intrinsics_from_json(const nlohmann::json& j, const std::string& source = "",
                                       const std::string& where = "",
                                       ForeignDistortion foreign = ForeignDistortion::reject) {
  const detail::JsonFields f(j, source, where);
  Intrinsics in;
  in.width = f.integer("width");
  in.height = f.integer("height");
  in.fx = f.number({"fx"});
  in.fy = f.number({"fy"});
  in.ppx = f.number({"ppx", "cx"});
  in.ppy = f.number({"ppy", "cy"});
  if (f.has("model")) in.model = detail::parse_model(f, f.at("model"));
  if (f.has("coeffs")) {
    const auto& c = f.at("coeffs");
    if (!c.is_array() || c.size() != in.coeffs.size()) {
      f.fail(f.path("coeffs"), "expected an array of 5 numbers (k1 k2 p1 p2 k3)");
    }
    for (std::size_t i = 0; i < in.coeffs.size(); ++i) {
      if (!c[i].is_number() || !std::isfinite(c[i].get<double>())) {
        f.fail(f.path("coeffs") + "/" + std::to_string(i), "is not a finite number");
      }
      in.coeffs[i] = c[i].get<double>();
    }
    const bool any =
        std::any_of(in.coeffs.begin(), in.coeffs.end(), [](double v) { return v != 0; });
    if (any && !f.has("model")) {
      f.fail(f.path("model"),
             "missing, and coeffs are not all zero: which model do they belong to?");
    }
  }
  if (f.has("coefs")) {
    const auto& c = f.at("coefs");
    const bool any = c.is_array() && std::any_of(c.begin(), c.end(), [](const nlohmann::json& v) {
                       return !v.is_number() || v.get<double>() != 0;
                     });
    if (any && foreign == ForeignDistortion::reject) {
      f.fail(f.path("coefs"),
             "DepthAI distortion coefficients, a model the RealSense SDK does not have; pass "
             "ForeignDistortion::ignore to read this camera as a pinhole");
    }
  }
  if (f.has("depth_scale") || f.has("DepthScale")) {
    in.depth_scale = f.number({"depth_scale", "DepthScale"});
  }
  try {
    validate(in);
  } catch (const InvalidArgument& e) {
    f.fail(where.empty() ? "intrinsics" : where, e.what());
  }
  return in;
}

/// The JSON object intrinsics_from_json reads back to exactly `in`.
inline nlohmann::json intrinsics_to_json(const Intrinsics& in) {
  validate(in);
  return {{"width", in.width},
          {"height", in.height},
          {"fx", in.fx},
          {"fy", in.fy},
          {"ppx", in.ppx},
          {"ppy", in.ppy},
          {"model", to_string(in.model)},
          {"coeffs", in.coeffs},
          {"depth_scale", in.depth_scale}};
}

/// Parses the intrinsics at JSON pointer `pointer` ("" for the whole document, "/color_int" for
/// an OAK config's colour camera) of the JSON text `text`; `source` names it in errors. Throws
/// ParseError naming `source` for text that is not JSON (with its line; a number beyond the range
/// of double is an error too), a pointer that names no value in it and, as intrinsics_from_json,
/// for a bad field; InvalidArgument when `pointer` is not a JSON pointer.
inline Intrinsics parse_intrinsics_json(const std::string& text, const std::string& source,
                                        const std::string& pointer = "",
                                        ForeignDistortion foreign = ForeignDistortion::reject) {
  nlohmann::json::json_pointer at;
  try {
    at = nlohmann::json::json_pointer(pointer);
  } catch (const nlohmann::json::exception&) {
    throw InvalidArgument("parse_intrinsics_json: '" + pointer + "' is not a JSON pointer");
  }
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const auto end = static_cast<std::ptrdiff_t>(std::min<std::size_t>(e.byte, text.size()));
    const auto line = std::count(text.begin(), text.begin() + end, '\n') + 1;
    throw ParseError(source, static_cast<std::size_t>(line), std::string("not JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {
    // out_of_range: a number literal beyond double (1e400), which nlohmann reports apart from
    // syntax errors.
    throw ParseError(source, 0, std::string("not JSON: ") + e.what());
  }
  const nlohmann::json* value = nullptr;
  try {
    if (doc.contains(at)) value = &doc.at(at);
  } catch (const nlohmann::json::exception&) {
    // An array index out of the range of size_t ("/cams/99999999999999999999") names no value.
  }
  if (value == nullptr) throw ParseError(source, 0, pointer + ": missing");
  return intrinsics_from_json(*value, source, pointer, foreign);
}

/// Reads the intrinsics at JSON pointer `pointer` of the JSON file at `path`; see
/// parse_intrinsics_json. A file that cannot be opened or read (a folder) is a ParseError too.
inline Intrinsics read_intrinsics_json(const std::string& path, const std::string& pointer = "",
                                       ForeignDistortion foreign = ForeignDistortion::reject) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ParseError(path, 0, "is a folder, not a JSON file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ParseError(path, 0, "read error");
  return parse_intrinsics_json(std::move(text).str(), path, pointer, foreign);
}

/// Writes `in` to `path` as intrinsics_to_json lays it out.
inline void write_intrinsics_json(const std::string& path, const Intrinsics& in) {
  const std::string text = intrinsics_to_json(in).dump(2) + "\n";
  std::ofstream out(path);
  if (!out) throw Error("write_intrinsics_json: cannot open '" + path + "' for writing");
  out << text;
  out.close();
  if (!out) throw Error("write_intrinsics_json: writing '" + path + "' failed");
}

/// nlohmann's conversion hooks, so Intrinsics sit inside larger JSON documents.
inline void to_json(nlohmann::json& j, const Intrinsics& in) { j = intrinsics_to_json(in); }
inline void from_json(const nlohmann::json& j, Intrinsics& in) { in = intrinsics_from_json(j); }

}  // namespace agrimot::l515
