#include "wheeltwin/mesh/vertex_clustering.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace wheeltwin::mesh {

namespace {

// clusters the mesh on a grid with `cells` cells along its longest side
TriangleMesh cluster(const TriangleMesh& in, int cells) {
  const Bounds3 b = bounds_of(in);
  const Vec3 e = b.extent();
  const double longest = std::max({e[0], e[1], e[2], 1e-12});
  const double h = longest / cells;

  // cell key of each vertex; one output vertex per occupied cell at the members' mean
  std::unordered_map<std::uint64_t, std::uint32_t> cell_of;
  TriangleMesh out;
  std::vector<std::uint32_t> remap(in.positions.size());
  std::vector<int> members;
  for (std::size_t i = 0; i < in.positions.size(); ++i) {
    std::uint64_t key = 0;
    for (int k = 0; k < 3; ++k) {
      const auto c = static_cast<std::uint64_t>(
          std::clamp(std::floor((in.positions[i][k] - b.min[k]) / h), 0.0, 2097151.0));
      key = (key << 21) | c;
    }
    auto [it, inserted] = cell_of.emplace(key, static_cast<std::uint32_t>(out.positions.size()));
    if (inserted) {
      out.positions.push_back({0, 0, 0});
      members.push_back(0);
    }
    const std::uint32_t v = it->second;
    for (int k = 0; k < 3; ++k) out.positions[v][k] += in.positions[i][k];
    ++members[v];
    remap[i] = v;
  }
  for (std::size_t v = 0; v < out.positions.size(); ++v) {
    for (int k = 0; k < 3; ++k) out.positions[v][k] /= members[v];
  }

  // faces whose three corners stay distinct
  for (const auto& f : in.faces) {
    const std::array<std::uint32_t, 3> g = {remap[f[0]], remap[f[1]], remap[f[2]]};
    if (g[0] != g[1] && g[1] != g[2] && g[0] != g[2]) out.faces.push_back(g);
  }
  return out;
}

}  // namespace

bool simplify_to(TriangleMesh& mesh, std::size_t max_faces) {
  if (mesh.faces.size() <= max_faces) return true;

  // bisect the grid resolution: the finest grid that meets the limit
  int lo = 2;
  int hi = 4096;
  TriangleMesh best = cluster(mesh, lo);
  if (best.faces.size() > max_faces || best.faces.empty()) return false;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    TriangleMesh trial = cluster(mesh, mid);
    if (trial.faces.size() <= max_faces) {
      lo = mid;
      best = std::move(trial);
    } else {
      hi = mid;
    }
  }
  compute_normals(best);
  mesh = std::move(best);
  return true;
}

}  // namespace wheeltwin::mesh
