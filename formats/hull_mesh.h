#pragma once
// A hull as a mesh file for other tools (Blender, MeshLab, trimesh): OBJ, OFF, PLY or STL, as
// CGAL's writers write them (hull-gen --mesh-out). See formats/meshes.md, "Hulls as meshes".

#include <optional>
#include <string>

#include "lib/geometry/convex_hull.h"

namespace sinew {

enum class MeshFileFormat { Obj, Off, Ply, Stl };

// The format named by an extension without its dot, in any case ("obj", "PLY"); nullopt for
// others.
std::optional<MeshFileFormat> mesh_file_format(const std::string& name);
// The extension of a format, without the dot ("obj").
std::string mesh_file_extension(MeshFileFormat format);

// The hull (metres) as a file of `format` (ASCII; STL's solid named after `name`). Before
// writing, CGAL's half-edge structure checks that it is a closed, 2-manifold triangle mesh
// wound outward: a hull that is not is a sinew::Error naming `name` (none from convex_hull()).
std::string format_hull_mesh(const ConvexHull& hull, MeshFileFormat format,
                             const std::string& name);

}  // namespace sinew
