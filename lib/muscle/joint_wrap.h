#pragma once
// Tendons held on the bone at a joint, after the obstacle-set method (Garner & Pandy 2000;
// MuJoCo's spatial tendons wrap over cylinders the same way). A straight tendon segment from a
// locator just before a hinge to one just after it loses its moment arm as the joint bends:
// on the sample's MCP (locators 3 and 5.5 mm either side of the axis, the tendon 5.6 mm from
// it) the extensor's line cuts the corner over the knuckle, and the flexor's line, after
// bowstringing a little, swings through the axis at θ ≈ 180° − atan(r/d₁) − atan(r/d₂) ≈ 74°
// and turns the joint back beyond. A real tendon is held off the joint: the extensor wraps
// over the head of the bone, the flexor runs over the volar plate and through the sheath's
// pulleys, which keep it on the palmar face of each bone (the thesis's locator height
// stands for the sesamoids that do this, §4.5).
//
// So a segment that passes over the joint between its two bodies keeps at least its rest
// moment arm about the joint's axis. The axis carries a cylinder whose radius is the
// segment's distance from the axis at the rest pose; whenever the segment's line would pass
// closer to the axis than that on the side it passes at rest (or on the other side), the
// tendon reaches its locator on the child along the tangent from that locator to the
// cylinder on that side. On the convex side of the bend that is the tendon wrapped over the
// cylinder (its length then changes by radius·dθ); on the concave side it is the tendon held
// along the child bone up to the joint by a pulley in the corner, whose pull on the child
// acts along the same line. The pull on the parent (along the approach, around the cylinder
// or over the pulley) adds up to the opposite force on that line, put where it touches the
// cylinder: the segment acts as a straight one from that exit point, on the parent, to the
// locator on the child: equal and opposite forces on one line, T·radius about the joint.
// Where the segment's line clears the cylinder it acts as before.

#include <optional>

#include <Eigen/Geometry>

namespace sinew {

// A cylinder a segment wraps around: the joint axis through `p_O` in direction `u`, of
// `radius`, the tendon passing on `side` of it. Positions and directions are in the frame of
// body `frame_body` (Rig::bodies index), the body the axis is fixed in.
struct JointWrap {
  int frame_body = 0;
  Eigen::Vector3d p_O = Eigen::Vector3d::Zero();  // m: a point of the axis (the joint's origin)
  Eigen::Vector3d u = Eigen::Vector3d::UnitZ();    // unit axis direction
  double radius = 0;                                // m, > 0
  // The side the tendon passes the axis on, travelling from its point on the parent to its
  // point on the child: the sign of signed_axis_distance of the two at the rest pose.
  int side = 1;
};

// The signed distance from the axis through O along the unit u of the line from a to b,
// measured in the plane normal to u: positive when the line, travelling from a to b, passes
// the axis counterclockwise about u (the axis on its left). Its magnitude is the moment arm
// about the axis of a pull along the line. All points in one frame; zero for points whose
// projections coincide.
double signed_axis_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& O,
                            const Eigen::Vector3d& u);

// Where the segment from `p_parent` (on the cylinder's body) to `p_child` leaves the cylinder
// of radius `radius` about the axis (O, unit u) when it wraps on `side`; nullopt when its
// line stays at least the radius from the axis on `side` (it clears the cylinder), or when
// an end lies within the radius of the axis (it cannot wrap). All points in one frame (m).
//
// In the plane normal to u the exit point is where the tangent from p_child touches the
// circle on `side`; along u it lies where a path from p_parent over the cylinder to p_child
// would be, in proportion to the lengths of the tangents from the two points (a helix
// unrolled, less the arc). Where wrapping begins the pull on the child keeps its direction
// in that plane; on the convex side the exit point is then the straight segment's point
// nearest the axis, so that the pull does not change at all.
std::optional<Eigen::Vector3d> wrap_exit_point(const Eigen::Vector3d& p_parent, const Eigen::Vector3d& p_child,
                                               const Eigen::Vector3d& O, const Eigen::Vector3d& u, double radius,
                                               int side);

}  // namespace sinew
