#include "formats/tip_path.h"

#include "formats/numbers.h"
#include "lib/core/error.h"

namespace sinew {

std::string format_tip_path(const std::vector<double>& times, const std::vector<Eigen::Vector3d>& p_W) {
  if (times.size() != p_W.size()) throw Error("a tip path needs one position per time");
  std::string text = "frame,time,x,y,z\n";
  for (std::size_t i = 0; i < times.size(); ++i) {
    text += std::to_string(i + 1) + "," + format_double(times[i]) + "," + format_double(p_W[i].x()) + "," +
            format_double(p_W[i].y()) + "," + format_double(p_W[i].z()) + "\n";
  }
  return text;
}

}  // namespace sinew
