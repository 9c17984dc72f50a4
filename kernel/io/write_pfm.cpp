#include "kernel/io/write_pfm.h"

#include <cstdint>
#include <cstring>
#include <fstream>

#include "kernel/error.h"

namespace ism {

void write_pfm(const std::string& path, std::size_t width, std::size_t height,
               const std::vector<std::array<double, 3>>& pixels) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "cannot be opened for writing");
  out << "PF\n" << width << " " << height << "\n-1\n";
  std::vector<unsigned char> bytes;
  bytes.reserve(pixels.size() * 12);
  for (const auto& pixel : pixels) {
    for (const double x : pixel) {
      const float f = static_cast<float>(x);
      std::uint32_t bits;
      std::memcpy(&bits, &f, sizeof bits);
      // Little-endian whatever the machine, as the header's -1 says.
      for (int k = 0; k < 4; ++k) bytes.push_back(static_cast<unsigned char>(bits >> (8 * k)));
    }
  }
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw InputError(path, "write error");
}

}  // namespace ism
