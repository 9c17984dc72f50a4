// Writing a floating-point RGB image as a Portable Float Map (PFM), the plain format
// geometry images are exchanged in: the text header "PF\n<width> <height>\n-1\n" (a
// negative scale means little-endian), then width * height pixels of three IEEE-754
// 32-bit floats, rows from the bottom row up. Readers: netpbm, OpenCV, ImageMagick,
// Blender, Python in ten lines.
//
// The floats round the doubles they are given (a PFM has no wider sample), so a
// geometry image loses precision; the remeshed OBJ written beside it keeps the doubles.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace ism {

// \pre pixels.size() == width * height, row by row from the bottom.
// \throw InputError when the file cannot be written.
void write_pfm(const std::string& path, std::size_t width, std::size_t height,
               const std::vector<std::array<double, 3>>& pixels);

}  // namespace ism
