#pragma once
// The part of main() every tool shares: its exit status and error line (docs/robustness.md).
//   0  success (and --help)
//   1  the work was done but a side step failed, where a tool documents one
//   2  anything else: a bad command line, a file that cannot be read or written, bad input, out of
//      memory, an interruption — with one line "<tool>: <file>[:<line>]: <problem>" on stderr.

#include <exception>
#include <iostream>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include <agrimot/core/error.hpp>

#include "pending_outputs.hpp"

namespace agrimot_tools {

/// `message` on one line: line breaks in it become spaces.
inline std::string one_line(std::string message) {
  for (char& c : message) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return message;
}

/// Parses the command line into `app`, then returns `body()`, turning every failure into status 2
/// and one line on stderr. Sets up the handling of interruptions first (pending_outputs.hpp).
template <class Body>
int tool_main(const char* tool, CLI::App& app, int argc, char** argv, Body&& body) {
  handle_interruptions(tool);
  const auto fail = [tool](const std::string& message) {
    std::cerr << tool << ": " << one_line(message) << "\n";
    return 2;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(std::string(e.what()) + " (see --help)");
  }
  try {
    return body();
  } catch (const agrimot::Error& e) {
    return fail(e.what());
  } catch (const std::bad_alloc&) {
    return fail("out of memory");
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}

}  // namespace agrimot_tools
