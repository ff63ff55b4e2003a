// hull-gen: bone meshes in, one convex hull per bone out, with its mass properties.

#include <optional>
#include <string>

#include "app/hull.h"
#include "formats/bone_meshes.h"
#include "formats/text_file.h"
#include "tools/common/file_roles.h"
#include "tools/common/options.h"
#include "tools/common/tool_main.h"

namespace {

struct Args {
  sinew::HullRequest request;
  std::optional<int> max_vertices;
  std::string mesh_format = "obj";
  sinew::FileRoles files;
};

void Configure(CLI::App& app, Args& args) {
  sinew::HullRequest& r = args.request;
  args.files
      .input(app.add_option(
          "inputs", r.inputs,
          std::string("bone meshes, by extension: ") + sinew::kMeshExtensions +
              ". .bdy: one bone per OBJECT, named by NAME ('-': a .bdy on standard input); "
              ".obj/.off/.ply/.stl: one bone named after the file; .gltf/.glb/.fbx: one bone per "
              "node with a mesh, named after the node, in world space, and a skinned mesh one "
              "per joint (the vertices it weighs most), named after the joint"))
      ->required();
  args.files
      .output(app.add_option("-o,--output", r.output,
                             "hulls file to write, lengths in metres ('-': standard output)"))
      ->required();
  app.add_option("--mesh-out", r.mesh_out,
                 "also write each hull as a mesh file into this folder (it must exist), named "
                 "after its bone (formats/meshes.md, \"Hulls as meshes\")");
  app.add_option("--mesh-format", args.mesh_format,
                 "with --mesh-out: obj (the default), off, ply or stl (CGAL's writers, ASCII)")
      ->check(CLI::IsMember({"obj", "off", "ply", "stl"}));
  sinew::add_hull_options(app, r.options.density, args.max_vertices);
  sinew::add_old_spelling(app, "--unit", sinew::add_input_unit(app, r.input_unit));
}

int Run(Args& args) {
  args.files.check();
  args.request.options.max_vertices = args.max_vertices.value_or(0);
  args.request.mesh_format = *sinew::mesh_file_format(args.mesh_format);
  std::vector<std::string> warnings;
  const std::vector<sinew::OutputFile> files = sinew::make_hulls(args.request, &warnings);
  sinew::print_warnings("hull-gen", warnings);
  sinew::write_files_atomically(files);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(
      argc, argv, "hull-gen", "Convex hull and mass properties of each bone mesh.", Configure, Run);
}
