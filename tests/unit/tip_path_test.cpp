#include <catch2/catch.hpp>

#include "formats/tip_path.h"
#include "lib/core/error.h"

using namespace sinew;

TEST_CASE("a tip path is CSV with a row per frame, numbered from 1") {
  CHECK(format_tip_path({0, 0.5}, {{Eigen::Vector3d(0.1, -0.2, 0)}, {Eigen::Vector3d(1, 2, 3)}},
                        {"tip"}) == "frame,time,x,y,z\n1,0,0.1,-0.2,0\n2,0.5,1,2,3\n");
  CHECK_THROWS_AS(format_tip_path({0}, {}, {"tip"}), Error);
}

TEST_CASE("a tip path of several end effectors has columns NAME.x, NAME.y, NAME.z for each") {
  CHECK(format_tip_path({0.25}, {{Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(-4, 5, 0.5)}},
                        {"tip", "tip2"}) ==
        "frame,time,tip.x,tip.y,tip.z,tip2.x,tip2.y,tip2.z\n1,0.25,1,2,3,-4,5,0.5\n");
  CHECK_THROWS_AS(format_tip_path({0}, {{Eigen::Vector3d::Zero()}}, {"tip", "tip2"}), Error);
  CHECK_THROWS_AS(format_tip_path({0}, {{}}, {}), Error);
}
