#include "lib/control/object_grip.h"

#include <cmath>
#include <limits>

#include "lib/control/bounded_linear_least_squares.h"
#include "lib/core/enum_names.h"
#include "lib/core/error.h"

namespace sinew {
namespace {

constexpr EnumName<ContactTerm> kTermNames[] = {
    {ContactTerm::None, "none"}, {ContactTerm::Reaction, "reaction"}, {ContactTerm::Grip, "grip"}};

// Two unit vectors perpendicular to unit `n` and to each other.
void tangents(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  const Eigen::Vector3d other =
      std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  t1 = n.cross(other).normalized();
  t2 = n.cross(t1);
}

}  // namespace

std::string contact_term_name(ContactTerm term) { return enum_name(kTermNames, term); }
bool parse_contact_term(const std::string& text, ContactTerm& term) {
  return parse_enum_name(kTermNames, text, term);
}
std::vector<std::string> contact_term_names() { return enum_names(kTermNames); }

ObjectGrip::ObjectGrip(const std::vector<Eigen::Vector3d>& captured_W, double frame_time,
                       double cutoff_hz, const GripSettings& settings)
    : settings_(settings) {
  if (captured_W.size() < 2) throw Error("a grip follows an object path of two frames or more");
  for (int k = 0; k < 3; ++k) {
    std::vector<double> values;
    for (const Eigen::Vector3d& p : captured_W) values.push_back(p[k]);
    path_.emplace_back(values, frame_time, cutoff_hz);
  }
}

Eigen::VectorXd ObjectGrip::torques(const PhysicsWorld& world, double t) const {
  const Eigen::Index coordinates = world.joint_positions().size();
  const std::vector<ObjectContact> contacts = world.object_contacts();
  if (contacts.empty()) return Eigen::VectorXd::Zero(coordinates);
  const Eigen::Vector3d p = world.object_pose().translation(), v = world.object_velocity();
  Eigen::Vector3d acceleration;
  for (int k = 0; k < 3; ++k) {
    const SmoothingSpline& c = path_[static_cast<std::size_t>(k)];
    acceleration[k] =
        c.acceleration(t) + settings_.kp * (c.value(t) - p[k]) + settings_.kd * (c.rate(t) - v[k]);
  }
  const Rig& rig = world.rig();
  const Eigen::Vector3d gravity = world.options().gravity ? rig.gravity : Eigen::Vector3d::Zero();
  const Eigen::Vector3d force = rig.object->mass.mass * (acceleration - gravity);

  // The force as non-negative weights of the cones' edges, n ± μ·t, least squares with a small
  // ridge (which keeps the problem of full rank and the weights small).
  const Eigen::Index edges = 4 * static_cast<Eigen::Index>(contacts.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 + edges, edges);
  std::vector<Eigen::Vector3d> edge(static_cast<std::size_t>(edges));
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    Eigen::Vector3d t1, t2;
    tangents(contacts[c].normal_W, t1, t2);
    const double mu = settings_.friction;
    const Eigen::Vector3d directions[4] = {t1, -t1, t2, -t2};
    for (int k = 0; k < 4; ++k) {
      const Eigen::Index e = 4 * static_cast<Eigen::Index>(c) + k;
      edge[static_cast<std::size_t>(e)] = contacts[c].normal_W + mu * directions[k];
      A.block<3, 1>(0, e) = edge[static_cast<std::size_t>(e)];
    }
  }
  const double ridge = 1e-2;
  A.bottomRows(edges).diagonal().setConstant(ridge);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(3 + edges);
  b.head<3>() = force;
  const Eigen::VectorXd weights = bounded_linear_least_squares(
      A, b, Eigen::VectorXd::Zero(edges),
      Eigen::VectorXd::Constant(edges, std::numeric_limits<double>::infinity()),
      Eigen::VectorXd::Zero(edges));
  std::vector<PointForce> pushes;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    Eigen::Vector3d f = settings_.squeeze * contacts[c].normal_W;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Index e = 4 * static_cast<Eigen::Index>(c) + k;
      f += weights[e] * edge[static_cast<std::size_t>(e)];
    }
    pushes.push_back({contacts[c].body, f, contacts[c].p_W});
  }
  return world.generalized_forces(pushes);
}

}  // namespace sinew
