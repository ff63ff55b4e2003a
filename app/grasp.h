#pragma once
// simulate's grasp inputs: a captured object motion for the rig's object (--object-motion) and
// pushes (--push), read and checked against the rig and the clip.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lib/motion/rig_motion.h"
#include "lib/rig/rig.h"
#include "lib/simulation/replay.h"

namespace sinew {

// The object's captured pose per frame from the table at `path` (.sto/.mot: columns x y z qw
// qx qy qz, O relative to where the model places the object: what `make realdata` writes,
// MyoDM's object coordinates). A rig without an object, a table without those columns, of
// another frame count than `frames` or another frame time than `frame_time` (s), is an Error
// naming the file (its line where there is one).
std::vector<Eigen::Isometry3d> read_object_motion(const std::string& path, const Rig& rig,
                                                  int frames, double frame_time);

// The object's poses `X_WO` at `times` as read_object_motion reads them (x y z qw qx qy qz,
// relative to where the model places it).
CoordinateTable object_motion_table(const RigObject& object, const std::vector<double>& times,
                                    const std::vector<Eigen::Isometry3d>& X_WO);

// "BODY:TIME:FX,FY,FZ:DURATION" (s, N, s): BODY a rig body or the rig's object. A body the rig
// lacks, a duration not positive, a time negative or a number not finite is an Error at --push.
Push parse_push(const std::string& text, const Rig& rig);

}  // namespace sinew
