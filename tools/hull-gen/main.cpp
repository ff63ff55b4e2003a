// hull-gen: bone meshes in, one convex hull per bone out, with its mass properties.

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "formats/bone_meshes.h"
#include "formats/hulls_file.h"
#include "formats/length_unit.h"
#include "formats/numbers.h"
#include "formats/text_file.h"
#include "lib/geometry/bone_hull.h"
#include "tools/common/tool_main.h"

namespace {

struct Args {
  std::vector<std::string> inputs;
  std::string output;
  double density = sinew::HullOptions().density;
  std::string unit;  // empty: each format's default
  int max_vertices = 0;
};

// CLI11's PositiveNumber lets "nan" through and prints DBL_MAX in its message.
const CLI::Validator kPositiveFinite(
    [](std::string& text) -> std::string {
      std::optional<double> value = sinew::parse_double(text);
      return value && *value > 0 ? "" : "'" + text + "' is not a positive finite number";
    },
    "POSITIVE");

void Configure(CLI::App& app, Args& args) {
  app.add_option("inputs", args.inputs,
                 std::string("bone meshes, by extension: ") + sinew::kMeshExtensions +
                     ". .bdy: one bone per OBJECT, named by NAME ('-': a .bdy on standard input); "
                     ".obj/.off/.ply/.stl: one bone named after the file; .gltf/.glb: one bone per node "
                     "with a mesh, named after the node, in world space")
      ->required();
  app.add_option("-o,--output", args.output, "hulls file to write, lengths in metres ('-': standard output)")
      ->required();
  app.add_option("--density", args.density, "density of the bones, kg/m³ (bone: about 1900)")
      ->check(kPositiveFinite);
  app.add_option("--unit", args.unit,
                 "length unit of the inputs' numbers: m, cm or mm [default: cm for .bdy (Maya's unit), "
                 "m for the others (glTF's unit)]")
      ->check(CLI::IsMember({"m", "cm", "mm"}));
  app.add_option("--max-vertices", args.max_vertices,
                 "write hulls of at most N vertices that still enclose every input point (the exact "
                 "hull when it has no more); mass properties stay those of the exact hull [0: no limit]")
      ->check(CLI::Range(4, std::numeric_limits<int>::max()).description("N >= 4"));
}

int Run(const Args& args) {
  std::optional<double> metres_per_unit;
  if (!args.unit.empty()) metres_per_unit = sinew::metres_per_unit(args.unit);
  std::vector<sinew::BoneMesh> meshes;
  for (const std::string& input : args.inputs) {
    for (sinew::BoneMesh& mesh : sinew::read_bone_meshes(input, metres_per_unit)) meshes.push_back(std::move(mesh));
  }
  sinew::HullOptions options;
  options.density = args.density;
  options.max_vertices = args.max_vertices;
  sinew::write_file_atomically(args.output, sinew::format_hulls(sinew::make_bone_hulls(meshes, options)));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(argc, argv, "hull-gen", "Convex hull and mass properties of each bone mesh.",
                               Configure, Run);
}
