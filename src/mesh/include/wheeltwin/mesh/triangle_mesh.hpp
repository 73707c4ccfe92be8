// An indexed triangle mesh with per-vertex normals: what the mesh layer reads, transforms,
// simplifies and writes.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace wheeltwin::mesh {

using Vec3 = std::array<double, 3>;

/// An indexed triangle mesh. Positions in metres once imported; normals unit length (or empty
/// until compute_normals()); faces index vertices counter-clockwise seen from outside.
struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;  ///< Empty, or one per position.
  std::vector<std::array<std::uint32_t, 3>> faces;

  /// Appends another mesh (its indices shifted).
  void append(const TriangleMesh& other);
};

/// Axis-aligned bounds of a mesh's vertices [m].
struct Bounds3 {
  Vec3 min{0, 0, 0};
  Vec3 max{0, 0, 0};
  Vec3 centre() const;
  Vec3 extent() const;
};

/// Bounds of the vertices; all zero for an empty mesh.
Bounds3 bounds_of(const TriangleMesh& mesh);

/// Sets area-weighted smooth vertex normals from the faces.
void compute_normals(TriangleMesh& mesh);

/// Signed volume enclosed by the faces [m^3] (positive for outward winding of a closed mesh).
double signed_volume(const TriangleMesh& mesh);

}  // namespace wheeltwin::mesh
