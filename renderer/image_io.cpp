#include "renderer/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstring>

#include "renderer/encoded_input.h"
#include "renderer/error.h"
#include "renderer/png_encoder.h"

namespace glint {
namespace {

// OIIO picks the writer by the file name's extension; nothing touches disk.
const char* file_name_for(ImageFormat format) { return format == ImageFormat::exr ? "image.exr" : "image.png"; }

}  // namespace

std::string_view mime_type(ImageFormat format) {
  return format == ImageFormat::exr ? "image/x-exr" : "image/png";
}

int stored_channels(const Image& image) {
  auto opaque = [](const auto& samples, auto full) {
    for (std::size_t i = 3; i < samples.size(); i += 4)
      if (samples[i] != full) return false;
    return true;
  };
  switch (image.format) {
    case ImageFormat::png: return opaque(image.rgba8, std::uint8_t{255}) ? 3 : 4;
    case ImageFormat::png16: return opaque(image.rgba16, std::uint16_t{65535}) ? 3 : 4;
    case ImageFormat::exr: return opaque(image.rgba32f, 1.0f) ? 3 : 4;
  }
  return 4;
}

std::vector<std::uint8_t> encode_image(const Image& image, const EncodeOptions& options) {
  if (image.format != ImageFormat::exr && options.png_encoder == PngEncoder::libdeflate)
    return encode_png(image, options.png_compression);
  OIIO::TypeDesc type = OIIO::TypeDesc::UINT8;
  const void* pixels = image.rgba8.data();
  if (image.format == ImageFormat::png16) {
    type = OIIO::TypeDesc::UINT16;
    pixels = image.rgba16.data();
  } else if (image.format == ImageFormat::exr) {
    type = OIIO::TypeDesc::FLOAT;
    pixels = image.rgba32f.data();
  }
  const int channels = stored_channels(image);
  OIIO::ImageSpec spec(image.width, image.height, channels, type);
  if (image.format == ImageFormat::exr) {
    spec.attribute("compression", "zip");
    // The OpenEXR writer stamps the current time unless DateTime is set:
    // pin it, so the same scene gives the same bytes.
    spec.attribute("DateTime", "1970:01:01 00:00:00");
  } else {
    spec.attribute("png:compressionLevel", options.png_compression);
  }
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput sink(bytes);
  const char* name = file_name_for(image.format);
  auto out = OIIO::ImageOutput::create(name);
  if (!out) throw Error(std::string("OpenImageIO: no writer for ") + name + ": " + OIIO::geterror());
  if (!out->set_ioproxy(&sink) || !out->open(name, spec) || !out->write_image(type, pixels, 4 * static_cast<OIIO::stride_t>(type.size())) ||
      !out->close())
    throw Error("OpenImageIO: encoding " + std::string(name) + " failed: " + out->geterror());
  return {bytes.begin(), bytes.end()};
}

std::unique_ptr<OIIO::ImageInput> open_encoded(const std::vector<std::uint8_t>& bytes,
                                               OIIO::Filesystem::IOMemReader& source) {
  const bool png = bytes.size() >= 4 && std::memcmp(bytes.data(), "\x89PNG", 4) == 0;
  const char* name = png ? "image.png" : "image.exr";
  OIIO::ImageSpec config;  // a config replaces the proxy argument: the proxy goes in it too
  config.attribute("oiio:UnassociatedAlpha", 1);
  const void* proxy = &source;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  auto in = OIIO::ImageInput::open(name, &config, &source);
  if (!in) throw Error(std::string("OpenImageIO: cannot decode ") + name + ": " + OIIO::geterror());
  return in;
}

DecodedImage decode_image(const std::vector<std::uint8_t>& bytes) {
  OIIO::Filesystem::IOMemReader source(bytes.data(), bytes.size());
  auto in = open_encoded(bytes, source);
  const OIIO::ImageSpec& spec = in->spec();
  DecodedImage image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  image.pixels.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
    throw Error("OpenImageIO: decoding failed: " + in->geterror());
  return image;
}

}  // namespace glint
