#include "wheeltwin/mesh/mesh_import.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "wheeltwin/input/input_file.hpp"
#include "wheeltwin/mesh/mesh_writers.hpp"
#include "wheeltwin/mesh/vertex_clustering.hpp"

namespace wheeltwin::mesh {

namespace {
constexpr double kSmoothingAngle_deg = 45.0;
}  // namespace

bool read_mesh(const std::filesystem::path& path, TriangleMesh& out, std::string& error) {
  out = TriangleMesh{};
  std::error_code ec;
  if (const std::string bad = input::regular_file_problem(path, input::kMaxMeshBytes);
      !bad.empty()) {
    error = path.string() + ": " + bad;
    return false;
  }
  if (std::filesystem::file_size(path, ec) == 0) {
    error = path.string() + ": empty file";
    return false;
  }
  if (!std::ifstream(path).good()) {
    error = path.string() + ": cannot be read";
    return false;
  }

  // triangulated, transforms applied, points and lines dropped, normals regenerated
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE,
                            static_cast<float>(kSmoothingAngle_deg));
  const unsigned flags = aiProcess_Triangulate | aiProcess_PreTransformVertices |
                         aiProcess_SortByPType | aiProcess_GenSmoothNormals |
                         aiProcess_ForceGenNormals | aiProcess_JoinIdenticalVertices |
                         aiProcess_FindInvalidData | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(path.string(), flags);
  if (scene == nullptr) {
    error = path.string() + ": assimp cannot read it: " + importer.GetErrorString();
    return false;
  }

  // all triangle meshes merged
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    if ((am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    TriangleMesh part;
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      part.positions.push_back({p.x, p.y, p.z});
      if (am->HasNormals()) {
        const aiVector3D& n = am->mNormals[v];
        part.normals.push_back({n.x, n.y, n.z});
      }
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices == 3)
        part.faces.push_back({face.mIndices[0], face.mIndices[1], face.mIndices[2]});
    }
    out.append(part);
  }
  if (out.faces.empty()) {
    error = path.string() + ": contains no triangles";
    return false;
  }
  return true;
}

ImportResult import_mesh(const std::filesystem::path& in_path,
                         const std::filesystem::path& out_obj_path,
                         const MeshImportOptions& options) {
  ImportResult r;
  if (!(options.scale > 0.0) || !std::isfinite(options.scale)) {
    r.error = "import_mesh: scale = " + std::to_string(options.scale) + ": must be > 0";
    return r;
  }
  if (options.max_faces < 4) {
    r.error = "import_mesh: max_faces = " + std::to_string(options.max_faces) + ": must be >= 4";
    return r;
  }
  TriangleMesh mesh;
  if (!read_mesh(in_path, mesh, r.error)) {
    r.error = "import_mesh: " + r.error;
    return r;
  }
  r.source_faces = mesh.faces.size();

  // units and axes: y-up sources turned to z-up, (x, y, z) -> (x, -z, y)
  const bool y_up = options.up_axis == UpAxis::y;
  for (auto& p : mesh.positions) {
    p = y_up ? Vec3{p[0], -p[2], p[1]} : p;
    for (auto& c : p) c *= options.scale;
    for (auto c : p) {
      if (!std::isfinite(c)) {
        r.error = "import_mesh: " + in_path.string() + ": non-finite vertex coordinates";
        return r;
      }
    }
  }
  if (y_up) {
    for (auto& n : mesh.normals) n = Vec3{n[0], -n[2], n[1]};
  }

  // size check, then recentring on the bounding-box centre
  Bounds3 b = bounds_of(mesh);
  const Vec3 e = b.extent();
  const double largest = std::max({e[0], e[1], e[2]});
  if (largest > options.max_extent_m) {
    std::ostringstream s;
    s << "import_mesh: " << in_path.string() << ": " << largest << " m across after scale "
      << options.scale << ", above max_extent_m = " << options.max_extent_m
      << " (wrong units? millimetres need scale 0.001)";
    r.error = s.str();
    return r;
  }
  if (!(largest > 0.0)) {
    r.error = "import_mesh: " + in_path.string() + ": all vertices coincide";
    return r;
  }
  r.source_centre = b.centre();
  if (options.recentre) {
    for (auto& p : mesh.positions) {
      for (int k = 0; k < 3; ++k) p[k] -= r.source_centre[k];
    }
  }

  // face limit: simplify or refuse
  if (mesh.faces.size() > options.max_faces) {
    if (options.over_limit == OverLimit::refuse) {
      r.error = "import_mesh: " + in_path.string() + ": " + std::to_string(mesh.faces.size()) +
                " faces, above max_faces = " + std::to_string(options.max_faces) +
                " (raise the limit or let it simplify)";
      return r;
    }
    if (!simplify_to(mesh, options.max_faces)) {
      r.error = "import_mesh: " + in_path.string() + ": cannot simplify " +
                std::to_string(mesh.faces.size()) + " faces to " +
                std::to_string(options.max_faces);
      return r;
    }
    r.simplified = true;
  }
  if (mesh.normals.size() != mesh.positions.size()) compute_normals(mesh);

  // output with a header that says where it came from
  std::ostringstream comment;
  comment << "wheeltwin import_mesh from " << in_path.filename().string() << "\n"
          << "scale " << options.scale << ", up axis " << (y_up ? "y" : "z") << ", recentred "
          << (options.recentre ? "yes" : "no") << ", faces " << mesh.faces.size() << " of "
          << r.source_faces;
  if (!write_obj(mesh, out_obj_path, comment.str(), r.error)) {
    r.error = "import_mesh: " + r.error;
    return r;
  }
  r.ok = true;
  r.vertices = mesh.positions.size();
  r.faces = mesh.faces.size();
  r.bounds = bounds_of(mesh);
  return r;
}

}  // namespace wheeltwin::mesh
