#pragma once
// hull-gen's inputs: bone meshes in any format it reads, the reader picked by the file's
// extension. See formats/meshes.md and formats/bdy.md.

#include <optional>
#include <string>
#include <vector>

#include "lib/geometry/bone_hull.h"

namespace sinew {

enum class MeshFormat { Bdy, Obj, Off, Ply, Stl, Gltf, Glb, Fbx };

// The extensions read_bone_meshes() knows, for help texts and messages.
inline constexpr const char* kMeshExtensions = ".bdy, .obj, .off, .ply, .stl, .gltf, .glb, .fbx";

// The format of `path` by its extension, in any case (".OBJ" = ".obj"); "-" (standard input)
// is .bdy. Any other extension is a sinew::Error naming the file and the known ones.
MeshFormat mesh_format_of(const std::string& path);

// Metres per unit of a format's numbers when the user names no unit: centimetres for .bdy
// (Maya's default unit, that of the thesis's exports), metres for the others (glTF's
// specified unit; OBJ, OFF, PLY and STL name none, and metres is the usual choice).
double default_metres_per_unit(MeshFormat format);

// The bone meshes of the file at `path` ("-": a .bdy on standard input), points in metres:
// the file's numbers times `metres_per_unit`, or times the format's default when it is
// nullopt. .bdy: one mesh per OBJECT, named by its NAME; OBJ, OFF, PLY, STL: one mesh, named
// after the file's stem ("bones/Proximal.stl" → "Proximal"); glTF, GLB: one per node with a
// mesh, named after the node. An unreadable, empty or malformed file is a sinew::Error; what a
// reader lets pass ("file:line: warning: ...") goes to `warnings` where given.
std::vector<BoneMesh> read_bone_meshes(const std::string& path,
                                       std::optional<double> metres_per_unit,
                                       std::vector<std::string>* warnings = nullptr);

}  // namespace sinew
