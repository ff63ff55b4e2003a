// hull-gen: bone meshes in, one convex hull per bone out, with its mass properties.

#include <string>
#include <vector>

#include "formats/bdy.h"
#include "formats/hulls_file.h"
#include "formats/text_file.h"
#include "lib/geometry/bone_hull.h"
#include "tools/common/tool_main.h"

namespace {

struct Args {
  std::vector<std::string> inputs;
  std::string output;
  double density = 1900;
  std::string unit = "cm";
};

void Configure(CLI::App& app, Args& args) {
  app.add_option("inputs", args.inputs, "bone meshes: .bdy (thesis object export)")->required();
  app.add_option("-o,--output", args.output, "hulls file to write ('-': standard output)")->required();
  app.add_option("--density", args.density, "density of bone, kg/m³")->check(CLI::PositiveNumber);
  app.add_option("--unit", args.unit, "length unit of the input meshes")->check(CLI::IsMember({"m", "cm", "mm"}));
}

double metres_per(const std::string& unit) { return unit == "m" ? 1 : unit == "cm" ? 0.01 : 0.001; }

int Run(const Args& args) {
  std::vector<sinew::BoneHull> hulls;
  for (const std::string& input : args.inputs) {
    for (const sinew::BdyObject& object : sinew::read_bdy_file(input)) {
      std::vector<Eigen::Vector3d> points;
      for (const Eigen::Vector3d& v : object.vertices) points.push_back(v * metres_per(args.unit));
      hulls.push_back(sinew::make_bone_hull(object.name, points, args.density, object.source));
    }
  }
  sinew::write_file_atomically(args.output, sinew::format_hulls(hulls));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sinew::run_tool<Args>(argc, argv, "hull-gen", "Convex hull and mass properties of each bone mesh.",
                               Configure, Run);
}
