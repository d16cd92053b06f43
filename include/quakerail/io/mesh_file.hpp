// Triangle meshes from STL, OBJ, PLY and the other formats Assimp reads (the vehicle parts of a
// case file, docs/contact.md "Parts in the case file").
#pragma once

#include <array>
#include <string>
#include <vector>

#include "quakerail/common/math.hpp"

namespace quakerail::io {

/// Every mesh of the file as one indexed triangle list, node transforms applied, coincident
/// vertices merged (so an STL's per-facet corners become shared vertices), in the file's units.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// Reads a mesh file. Throws std::runtime_error with the reader's message (missing file, unknown
/// format, no triangles).
TriangleMesh read_triangle_mesh(const std::string& path);

}  // namespace quakerail::io
