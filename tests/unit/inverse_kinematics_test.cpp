#include "lib/control/inverse_kinematics.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "error_text.h"
#include "forefinger_sample.h"
#include "lib/control/rig_chain.h"
#include "lib/core/error.h"
#include "lib/motion/rig_motion.h"

using namespace sinew;

namespace {

const double kDegree = 3.14159265358979323846 / 180;
const std::vector<std::vector<std::string>> kChain = {{"WristJnt", "MCPJnt", "PIPJnt", "DIPJnt"}};

JointAxis rotation_axis(const std::string& name, const Eigen::Vector3d& axis) {
  JointAxis a;
  a.name = name;
  a.axis_J = axis;
  a.limited = true;
  a.lower = -0.1;  // limits a base joint's fit ignores
  a.upper = 0.1;
  return a;
}

// The forefinger with two base joints above its root: a turn about world z and one about x,
// both through the wrist.
Rig forefinger_on_base() {
  Rig rig = test::forefinger_rig();
  Joint yaw, pitch;
  yaw.name = "yaw";
  pitch.name = "pitch";
  yaw.X_WJ.translation() = pitch.X_WJ.translation() = rig.bodies.front().X_WB.translation();
  yaw.axes.push_back(rotation_axis("yaw", Eigen::Vector3d::UnitZ()));
  pitch.axes.push_back(rotation_axis("pitch", Eigen::Vector3d::UnitX()));
  rig.base_joints = {yaw, pitch};
  return rig;
}

// The rig's chain, frame by frame, at joint coordinates q[f] (abduction, MCP, PIP, DIP) and
// base coordinates base[f].
Motion motion_at(const Rig& rig, const std::vector<Eigen::Vector4d>& q,
                 const std::vector<Eigen::Vector2d>& base) {
  std::vector<RigPose> poses;
  for (std::size_t f = 0; f < q.size(); ++f) {
    JointCoordinates joint_q = rest_coordinates(rig);
    const std::vector<JointCoordinate> coordinates = joint_coordinates(rig);
    for (std::size_t i = 0; i < coordinates.size(); ++i)
      joint_q[coordinates[i].joint][coordinates[i].axis] = q[f][i];
    JointCoordinates base_q = rest_base_coordinates(rig);
    for (std::size_t b = 0; b < base_q.size(); ++b) base_q[b][0] = base[f][b];
    poses.push_back(forward_kinematics(rig, joint_q, root_pose(rig, base_q)));
  }
  return rig_poses_to_vectors(rig, poses, 0.02, kChain, "test");
}

}  // namespace

TEST_CASE("a capture of the rig's own chains fits back to its coordinates, base joints included",
          "[inverse_kinematics]") {
  const Rig rig = forefinger_on_base();
  const std::vector<Eigen::Vector4d> q = {Eigen::Vector4d::Zero(),
                                          {5 * kDegree, 20 * kDegree, 30 * kDegree, 10 * kDegree},
                                          {-8 * kDegree, 50 * kDegree, 70 * kDegree, 40 * kDegree}};
  // The base turns past its joints' limits: they only place the kinematic root.
  const std::vector<Eigen::Vector2d> base = {{0, 0}, {0.3, -0.2}, {0.6, 0.4}};
  const Motion capture = motion_at(rig, q, base);
  const std::vector<IkFrame> fit = fit_rig_to_capture(rig, capture, kChain, "capture.vec");
  REQUIRE(fit.size() == 3);
  const std::vector<JointCoordinate> coordinates = joint_coordinates(rig);
  for (std::size_t f = 0; f < fit.size(); ++f) {
    for (std::size_t i = 0; i < coordinates.size(); ++i) {
      CHECK(fit[f].q[coordinates[i].joint][coordinates[i].axis] == Approx(q[f][i]).margin(1e-9));
    }
    CHECK(fit[f].q_base[0][0] == Approx(base[f][0]).margin(1e-9));
    CHECK(fit[f].q_base[1][0] == Approx(base[f][1]).margin(1e-9));
    CHECK(fit[f].residual.max_rad < 1e-9);
    CHECK(fit[f].residual.points_rms_m < 1e-9);
  }
  // The fitted pose's chains are the capture's, root frames included.
  const Motion again = rig_poses_to_vectors(rig, {fitted_pose(rig, fit[2])}, 0.02, kChain, "fit");
  CHECK(again.frames[0].chains[0].R_WR->isApprox(*capture.frames[2].chains[0].R_WR, 1e-9));
  CHECK((again.frames[0].chains[0].endnode - capture.frames[2].chains[0].endnode).norm() < 1e-12);
}

TEST_CASE("the fit keeps the joints within their limits, and says by how much it misses",
          "[inverse_kinematics]") {
  const Rig rig = test::forefinger_rig();
  // The PIP bent to 125°, past its 110° limit.
  const Motion capture =
      motion_at(rig, {{0, 30 * kDegree, 125 * kDegree, 20 * kDegree}}, {Eigen::Vector2d::Zero()});
  const std::vector<IkFrame> fit = fit_rig_to_capture(rig, capture, kChain, "capture.vec");
  CHECK(fit[0].q[2][0] == Approx(110 * kDegree).margin(1e-12));
  CHECK(fit[0].residual.max_rad > 3 * kDegree);
  CHECK(fit[0].residual.points_rms_m > 1e-3);
}

TEST_CASE("a root held where the replay puts it fits the joints alone, the base not turned",
          "[inverse_kinematics]") {
  const Rig rig = forefinger_on_base();
  // The PIP past its limit, the base turned: fitted freely, the base joints turn the whole
  // finger towards what the PIP cannot reach.
  const Eigen::Vector2d base(0.3, -0.2);
  const Motion capture = motion_at(rig, {{0, 30 * kDegree, 125 * kDegree, 20 * kDegree}}, {base});
  const std::vector<IkFrame> free = fit_rig_to_capture(rig, capture, kChain, "capture.vec");
  CHECK(std::abs(free[0].q_base[0][0] - base[0]) + std::abs(free[0].q_base[1][0] - base[1]) > 1e-3);
  JointCoordinates base_q = rest_base_coordinates(rig);
  base_q[0][0] = base[0];
  base_q[1][0] = base[1];
  const Eigen::Isometry3d X_W_root = root_pose(rig, base_q);
  const std::vector<IkFrame> held =
      fit_rig_to_capture(rig, capture, kChain, "capture.vec", {X_W_root});
  REQUIRE(held[0].X_W_root);
  CHECK(held[0].X_W_root->isApprox(X_W_root, 1e-15));
  CHECK(fitted_pose(rig, held[0]).X_WB[0].isApprox(X_W_root, 1e-15));
  CHECK(held[0].q[2][0] == Approx(110 * kDegree).margin(1e-12));
  CHECK(held[0].residual.max_rad > 3 * kDegree);
  CHECK(test::error_text([&] {
          fit_rig_to_capture(rig, capture, kChain, "capture.vec", {X_W_root, X_W_root});
        }) == "capture.vec: the root is held at 2 poses for 1 frames");
}

TEST_CASE("a capture whose chains do not match the rig's is an error naming it",
          "[inverse_kinematics]") {
  const Rig rig = test::forefinger_rig();
  Motion capture = motion_at(rig, {Eigen::Vector4d::Zero()}, {Eigen::Vector2d::Zero()});
  capture.frames[0].chains[0].vectors.pop_back();
  CHECK(test::error_text([&] { fit_rig_to_capture(rig, capture, kChain, "capture.bvh"); }) ==
        "capture.bvh: chain 0 has 3 vectors, the rig's 4: name the capture's joints that match the "
        "rig's chain");
  capture.frames[0].chains.clear();
  CHECK(test::error_text([&] { fit_rig_to_capture(rig, capture, kChain, "capture.bvh"); }) ==
        "capture.bvh: frame 1 has 0 chain(s), the rig's fit 1");
}

TEST_CASE("fitted coordinates as a table that reads back onto the rig", "[inverse_kinematics]") {
  const Rig rig = forefinger_on_base();
  const Motion capture =
      motion_at(rig, {{5 * kDegree, 20 * kDegree, 30 * kDegree, 10 * kDegree}}, {{0.3, -0.2}});
  const std::vector<IkFrame> fit = fit_rig_to_capture(rig, capture, kChain, "capture.vec");
  const CoordinateTable table = ik_table(rig, fit, 0.02, "fit.mot");
  CHECK(table.columns == std::vector<std::string>{"MCPJnt_abduction", "MCPJnt_flexion",
                                                  "PIPJnt_flexion", "DIPJnt_flexion", "yaw",
                                                  "pitch"});
  CHECK(table.in_degrees);
  CHECK(table.rows[0][1] == Approx(20).margin(1e-7));
  const CoordinateColumns columns = match_coordinate_columns(rig, table.columns);
  CHECK(columns.unused.empty());
  MocapOptions options;
  options.chains = kChain;
  const Motion back = rig_motion_to_vectors(rig, table, options);
  CHECK((back.frames[0].chains[0].endnode - capture.frames[0].chains[0].endnode).norm() < 1e-12);
}
