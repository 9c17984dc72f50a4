// PNG output of an 8-bit RGB image (libpng): the pictures `ism picture` and the demo
// write. Deterministic: the same pixels give the same bytes (no time or text chunks,
// fixed compression settings).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ism::io {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major from the top row, 3 bytes per pixel
};

// \throw InputError(path, ...) when the file cannot be written; PreconditionError
//        when the pixel buffer does not match the size.
void write_png(const std::string& path, const RgbImage& image);

}  // namespace ism::io
