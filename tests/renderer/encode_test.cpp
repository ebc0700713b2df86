// Encoding keeps only the channels an image holds (issue 13): an opaque
// image (every alpha at its largest value) is written as RGB, in 8-bit and
// 16-bit PNG and in EXR; one pixel short of opaque keeps RGBA. Colour is
// unchanged either way, and an opaque PNG is smaller.
#include <gtest/gtest.h>

#include "renderer/image_io.h"

namespace glint {
namespace {

// A 16 x 8 ramp in every format, opaque.
Image ramp(ImageFormat format) {
  Image image;
  image.width = 16;
  image.height = 8;
  image.format = format;
  for (int i = 0; i < 16 * 8 * 4; ++i) {
    const bool alpha = i % 4 == 3;
    const int level = alpha ? 255 : (i * 7) % 256;
    switch (format) {
      case ImageFormat::png: image.rgba8.push_back(static_cast<std::uint8_t>(level)); break;
      case ImageFormat::png16: image.rgba16.push_back(static_cast<std::uint16_t>(alpha ? 65535 : level * 257 + 3)); break;
      case ImageFormat::exr: image.rgba32f.push_back(alpha ? 1.0f : static_cast<float>(level) / 300); break;
    }
  }
  return image;
}

// A PNG's IHDR colour type (byte 25 of the file: 2 RGB, 6 RGBA).
int colour_type(const std::vector<std::uint8_t>& png) { return png.at(25); }

void make_translucent(Image& image) {  // the last pixel's alpha one step short
  if (!image.rgba8.empty()) image.rgba8.back() = 254;
  if (!image.rgba16.empty()) image.rgba16.back() = 65534;
  if (!image.rgba32f.empty()) image.rgba32f.back() = 0.999f;
}

TEST(Encode, OpaqueImagesAreRgbOthersRgba) {
  for (ImageFormat format : {ImageFormat::png, ImageFormat::png16, ImageFormat::exr}) {
    Image opaque = ramp(format), translucent = ramp(format);
    make_translucent(translucent);
    EXPECT_EQ(stored_channels(opaque), 3);
    EXPECT_EQ(stored_channels(translucent), 4);
    const DecodedImage rgb = decode_image(encode_image(opaque));
    const DecodedImage rgba = decode_image(encode_image(translucent));
    ASSERT_EQ(rgb.channels, 3) << static_cast<int>(format);
    ASSERT_EQ(rgba.channels, 4);
    for (std::size_t p = 0; p < 16 * 8; ++p)
      for (std::size_t c = 0; c < 3; ++c)
        ASSERT_EQ(rgb.pixels[3 * p + c], rgba.pixels[4 * p + c]) << "pixel " << p << " channel " << c;
    EXPECT_FLOAT_EQ(rgba.pixels.back(), format == ImageFormat::png ? 254 / 255.0f
                                        : format == ImageFormat::png16 ? 65534 / 65535.0f
                                                                        : 0.999f);
  }
}

TEST(Encode, BothPngWritersAgreeOnTheChannels) {
  for (ImageFormat format : {ImageFormat::png, ImageFormat::png16}) {
    Image opaque = ramp(format), translucent = ramp(format);
    make_translucent(translucent);
    for (PngEncoder encoder : {PngEncoder::libdeflate, PngEncoder::oiio}) {
      EncodeOptions options;
      options.png_encoder = encoder;
      const auto rgb = encode_image(opaque, options), rgba = encode_image(translucent, options);
      EXPECT_EQ(colour_type(rgb), 2);
      EXPECT_EQ(colour_type(rgba), 6);
      EXPECT_EQ(rgb.at(24), format == ImageFormat::png16 ? 16 : 8) << "bit depth";
      EXPECT_TRUE(decode_image(rgb).pixels == decode_image(encode_image(opaque)).pixels)
          << "libdeflate and OIIO decode to the same pixels";
    }
  }
}

TEST(Encode, TheSamePixelsGiveTheSameBytes) {
  EXPECT_EQ(encode_image(ramp(ImageFormat::png)), encode_image(ramp(ImageFormat::png)));
  EXPECT_EQ(encode_image(ramp(ImageFormat::exr)), encode_image(ramp(ImageFormat::exr)));
}

}  // namespace
}  // namespace glint
