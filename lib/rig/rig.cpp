#include "lib/rig/rig.h"

namespace sinew {
namespace {

template <class T>
const T* find_named(const std::vector<T>& items, const std::string& name) {
  for (const T& item : items) {
    if (item.name == name) return &item;
  }
  return nullptr;
}

}  // namespace

const Body* Rig::find_body(const std::string& name) const { return find_named(bodies, name); }
const Joint* Rig::find_joint(const std::string& name) const { return find_named(joints, name); }
const Muscle* Rig::find_muscle(const std::string& name) const { return find_named(muscles, name); }

int Rig::body_index(const std::string& name) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

const Joint* Rig::joint_to(const std::string& body) const {
  for (const Joint& joint : joints) {
    if (joint.child == body) return &joint;
  }
  return nullptr;
}

}  // namespace sinew
