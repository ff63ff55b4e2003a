#pragma once
// hull-gen as one call: bone meshes in, one convex hull per bone with its mass properties out.

#include <optional>
#include <string>
#include <vector>

#include "formats/hull_mesh.h"
#include "formats/text_file.h"
#include "lib/geometry/bone_hull.h"

namespace sinew {

struct HullRequest {
  std::vector<std::string> inputs;  // mesh files (formats/meshes.md); "-": a .bdy on standard input
  std::optional<std::string> input_unit;  // m, cm, mm; empty: each format's own
  HullOptions options;                    // density, vertex budget
  std::string output;                     // the hulls file
  // A folder to write each hull into as a mesh file too, named after its bone; empty: none.
  std::string mesh_out;
  MeshFileFormat mesh_format = MeshFileFormat::Obj;
};

// The hulls file and, with mesh_out, each hull's mesh file (mesh_out/BONE.EXT, the bone's name
// with any character but letters, digits, '.', '-' and '_' as '_'), built in memory; errors
// are sinew::Errors naming the file. Two bones whose file names would be one are an error.
// What the readers let pass goes to `warnings` ("file:line: warning: ...") where given.
std::vector<OutputFile> make_hulls(const HullRequest& request,
                                   std::vector<std::string>* warnings = nullptr);

}  // namespace sinew
