// Texture transfer through a map (Schreiner et al. 2004, slide 23: "texture transfer"):
// the target surface gets the source's texture coordinates, so the source's texture
// image dresses it.
//
// Texture coordinates live per triangle corner and jump across the source's seams, so
// they cannot be carried per target vertex without smearing a chart across a seam.
// The mutual tessellation has no such problem: each of its cells lies inside one source
// face, whose corner coordinates interpolate linearly over it. So the result is the
// map's merged mesh (kernel/inter_surface_map.h, the cells' fans) on the target's
// geometry, each triangle corner given the coordinates of its node in the source face
// of its cell: seams are honoured exactly, at the price of the merged mesh's size.
#pragma once

#include <array>
#include <vector>

#include "kernel/inter_surface_map.h"
#include "kernel/io/read_obj_texture.h"
#include "kernel/triangle_soup.h"

namespace ism {

struct TexturedSurface {
  std::vector<Point_3> points;                      // the map's nodes on the target surface
  std::vector<Triangle> triangles;                  // the cells' fans, counterclockwise
  std::vector<std::array<double, 2>> coordinates;   // distinct (node, source face) texture coordinates
  std::vector<std::array<Index, 3>> corners;        // per triangle: its corners' coordinates
};

// \pre `texture` belongs to the source mesh (A when from_a, else B) with its triangles
//      `source_triangles` in the map's face order (the soup read from the textured file;
//      corners may be listed in any rotation). \throw PreconditionError otherwise.
TexturedSurface transfer_texture(const InterSurfaceMap& map, bool from_a, const std::vector<Triangle>& source_triangles,
                                 const ObjTexture& texture);

}  // namespace ism
