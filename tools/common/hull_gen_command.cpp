#include "tools/common/hull_gen_command.h"

#include "formats/bone_meshes.h"
#include "tools/common/options.h"

namespace sinew::hull_gen_command {

void Configure(CLI::App& app, Args& args) {
  HullRequest& r = args.request;
  args.files
      .input(app.add_option(
          "inputs", r.inputs,
          std::string("bone meshes, by extension: ") + kMeshExtensions +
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
  add_hull_options(app, r.options.density, args.max_vertices);
  add_input_unit(app, r.input_unit);
  add_gone_spelling(app, "--unit", why_unit_is_gone("--input-unit"));
}

void complete_request(Args& args) {
  args.request.options.max_vertices = args.max_vertices.value_or(0);
  args.request.mesh_format = *mesh_file_format(args.mesh_format);
}

}  // namespace sinew::hull_gen_command
