#pragma once
// 8-bit PNG files (through stb_image / stb_image_write) and the one entry point
// that writes an image by extension.
#include <string>

#include "engine/image/image.h"
#include "engine/image/tonemap.h"

namespace spec::image {

// Writes the tone-mapped image (see tonemap.h) as 8-bit RGBA.
void writePng(const std::string& path, const ImageRGBA& image,
              const ToneMapSettings& settings = {});
// Writes display-ready pixels as they are, 8-bit RGBA (e.g. makeDiffImage).
void writePng(const std::string& path, const ImageRGBA8& image);
// Writes an 8-bit grey PNG: 255 where the mask is non-zero, 0 elsewhere.
void writeMaskPng(const std::string& path, const Mask& mask);

// Reads any PNG stb_image understands (grey, grey+alpha, RGB, RGBA; 16-bit
// files are reduced to 8 bits) as RGBA8; missing alpha is 255.
ImageRGBA8 readPng(const std::string& path);
// Reads a PNG as a mask: 1 where any of R, G, B is non-zero, else 0 (alpha is
// ignored), so writeMaskPng and readMaskPng round-trip.
Mask readMaskPng(const std::string& path);

// By extension (case-insensitive): ".exr" writes linear float (settings
// unused), ".png" writes tone mapped with `settings`. Any other extension
// throws spec::Error("<path>: unsupported image extension ...").
void writeImage(const std::string& path, const ImageRGBA& image,
                const ToneMapSettings& settings = {});

}  // namespace spec::image
