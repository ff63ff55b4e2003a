// How the bones' hulls reach MuJoCo. As binary mesh files (MjcfOptions::hull_files, what the
// backend builds a world with collisions from) they compile to the same model as the hulls
// written out in the MJCF text (what rig-import's --mjcf-out writes). A world whose bones
// collide with nothing is built without their geoms (MjcfOptions::bone_geoms off): the same
// bodies, masses and motion, bit for bit, without a mesh to compile or a geom to place.
#include <catch2/catch.hpp>

#include <cstring>
#include <vector>

#include <mujoco/mujoco.h>

#include "lib/physics/mjcf.h"
#include "lib/physics/mujoco_model.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;

namespace {

template <typename T>
bool same(const T* a, const T* b, int count) {
  return std::memcmp(a, b, sizeof(T) * static_cast<std::size_t>(count)) == 0;
}

// The joint coordinates after `steps` steps under gravity from the rest pose, every joint
// given the same small push.
std::vector<mjtNum> fallen(const MujocoModel& model, int steps) {
  MujocoData data(mj_makeData(model.get()));
  for (int i = 0; i < model->nv; ++i) data->qvel[i] = 1;
  for (int s = 0; s < steps; ++s) mj_step(model.get(), data.get());
  return {data->qpos, data->qpos + model->nq};
}

}  // namespace

TEST_CASE("hulls given as mesh files compile to the model the inline hulls give") {
  const Rig rig = test::forefinger_rig();  // the thesis's bone hulls
  MjcfOptions inline_hulls, hull_files;
  hull_files.hull_files = true;
  const std::string file_text = rig_to_mjcf(rig, hull_files);
  CHECK(file_text.find("sinew.hull.0.msh") != std::string::npos);
  CHECK(file_text.find("vertex=") == std::string::npos);
  CHECK(rig_to_mjcf(rig, inline_hulls).find("vertex=") != std::string::npos);

  const MujocoModel a = load_mujoco_model(rig_to_mjcf(rig, inline_hulls));
  const MujocoModel b = load_mujoco_model(file_text, hull_mesh_files(rig));
  REQUIRE(a->nmesh == static_cast<int>(rig.bodies.size()));
  REQUIRE(b->nmesh == a->nmesh);
  REQUIRE(b->nmeshvert == a->nmeshvert);
  REQUIRE(b->nmeshface == a->nmeshface);
  REQUIRE(b->ngeom == a->ngeom);
  CHECK(same(a->mesh_vertadr, b->mesh_vertadr, a->nmesh));
  CHECK(same(a->mesh_vert, b->mesh_vert, 3 * a->nmeshvert));
  CHECK(same(a->mesh_face, b->mesh_face, 3 * a->nmeshface));
  CHECK(same(a->geom_pos, b->geom_pos, 3 * a->ngeom));
  CHECK(same(a->geom_quat, b->geom_quat, 4 * a->ngeom));
  CHECK(same(a->geom_rbound, b->geom_rbound, a->ngeom));
  CHECK(same(a->body_mass, b->body_mass, a->nbody));
  CHECK(same(a->body_inertia, b->body_inertia, 3 * a->nbody));
}

TEST_CASE("a hull's mesh file is MuJoCo's binary mesh: counts, float vertices, int faces") {
  const Rig rig = test::forefinger_rig();
  const std::vector<MjcfFile> files = hull_mesh_files(rig);
  REQUIRE(files.size() == rig.bodies.size());
  const ConvexHull& hull = rig.bodies[1].hull;
  const std::string& bytes = files[1].bytes;
  CHECK(files[1].name == "sinew.hull.1.msh");
  REQUIRE(bytes.size() == 16 + 12 * (hull.vertices.size() + hull.triangles.size()));
  std::int32_t counts[4];
  std::memcpy(counts, bytes.data(), sizeof counts);
  CHECK(counts[0] == static_cast<std::int32_t>(hull.vertices.size()));
  CHECK(counts[1] == 0);
  CHECK(counts[2] == 0);
  CHECK(counts[3] == static_cast<std::int32_t>(hull.triangles.size()));
  float last_vertex[3];
  std::memcpy(last_vertex, bytes.data() + 16 + 12 * (hull.vertices.size() - 1), 12);
  CHECK(last_vertex[2] == static_cast<float>(hull.vertices.back().z()));
  std::int32_t last_face[3];
  std::memcpy(last_face, bytes.data() + bytes.size() - 12, 12);
  CHECK(last_face[0] == hull.triangles.back()[0]);
}

TEST_CASE("a rig without its bone geoms is the same bodies and moves the same") {
  const Rig rig = test::forefinger_rig();
  MjcfOptions with_geoms;
  with_geoms.muscle_paths = false;  // no tendon geoms: the bones' alone
  MjcfOptions without = with_geoms;
  without.bone_geoms = false;
  const std::string text = rig_to_mjcf(rig, without);
  CHECK(text.find("type=\"mesh\"") == std::string::npos);
  CHECK(text.find("<mesh") == std::string::npos);

  const MujocoModel a = load_mujoco_model(rig_to_mjcf(rig, with_geoms));
  const MujocoModel b = load_mujoco_model(text);
  REQUIRE(a->ngeom == static_cast<int>(rig.bodies.size()));
  CHECK(b->ngeom == 0);
  CHECK(b->nmesh == 0);
  REQUIRE(b->nbody == a->nbody);
  REQUIRE(b->nq == a->nq);
  CHECK(same(a->body_mass, b->body_mass, a->nbody));
  CHECK(same(a->body_inertia, b->body_inertia, 3 * a->nbody));
  CHECK(same(a->body_ipos, b->body_ipos, 3 * a->nbody));
  CHECK(same(a->body_iquat, b->body_iquat, 4 * a->nbody));
  CHECK(fallen(a, 300) == fallen(b, 300));
}

TEST_CASE("bones that collide keep their geoms whatever bone_geoms says") {
  const Rig rig = test::forefinger_rig();
  MjcfOptions options;
  options.muscle_paths = false;
  options.bone_geoms = false;
  options.physics.collisions = true;
  const MujocoModel model = load_mujoco_model(rig_to_mjcf(rig, options));
  CHECK(model->ngeom == static_cast<int>(rig.bodies.size()));
  CHECK(model->geom_contype[0] == 1);
}
