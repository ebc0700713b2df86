#include "renderer/png_encoder.h"

#include <libdeflate.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "renderer/error.h"
#include "renderer/image_io.h"

namespace glint {
namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// One chunk: length, type, data, CRC-32 of type and data (PNG spec §5.3).
void put_chunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data, std::size_t size) {
  put_u32(out, static_cast<std::uint32_t>(size));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  put_u32(out, libdeflate_crc32(0, out.data() + type_at, size + 4));
}

std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return static_cast<std::uint8_t>(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

// Filters one scanline (PNG spec §9): bpp bytes per pixel; prior is the
// unfiltered row above (zeros for the first row).
void filter_row(PngFilter filter, const std::uint8_t* row, const std::uint8_t* prior, std::size_t size,
                std::size_t bpp, std::uint8_t* out) {
  for (std::size_t i = 0; i < size; ++i) {
    const int a = i >= bpp ? row[i - bpp] : 0, b = prior[i], c = i >= bpp ? prior[i - bpp] : 0;
    int predicted = 0;
    switch (filter) {
      case PngFilter::none: predicted = 0; break;
      case PngFilter::sub: predicted = a; break;
      case PngFilter::up: predicted = b; break;
      case PngFilter::average: predicted = (a + b) / 2; break;
      case PngFilter::paeth: predicted = paeth(a, b, c); break;
    }
    out[i] = static_cast<std::uint8_t>(row[i] - predicted);
  }
}

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, int level, PngFilter filter) {
  const bool wide = image.format == ImageFormat::png16;
  const std::size_t channels = static_cast<std::size_t>(stored_channels(image));
  const std::size_t bpp = channels * (wide ? 2 : 1);
  const std::size_t row_bytes = bpp * static_cast<std::size_t>(image.width);
  const std::size_t height = static_cast<std::size_t>(image.height);
  // The rows as PNG sees them: RGB or RGBA, 16-bit samples big-endian.
  std::vector<std::uint8_t> rows(row_bytes * height);
  const std::size_t pixels = static_cast<std::size_t>(image.width) * height;
  if (wide) {
    std::uint8_t* out = rows.data();
    for (std::size_t p = 0; p < pixels; ++p)
      for (std::size_t c = 0; c < channels; ++c) {
        const std::uint16_t v = image.rgba16[4 * p + c];
        *out++ = static_cast<std::uint8_t>(v >> 8);
        *out++ = static_cast<std::uint8_t>(v & 0xff);
      }
  } else if (channels == 4) {
    std::memcpy(rows.data(), image.rgba8.data(), rows.size());
  } else {
    for (std::size_t p = 0; p < pixels; ++p) std::memcpy(&rows[3 * p], &image.rgba8[4 * p], 3);
  }
  std::vector<std::uint8_t> filtered((row_bytes + 1) * height);
  const std::vector<std::uint8_t> zeros(row_bytes, 0);
  for (std::size_t y = 0; y < height; ++y) {
    std::uint8_t* out = &filtered[y * (row_bytes + 1)];
    out[0] = static_cast<std::uint8_t>(filter);
    filter_row(filter, &rows[y * row_bytes], y ? &rows[(y - 1) * row_bytes] : zeros.data(), row_bytes, bpp,
               out + 1);
  }
  std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor(libdeflate_alloc_compressor(level));
  if (!compressor) throw Error("libdeflate: no compressor for level " + std::to_string(level));
  std::vector<std::uint8_t> compressed(libdeflate_zlib_compress_bound(compressor.get(), filtered.size()));
  const std::size_t compressed_size = libdeflate_zlib_compress(compressor.get(), filtered.data(), filtered.size(),
                                                               compressed.data(), compressed.size());
  if (compressed_size == 0) throw Error("libdeflate: zlib compression failed");

  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  put_u32(header, static_cast<std::uint32_t>(image.width));
  put_u32(header, static_cast<std::uint32_t>(image.height));
  const std::uint8_t colour_type = channels == 4 ? 6 /* RGBA */ : 2 /* RGB */;
  header.insert(header.end(), {static_cast<std::uint8_t>(wide ? 16 : 8), colour_type, 0, 0, 0});
  put_chunk(png, "IHDR", header.data(), header.size());
  put_chunk(png, "IDAT", compressed.data(), compressed_size);
  put_chunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace glint
