// make_chair_assets: generates the default wheelchair's visual source assets procedurally
// and imports them through wheeltwin's mesh pipeline into MuJoCo-ready OBJ files.
//
//   make_chair_assets [--sources DIR] [--out DIR]
//
// Step 1 writes the source assets into --sources (default ./chair_sources), in the formats a
// modeller would hand over, so that the import exercises units and axes:
//   frame.obj (millimetres, z up), backrest.obj (metres, y up), drive_tyre.stl and
//   caster_tyre.stl (binary STL, metres), the rest OBJ in metres, z up.
// Step 2 imports each with import_mesh (scale, up axis, recentring, normals, face limit) into
// --out (default models/meshes of the source tree when run by the `chair_meshes` target) and
// writes chair_visuals.xml there: the <asset><mesh> lines and the visual <geom> lines for
// models/wheelchair.xml, with each geom's pos set to the part's recentred origin.
//
// Dimensions follow models/wheelchair.xml (see models/README.md): drive wheels r = 0.17 m,
// tyre width 0.076 m, casters r = 0.10 m, seat pan top 0.50 m above the floor. Every part is
// authored in its MuJoCo body frame: chassis (origin at the axle midpoint P, at wheel-centre
// height), wheel bodies (origin at the hub, axle along y), caster fork and wheel bodies.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "shapes.hpp"
#include "wheeltwin/mesh/mesh_import.hpp"
#include "wheeltwin/mesh/mesh_writers.hpp"

namespace {

using namespace make_chair_assets;
namespace fs = std::filesystem;
using wheeltwin::mesh::MeshImportOptions;
using wheeltwin::mesh::UpAxis;

constexpr double kPi = 3.14159265358979323846;

// one source asset and how it is written and imported
struct Part {
  std::string name;    // mesh name and output file stem
  std::string file;    // source file name (extension picks the format)
  TriangleMesh mesh;   // authored in metres, z up, in its body frame
  double write_scale;  // units of the source file per metre
  bool y_up;           // source file written y up
  std::size_t max_faces;
};

// one visual geom that uses a part
struct Use {
  std::string geom, mesh, body, material;
  Vec3 offset;  // added to the part's recentred origin [m]
};

// tubular frame: side rails, cross tubes, seat column, motor housings, head tubes, anti-tippers
TriangleMesh frame_part() {
  TriangleMesh m;
  for (double y : {-0.20, 0.20}) {
    m.append(tube({-0.12, y, -0.03}, {0.52, y, -0.03}, 0.02));
    m.append(tube({0.52, y, -0.03}, {0.52, y * 1.1, 0.03}, 0.018));
    m.append(tube({0.52, y * 1.1, 0.03}, {0.52, y * 1.1, 0.11}, 0.025));
    m.append(tube({-0.12, y, -0.03}, {-0.35, y * 0.9, -0.05}, 0.015));
    m.append(tube({0.03, y * 0.75, 0.0}, {0.21, y * 0.75, 0.0}, 0.045, 20));
    m.append(box({0.0, y * 0.95, 0.0}, {0.06, 0.03, 0.06}));
  }
  m.append(tube({-0.10, -0.20, -0.03}, {-0.10, 0.20, -0.03}, 0.018));
  m.append(tube({0.45, -0.20, -0.03}, {0.45, 0.20, -0.03}, 0.018));
  m.append(tube({-0.35, -0.18, -0.05}, {-0.35, 0.18, -0.05}, 0.015));
  m.append(tube({0.10, 0.0, -0.03}, {0.10, 0.0, 0.26}, 0.03, 20));
  m.append(box({0.20, 0.0, -0.08}, {0.20, 0.18, 0.01}));
  return m;
}

// backrest: cushion on two posts with push handles
TriangleMesh backrest_part() {
  TriangleMesh m = rounded_box({-0.12, 0.0, 0.60}, {0.045, 0.22, 0.27});
  for (double y : {-0.21, 0.21}) {
    m.append(tube({-0.17, y, 0.26}, {-0.17, y, 0.90}, 0.013));
    m.append(tube({-0.17, y, 0.90}, {-0.27, y, 0.92}, 0.015));
  }
  return m;
}

// armrest: pad on two posts, authored at y = 0
TriangleMesh armrest_part() {
  TriangleMesh m = rounded_box({0.08, 0.0, 0.56}, {0.15, 0.035, 0.025}, 8, 20);
  m.append(tube({-0.02, 0.0, 0.33}, {-0.02, 0.0, 0.545}, 0.012));
  m.append(tube({0.16, 0.0, 0.33}, {0.16, 0.0, 0.545}, 0.012));
  return m;
}

// right footrest: hanger tube and footplate
TriangleMesh footrest_part() {
  TriangleMesh m = tube({0.32, -0.14, 0.25}, {0.50, -0.14, -0.05}, 0.015);
  m.append(tube({0.50, -0.14, -0.05}, {0.50, -0.10, -0.06}, 0.012));
  m.append(box({0.52, -0.10, -0.07}, {0.07, 0.08, 0.008}));
  return m;
}

// drive wheel rim, five spokes and hub (axle along y)
TriangleMesh drive_rim_part() {
  TriangleMesh m = wheel_torus(0.118, 0.014, 0.028, 48, 10);
  m.append(tube({0.0, -0.035, 0.0}, {0.0, 0.035, 0.0}, 0.035, 20));
  for (int k = 0; k < 5; ++k) {
    const double a = 2 * kPi * k / 5;
    m.append(tube({0.03 * std::cos(a), 0.0, 0.03 * std::sin(a)},
                  {0.108 * std::cos(a), 0.0, 0.108 * std::sin(a)}, 0.011, 10));
  }
  return m;
}

// caster wheel hub and disc (axle along y)
TriangleMesh caster_hub_part() {
  TriangleMesh m = tube({0.0, -0.027, 0.0}, {0.0, 0.027, 0.0}, 0.022, 16);
  m.append(tube({0.0, -0.008, 0.0}, {0.0, 0.008, 0.0}, 0.066, 32));
  return m;
}

// caster fork: swivel stem, crown plate and two legs down to the axle 0.05 m behind the swivel
TriangleMesh caster_fork_part() {
  TriangleMesh m = tube({0.0, 0.0, -0.015}, {0.0, 0.0, 0.045}, 0.012);
  m.append(box({-0.02, 0.0, -0.015}, {0.04, 0.038, 0.007}));
  for (double y : {-0.032, 0.032}) m.append(box({-0.05, y, -0.07}, {0.014, 0.005, 0.06}));
  return m;
}

// writes one source asset in its own format and units
bool write_source(const Part& p, const fs::path& dir, std::string& error) {
  TriangleMesh m = scaled(p.mesh, p.write_scale);
  if (p.y_up) m = to_y_up(m);
  const fs::path file = dir / p.file;
  if (file.extension() == ".stl") return wheeltwin::mesh::write_stl(m, file, error);
  return wheeltwin::mesh::write_obj(m, file,
                                    "wheeltwin chair source asset '" + p.name + "' (" +
                                        (p.write_scale == 1000 ? "millimetres" : "metres") +
                                        (p.y_up ? ", y up" : ", z up") + ")",
                                    error);
}

}  // namespace

int main(int argc, char** argv) {
  fs::path sources = "chair_sources";
  fs::path out = "models/meshes";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--sources" || a == "--out") && i + 1 < argc) {
      (a == "--sources" ? sources : out) = argv[++i];
    } else {
      std::fprintf(stderr, "usage: make_chair_assets [--sources DIR] [--out DIR]\n");
      return 2;
    }
  }
  fs::create_directories(sources);
  fs::create_directories(out);

  // the parts, their source formats and face limits
  std::vector<Part> parts = {
      {"frame", "frame.obj", frame_part(), 1000.0, false, 6000},
      {"seat_cushion", "seat_cushion.obj", rounded_box({0.12, 0.0, 0.29}, {0.22, 0.23, 0.045}), 1.0,
       false, 2000},
      {"backrest", "backrest.obj", backrest_part(), 1.0, true, 3000},
      {"armrest", "armrest.obj", armrest_part(), 1.0, false, 2000},
      {"footrest_right", "footrest_right.obj", footrest_part(), 1.0, false, 1000},
      {"footrest_left", "footrest_left.obj", mirror_y(footrest_part()), 1.0, false, 1000},
      {"drive_tyre", "drive_tyre.stl", wheel_torus(0.135, 0.035, 0.038, 72, 12, 24, 0.005), 1.0,
       false, 4000},
      {"drive_rim", "drive_rim.obj", drive_rim_part(), 1.0, false, 3000},
      {"caster_tyre", "caster_tyre.stl", wheel_torus(0.078, 0.022, 0.025, 48, 10, 16, 0.003), 1.0,
       false, 1500},
      {"caster_hub", "caster_hub.obj", caster_hub_part(), 1.0, false, 600},
      {"caster_fork", "caster_fork.obj", caster_fork_part(), 1.0, false, 400},
  };
  const std::vector<Use> uses = {
      {"frame_mesh", "frame", "frame", "chair_frame", {0, 0, 0}},
      {"seat_cushion_mesh", "seat_cushion", "seat", "chair_upholstery", {0, 0, 0}},
      {"backrest_mesh", "backrest", "seat", "chair_upholstery", {0, 0, 0}},
      {"armrest_right_mesh", "armrest", "seat", "chair_upholstery", {0, -0.26, 0}},
      {"armrest_left_mesh", "armrest", "seat", "chair_upholstery", {0, 0.26, 0}},
      {"footrest_right_mesh", "footrest_right", "seat", "chair_frame", {0, 0, 0}},
      {"footrest_left_mesh", "footrest_left", "seat", "chair_frame", {0, 0, 0}},
      {"wheel_right_tyre_mesh", "drive_tyre", "wheel_right", "chair_tyre", {0, 0, 0}},
      {"wheel_right_rim_mesh", "drive_rim", "wheel_right", "chair_rim", {0, 0, 0}},
      {"wheel_left_tyre_mesh", "drive_tyre", "wheel_left", "chair_tyre", {0, 0, 0}},
      {"wheel_left_rim_mesh", "drive_rim", "wheel_left", "chair_rim", {0, 0, 0}},
      {"caster_right_tyre_mesh", "caster_tyre", "caster_right_wheel", "chair_tyre", {0, 0, 0}},
      {"caster_right_hub_mesh", "caster_hub", "caster_right_wheel", "chair_rim", {0, 0, 0}},
      {"caster_left_tyre_mesh", "caster_tyre", "caster_left_wheel", "chair_tyre", {0, 0, 0}},
      {"caster_left_hub_mesh", "caster_hub", "caster_left_wheel", "chair_rim", {0, 0, 0}},
      {"caster_right_fork_mesh", "caster_fork", "caster_right_fork", "chair_frame", {0, 0, 0}},
      {"caster_left_fork_mesh", "caster_fork", "caster_left_fork", "chair_frame", {0, 0, 0}},
  };

  // sources written, then imported; the recentred origin of each part is kept for its geoms
  std::vector<Vec3> origin(parts.size());
  std::string error;
  std::size_t total_faces = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Part& p = parts[i];
    if (wheeltwin::mesh::signed_volume(p.mesh) <= 0.0) {
      std::fprintf(stderr, "make_chair_assets: part %s is not outward wound\n", p.name.c_str());
      return 1;
    }
    if (!write_source(p, sources, error)) {
      std::fprintf(stderr, "make_chair_assets: %s\n", error.c_str());
      return 1;
    }
    MeshImportOptions o;
    o.scale = 1.0 / p.write_scale;
    o.up_axis = p.y_up ? UpAxis::y : UpAxis::z;
    o.max_faces = p.max_faces;
    const auto r = wheeltwin::mesh::import_mesh(sources / p.file, out / (p.name + ".obj"), o);
    if (!r.ok) {
      std::fprintf(stderr, "make_chair_assets: %s\n", r.error.c_str());
      return 1;
    }
    origin[i] = r.source_centre;
    total_faces += r.faces;
    std::printf("%-15s %6zu faces (source %6zu%s)  size %.3f x %.3f x %.3f m\n", p.name.c_str(),
                r.faces, r.source_faces, r.simplified ? ", simplified" : "",
                r.bounds.max[0] - r.bounds.min[0], r.bounds.max[1] - r.bounds.min[1],
                r.bounds.max[2] - r.bounds.min[2]);
  }

  // the mjcf lines for models/wheelchair.xml
  std::ofstream xml(out / "chair_visuals.xml");
  xml << "<!-- generated by tools/make_chair_assets: visual meshes of the default chair.\n"
         "     Paste the <asset> lines into wheelchair.xml's <asset>, each <geom> into the body\n"
         "     named in front of it. Geoms are visual only (group 1, no contacts, no mass since\n"
         "     every body has an explicit inertial). -->\n<asset>\n";
  xml << "  <material name=\"chair_frame\" specular=\"0.6\" shininess=\"0.6\"/>\n"
         "  <material name=\"chair_upholstery\" specular=\"0.1\"/>\n"
         "  <material name=\"chair_tyre\" specular=\"0.05\"/>\n"
         "  <material name=\"chair_rim\" specular=\"0.8\" shininess=\"0.8\"/>\n";
  for (const auto& p : parts)
    xml << "  <mesh name=\"" << p.name << "\" file=\"meshes/" << p.name << ".obj\"/>\n";
  xml << "</asset>\n";
  // explicit rgba on every geom: a class rgba in the model would override the material's
  const auto rgba_of = [](const std::string& material) {
    if (material == "chair_frame") return "0.22 0.24 0.27 1";
    if (material == "chair_upholstery") return "0.12 0.16 0.28 1";
    if (material == "chair_tyre") return "0.06 0.06 0.06 1";
    return "0.72 0.74 0.78 1";
  };
  char line[512];
  for (const auto& u : uses) {
    std::size_t k = 0;
    while (parts[k].name != u.mesh) ++k;
    std::snprintf(line, sizeof line,
                  "<!-- body %s --> <geom name=\"%s\" type=\"mesh\" mesh=\"%s\" material=\"%s\" "
                  "rgba=\"%s\" pos=\"%.4f %.4f %.4f\" contype=\"0\" conaffinity=\"0\" "
                  "group=\"1\"/>\n",
                  u.body.c_str(), u.geom.c_str(), u.mesh.c_str(), u.material.c_str(),
                  rgba_of(u.material), origin[k][0] + u.offset[0], origin[k][1] + u.offset[1],
                  origin[k][2] + u.offset[2]);
    xml << line;
  }
  std::printf("%zu meshes, %zu faces in all, written to %s\n", parts.size(), total_faces,
              out.c_str());
  return xml ? 0 : 1;
}
