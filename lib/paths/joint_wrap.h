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
//
// The `wrapped` muscle model wraps the same segments over the same cylinders by MuJoCo's own
// rule for a spatial tendon over a wrapping cylinder with a side site (mju_wrap in MuJoCo
// 2.2's engine_util_misc.c), so that the rig's MJCF export (lib/physics/mjcf.h) moves in plain
// MuJoCo as simulate moves it: a segment wraps only where the segment itself, between its two
// points, would cut into the cylinder, or where its point nearest the axis has crossed to the
// other side; it then runs along the tangent from each end and round the arc between. It has
// no pulley: past about 66° of the sample's MCP flexion the flexor's line swings through the
// axis beyond its parent locator, its segment runs straight and loses its moment arm, as the
// straight model's does. Its way round is MuJoCo's too: the pair of tangents whose touching
// points' middle lies more towards the side site, which takes the long way round where the
// long way's two touching points lie nearly opposite (MuJoCo 2.2.2 to 3.5.0 do the same):
// side_sites.h turns a side site where that would happen within its joint's range.

#include <cmath>
#include <optional>

#include <Eigen/Geometry>

namespace sinew {

// A cylinder a segment wraps around: the joint axis through `p_O` in direction `u`, of
// `radius`, the tendon passing on `side` of it. Positions and directions are in the frame of
// body `frame_body` (Rig::bodies index), the body the axis is fixed in.
struct JointWrap {
  int frame_body = 0;
  Eigen::Vector3d p_O = Eigen::Vector3d::Zero();  // m: a point of the axis (the joint's origin)
  Eigen::Vector3d u = Eigen::Vector3d::UnitZ();   // unit axis direction
  double radius = 0;                              // m, > 0
  // The side the tendon passes the axis on, travelling from its point on the parent to its
  // point on the child: the sign of signed_axis_distance of the two at the rest pose.
  int side = 1;
  // Unit, normal to u: from the axis towards the segment's point nearest it at the rest pose
  // (where MuJoCo's side site lies).
  Eigen::Vector3d toward_side = Eigen::Vector3d::UnitX();
};

// The radius of the cylinder the wrapped model and the MJCF export wrap over: a hair inside
// the rest line, which just touches the full radius, where MuJoCo's wrap gives no length (NaN).
inline double mujoco_cylinder_radius(const JointWrap& wrap) { return wrap.radius * (1 - 1e-6); }

// The signed distance from the axis through O along the unit u of the line from a to b,
// measured in the plane normal to u: positive when the line, travelling from a to b, passes
// the axis counterclockwise about u (the axis on its left). Its magnitude is the moment arm
// about the axis of a pull along the line. All points in one frame; zero for points whose
// projections coincide.
double signed_axis_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& O, const Eigen::Vector3d& u);

namespace detail {

// Where the tangent from p (in the plane normal to u, |p| > R) touches the circle of radius R
// about the origin, on the side `sign`: (p × t)·u has the sign of `sign`. `rho2` is |p|²,
// `tangent` the tangent's length √(|p|² − R²).
inline Eigen::Vector3d tangent_point(const Eigen::Vector3d& p, double rho2, double tangent,
                                     const Eigen::Vector3d& u, double R, int sign) {
  const double scale = R / rho2;
  return (scale * R) * p + (sign * scale * tangent) * u.cross(p);
}

}  // namespace detail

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
//
// Defined in this header: the via-point model calls it for every wrapped segment at every
// physics step, and inlined there it costs less (bench-simulate).
inline std::optional<Eigen::Vector3d> wrap_exit_point(const Eigen::Vector3d& p_parent,
                                                      const Eigen::Vector3d& p_child,
                                                      const Eigen::Vector3d& O,
                                                      const Eigen::Vector3d& u, double radius,
                                                      int side) {
  const double R = radius;
  const Eigen::Vector3d r_parent = p_parent - O, r_child = p_child - O;
  const double h_parent = r_parent.dot(u), h_child = r_child.dot(u);
  const Eigen::Vector3d a = r_parent - h_parent * u,
                        b = r_child - h_child * u;  // in the plane normal to u
  const Eigen::Vector3d d = b - a;
  const double length2 = d.squaredNorm();
  // The line clears the cylinder: signed_axis_distance(p_parent, p_child)·side ≥ R, that is
  // side·(a × d)·u ≥ R·|d| (squared: no root on this path, taken every step).
  const double arm = side * a.cross(d).dot(u);
  if (!(length2 > 1e-30) || (arm >= 0 && arm * arm >= R * R * length2)) return std::nullopt;
  const double a2 = a.squaredNorm(), b2 = b.squaredNorm();
  if (!(a2 > R * R && b2 > R * R)) return std::nullopt;
  // Travelling from the parent's point the tendon turns about u by `side` onto the cylinder,
  // and by `side` again off it to the child's point: (t2 × (b − t2))·u = (t2 × b)·u.
  const double approach = std::sqrt(a2 - R * R), leave = std::sqrt(b2 - R * R);
  const Eigen::Vector3d t2 = detail::tangent_point(b, b2, leave, u, R, -side);
  const double h_exit = h_child + (h_parent - h_child) * leave / (approach + leave);
  return O + t2 + h_exit * u;
}

// The wrapped model's wrap (see above): where the segment from `p_from` to `p_to` touches the
// cylinder of `radius` about the axis (O, unit u) when it wraps round it towards `toward_side`
// (unit, normal to u), the tangent point from each end; nullopt where it runs straight (it clears
// the cylinder on that side, an end lies within the radius, or the wrapped path would cross
// itself). All points in one frame (m). Along u the tangent points lie where the path unrolled
// (the tangents and the arc) puts them: MuJoCo's helix.
struct WrapTangents {
  Eigen::Vector3d from;  // the tangent point from p_from
  Eigen::Vector3d to;    // from p_to
  double arc = 0;        // m: the arc between them in the plane normal to u, the way round taken
};
std::optional<WrapTangents> wrap_tangents(const Eigen::Vector3d& p_from,
                                          const Eigen::Vector3d& p_to, const Eigen::Vector3d& O,
                                          const Eigen::Vector3d& u, double radius,
                                          const Eigen::Vector3d& toward_side);

}  // namespace sinew
