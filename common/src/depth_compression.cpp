#include "poleguard/common/depth_compression.hpp"

#include <zstd.h>

#include <stdexcept>

namespace poleguard {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "depth samples are stored little-endian");

std::vector<std::uint8_t> compressDepthSamples(const std::uint16_t* samples, std::size_t count, int level) {
  const std::size_t source_size = count * sizeof(std::uint16_t);
  std::vector<std::uint8_t> out(ZSTD_compressBound(source_size));
  const std::size_t written = ZSTD_compress(out.data(), out.size(), samples, source_size, level);
  if (ZSTD_isError(written)) throw std::runtime_error(std::string("zstd compression failed: ") + ZSTD_getErrorName(written));
  out.resize(written);
  return out;
}

std::string decompressDepthSamples(const std::uint8_t* data, std::size_t size, std::uint16_t* samples,
                                   std::size_t count) {
  const std::size_t expected = count * sizeof(std::uint16_t);
  const unsigned long long declared = ZSTD_getFrameContentSize(data, size);
  if (declared == ZSTD_CONTENTSIZE_ERROR) return "not a zstd frame";
  if (declared != ZSTD_CONTENTSIZE_UNKNOWN && declared != expected)
    return "zstd frame holds " + std::to_string(declared) + " bytes, expected " + std::to_string(expected);
  const std::size_t decoded = ZSTD_decompress(samples, expected, data, size);
  if (ZSTD_isError(decoded)) return std::string("corrupt zstd frame: ") + ZSTD_getErrorName(decoded);
  if (decoded != expected)
    return "zstd frame decoded to " + std::to_string(decoded) + " bytes, expected " + std::to_string(expected);
  return {};
}

}  // namespace poleguard
