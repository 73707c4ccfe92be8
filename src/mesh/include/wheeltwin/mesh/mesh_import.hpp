// Import of any assimp-readable mesh file (STL, OBJ, glTF, PLY, COLLADA, ...) into an OBJ
// that MuJoCo 2.2.2 loads as a <mesh> asset.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "wheeltwin/mesh/triangle_mesh.hpp"

namespace wheeltwin::mesh {

/// Which source axis points up; MuJoCo's is +z. A y-up file (glTF, most DCC exports) is
/// turned by +90 deg about x: (x, y, z) -> (x, -z, y).
enum class UpAxis { y, z };

/// What to do when the source has more faces than max_faces.
enum class OverLimit {
  simplify,  ///< Simplify by vertex clustering (see simplify_to) down to max_faces.
  refuse,    ///< Fail with an error.
};

/// Options of import_mesh().
struct MeshImportOptions {
  double scale = 1.0;             ///< Source units to metres (0.001 for millimetres).
  UpAxis up_axis = UpAxis::z;     ///< Up axis of the source file.
  bool recentre = true;           ///< Move the bounding-box centre to the origin.
  std::size_t max_faces = 20000;  ///< Face limit of the output.
  OverLimit over_limit = OverLimit::simplify;
  double max_extent_m = 20.0;  ///< Largest accepted size after scaling [m] (catches units).
};

/// Outcome of import_mesh(): on success the written mesh's counts and bounds [m] (after
/// scaling, axis change and recentring) and whether it was simplified; on failure an error
/// naming the file and the problem.
struct ImportResult {
  bool ok = false;
  std::string error;
  std::size_t vertices = 0;
  std::size_t faces = 0;
  std::size_t source_faces = 0;
  bool simplified = false;
  Bounds3 bounds;
  Vec3 source_centre{0, 0, 0};  ///< Bounding-box centre before recentring, in output axes [m].
  explicit operator bool() const { return ok; }
};

/// Reads `in_path` with assimp (triangulated, node transforms applied, points and lines
/// dropped, all meshes merged), converts units and axes, recentres, regenerates vertex
/// normals from the geometry (smooth across edges under 45 deg, split at sharper ones; the
/// source's own normals are not kept), applies the face limit and writes `out_obj_path`.
/// Fails for a missing, unreadable or empty file, a file without triangles, one larger than
/// max_extent_m, or too many faces under OverLimit::refuse.
ImportResult import_mesh(const std::filesystem::path& in_path,
                         const std::filesystem::path& out_obj_path,
                         const MeshImportOptions& options = {});

/// Reads any assimp-readable file into a merged triangle mesh without any conversion; false
/// with an error on failure (used by import_mesh and by tests to read files back).
bool read_mesh(const std::filesystem::path& path, TriangleMesh& out, std::string& error);

}  // namespace wheeltwin::mesh
