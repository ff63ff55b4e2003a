// drive-mjcf: a test helper (not installed) that drives a MuJoCo model in MuJoCo alone, with no
// sinew in the loop, by an excitation table, and compares its joints with a replay's:
//
//   drive-mjcf MODEL.xml EXCITATIONS.sto COORDINATES.mot [--rig RIG] [--tolerance DEGREES]
//              [--no-contacts]
//
// The model is loaded as MuJoCo loads any file (mj_loadXML). Each actuator takes its ctrl from
// the table's column of its name (or NAME.activation), held over a frame (a row): the model's
// own time step must divide the table's frame time. Its joints start where the coordinates'
// first row puts them, at rest, and after every frame they are compared with the next row:
// columns are the model's joint names, or with --rig, a rig's coordinate columns
// (match_coordinate_columns) turned into its MJCF export's joint names (JOINT.AXIS). Prints the
// worst difference per joint and over all (degrees, or mm for a slide), and how far the joints
// moved from their start (at most: a run that moves nothing proves nothing); exits 1 past the
// tolerance (default 0.01), 2 on bad input. --no-contacts turns the model's contacts off
// (mjDSBL_CONTACT) where the replay it is compared with has none; the most contacts at once are
// printed.

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "formats/mot.h"
#include "formats/rig_file.h"
#include "lib/core/error.h"
#include "lib/physics/mjcf.h"

namespace {

const double kDegrees = 180 / std::acos(-1.0);

int run(int argc, char** argv) {
  std::vector<std::string> positional;
  std::string rig_path;
  double tolerance = 0.01;
  bool no_contacts = false;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--rig" && i + 1 < argc) {
      rig_path = argv[++i];
    } else if (word == "--no-contacts") {
      no_contacts = true;
    } else if (word == "--tolerance" && i + 1 < argc) {
      tolerance = std::stod(argv[++i]);
    } else {
      positional.push_back(word);
    }
  }
  if (positional.size() != 3) {
    std::cerr << "usage: drive-mjcf MODEL.xml EXCITATIONS.sto COORDINATES.mot [--rig RIG] "
                 "[--tolerance DEGREES]\n";
    return 2;
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(positional[0].c_str(), nullptr, error, sizeof error);
  if (!m) throw sinew::Error({positional[0], 0}, std::string("MuJoCo: ") + error);
  if (no_contacts) m->opt.disableflags |= mjDSBL_CONTACT;
  mjData* d = mj_makeData(m);
  const sinew::CoordinateTable excitations = sinew::read_mot_file(positional[1]).table;
  const sinew::CoordinateTable coordinates = sinew::read_mot_file(positional[2]).table;

  // Per actuator, its excitation column.
  std::vector<int> column(static_cast<std::size_t>(m->nu), -1);
  for (std::size_t c = 0; c < excitations.columns.size(); ++c) {
    std::string name = excitations.columns[c];
    const std::string suffix = ".activation";
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      name.resize(name.size() - suffix.size());
    const int u = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    if (u < 0) throw sinew::Error({positional[1], 0}, "no actuator '" + name + "' in the model");
    column[static_cast<std::size_t>(u)] = static_cast<int>(c);
  }
  for (int u = 0; u < m->nu; ++u) {
    if (column[static_cast<std::size_t>(u)] < 0)
      throw sinew::Error({positional[1], 0}, std::string("no column for actuator '") +
                                                 mj_id2name(m, mjOBJ_ACTUATOR, u) + "'");
  }
  // Per coordinate column, the model's joint.
  std::vector<std::string> joint_names = coordinates.columns;
  if (!rig_path.empty()) {
    const sinew::Rig rig = sinew::read_rig_file(rig_path);
    const sinew::CoordinateColumns matched =
        sinew::match_coordinate_columns(rig, coordinates.columns);
    for (std::size_t c = 0; c < joint_names.size(); ++c) {
      const auto [joint, axis] = matched.coordinate[c];
      if (joint >= 0)
        joint_names[c] =
            sinew::mjcf_joint_name(rig.joints[joint].name, rig.joints[joint].axes[axis].name);
    }
  }
  std::vector<int> joint;
  for (const std::string& name : joint_names) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw sinew::Error({positional[2], 0}, "no joint '" + name + "' in the model");
    joint.push_back(j);
  }
  if (excitations.times.size() < 2 || coordinates.times.size() != excitations.times.size())
    throw sinew::Error({positional[2], 0}, "the two tables need the same rows, two or more");
  const double frame_time = excitations.times[1] - excitations.times[0];
  const int substeps = static_cast<int>(std::lround(frame_time / m->opt.timestep));
  if (substeps < 1 || std::abs(substeps * m->opt.timestep - frame_time) > 1e-9)
    throw sinew::Error({positional[0], 0}, "its time step does not divide the tables' frame time");

  for (std::size_t c = 0; c < joint.size(); ++c)
    d->qpos[m->jnt_qposadr[joint[c]]] = coordinates.rows[0][c];
  std::vector<double> worst(joint.size(), 0);
  double moved = 0;  // the farthest any joint went from its start, degrees (mm)
  int contacts = 0;  // the most at once
  for (std::size_t f = 0; f + 1 < excitations.rows.size(); ++f) {
    for (int u = 0; u < m->nu; ++u)
      d->ctrl[u] =
          excitations.rows[f][static_cast<std::size_t>(column[static_cast<std::size_t>(u)])];
    for (int step = 0; step < substeps; ++step) {
      mj_step(m, d);
      contacts = std::max(contacts, d->ncon);
    }
    for (std::size_t c = 0; c < joint.size(); ++c) {
      const double scale = m->jnt_type[joint[c]] == mjJNT_SLIDE ? 1000 : kDegrees;
      const double difference =
          std::abs(d->qpos[m->jnt_qposadr[joint[c]]] - coordinates.rows[f + 1][c]) * scale;
      worst[c] = std::max(worst[c], std::isfinite(difference) ? difference : INFINITY);
      moved = std::max(
          moved, std::abs(d->qpos[m->jnt_qposadr[joint[c]]] - coordinates.rows[0][c]) * scale);
    }
  }
  double overall = 0;
  for (std::size_t c = 0; c < joint.size(); ++c) {
    std::printf("%s\t%.3g\n", joint_names[c].c_str(), worst[c]);
    overall = std::max(overall, worst[c]);
  }
  std::printf("worst\t%.3g\t(%zu frames of %d steps)\nmoved\t%.3g\ncontacts\t%d\n", overall,
              excitations.rows.size() - 1, substeps, moved, contacts);
  mj_deleteData(d);
  mj_deleteModel(m);
  return overall <= tolerance ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "drive-mjcf: " << e.what() << "\n";
    return 2;
  }
}
