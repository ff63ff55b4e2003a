#include "app/grasp.h"

#include <array>
#include <cmath>
#include <optional>

#include "formats/mot.h"
#include "formats/numbers.h"
#include "lib/simulation/object_error.h"

namespace sinew {

std::vector<Eigen::Isometry3d> read_object_motion(const std::string& path, const Rig& rig,
                                                  int frames, double frame_time) {
  if (!rig.object)
    throw Error({path, 0},
                "the rig has no object: import it with rig-import mjcf --object BODY (a scene "
                "with the hand and the object)");
  const CoordinateTable table = read_mot_file(path).table;
  static const char* const kColumns[] = {"x", "y", "z", "qw", "qx", "qy", "qz"};  // as written
  std::array<std::size_t, 7> column{};
  for (std::size_t k = 0; k < 7; ++k) {
    std::size_t c = 0;
    while (c < table.columns.size() && table.columns[c] != kColumns[k]) ++c;
    if (c == table.columns.size())
      throw Error({path, table.label_line},
                  "no column '" + std::string(kColumns[k]) +
                      "' (an object motion has x y z qw qx qy qz: its position and orientation)");
    column[k] = c;
  }
  if (static_cast<int>(table.rows.size()) != frames)
    throw Error({path, 0}, "the object motion has " + std::to_string(table.rows.size()) +
                               " frames, the clip " + std::to_string(frames));
  for (std::size_t r = 1; r < table.times.size(); ++r) {
    const double step = table.times[r] - table.times[r - 1];
    if (std::abs(step - frame_time) > 1e-6 * std::max(1.0, frame_time) + 1e-9)
      throw Error({path, table.row_lines.empty() ? 0 : table.row_lines[r]},
                  "the object motion's frames are " + format_double(step) +
                      " s apart, the clip's " + format_double(frame_time) + " s");
  }
  std::vector<std::array<double, 7>> rows;
  for (const std::vector<double>& row : table.rows) {
    std::array<double, 7>& values = rows.emplace_back();
    for (std::size_t k = 0; k < 7; ++k) values[k] = row[column[k]];
  }
  try {
    return captured_object_poses(*rig.object, rows);
  } catch (const Error& e) {
    throw Error({path, 0}, e.what());
  }
}

CoordinateTable object_motion_table(const RigObject& object, const std::vector<double>& times,
                                    const std::vector<Eigen::Isometry3d>& X_WO) {
  CoordinateTable table;
  table.columns = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  table.times = times;
  for (const Eigen::Isometry3d& X : X_WO) {
    const Eigen::Isometry3d X_OF = object.X_WO.inverse() * X;
    const Eigen::Quaterniond q(X_OF.linear());
    const Eigen::Vector3d& p = X_OF.translation();
    table.rows.push_back({p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()});
  }
  return table;
}

Push parse_push(const std::string& text, const Rig& rig) {
  const SourceLocation at{"--push", 0};
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (std::size_t colon; (colon = text.find(':', begin)) != std::string::npos; begin = colon + 1)
    parts.push_back(text.substr(begin, colon - begin));
  parts.push_back(text.substr(begin));
  if (parts.size() != 4) throw Error(at, "'" + text + "' is not BODY:TIME:FX,FY,FZ:DURATION");
  Push push;
  if (rig.object && parts[0] == rig.object->name) {
    push.body = kObjectBody;
  } else {
    push.body = rig.body_index(parts[0]);
    if (push.body < 0)
      throw Error(at, "no body '" + parts[0] + "' in the rig" +
                          (rig.object ? " (nor is it the object, " + rig.object->name + ")" : ""));
  }
  auto number = [&](const std::string& part, const char* what) {
    const std::optional<double> value = parse_double(part);
    if (!value || !std::isfinite(*value))
      throw Error(at, "'" + text + "': " + what + " '" + part + "' is not a finite number");
    return *value;
  };
  push.time = number(parts[1], "the time");
  push.duration = number(parts[3], "the duration");
  std::vector<std::string> force;
  begin = 0;
  for (std::size_t comma; (comma = parts[2].find(',', begin)) != std::string::npos;
       begin = comma + 1)
    force.push_back(parts[2].substr(begin, comma - begin));
  force.push_back(parts[2].substr(begin));
  if (force.size() != 3) throw Error(at, "'" + text + "': the force is FX,FY,FZ (N, in the world)");
  for (int k = 0; k < 3; ++k) push.force_W[k] = number(force[k], "a force component");
  if (push.time < 0) throw Error(at, "'" + text + "': the time must not be negative");
  if (!(push.duration > 0)) throw Error(at, "'" + text + "': the duration must be positive");
  return push;
}

}  // namespace sinew
