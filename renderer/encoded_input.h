// Opening an encoded PNG or EXR held in memory for reading, shared by
// decode_image() and the strip-by-strip comparison (renderer/compare.cpp).
#pragma once

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace glint {

// The format from the PNG signature (else EXR); throws glint::Error when the
// bytes do not open. Samples are read as stored: OIIO would multiply a PNG's
// colour by its alpha, so that a translucent pixel's colour would change
// what /v1/compare reports, where alpha never counts.
std::unique_ptr<OIIO::ImageInput> open_encoded(const std::vector<std::uint8_t>& bytes,
                                               OIIO::Filesystem::IOMemReader& source);

}  // namespace glint
