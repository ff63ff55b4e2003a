#pragma once
// Loading MuJoCo models from MJCF text held in memory (MuJoCo 2.2.2's virtual file system).
// Part of the MuJoCo backend: only lib/physics/mujoco_* files include this header.

#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "lib/physics/mjcf.h"

namespace sinew {

struct MujocoModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct MujocoDataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};
using MujocoModel = std::unique_ptr<mjModel, MujocoModelDeleter>;
using MujocoData = std::unique_ptr<mjData, MujocoDataDeleter>;

// Compiles `xml` (MJCF) through a virtual file, never the disk. MuJoCo's refusal is a
// sinew::Error carrying its message, less the line and column in `xml` it names (a generated
// model's, which no user sees). Also routes MuJoCo's own errors and warnings away from
// its defaults (a log file in the working folder, a prompt on the terminal): its errors
// become sinew::Errors, its warnings are left to the counters in mjData::warning.
// `files` lie beside it there (the meshes it names by file=).
MujocoModel load_mujoco_model(const std::string& xml, const std::vector<MjcfFile>& files = {});

// The model the MuJoCo backend builds its world from (rig_to_mjcf): `physics`'s options, a
// mocap base, the MJCF muscles where `physics` has model_muscles and no sinew paths, the bones'
// hulls (as mesh files) only where they collide, and room for only the constraint rows the
// model can have. Benchmarks that step MuJoCo alone compile the same.
MujocoModel load_world_model(const Rig& rig, const PhysicsOptions& physics);

// Compiles the MJCF file at `path`, its includes and mesh files resolving relative to it (the
// MJCF import), with MuJoCo's muscle length-range computation off (it simulates the model, and
// can spin for minutes on a wild mesh; sinew uses none of MuJoCo's muscle dynamics). A file that
// cannot be opened, or MuJoCo's refusal (its message on one line), is a sinew::Error at the
// file. With `length_ranges`, MuJoCo's compiler computes them as it would by default (for the
// native muscle model's muscles whose file gives none).
MujocoModel load_mujoco_model_file(const std::string& path, bool length_ranges = false);

}  // namespace sinew
