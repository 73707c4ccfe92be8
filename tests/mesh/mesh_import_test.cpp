// Mesh import: round trips keep bounds (OBJ, STL, glTF), axes and units convert, MuJoCo loads
// the output, face limits simplify or refuse, broken input gives a clear error.
#include "wheeltwin/mesh/mesh_import.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <string>

#include "wheeltwin/mesh/mesh_writers.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::mesh {
namespace {

using wheeltwin::testing::absolute;

struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name) {
    path = std::filesystem::temp_directory_path() /
           ("wheeltwin_mesh_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

// corners of the box [x0, x1] x [y0, y1] x [z0, z1] in the usual binary order
std::array<std::array<double, 3>, 8> corners(double x0, double x1, double y0, double y1, double z0,
                                             double z1) {
  std::array<std::array<double, 3>, 8> c;
  for (int i = 0; i < 8; ++i) c[i] = {i & 1 ? x1 : x0, i & 2 ? y1 : y0, i & 4 ? z1 : z0};
  return c;
}
// outward-wound triangles of that box
constexpr int kBoxFaces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                  {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};

// a box written by hand as OBJ
void write_box_obj(const std::filesystem::path& p, double x0, double x1, double y0, double y1,
                   double z0, double z1) {
  std::ofstream out(p);
  for (const auto& c : corners(x0, x1, y0, y1, z0, z1))
    out << "v " << c[0] << " " << c[1] << " " << c[2] << "\n";
  for (const auto& f : kBoxFaces)
    out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
}

// a box written by hand as ASCII STL
void write_box_stl(const std::filesystem::path& p, double x0, double x1, double y0, double y1,
                   double z0, double z1) {
  const auto c = corners(x0, x1, y0, y1, z0, z1);
  std::ofstream out(p);
  out << "solid box\n";
  for (const auto& f : kBoxFaces) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (int k : f) out << "   vertex " << c[k][0] << " " << c[k][1] << " " << c[k][2] << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid box\n";
}

std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

// a y-up glTF 2.0 box with an embedded buffer (float positions, uint16 indices)
void write_box_gltf(const std::filesystem::path& p, double x0, double x1, double y0, double y1,
                    double z0, double z1) {
  std::string buf;
  for (const auto& c : corners(x0, x1, y0, y1, z0, z1)) {
    for (double v : c) {
      const float f = static_cast<float>(v);
      buf.append(reinterpret_cast<const char*>(&f), 4);
    }
  }
  for (const auto& f : kBoxFaces) {
    for (int k : f) {
      const auto s = static_cast<std::uint16_t>(k);
      buf.append(reinterpret_cast<const char*>(&s), 2);
    }
  }
  std::ofstream out(p);
  out << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      << R"("buffers":[{"byteLength":)" << buf.size()
      << R"(,"uri":"data:application/octet-stream;base64,)" << base64(buf) << R"("}],)"
      << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96},)"
      << R"({"buffer":0,"byteOffset":96,"byteLength":72}],)"
      << R"("accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3",)"
      << R"("min":[)" << x0 << "," << y0 << "," << z0 << R"(],"max":[)" << x1 << "," << y1 << ","
      << z1 << R"(]},)"
      << R"({"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
}

void expect_bounds(const Bounds3& b, const Vec3& lo, const Vec3& hi, double tol) {
  for (int k = 0; k < 3; ++k) {
    EXPECT_WITHIN(b.min[k], lo[k], absolute(tol));
    EXPECT_WITHIN(b.max[k], hi[k], absolute(tol));
  }
}

TEST(ImportMesh, ObjRoundTripKeepsScaledRecentredBounds) {
  TempDir tmp("obj");
  write_box_obj(tmp.path / "box.obj", 2, 4, 3, 4, 5, 5.5);
  MeshImportOptions o;
  o.scale = 0.5;
  const auto r = import_mesh(tmp.path / "box.obj", tmp.path / "out.obj", o);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.faces, 12u);
  expect_bounds(r.bounds, {-0.5, -0.25, -0.125}, {0.5, 0.25, 0.125}, 1e-9);
  EXPECT_WITHIN(r.source_centre[0], 1.5, absolute(1e-9));

  // read back independently of the importer's own numbers
  TriangleMesh back;
  std::string error;
  ASSERT_TRUE(read_mesh(tmp.path / "out.obj", back, error)) << error;
  EXPECT_EQ(back.faces.size(), 12u);
  expect_bounds(bounds_of(back), {-0.5, -0.25, -0.125}, {0.5, 0.25, 0.125}, 1e-5);
  EXPECT_WITHIN(signed_volume(back), 1.0 * 0.5 * 0.25, absolute(1e-5));
}

TEST(ImportMesh, StlWithYUpTurnsToZUp) {
  TempDir tmp("stl");
  write_box_stl(tmp.path / "box.stl", 0, 1, 0, 2, 0, 0.5);  // 2 m tall along y
  MeshImportOptions o;
  o.up_axis = UpAxis::y;
  const auto r = import_mesh(tmp.path / "box.stl", tmp.path / "out.obj", o);
  ASSERT_TRUE(r.ok) << r.error;
  expect_bounds(r.bounds, {-0.5, -0.25, -1.0}, {0.5, 0.25, 1.0}, 1e-6);
  TriangleMesh back;
  std::string error;
  ASSERT_TRUE(read_mesh(tmp.path / "out.obj", back, error)) << error;
  EXPECT_GT(signed_volume(back), 0.0) << "the axis change must keep outward winding";
}

TEST(ImportMesh, GltfMillimetresRoundTrip) {
  TempDir tmp("gltf");
  write_box_gltf(tmp.path / "box.gltf", -100, 100, 0, 300, -50, 50);  // mm, y up
  MeshImportOptions o;
  o.scale = 0.001;
  o.up_axis = UpAxis::y;
  o.recentre = false;
  const auto r = import_mesh(tmp.path / "box.gltf", tmp.path / "out.obj", o);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.faces, 12u);
  expect_bounds(r.bounds, {-0.1, -0.05, 0.0}, {0.1, 0.05, 0.3}, 1e-6);
}

TEST(ImportMesh, OutputLoadsInMujoco) {
  TempDir tmp("mujoco");
  write_box_obj(tmp.path / "box.obj", 0, 0.4, 0, 0.2, 0, 0.1);
  const auto r = import_mesh(tmp.path / "box.obj", tmp.path / "part.obj");
  ASSERT_TRUE(r.ok) << r.error;
  const auto xml = tmp.path / "m.xml";
  std::ofstream(xml) << "<mujoco><asset><mesh name='part' file='part.obj'/></asset><worldbody>"
                        "<body><freejoint/><geom type='mesh' mesh='part'/></body>"
                        "</worldbody></mujoco>";
  char err[1000] = "";
  mjModel* m = mj_loadXML(xml.c_str(), nullptr, err, sizeof err);
  ASSERT_NE(m, nullptr) << err;
  EXPECT_EQ(m->nmesh, 1);
  EXPECT_EQ(m->mesh_facenum[0], 12);
  // the mesh geom's bounding radius is half the box diagonal
  EXPECT_WITHIN(m->geom_rbound[0], 0.5 * std::sqrt(0.16 + 0.04 + 0.01), absolute(1e-6));
  mj_deleteModel(m);
}

TEST(ImportMesh, BrokenInputGivesAClearError) {
  TempDir tmp("broken");
  const auto missing = import_mesh(tmp.path / "nope.stl", tmp.path / "o.obj");
  EXPECT_FALSE(missing.ok);
  EXPECT_NE(missing.error.find("no such file"), std::string::npos) << missing.error;

  std::ofstream(tmp.path / "empty.obj").close();
  const auto empty = import_mesh(tmp.path / "empty.obj", tmp.path / "o.obj");
  EXPECT_FALSE(empty.ok);
  EXPECT_NE(empty.error.find("empty file"), std::string::npos) << empty.error;

  std::ofstream(tmp.path / "junk.stl") << "solid junk\n this is not a facet at all \x01\x02\n";
  const auto junk = import_mesh(tmp.path / "junk.stl", tmp.path / "o.obj");
  EXPECT_FALSE(junk.ok);
  EXPECT_NE(junk.error.find("junk.stl"), std::string::npos) << junk.error;

  std::ofstream(tmp.path / "points.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const auto points = import_mesh(tmp.path / "points.obj", tmp.path / "o.obj");
  EXPECT_FALSE(points.ok);
  EXPECT_FALSE(std::filesystem::exists(tmp.path / "o.obj"));
}

TEST(ImportMesh, OversizedInputIsRefused) {
  TempDir tmp("big");
  write_box_obj(tmp.path / "box.obj", 0, 500, 0, 300, 0, 100);  // millimetres read as metres
  const auto r = import_mesh(tmp.path / "box.obj", tmp.path / "o.obj");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("max_extent_m"), std::string::npos) << r.error;
}

// a closed uv sphere of radius 1 with rings x segments quads
TriangleMesh sphere(int rings, int segments) {
  TriangleMesh m;
  const double pi = 3.14159265358979323846;
  m.positions.push_back({0, 0, 1});
  for (int i = 1; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const double th = pi * i / rings, ph = 2 * pi * j / segments;
      m.positions.push_back(
          {std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)});
    }
  }
  m.positions.push_back({0, 0, -1});
  const auto ring = [&](int i, int j) {
    return static_cast<std::uint32_t>(1 + (i - 1) * segments + (j % segments));
  };
  const auto south = static_cast<std::uint32_t>(m.positions.size() - 1);
  for (int j = 0; j < segments; ++j) {
    m.faces.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i) {
      m.faces.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.faces.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
    m.faces.push_back({ring(rings - 1, j), south, ring(rings - 1, j + 1)});
  }
  return m;
}

TEST(ImportMesh, FaceLimitSimplifiesOrRefuses) {
  TempDir tmp("limit");
  std::string error;
  const TriangleMesh s = sphere(40, 80);  // 6320 faces
  ASSERT_TRUE(write_obj(s, tmp.path / "sphere.obj", "test sphere", error)) << error;

  MeshImportOptions refuse;
  refuse.max_faces = 1000;
  refuse.over_limit = OverLimit::refuse;
  const auto no = import_mesh(tmp.path / "sphere.obj", tmp.path / "o.obj", refuse);
  EXPECT_FALSE(no.ok);
  EXPECT_NE(no.error.find("max_faces = 1000"), std::string::npos) << no.error;

  MeshImportOptions simplify;
  simplify.max_faces = 1000;
  const auto yes = import_mesh(tmp.path / "sphere.obj", tmp.path / "o.obj", simplify);
  ASSERT_TRUE(yes.ok) << yes.error;
  EXPECT_TRUE(yes.simplified);
  EXPECT_LE(yes.faces, 1000u);
  EXPECT_GT(yes.faces, 250u) << "simplification should use most of the budget";
  // shape kept: bounds within a few cells (2 m / cells) of the unit sphere's
  expect_bounds(yes.bounds, {-1, -1, -1}, {1, 1, 1}, 0.15);
  TriangleMesh back;
  ASSERT_TRUE(read_mesh(tmp.path / "o.obj", back, error)) << error;
  EXPECT_WITHIN(signed_volume(back), 4.0 / 3.0 * 3.14159265358979,
                wheeltwin::testing::relative(0.1));
}

}  // namespace
}  // namespace wheeltwin::mesh
