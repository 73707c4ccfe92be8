// Writing triangle meshes as Wavefront OBJ (what MuJoCo loads) and binary STL.
#pragma once

#include <filesystem>
#include <string>

#include "wheeltwin/mesh/triangle_mesh.hpp"

namespace wheeltwin::mesh {

/// Writes `mesh` as OBJ (v, vn when normals exist, f a//a b//b c//c) with `comment` lines
/// at the top. False with an error naming the file when it cannot be written.
bool write_obj(const TriangleMesh& mesh, const std::filesystem::path& path,
               const std::string& comment, std::string& error);

/// Writes `mesh` as binary STL with facet normals from the winding.
bool write_stl(const TriangleMesh& mesh, const std::filesystem::path& path, std::string& error);

}  // namespace wheeltwin::mesh
