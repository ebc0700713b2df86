#include "renderer/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstring>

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
  OIIO::ImageSpec spec(image.width, image.height, 4, type);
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
  if (!out->set_ioproxy(&sink) || !out->open(name, spec) || !out->write_image(type, pixels) ||
      !out->close())
    throw Error("OpenImageIO: encoding " + std::string(name) + " failed: " + out->geterror());
  return {bytes.begin(), bytes.end()};
}

DecodedImage decode_image(const std::vector<std::uint8_t>& bytes) {
  const bool png = bytes.size() >= 4 && std::memcmp(bytes.data(), "\x89PNG", 4) == 0;
  OIIO::Filesystem::IOMemReader source(bytes.data(), bytes.size());
  const char* name = png ? "image.png" : "image.exr";
  auto in = OIIO::ImageInput::open(name, nullptr, &source);
  if (!in) throw Error(std::string("OpenImageIO: cannot decode ") + name + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  DecodedImage image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  image.pixels.resize(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
    throw Error("OpenImageIO: reading " + std::string(name) + " failed: " + in->geterror());
  return image;
}

}  // namespace glint
