#pragma once
/// \file
/// What every fuzz target checks: a reader given any bytes returns a value or throws an
/// agrimot::Error. Any other exception, and a broken property of a returned value, aborts, which
/// libFuzzer reports as a crash with the input that caused it.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "agrimot/core/error.hpp"

namespace agrimot::fuzz {

/// The fuzzer's bytes as text.
inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Aborts with `what` unless `ok`: a property of a value the reader returned does not hold.
inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "agrimot fuzz: property violated: %s\n", what);
    std::abort();
  }
}

/// Runs `read` (which reads the input and checks what it returns); an agrimot::Error ends it as
/// the contract allows, any other exception aborts.
template <class Read>
void check_contract(Read&& read) {
  try {
    read();
  } catch (const Error&) {
    // The documented failure: the input is not a valid file of this format.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "agrimot fuzz: an exception other than agrimot::Error escaped: %s\n",
                 e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "agrimot fuzz: a non-standard exception escaped\n");
    std::abort();
  }
}

}  // namespace agrimot::fuzz
