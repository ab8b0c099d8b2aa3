#pragma once
/// \file
/// The fuzz targets, one per reader, each in its own source file; main.cpp picks one by name.

#include <cstddef>
#include <cstdint>

namespace agrimot::fuzz {

/// A reader's target: reads `size` bytes at `data` and checks the contract (fuzz_contract.hpp).
using Target = void (*)(const std::uint8_t* data, std::size_t size);

void mot_txt(const std::uint8_t* data, std::size_t size);
void detection_frame(const std::uint8_t* data, std::size_t size);
void sequence_json(const std::uint8_t* data, std::size_t size);
void image_detections(const std::uint8_t* data, std::size_t size);
void ground_truth_json(const std::uint8_t* data, std::size_t size);
void pcd(const std::uint8_t* data, std::size_t size);
void l515_intrinsics(const std::uint8_t* data, std::size_t size);
void abb_robtarget(const std::uint8_t* data, std::size_t size);
void abb_pose_log(const std::uint8_t* data, std::size_t size);
void ply(const std::uint8_t* data, std::size_t size);

}  // namespace agrimot::fuzz
