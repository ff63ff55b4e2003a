#include "lib/muscle/muscle_paths.h"

namespace sinew {

MusclePaths muscle_paths(const Rig& rig) {
  MusclePaths paths;
  paths.muscle_count = static_cast<int>(rig.muscles.size());
  for (std::size_t m = 0; m < rig.muscles.size(); ++m) {
    const Muscle& muscle = rig.muscles[m];
    if (muscle.strands.empty()) throw Error("muscle " + muscle.name + " has no strands");
    for (const std::vector<MuscleLocator>& strand : muscle.strands) {
      if (strand.size() < 2) {
        throw Error("muscle " + muscle.name + " has a strand of " + std::to_string(strand.size()) +
                    " locator(s): a tendon path needs an origin and an insertion");
      }
      TendonPath path;
      path.muscle = static_cast<int>(m);
      path.strand_count = static_cast<int>(muscle.strands.size());
      for (const MuscleLocator& locator : strand) {
        const int body = rig.body_index(locator.body);
        if (body < 0) throw Error("muscle " + muscle.name + ": a locator lies on body " + locator.body + ", which the rig lacks");
        path.points.push_back(
            {body, rig.bodies[body].kinematic, locator.tendon_point_B(), locator.normal_B.normalized()});
        const std::size_t k = path.points.size() - 1;
        if (k > 0 && path.points[k - 1].body != body) path.crossings.push_back(static_cast<int>(k));
      }
      paths.strands.push_back(std::move(path));
    }
  }
  return paths;
}

}  // namespace sinew
