#pragma once
/// \file
/// RAPID robtarget data, [[x,y,z],[q1,q2,q3,q4],[cf1,cf4,cf6,cfx],[eax_a,...,eax_f]]: trans in
/// mm, rot as a quaternion with the scalar first, robconf and extax optional (a plain pose is
/// [[x,y,z],[q1,q2,q3,q4]]). A declaration around it ("CONST robtarget p10:=[...];") is accepted.
/// The pose is that of the active tool (TCP) in the work object: with tool0 and wobj0, the flange
/// in the robot base frame.

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agrimot/abb/pose.hpp"
#include "agrimot/core/error.hpp"

namespace agrimot::abb {

/// Every part of a robtarget; pose in metres.
struct RobTarget {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::optional<std::array<int, 4>> robconf;  ///< cf1, cf4, cf6, cfx
  /// eax_a ... eax_f as written (mm or degrees; 9E+09 marks an axis that is not connected).
  std::optional<std::array<double, 6>> extax;
};

namespace detail {

/// A bracketed RAPID aggregate: a number, or a list of nodes.
struct RapidNode {
  std::size_t offset = 0;  ///< 1-based character where the node starts
  bool is_list = false;
  std::string_view number;
  std::vector<RapidNode> items;
};

class RapidParser {
 public:
  RapidParser(std::string_view text, const std::string& source, std::size_t line)
      : text_(text), source_(source), line_(line) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError(source_, line_, "robtarget: " + what);
  }
  [[noreturn]] void fail_at(std::size_t offset, const std::string& what) const {
    fail("character " + std::to_string(offset) + ": " + what);
  }

  RapidNode parse_document() {
    // A declaration "... name := value ;" or the bare value.
    const std::size_t assign = text_.find(":=");
    at_ = assign == std::string_view::npos ? 0 : assign + 2;
    skip_blanks();
    if (at_ == text_.size() || text_[at_] != '[') fail_at(at_ + 1, "expected '['");
    RapidNode root = parse_node();
    skip_blanks();
    if (at_ < text_.size() && text_[at_] == ';') ++at_;
    skip_blanks();
    if (at_ != text_.size()) fail_at(at_ + 1, "unexpected text after the closing ']'");
    return root;
  }

 private:
  void skip_blanks() {
    while (at_ < text_.size() &&
           (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\r' || text_[at_] == '\n')) {
      ++at_;
    }
  }

  RapidNode parse_node(int depth = 0) {
    constexpr int max_depth = 4;  // a robtarget nests two deep
    skip_blanks();
    if (depth > max_depth) fail_at(at_ + 1, "lists nested too deep");
    RapidNode node;
    node.offset = at_ + 1;
    if (at_ == text_.size()) fail_at(at_ + 1, "the text ends inside a list");
    if (text_[at_] != '[') {
      const std::size_t begin = at_;
      while (at_ < text_.size() && text_[at_] != ',' && text_[at_] != ']' && text_[at_] != ' ' &&
             text_[at_] != '\t') {
        ++at_;
      }
      if (at_ == begin) fail_at(begin + 1, "expected a number");
      node.number = text_.substr(begin, at_ - begin);
      return node;
    }
    node.is_list = true;
    ++at_;
    for (;;) {
      node.items.push_back(parse_node(depth + 1));
      skip_blanks();
      if (at_ == text_.size()) fail_at(at_ + 1, "the text ends inside a list");
      if (text_[at_] == ']') {
        ++at_;
        return node;
      }
      if (text_[at_] != ',') fail_at(at_ + 1, "expected ',' or ']'");
      ++at_;
    }
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t line_;
  std::size_t at_ = 0;
};

/// The numbers of list `node`, which must hold exactly `n` of them; `field` names it in errors.
inline std::vector<double> rapid_numbers(const RapidParser& p, const RapidNode& node,
                                         const char* field, std::size_t n) {
  if (!node.is_list || node.items.size() != n) {
    p.fail(std::string(field) + ": expected [" + std::to_string(n) + " numbers]");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    const RapidNode& item = node.items[i];
    std::string_view text = item.number;
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (item.is_list || text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
      p.fail(std::string(field) + "[" + std::to_string(i + 1) + "] (character " +
             std::to_string(item.offset) + "): '" + std::string(item.number) +
             "' is not a finite number");
    }
    out.push_back(value);
  }
  return out;
}

}  // namespace detail

/// Parses robtarget (or plain pose) text; `source` and `line` locate it in errors. Throws
/// ParseError naming the field (trans, rot, robconf, extax) that is malformed, and for a
/// quaternion whose norm is off 1 by more than quaternion_norm_tolerance.
inline RobTarget parse_robtarget_data(std::string_view text, const std::string& source = "",
                                      std::size_t line = 0) {
  detail::RapidParser parser(text, source, line);
  const detail::RapidNode root = parser.parse_document();
  if (!root.is_list || root.items.size() < 2 || root.items.size() > 4) {
    parser.fail("expected [trans, rot] or [trans, rot, robconf, extax]");
  }
  const auto trans = detail::rapid_numbers(parser, root.items[0], "trans", 3);
  const auto rot = detail::rapid_numbers(parser, root.items[1], "rot", 4);
  const std::string problem = detail::quaternion_problem(rot[0], rot[1], rot[2], rot[3]);
  if (!problem.empty()) parser.fail("rot: " + problem);

  RobTarget target;
  target.pose = pose_from_abb(Eigen::Vector3d(trans[0], trans[1], trans[2]),
                              Eigen::Vector4d(rot[0], rot[1], rot[2], rot[3]));
  if (root.items.size() >= 3) {
    const auto conf = detail::rapid_numbers(parser, root.items[2], "robconf", 4);
    std::array<int, 4> cf{};
    for (std::size_t i = 0; i < 4; ++i) {
      if (conf[i] != std::floor(conf[i]) || std::abs(conf[i]) > 1e6) {
        parser.fail("robconf[" + std::to_string(i + 1) + "]: expected an integer");
      }
      cf[i] = static_cast<int>(conf[i]);
    }
    target.robconf = cf;
  }
  if (root.items.size() == 4) {
    const auto eax = detail::rapid_numbers(parser, root.items[3], "extax", 6);
    std::array<double, 6> axes{};
    for (std::size_t i = 0; i < 6; ++i) axes[i] = eax[i];
    target.extax = axes;
  }
  return target;
}

/// The pose (metres) of robtarget or plain pose text; see parse_robtarget_data.
inline Eigen::Isometry3d parse_robtarget(std::string_view text, const std::string& source = "",
                                         std::size_t line = 0) {
  return parse_robtarget_data(text, source, line).pose;
}

}  // namespace agrimot::abb
