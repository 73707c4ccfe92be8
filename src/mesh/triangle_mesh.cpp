#include "wheeltwin/mesh/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::mesh {

namespace {
Vec3 sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
}  // namespace

void TriangleMesh::append(const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(positions.size());
  const bool keep_normals =
      normals.size() == positions.size() && other.normals.size() == other.positions.size();
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  if (keep_normals) {
    normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  } else {
    normals.clear();
  }
  for (const auto& f : other.faces) faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
}

Vec3 Bounds3::centre() const {
  return {0.5 * (min[0] + max[0]), 0.5 * (min[1] + max[1]), 0.5 * (min[2] + max[2])};
}

Vec3 Bounds3::extent() const {
  return sub(max, min);
}

Bounds3 bounds_of(const TriangleMesh& mesh) {
  Bounds3 b;
  if (mesh.positions.empty()) return b;
  b.min = b.max = mesh.positions.front();
  for (const auto& p : mesh.positions) {
    for (int k = 0; k < 3; ++k) {
      b.min[k] = std::min(b.min[k], p[k]);
      b.max[k] = std::max(b.max[k], p[k]);
    }
  }
  return b;
}

void compute_normals(TriangleMesh& mesh) {
  // area-weighted sum of face normals at each vertex
  mesh.normals.assign(mesh.positions.size(), Vec3{0, 0, 0});
  for (const auto& f : mesh.faces) {
    const Vec3 n = cross(sub(mesh.positions[f[1]], mesh.positions[f[0]]),
                         sub(mesh.positions[f[2]], mesh.positions[f[0]]));
    for (auto i : f) {
      for (int k = 0; k < 3; ++k) mesh.normals[i][k] += n[k];
    }
  }
  for (auto& n : mesh.normals) {
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    n = len > 0.0 ? Vec3{n[0] / len, n[1] / len, n[2] / len} : Vec3{0, 0, 1};
  }
}

double signed_volume(const TriangleMesh& mesh) {
  // sum of signed tetrahedra with the origin
  double v = 0.0;
  for (const auto& f : mesh.faces) {
    const Vec3& a = mesh.positions[f[0]];
    const Vec3 c = cross(mesh.positions[f[1]], mesh.positions[f[2]]);
    v += a[0] * c[0] + a[1] * c[1] + a[2] * c[2];
  }
  return v / 6.0;
}

}  // namespace wheeltwin::mesh
