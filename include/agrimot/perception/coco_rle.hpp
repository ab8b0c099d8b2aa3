#pragma once
/// \file
/// COCO run-length encoding of masks, as pycocotools and detectron2 write it: runs over the
/// column-major (Fortran-order) pixels of the frame, alternating false/true and starting with a
/// (possibly empty) run of false pixels. Two forms: the counts list, and the compressed string.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/perception/mask.hpp"

namespace agrimot {

/// The run lengths of `mask` over its whole frame (uncompressed COCO RLE). Always starts with the
/// run of false pixels, so a mask whose first pixel is true starts with 0; a 0 × 0 frame gives {0}.
inline std::vector<std::uint32_t> coco_rle_counts(const Mask& mask) {
  std::vector<std::uint32_t> counts;
  bool current = false;
  std::uint32_t run = 0;
  for (int col = 0; col < mask.frame_width(); ++col) {
    for (int row = 0; row < mask.frame_height(); ++row) {
      const bool pixel = mask(row, col);
      if (pixel != current) {
        counts.push_back(run);
        run = 0;
        current = pixel;
      }
      ++run;
    }
  }
  counts.push_back(run);
  return counts;
}

/// The full-frame mask of `height` × `width` pixels that `counts` encode. Throws
/// InvalidArgument when a count is negative or the counts do not add up to height · width.
inline Mask mask_from_coco_rle_counts(int height, int width,
                                      const std::vector<std::int64_t>& counts) {
  if (height < 0 || width < 0) throw InvalidArgument("COCO RLE: negative mask size");
  const auto h = static_cast<std::size_t>(height);
  const std::size_t total = h * static_cast<std::size_t>(width);
  std::vector<std::uint8_t> pixels(total, 0);
  std::size_t at = 0;  // column-major index of the next pixel
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (counts[i] < 0) {
      throw InvalidArgument("COCO RLE: count " + std::to_string(i) + " is negative (" +
                            std::to_string(counts[i]) + ")");
    }
    const auto run = static_cast<std::uint64_t>(counts[i]);
    if (run > total - at) {
      throw InvalidArgument("COCO RLE: counts exceed the " + std::to_string(height) + " x " +
                            std::to_string(width) + " mask at count " + std::to_string(i));
    }
    const auto end = at + static_cast<std::size_t>(run);
    if (i % 2 == 1) {
      for (std::size_t k = at; k < end; ++k) {
        pixels[(k % h) * static_cast<std::size_t>(width) + k / h] = 1;
      }
    }
    at = end;
  }
  if (at != total) {
    throw InvalidArgument("COCO RLE: counts add up to " + std::to_string(at) + " pixels, the " +
                          std::to_string(height) + " x " + std::to_string(width) + " mask has " +
                          std::to_string(total));
  }
  return Mask(height, width, std::move(pixels));
}

/// The compressed COCO string of `counts`: each count (from the fourth on, its difference to the
/// count two before) is written as a signed little-endian number in 5-bit groups, one character
/// per group, '0' + group, with 0x20 marking "more groups follow" and 0x10 the sign of the last.
inline std::string compress_coco_rle_counts(const std::vector<std::uint32_t>& counts) {
  std::string out;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    std::int64_t x = counts[i];
    if (i > 2) x -= counts[i - 2];
    bool more = true;
    while (more) {
      const std::int64_t group = ((x % 32) + 32) % 32;  // low 5 bits, also for negative x
      x = (x - group) / 32;                             // exact: floor(x / 32)
      more = (group & 0x10) != 0 ? x != -1 : x != 0;
      out.push_back(static_cast<char>('0' + (more ? group | 0x20 : group)));
    }
  }
  return out;
}

/// The counts of a compressed COCO string. Throws ParseError (naming `source`, e.g. the file
/// the string came from) on a character outside '0'..'o', a truncated or over-long number, or a
/// negative count.
inline std::vector<std::uint32_t> decompress_coco_rle_counts(const std::string& text,
                                                             const std::string& source = "") {
  constexpr int max_groups = 12;  // 60 bits: far beyond any 32-bit count
  std::vector<std::uint32_t> counts;
  std::size_t p = 0;
  while (p < text.size()) {
    const std::size_t start = p;
    std::int64_t x = 0;
    int k = 0;
    bool more = true;
    while (more) {
      if (p == text.size()) {
        throw ParseError(source, 0,
                         "COCO RLE: string ends inside the number that starts at offset " +
                             std::to_string(start));
      }
      const int c = static_cast<unsigned char>(text[p]) - '0';
      if (c < 0 || c > 63) {
        throw ParseError(source, 0,
                         "COCO RLE: character '" + std::string(1, text[p]) + "' at offset " +
                             std::to_string(p) + " is not in '0'..'o'");
      }
      if (k == max_groups) {
        throw ParseError(source, 0,
                         "COCO RLE: number at offset " + std::to_string(start) + " is too long");
      }
      x += static_cast<std::int64_t>(c & 0x1f) << (5 * k);
      more = (c & 0x20) != 0;
      ++p;
      ++k;
      if (!more && (c & 0x10) != 0) x -= std::int64_t{1} << (5 * k);  // sign-extend
    }
    if (counts.size() > 2) x += counts[counts.size() - 2];
    if (x < 0 || x > static_cast<std::int64_t>(UINT32_MAX)) {
      throw ParseError(source, 0,
                       "COCO RLE: count " + std::to_string(counts.size()) + " at offset " +
                           std::to_string(start) + " is out of range (" + std::to_string(x) + ")");
    }
    counts.push_back(static_cast<std::uint32_t>(x));
  }
  return counts;
}

/// The compressed COCO string of `mask` over its whole frame.
inline std::string encode_coco_rle(const Mask& mask) {
  return compress_coco_rle_counts(coco_rle_counts(mask));
}

/// The full-frame mask of `height` × `width` pixels a compressed COCO string encodes. Throws
/// ParseError (naming `source`) when the string is malformed or its counts do not add up to
/// height · width.
inline Mask decode_coco_rle(int height, int width, const std::string& text,
                            const std::string& source = "") {
  if (height < 0 || width < 0) throw InvalidArgument("COCO RLE: negative mask size");
  const std::vector<std::uint32_t> counts = decompress_coco_rle_counts(text, source);
  try {
    return mask_from_coco_rle_counts(height, width,
                                     std::vector<std::int64_t>(counts.begin(), counts.end()));
  } catch (const InvalidArgument& e) {
    throw ParseError(source, 0, e.what());
  }
}

}  // namespace agrimot
