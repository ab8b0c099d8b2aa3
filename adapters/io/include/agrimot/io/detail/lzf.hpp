#pragma once
/// \file
/// LZF, the byte-oriented Lempel-Ziv format of liblzf that PCL uses for `binary_compressed` PCD
/// data. A stream is a sequence of chunks, each opened by a control byte `c`:
///   c < 32:  a literal run, the next c + 1 bytes are copied to the output;
///   c >= 32: a back reference of length (c >> 5) + 2, where a length field of 7 is extended by the
///            next byte, copied from ((c & 0x1f) << 8) + <next byte> + 1 bytes behind the output
///            end (the source may overlap the bytes being written).
/// Decompression checks every read and write against its buffer; compression emits valid streams.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "agrimot/core/error.hpp"

namespace agrimot::io::detail {

/// Decodes the LZF stream in[0, in_size) into exactly out_size bytes at `out`. Throws ParseError
/// naming `source` and the offending compressed byte when the stream is corrupt: a chunk that runs
/// past the input, a back reference before the start of the output, output that overflows
/// out_size, or a stream that ends short of it.
inline void lzf_decompress(const std::uint8_t* in, std::size_t in_size, std::uint8_t* out,
                           std::size_t out_size, const std::string& source) {
  const auto fail = [&](std::size_t at, const std::string& what) {
    throw ParseError(source, 0,
                     "corrupt LZF data at compressed byte " + std::to_string(at) + ": " + what);
  };
  std::size_t ip = 0;
  std::size_t op = 0;
  while (ip < in_size) {
    const std::size_t chunk = ip;
    const std::size_t ctrl = in[ip++];
    if (ctrl < 32) {
      const std::size_t length = ctrl + 1;
      if (length > in_size - ip) {
        fail(chunk, "a literal run of " + std::to_string(length) + " bytes runs past the end");
      }
      if (length > out_size - op) {
        fail(chunk, "a literal run overflows the " + std::to_string(out_size) + "-byte output");
      }
      std::copy(in + ip, in + ip + length, out + op);
      ip += length;
      op += length;
      continue;
    }
    std::size_t length = ctrl >> 5;
    if (length == 7) {
      if (ip == in_size) fail(chunk, "a back reference lacks its length byte");
      length += in[ip++];
    }
    if (ip == in_size) fail(chunk, "a back reference lacks its offset byte");
    const std::size_t distance = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
    length += 2;
    if (distance > op) {
      fail(chunk, "a back reference reaches " + std::to_string(distance) +
                      " bytes back with only " + std::to_string(op) + " decoded");
    }
    if (length > out_size - op) {
      fail(chunk, "a back reference overflows the " + std::to_string(out_size) + "-byte output");
    }
    if (distance >= length) {
      std::copy(out + op - distance, out + op - distance + length, out + op);
      op += length;
    } else {  // the source overlaps the bytes being written: a run, copied byte by byte
      for (std::size_t k = 0; k < length; ++k, ++op) out[op] = out[op - distance];
    }
  }
  if (op != out_size) {
    fail(in_size, "the stream decodes to " + std::to_string(op) + " bytes, " +
                      std::to_string(out_size) + " expected");
  }
}

/// Encodes in[0, size) as an LZF stream: greedy matching of 3-byte prefixes through a hash table
/// of last positions. The ratio is modest; every stream is valid for any LZF decoder.
inline std::vector<std::uint8_t> lzf_compress(const std::uint8_t* in, std::size_t size) {
  constexpr std::size_t max_literal = 32;
  constexpr std::size_t min_match = 3;
  constexpr std::size_t max_match = 7 + 255 + 2;
  constexpr std::size_t max_distance = std::size_t{1} << 13;
  constexpr int hash_bits = 14;
  constexpr std::size_t no_position = std::numeric_limits<std::size_t>::max();

  std::vector<std::uint8_t> out;
  out.reserve(size + size / max_literal + 1);
  std::vector<std::size_t> last(std::size_t{1} << hash_bits, no_position);

  std::size_t literal_begin = 0;
  const auto emit_literals = [&](std::size_t end) {
    while (literal_begin < end) {
      const std::size_t n = std::min(max_literal, end - literal_begin);
      out.push_back(static_cast<std::uint8_t>(n - 1));
      out.insert(out.end(), in + literal_begin, in + literal_begin + n);
      literal_begin += n;
    }
  };

  const auto slot_of = [&](std::size_t at) -> std::size_t {
    const std::uint32_t key = static_cast<std::uint32_t>(in[at]) |
                              static_cast<std::uint32_t>(in[at + 1]) << 8 |
                              static_cast<std::uint32_t>(in[at + 2]) << 16;
    return (key * 2654435761u) >> (32 - hash_bits);
  };

  std::size_t i = 0;
  while (i + min_match <= size) {
    const std::size_t slot = slot_of(i);
    const std::size_t candidate = last[slot];
    last[slot] = i;
    if (candidate == no_position || i - candidate > max_distance ||
        !std::equal(in + i, in + i + min_match, in + candidate)) {
      ++i;
      continue;
    }
    const std::size_t limit = std::min(max_match, size - i);
    std::size_t length = min_match;
    while (length < limit && in[candidate + length] == in[i + length]) ++length;

    emit_literals(i);
    const std::size_t offset = i - candidate - 1;
    const std::size_t code = length - 2;
    const auto high = static_cast<std::uint8_t>(offset >> 8);
    if (code < 7) {
      out.push_back(static_cast<std::uint8_t>(code << 5 | high));
    } else {
      out.push_back(static_cast<std::uint8_t>(7 << 5 | high));
      out.push_back(static_cast<std::uint8_t>(code - 7));
    }
    out.push_back(static_cast<std::uint8_t>(offset & 0xff));
    // Positions inside the match enter the table too, so later repeats stay within reach.
    for (std::size_t k = i + 1; k < i + length && k + min_match <= size; ++k) last[slot_of(k)] = k;
    i += length;
    literal_begin = i;
  }
  emit_literals(size);
  return out;
}

}  // namespace agrimot::io::detail
