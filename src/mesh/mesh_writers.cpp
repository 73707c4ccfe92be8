#include "wheeltwin/mesh/mesh_writers.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace wheeltwin::mesh {

bool write_obj(const TriangleMesh& mesh, const std::filesystem::path& path,
               const std::string& comment, std::string& error) {
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path());
  std::FILE* fp = std::fopen(path.c_str(), "w");
  if (fp == nullptr) {
    error = path.string() + ": cannot be written";
    return false;
  }

  // comment lines, then vertices, normals and faces
  std::istringstream lines(comment);
  std::string line;
  while (std::getline(lines, line)) std::fprintf(fp, "# %s\n", line.c_str());
  for (const auto& p : mesh.positions) std::fprintf(fp, "v %.5g %.5g %.5g\n", p[0], p[1], p[2]);
  const bool normals = mesh.normals.size() == mesh.positions.size();
  if (normals) {
    for (const auto& n : mesh.normals) std::fprintf(fp, "vn %.3f %.3f %.3f\n", n[0], n[1], n[2]);
  }
  for (const auto& f : mesh.faces) {
    if (normals) {
      std::fprintf(fp, "f %u//%u %u//%u %u//%u\n", f[0] + 1, f[0] + 1, f[1] + 1, f[1] + 1, f[2] + 1,
                   f[2] + 1);
    } else {
      std::fprintf(fp, "f %u %u %u\n", f[0] + 1, f[1] + 1, f[2] + 1);
    }
  }
  if (std::fclose(fp) != 0) {
    error = path.string() + ": write failed";
    return false;
  }
  return true;
}

bool write_stl(const TriangleMesh& mesh, const std::filesystem::path& path, std::string& error) {
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  if (!out) {
    error = path.string() + ": cannot be written";
    return false;
  }

  // 80-byte header, face count, then normal, three vertices and attribute per face
  char header[80] = {};
  std::snprintf(header, sizeof header, "wheeltwin binary STL");
  out.write(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(mesh.faces.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& f : mesh.faces) {
    const Vec3& a = mesh.positions[f[0]];
    const Vec3& b = mesh.positions[f[1]];
    const Vec3& c = mesh.positions[f[2]];
    const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    double n[3] = {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    float rec[12];
    for (int k = 0; k < 3; ++k) rec[k] = static_cast<float>(len > 0 ? n[k] / len : 0.0);
    for (int k = 0; k < 3; ++k) {
      rec[3 + k] = static_cast<float>(a[k]);
      rec[6 + k] = static_cast<float>(b[k]);
      rec[9 + k] = static_cast<float>(c[k]);
    }
    out.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
  if (!out) {
    error = path.string() + ": write failed";
    return false;
  }
  return true;
}

}  // namespace wheeltwin::mesh
