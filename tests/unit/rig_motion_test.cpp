#include <catch2/catch.hpp>

#include <cmath>

#include "formats/mot.h"
#include "lib/core/error.h"
#include "lib/motion/rig_motion.h"
#include "tests/unit/test_rigs.h"
#include "tests/unit/test_support.h"

using namespace sinew;

namespace {

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

Joint hinge(const std::string& name, const std::string& parent, const std::string& child,
            const Eigen::Vector3d& p) {
  Joint joint;
  joint.name = name;
  joint.parent = parent;
  joint.child = child;
  joint.X_WJ = at(p);
  JointAxis flexion;
  flexion.name = "flexion";
  flexion.axis_J = Eigen::Vector3d::UnitZ();
  joint.axes.push_back(flexion);
  return joint;
}

// Base, Prox (hinged at x = 1) and Dist (hinged at x = 2), the end effector at x = 3.
Rig finger_rig() {
  Rig rig;
  rig.name = "finger";
  rig.bodies = {{"Base", at({0, 0, 0}), {}, {}, true},
                {"Prox", at({1.5, 0, 0}), {}, {}, false},
                {"Dist", at({2.5, 0, 0}), {}, {}, false}};
  rig.joints = {hinge("Knuckle", "Base", "Prox", {1, 0, 0}),
                hinge("Tip", "Prox", "Dist", {2, 0, 0})};
  rig.end_effectors = {EndEffector{"fingertip", "Dist", {0.5, 0, 0}, "Knuckle"}};
  return rig;
}

const char* kTable =
    "inDegrees=yes\nendheader\ntime\tKnuckle_flexion\tTip\tpelvis_tilt\n0\t0\t0\t5\n0."
    "1\t90\t0\t5\n0.2\t90\t90\t5\n";

}  // namespace

TEST_CASE("table columns drive rig coordinates by <joint>_<axis> or a one-axis joint's name") {
  Rig rig = finger_rig();
  CoordinateColumns columns =
      match_coordinate_columns(rig, {"Knuckle_flexion", "Tip", "pelvis_tilt"});
  CHECK(columns.coordinate == std::vector<std::pair<int, int>>{{0, 0}, {1, 0}, {-1, -1}});
  CHECK(columns.unused == std::vector<std::string>{"pelvis_tilt"});
  CHECK(match_coordinate_columns(rig, {"Tip.flexion"}).coordinate ==
        std::vector<std::pair<int, int>>{{1, 0}});
  CHECK_THROWS_WITH(match_coordinate_columns(rig, {"Tip", "Tip_flexion"}),
                    "columns 'Tip' and 'Tip_flexion' drive the same coordinate");
}

TEST_CASE("joint angles applied to a rig give its vector chains, ending at the end effector") {
  Rig rig = finger_rig();
  std::vector<std::string> unused;
  Motion motion = rig_motion_to_vectors(rig, parse_mot("t.mot", kTable).table,
                                        one_chain({"Knuckle", "Tip"}), &unused);
  CHECK(unused == std::vector<std::string>{"pelvis_tilt"});
  REQUIRE(motion.frames.size() == 3);
  CHECK(motion.frame_time == Approx(0.1));
  const VectorChain& rest = motion.frames[0].chains[0];
  REQUIRE(rest.vectors.size() == 2);
  CHECK(rest.vectors[0].coords.isApprox(Eigen::Vector3d(1, 0, 0), 1e-15));
  CHECK(rest.endnode.isApprox(Eigen::Vector3d(3, 0, 0), 1e-15));
  // Knuckle at 90 degrees, then the Tip too: the last vector turns back along −x.
  const VectorChain& curled = motion.frames[2].chains[0];
  CHECK(curled.vectors[0].coords.isApprox(Eigen::Vector3d(0, 1, 0), 1e-15));
  CHECK(curled.vectors[1].coords.isApprox(Eigen::Vector3d(-1, 0, 0), 1e-15));
  CHECK(curled.endnode.isApprox(Eigen::Vector3d(0, 1, 0), 1e-15));
  CHECK(curled.R_WR->isApprox(
      Eigen::Matrix3d(Eigen::AngleAxisd(std::acos(-1.0) / 2, Eigen::Vector3d::UnitZ())), 1e-15));
  // Resampled at 20 frames per second, halfway between the first two rows the knuckle is at 45
  // degrees.
  MocapOptions resampled = one_chain({"Knuckle", "Tip"});
  resampled.frame_rate = 20;
  Motion fine = rig_motion_to_vectors(rig, parse_mot("t.mot", kTable).table, resampled);
  REQUIRE(fine.frames.size() == 5);
  CHECK(fine.frames[1].chains[0].vectors[0].coords.isApprox(Eigen::Vector3d(1, 1, 0).normalized(),
                                                            1e-12));
}

TEST_CASE("rig motion errors name the joints and the columns") {
  Rig rig = finger_rig();
  CoordinateTable table = parse_mot("t.mot", kTable).table;
  CHECK_THROWS_WITH(rig_motion_to_vectors(rig, table, one_chain({"Knuckle", "Nail"})),
                    "chain 0: rig 'finger' has no joint 'Nail'; its joints are: Knuckle, Tip");
  CoordinateTable other = parse_mot("o.mot", "inDegrees=no\nendheader\ntime hip\n0 1\n").table;
  CHECK_THROWS_WITH(rig_motion_to_vectors(rig, other, one_chain({"Knuckle", "Tip"})),
                    Catch::Contains("no column names a coordinate"));
}

TEST_CASE("columns of the rig's base joints move its root, and are not unused") {
  Rig rig = finger_rig();
  Joint wrist = hinge("Wrist", "Arm", "Base", {0, 0, 0});  // about z through the origin
  rig.base_joints.push_back(wrist);
  const char* table = "inDegrees=yes\nendheader\ntime\tWrist\tKnuckle_flexion\n0\t90\t0\n";
  std::vector<std::string> unused;
  Motion motion = rig_motion_to_vectors(rig, parse_mot("t.mot", table).table,
                                        one_chain({"Knuckle", "Tip"}), &unused);
  CHECK(unused.empty());
  // The whole finger turned 90° about z: the chain runs along +y from (0, 1, 0).
  const VectorChain& chain = motion.frames[0].chains[0];
  CHECK(chain.vectors[0].coords.isApprox(Eigen::Vector3d(0, 1, 0), 1e-15));
  CHECK(chain.vectors[0].pos.isApprox(Eigen::Vector3d(0, 1, 0), 1e-15));
  CHECK(chain.endnode.isApprox(Eigen::Vector3d(0, 3, 0), 1e-15));
  CoordinateColumns columns = match_coordinate_columns(rig, {"Wrist", "Tip"});
  CHECK(columns.base_coordinate == std::vector<std::pair<int, int>>{{0, 0}, {-1, -1}});
  CHECK(columns.coordinate == std::vector<std::pair<int, int>>{{-1, -1}, {1, 0}});
}

TEST_CASE("bodies' poses give the same vector chains as the joint angles that put them there") {
  Rig rig = finger_rig();
  const CoordinateTable table = parse_mot("t.mot", kTable).table;
  const Motion from_angles = rig_motion_to_vectors(rig, table, one_chain({"Knuckle", "Tip"}));
  std::vector<RigPose> poses;
  const CoordinateColumns columns = match_coordinate_columns(rig, table.columns);
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    poses.push_back(rig_pose_of_bodies(
        rig, forward_kinematics(rig, coordinates_at(rig, table, columns, k)).X_WB));
  }
  const Motion from_poses = rig_poses_to_vectors(rig, poses, 0.1, {{"Knuckle", "Tip"}}, "replay");
  REQUIRE(from_poses.frames.size() == 3);
  CHECK(from_poses.frame_time == 0.1);
  for (std::size_t k = 0; k < 3; ++k) {
    const VectorChain& a = from_angles.frames[k].chains[0];
    const VectorChain& b = from_poses.frames[k].chains[0];
    CHECK(b.endnode.isApprox(a.endnode, 1e-12));
    CHECK(b.vectors[1].coords.isApprox(a.vectors[1].coords, 1e-12));
  }
}

TEST_CASE("a rig's own chain runs from the end effector's linkID joint to its body") {
  Rig rig = finger_rig();
  CHECK(end_effector_chains(rig) == std::vector<std::vector<std::string>>{{"Knuckle", "Tip"}});
  rig.end_effectors[0].chain_start_joint = "Tip";
  CHECK(end_effector_chains(rig) == std::vector<std::vector<std::string>>{{"Tip"}});
  rig.end_effectors[0].chain_start_joint = "Wrist";
  CHECK_THROWS_WITH(end_effector_chains(rig),
                    Catch::Contains("linkID joint 'Wrist' is not on the way"));
  rig.end_effectors.clear();
  CHECK_THROWS_AS(end_effector_chains(rig), Error);
}

TEST_CASE("a rig's own chains: one per end effector, in order, each named by its end") {
  const Rig rig = test::two_box_fingers();
  CHECK(end_effector_chains(rig) ==
        std::vector<std::vector<std::string>>{{"MCP", "PIP", "DIP"}, {"MCP2", "PIP2", "DIP2"}});
  CHECK(chain_end_name(rig, {"MCP2", "PIP2", "DIP2"}) == "tip2");
  CHECK(chain_end_name(rig, {"MCP", "PIP"}) == "PIP");  // no end effector on the middle phalanx
  // The poses' chains end at each chain's own end effector.
  const Motion motion = rig_poses_to_vectors(rig, {forward_kinematics(rig, rest_coordinates(rig))},
                                             std::nullopt, end_effector_chains(rig), "test");
  REQUIRE(motion.frames.front().chains.size() == 2);
  CHECK(motion.frames.front().chains[1].endnode.isApprox(rig.find_body("Distal2")->X_WB *
                                                         rig.end_effectors[1].p_BE_B));
}

TEST_CASE(
    "a column named as a model's joint drives the axis of that name on a joint named as its body") {
  // An MJCF import's body of two joints without a shared prefix (MyoHand's lunate: deviation,
  // flexion): the rig joint is named as the body, its axes keep the model's joint names.
  Rig rig = finger_rig();
  rig.joints[0].name = "Prox";  // named as its child body
  JointAxis deviation = rig.joints[0].axes[0];
  deviation.name = "deviation";
  rig.joints[0].axes.insert(rig.joints[0].axes.begin(), deviation);
  CHECK(match_coordinate_columns(rig, {"flexion", "deviation", "Tip"}).coordinate ==
        std::vector<std::pair<int, int>>{{0, 1}, {0, 0}, {1, 0}});
  // The replay's table names them so, and reads back to the same coordinates.
  const CoordinateTable table = coordinate_table(rig, {0.0}, {Eigen::Vector3d(0.1, 0.2, 0.3)});
  CHECK(table.columns == std::vector<std::string>{"deviation", "flexion", "Tip_flexion"});
  CHECK(match_coordinate_columns(rig, table.columns).coordinate ==
        std::vector<std::pair<int, int>>{{0, 0}, {0, 1}, {1, 0}});
  // Where two such joints have the axis, the bare name is no joint's.
  rig.joints[1].name = "Dist";
  CHECK(match_coordinate_columns(rig, {"flexion"}).coordinate ==
        std::vector<std::pair<int, int>>{{-1, -1}});
  CHECK(coordinate_table(rig, {0.0}, {Eigen::Vector3d(0, 0, 0)}).columns ==
        std::vector<std::string>{"deviation", "Prox_flexion", "Dist_flexion"});
}
