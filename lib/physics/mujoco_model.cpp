#include "lib/physics/mujoco_model.h"

#include <cstring>
#include <mutex>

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

}  // namespace

MujocoModel load_mujoco_model(const std::string& xml) {
  install_mujoco_handlers();
  const char* name = "model.xml";
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);  // about 2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw Error("MuJoCo: cannot make a virtual file for the model");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  MujocoModel model(mj_loadXML(name, vfs.get(), error, sizeof error));
  if (!model) throw Error(std::string("MuJoCo: ") + error);
  return model;
}

MujocoModel load_mujoco_model_file(const std::string& path) {
  install_mujoco_handlers();
  check_input_file(path);
  char error[1000] = "";
  MujocoModel model(mj_loadXML(path.c_str(), nullptr, error, sizeof error));
  if (!model) throw Error({path, 0}, "MuJoCo: " + one_line(error));
  return model;
}

}  // namespace sinew
