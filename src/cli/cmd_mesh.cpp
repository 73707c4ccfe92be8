#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "wheeltwin/mesh/mesh_import.hpp"

namespace wheeltwin::cli {

Action add_mesh(CLI::App& app) {
  struct Options {
    std::string in, out, up = "z";
    double scale = 1.0;
    std::size_t max_faces = 20000;
    bool refuse = false;
  };
  auto o = std::make_shared<Options>();
  auto* mesh = app.add_subcommand("mesh", "Mesh tools");
  mesh->require_subcommand(1);
  auto* cmd = mesh->add_subcommand(
      "import",
      "Convert any assimp-readable mesh (glTF/GLB, FBX, DAE, OBJ, STL, PLY, 3DS) to a "
      "MuJoCo-ready OBJ: units, axes, recentring, normals, face limit");
  cmd->add_option("IN", o->in, "Source mesh file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output OBJ, e.g. models/meshes/NAME.obj")->required();
  cmd->add_option("--scale", o->scale, "Source units to metres (0.001 for millimetres)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--up", o->up, "Up axis of the source: y or z")
      ->capture_default_str()
      ->check(CLI::IsMember({"y", "z"}));
  cmd->add_option("--max-faces", o->max_faces, "Face limit of the output")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--refuse-over-limit", o->refuse, "Fail instead of simplifying above --max-faces");
  return [o] {
    mesh::MeshImportOptions opt;
    opt.scale = o->scale;
    opt.up_axis = o->up == "y" ? mesh::UpAxis::y : mesh::UpAxis::z;
    opt.max_faces = o->max_faces;
    opt.over_limit = o->refuse ? mesh::OverLimit::refuse : mesh::OverLimit::simplify;
    const mesh::ImportResult r = mesh::import_mesh(o->in, o->out, opt);
    if (!r) {
      std::cerr << "mesh import: " << r.error << '\n';
      return kExitInvalidInput;
    }
    std::cout << "wrote " << o->out << ": " << r.vertices << " vertices, " << r.faces << " faces"
              << (r.simplified ? " (simplified from " + std::to_string(r.source_faces) + ")" : "")
              << '\n';
    return kExitOk;
  };
}

}  // namespace wheeltwin::cli
