#pragma once
/// \file
/// The exceptions the library throws. Every one derives from agrimot::Error, so a caller can
/// catch the library's failures in one place and let everything else through.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace agrimot {

/// Base of every exception the library throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A value handed to the library breaks a documented precondition (NaN, wrong size, not SPD, ...).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// A computation could not be carried out in floating point (e.g. a covariance lost definiteness).
class NumericalError : public Error {
 public:
  using Error::Error;
};

/// A file or text could not be read; names the source and the 1-based line (0 when unknown).
class ParseError : public Error {
 public:
  ParseError(std::string file, std::size_t line, const std::string& message)
      : Error(format(file, line, message)), file_(std::move(file)), line_(line) {}

  /// The file (or stream name) being read.
  const std::string& file() const noexcept { return file_; }
  /// 1-based line of the offending input; 0 when the error is not tied to a line.
  std::size_t line() const noexcept { return line_; }

 private:
  static std::string format(const std::string& file, std::size_t line, const std::string& message) {
    std::string out = file.empty() ? std::string("<input>") : file;
    if (line > 0) out += ":" + std::to_string(line);
    return out + ": " + message;
  }

  std::string file_;
  std::size_t line_;
};

}  // namespace agrimot
