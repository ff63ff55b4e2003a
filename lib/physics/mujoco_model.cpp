#include "lib/physics/mujoco_model.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <regex>

#include "lib/core/error.h"
#include "lib/core/input_file.h"

namespace sinew {
namespace {

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

// MuJoCo's default error handler writes MUJOCO_LOG.TXT, waits for Enter and exits; its
// default warning handler writes the log file and prints. Every warning sinew cares about
// is also counted in mjData::warning, which the backend reads.
[[noreturn]] void throw_mujoco_error(const char* message) {
  throw Error(std::string("MuJoCo: ") + message);
}
void ignore_mujoco_warning(const char*) {}

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_mujoco_error;
    mju_user_warning = ignore_mujoco_warning;
  });
}

// MuJoCo's message on one line: its lines joined by "; ", blanks collapsed.
std::string one_line(const std::string& message) {
  std::string out;
  bool gap = false, line_break = false;
  for (char c : message) {
    if (c == '\n' || c == '\r') {
      line_break = true;
    } else if (c == ' ' || c == '\t') {
      gap = true;
    } else {
      if (!out.empty() && line_break) {
        out += "; ";
      } else if (!out.empty() && gap) {
        out += ' ';
      }
      out += c;
      gap = line_break = false;
    }
  }
  return out;
}

// `message` without MuJoCo's ", line = L, column = C" (a position in the MJCF sinew generated,
// which the user never sees).
std::string without_position(const std::string& message) {
  static const std::regex position(", line = -?[0-9]+, column = -?[0-9]+");
  return std::regex_replace(message, position, "");
}

}  // namespace

namespace {

// Adds the virtual file `name` holding `bytes`.
void add_virtual_file(mjVFS* vfs, const std::string& name, const std::string& bytes) {
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(bytes.size())) != 0)
    throw Error("MuJoCo: cannot make the virtual file " + name);
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs, name.c_str())], bytes.data(), bytes.size());
}

// `xml` compiled as if it were the file `name`: from a virtual file of that name, so that its
// includes and meshes are found beside `name` on the disk as MuJoCo would find them, and
// `files` beside it.
MujocoModel load_from_memory(const std::string& name, const std::string& xml,
                             const std::vector<MjcfFile>& files = {}, bool generated = false) {
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);  // about 2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  add_virtual_file(vfs.get(), name, xml);
  for (const MjcfFile& file : files) add_virtual_file(vfs.get(), file.name, file.bytes);
  char error[1000] = "";
  MujocoModel model(mj_loadXML(name.c_str(), vfs.get(), error, sizeof error));
  if (!model)
    throw Error("MuJoCo: " + (generated ? without_position(one_line(error)) : one_line(error)));
  return model;
}

}  // namespace

MujocoModel load_mujoco_model(const std::string& xml, const std::vector<MjcfFile>& files) {
  install_mujoco_handlers();
  return load_from_memory("model.xml", xml, files, true);
}

MujocoModel load_world_model(const Rig& rig, const PhysicsOptions& physics) {
  MjcfOptions mjcf;
  mjcf.physics = physics;
  mjcf.mocap_kinematic_root = true;
  mjcf.muscle_paths = false;
  mjcf.model_muscles = physics.model_muscles;
  // The bones' hulls only where they collide: MuJoCo places every geom at every step.
  mjcf.bone_geoms = physics.collisions;
  mjcf.constraint_rows = true;
  mjcf.hull_files = true;
  return load_mujoco_model(rig_to_mjcf(rig, mjcf),
                           mjcf.bone_geoms ? hull_mesh_files(rig) : std::vector<MjcfFile>{});
}

MujocoModel load_mujoco_model_file(const std::string& path, bool length_ranges) {
  install_mujoco_handlers();
  check_input_file(path);
  std::ifstream file(path, std::ios::binary);
  std::string xml((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  // MuJoCo's compiler finds muscles' length ranges by simulating the model (mj_setLengthRange),
  // which spins for minutes on a model with a wild mesh (a vertex at 65536 m); sinew uses no
  // MuJoCo muscle dynamics, so that step is turned off: a last <compiler> (later settings
  // win) with <lengthrange mode="none"/>. A file without </mujoco> is MuJoCo's to refuse.
  const std::size_t end = xml.rfind("</mujoco>");
  if (end != std::string::npos && !length_ranges)
    xml.insert(end, "<compiler><lengthrange mode=\"none\"/></compiler>\n");
  try {
    return load_from_memory(path, xml);
  } catch (const Error& e) {
    throw Error({path, 0}, e.what());
  }
}

}  // namespace sinew
