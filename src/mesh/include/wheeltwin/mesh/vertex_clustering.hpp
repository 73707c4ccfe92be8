// Mesh simplification by vertex clustering.
#pragma once

#include <cstddef>

#include "wheeltwin/mesh/triangle_mesh.hpp"

namespace wheeltwin::mesh {

/// Simplifies `mesh` to at most `max_faces` faces by vertex clustering (Rossignac & Borrel
/// 1993): vertices are snapped to a uniform grid over the bounds, each occupied cell becomes
/// one vertex at the mean of its members, faces that collapse are dropped. The grid is the
/// finest (bisected on the number of cells along the longest side) that meets the limit. It
/// keeps the overall shape and bounds to within one cell, not thin details. Normals are
/// recomputed. Returns false when no grid of at least 2 cells meets the limit.
bool simplify_to(TriangleMesh& mesh, std::size_t max_faces);

}  // namespace wheeltwin::mesh
