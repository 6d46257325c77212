#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace poleguard {

// Lossless zstd compression of 16-bit depth samples (stored little-endian).
std::vector<std::uint8_t> compressDepthSamples(const std::uint16_t* samples, std::size_t count, int level = 1);

// Decodes a zstd frame into exactly `count` samples. Returns an empty string on success, otherwise
// what is wrong (corrupt frame, wrong decoded size); `samples` is then unspecified.
std::string decompressDepthSamples(const std::uint8_t* data, std::size_t size, std::uint16_t* samples,
                                   std::size_t count);

}  // namespace poleguard
