#include "formats/tip_path.h"

#include "formats/numbers.h"
#include "lib/core/error.h"

namespace sinew {

std::string format_tip_path(const std::vector<double>& times,
                            const std::vector<std::vector<Eigen::Vector3d>>& p_W,
                            const std::vector<std::string>& names) {
  if (times.size() != p_W.size()) throw Error("a tip path needs one position per time");
  if (names.empty()) throw Error("a tip path needs an end effector");
  std::string text = "frame,time";
  for (const std::string& name : names) {
    const std::string prefix = names.size() == 1 ? "" : name + ".";
    text += "," + prefix + "x," + prefix + "y," + prefix + "z";
  }
  text += "\n";
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (p_W[i].size() != names.size())
      throw Error("a tip path needs one position per end effector at every time");
    text += std::to_string(i + 1) + "," + format_double(times[i]);
    for (const Eigen::Vector3d& p : p_W[i]) {
      text += "," + format_double(p.x()) + "," + format_double(p.y()) + "," + format_double(p.z());
    }
    text += "\n";
  }
  return text;
}

}  // namespace sinew
