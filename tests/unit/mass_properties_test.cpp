#include <catch2/catch.hpp>

#include "formats/bdy.h"
#include "lib/geometry/bone_hull.h"
#include "lib/geometry/mass_properties.h"
#include "tests/unit/test_shapes.h"

using namespace sinew;
using sinew::test::relative_error;

namespace {

MassProperties solid_of(const std::vector<Eigen::Vector3d>& points, double density) {
  return mass_properties(convex_hull(points), density);
}

// Appendix B, cuboid: w along x, h along y, d along z, about the centre of mass.
Eigen::Matrix3d cuboid_inertia(double m, double w, double h, double d) {
  return Eigen::Vector3d(m * (h * h + d * d) / 12, m * (w * w + d * d) / 12,
                         m * (w * w + h * h) / 12)
      .asDiagonal();
}

}  // namespace

TEST_CASE("a cuboid's mass properties are appendix B's") {
  double w = 0.3, h = 0.5, d = 0.7, density = 1900;
  MassProperties solid = solid_of(test::cuboid_corners(w, h, d), density);
  double m = density * w * h * d;
  CHECK(relative_error(solid.volume, w * h * d) <= 1e-12);
  CHECK(relative_error(solid.mass, m) <= 1e-12);
  CHECK(relative_error(solid.center_of_mass, Eigen::Vector3d(w / 2, h / 2, d / 2)) <= 1e-12);
  CHECK(relative_error(solid.inertia, cuboid_inertia(m, w, h, d)) <= 1e-12);
}

TEST_CASE("a rotated, translated cuboid's inertia is R·I·Rᵀ about its moved centre") {
  double w = 0.02, h = 0.011, d = 0.047, density = 1900;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::Quaterniond(0.8, 0.1, -0.4, 0.3).normalized().toRotationMatrix();
  X_WB.translation() =
      Eigen::Vector3d(1.5, -20.25, 3.125);  // far from the origin, as world-space bones are
  MassProperties solid = solid_of(test::cuboid_corners(w, h, d, X_WB), density);
  double m = density * w * h * d;
  Eigen::Matrix3d R = X_WB.linear();
  CHECK(relative_error(solid.volume, w * h * d) <= 1e-9);
  CHECK(relative_error(solid.center_of_mass, X_WB * Eigen::Vector3d(w / 2, h / 2, d / 2)) <= 1e-12);
  CHECK(relative_error(solid.inertia, R * cuboid_inertia(m, w, h, d) * R.transpose()) <= 1e-9);
  CHECK((solid.inertia - solid.inertia.transpose()).norm() <= 1e-15 * solid.inertia.norm());
}

TEST_CASE("the WristBox of the sample forefinger has appendix B's cuboid properties") {
  std::vector<BdyObject> objects =
      read_bdy_file(SINEW_SOURCE_DIR "/samples/forefinger/forefinger.bdy");
  REQUIRE(objects.front().name == "WristBox");
  BoneMesh mesh{"WristBox", {}, objects.front().source};
  for (const Eigen::Vector3d& p_cm : objects.front().vertices) mesh.points.push_back(p_cm / 100);
  BoneHull bone = make_bone_hull(mesh, HullOptions{});
  // The box's extents, from appendix C's corners (cm → m).
  double w = (10.170724 - 5.751612273) / 100, h = (12.44223467 - 10.05044714) / 100,
         d = (1.855332545 + 4.551213571) / 100;
  double m = 1900 * w * h * d;
  CHECK(relative_error(bone.mass.volume, w * h * d) <= 1e-9);
  CHECK(relative_error(bone.mass.mass, m) <= 1e-9);
  CHECK(relative_error(bone.mass.center_of_mass,
                       Eigen::Vector3d(10.170724 + 5.751612273, 12.44223467 + 10.05044714,
                                       1.855332545 - 4.551213571) /
                           200) <= 1e-9);
  CHECK(relative_error(bone.mass.inertia, cuboid_inertia(m, w, h, d)) <= 1e-9);
}

TEST_CASE("icospheres approach the sphere's volume and inertia monotonically, at second order") {
  double r = 0.01, density = 1000;
  double volume = 4 * M_PI * r * r * r / 3;
  double inertia = 2 * density * volume * r * r / 5;  // appendix B, sphere
  double previous_volume_error = 1, previous_inertia_error = 1;
  for (int level = 0; level <= 5; ++level) {
    MassProperties solid = solid_of(test::icosphere(r, level), density);
    double volume_error = (volume - solid.volume) / volume;
    double inertia_error = relative_error(solid.inertia, inertia * Eigen::Matrix3d::Identity());
    INFO("level " << level << ": volume error " << volume_error << ", inertia error "
                  << inertia_error);
    CHECK(volume_error > 0);  // an inscribed polyhedron is smaller than the sphere
    CHECK(volume_error < previous_volume_error);
    CHECK(inertia_error < previous_inertia_error);
    if (level >= 3) {
      // Halving the edges quarters the error (once the mesh is fine enough).
      CHECK(previous_volume_error / volume_error == Approx(4).epsilon(0.05));
      CHECK(previous_inertia_error / inertia_error == Approx(4).epsilon(0.05));
    }
    previous_volume_error = volume_error;
    previous_inertia_error = inertia_error;
  }
  CHECK(previous_volume_error < 2e-3);
  CHECK(previous_inertia_error < 4e-3);
}

TEST_CASE("a regular prism has the polygon's exact inertia and approaches appendix B's cylinder") {
  double r = 0.006, h = 0.03, density = 1900;
  double previous_error = 1;
  for (int n : {6, 12, 24, 48, 96, 192}) {
    std::vector<Eigen::Vector3d> points = test::regular_polygon(n, r, -h / 2);
    for (const Eigen::Vector3d& p : test::regular_polygon(n, r, h / 2)) points.push_back(p);
    MassProperties solid = solid_of(points, density);
    double m = density * test::polygon_area(n, r) * h;
    double j = test::polygon_polar_moment_per_area(n, r);
    Eigen::Matrix3d exact =
        Eigen::Vector3d(m * (j / 2 + h * h / 12), m * (j / 2 + h * h / 12), m * j).asDiagonal();
    CHECK(relative_error(solid.mass, m) <= 1e-9);
    CHECK(relative_error(solid.inertia, exact) <= 1e-9);
    // Appendix B prints I_zz = m r²/12; a solid cylinder's is m r²/2.
    double cylinder_m = density * M_PI * r * r * h;
    Eigen::Matrix3d cylinder =
        Eigen::Vector3d(cylinder_m * (3 * r * r + h * h) / 12,
                        cylinder_m * (3 * r * r + h * h) / 12, cylinder_m * r * r / 2)
            .asDiagonal();
    double error = relative_error(solid.inertia, cylinder);
    CHECK(error < previous_error);
    previous_error = error;
  }
  CHECK(previous_error < 1e-3);
}

TEST_CASE("a regular pyramid has the exact inertia and approaches appendix B's cone") {
  double r = 0.005, h = 0.02, density = 1900;
  double previous_error = 1;
  for (int n : {6, 12, 24, 48, 96, 192}) {
    std::vector<Eigen::Vector3d> points = test::regular_polygon(n, r, 0);
    points.emplace_back(0, 0, h);  // apex
    MassProperties solid = solid_of(points, density);
    double m = density * test::polygon_area(n, r) * h / 3;
    double j = test::polygon_polar_moment_per_area(n, r);
    // About the centre of mass (h/4 above the base): I_zz = 3mJ/(5A), I_xx = 3mJ/(10A) + 3mh²/80.
    Eigen::Matrix3d exact = Eigen::Vector3d(m * (3 * j / 10 + 3 * h * h / 80),
                                            m * (3 * j / 10 + 3 * h * h / 80), m * 3 * j / 5)
                                .asDiagonal();
    CHECK(relative_error(solid.center_of_mass, Eigen::Vector3d(0, 0, h / 4)) <= 1e-9);
    CHECK(relative_error(solid.inertia, exact) <= 1e-9);
    // Appendix B's cone, 3/5 m h² + 3/20 m r², is about the apex: move ours there (parallel axes).
    double cone_m = density * M_PI * r * r * h / 3;
    double apex_xx = solid.inertia(0, 0) + solid.mass * (3 * h / 4) * (3 * h / 4);
    Eigen::Vector3d ours(apex_xx, apex_xx, solid.inertia(2, 2));
    Eigen::Vector3d cone(cone_m * (3 * h * h / 5 + 3 * r * r / 20),
                         cone_m * (3 * h * h / 5 + 3 * r * r / 20), cone_m * 3 * r * r / 10);
    double error = relative_error(ours, cone);
    CHECK(error < previous_error);
    previous_error = error;
  }
  CHECK(previous_error < 1e-3);
}
