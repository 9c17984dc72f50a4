// Internal: one reader per format, each over the file's whole content.
#pragma once

#include <string>
#include <string_view>

#include "kernel/triangle_soup.h"

namespace ism::io {

TriangleSoup read_obj(std::string_view bytes, const std::string& file);
TriangleSoup read_off(std::string_view bytes, const std::string& file);
TriangleSoup read_ply(std::string_view bytes, const std::string& file);
TriangleSoup read_stl(std::string_view bytes, const std::string& file);

}  // namespace ism::io
