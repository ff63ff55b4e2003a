#pragma once
// Joint-angle motion applied to a rig (OpenSim .mot/.sto tables, as biomechanics users and
// MyoSuite keep motion): per frame the rig's coordinates, forward kinematics, and the vector
// chains through the rig's joints (thesis §5.4.3.2).

#include <optional>
#include <string>
#include <vector>

#include "lib/motion/mocap_to_vectors.h"
#include "lib/rig/forward_kinematics.h"

namespace sinew {

// A table of coordinates over time: formats/mot.h reads it.
struct CoordinateTable {
  std::string source;                     // the file, for messages
  std::vector<std::string> columns;       // coordinate names, without the time column
  std::vector<double> times;              // s, increasing
  std::vector<std::vector<double>> rows;  // rows[k][c]: column c at times[k]
  bool in_degrees = false;                // rotational coordinates in degrees (translations in m)
  // Where the labels and each row were read (file lines), for messages; 0 and empty for a
  // table made in memory.
  int label_line = 0;
  std::vector<int> row_lines;
};

// Which rig coordinate each column drives: the column named "<joint>_<axis>" or
// "<joint>.<axis>" (rig-import's spelling) drives that axis of that joint, one named
// "<joint>" the only axis of a one-axis joint, and one named "<axis>" that axis of a joint
// named as its body (an MJCF import's body of several joints without a shared prefix, whose
// axes keep the model's joint names: MyoHand's lunate, deviation and flexion) where it is the
// only such axis of that name.
// Columns name the rig's base joints (Rig::base_joints, which place its root) the same way.
struct CoordinateColumns {
  std::vector<std::pair<int, int>> coordinate;       // per column: (joint, axis), or (−1, −1)
  std::vector<std::pair<int, int>> base_coordinate;  // per column: (base joint, axis), or (−1, −1)
  std::vector<std::string> unused;                   // columns that drive nothing, in file order
};
CoordinateColumns match_coordinate_columns(const Rig& rig, const std::vector<std::string>& columns);

// The column name of `axis` of `joint` (one of `joints`) as match_coordinate_columns reads it:
// "<axis>" for an axis named after the model's joint (see above), "<joint>" for a one-axis joint
// named as its axis or ending in "_<axis>" (an MJCF import's "pm2_flexion"), else
// "<joint>_<axis>" (for an MJCF import, the model's joint name where the axes share a prefix).
std::string coordinate_column(const std::vector<Joint>& joints, const Joint& joint,
                              const JointAxis& axis);

// The rig's joint coordinates over time (one per joint_coordinates entry and time) as a table of
// coordinate_column names, in radians (metres for translations).
CoordinateTable coordinate_table(const Rig& rig, const std::vector<double>& times,
                                 const std::vector<Eigen::VectorXd>& positions);

// The rig's coordinates at row `k` of `table` (rad, m); coordinates no column drives stay 0.
JointCoordinates coordinates_at(const Rig& rig, const CoordinateTable& table,
                                const CoordinateColumns& columns, std::size_t k);

// The root's pose at row `k`: its base joints at the row's values (0 where no column drives
// them), through root_pose(); the rest pose for a rig without base joints.
Eigen::Isometry3d root_pose_at(const Rig& rig, const CoordinateTable& table,
                               const CoordinateColumns& columns, std::size_t k);

// The vector chains of the rig moved by `table`, in metres, frames numbered from 1: per
// chain (options.chains, names of rig joints) the points are the joints' origins, and, where
// the last joint's child carries an end effector of the rig, that end effector; each chain's root
// frame is that of the body its first vector lies on (the first joint's child); the root moves
// with the base joints' columns (root_pose_at). options.frame_rate resamples the table (linear in
// the coordinates); otherwise each row is a frame. Columns that drive nothing are listed in
// `unused_columns`. Unknown joints, a table without rows, or nothing the table drives are a
// sinew::Error.
Motion rig_motion_to_vectors(const Rig& rig, const CoordinateTable& table,
                             const MocapOptions& options,
                             std::vector<std::string>* unused_columns = nullptr);

// The vector chains of the rig at `poses` (one per frame, numbered from 1), built as
// rig_motion_to_vectors builds them: per chain (names of rig joints) the joints' origins and,
// where the last joint's child carries an end effector, that end effector; the root frame is
// that of the body the first vector lies on. `source` names the poses' origin in messages.
Motion rig_poses_to_vectors(const Rig& rig, const std::vector<RigPose>& poses,
                            std::optional<double> frame_time,
                            const std::vector<std::vector<std::string>>& chains,
                            const std::string& source);

// The rig's own chains, one per end effector in Rig::end_effectors order: from the end
// effector's linkID joint (EndEffector::chain_start_joint) down through the joints to its
// body (the sample's WristJnt, MCPJnt, PIPJnt, DIPJnt). A rig without an end effector, or one
// whose linkID joint is not above it, is an Error.
std::vector<std::vector<std::string>> end_effector_chains(const Rig& rig);

// The name of the last point of the chain through `joints` (rig joints, root first): the end
// effector on the last joint's child, else that joint.
std::string chain_end_name(const Rig& rig, const std::vector<std::string>& joints);

}  // namespace sinew
