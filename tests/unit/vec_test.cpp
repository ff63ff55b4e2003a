#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "formats/text_file.h"
#include "formats/vec.h"
#include "lib/core/error.h"
#include "lib/motion/pose_differential.h"
#include "tests/unit/test_support.h"

using namespace sinew;

namespace {

const char* kAppendixC = SINEW_SOURCE_DIR "/samples/forefinger/appendix-c.trn";

std::string one_vector(const std::string& coords, const std::string& dcosines,
                       const std::string& pos, const std::string& endnode,
                       const std::string& header = "") {
  return "<motion>\n" + header + "<frame=1>\n<vectorchain>\n<id=0>\n<vector>\n<coords>\n" + coords +
         "\n</coords>\n<dcosines>\n" + dcosines + "\n</dcosines>\n<pos>\n" + pos +
         "\n</pos>\n</vector>\n<endnode>\n" + endnode +
         "\n</endnode>\n</vectorchain>\n</frame>\n</motion>\n";
}

std::string error_of(const std::string& text) {
  return error_text([&] { parse_vec("t.vec", text); });
}

}  // namespace

TEST_CASE("appendix C's sample reads with one warning, its coords taken from pos") {
  VecFile file = read_vec_file(kAppendixC);
  REQUIRE(file.warnings.size() == 1);
  CHECK(file.warnings[0] ==
        std::string(kAppendixC) +
            ":5: warning: in 4 vectors (the first here), coords disagree with pos and dcosines "
            "(appendix C's sample repeats y in place of z); used the pos differences");
  REQUIRE(file.motion.frames.size() == 1);
  const VectorChain& chain = file.motion.frames[0].chains[0];
  REQUIRE(chain.vectors.size() == 4);
  CHECK_FALSE(chain.R_WR);
  // Unitless: centimetres. Vector 0 runs from pos 0 to pos 1.
  CHECK(chain.vectors[0].coords.isApprox(Eigen::Vector3d(0.102684, 0.0121229, 0.0285501), 1e-12));
  CHECK(chain.vectors[0].angles.isApprox(Eigen::Vector3d(0.29335, 1.45754, 1.30139), 1e-4));
  CHECK(chain.endnode.isApprox(Eigen::Vector3d(0.200773, 0.0120017, 0.035546), 1e-12));
}

TEST_CASE("the motion format round-trips through its writer exactly") {
  Motion motion = read_vec_file(kAppendixC).motion;
  motion.frame_time = 1.0 / 30;
  motion.frames[0].chains[0].R_WR =
      Eigen::Matrix3d(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  for (const char* unit : {"m", "cm", "mm"}) {
    VecFile back = parse_vec("back.vec", format_vec(motion, unit));
    CHECK(back.warnings.empty());
    CHECK(back.motion.frame_time == motion.frame_time);
    const VectorChain& a = motion.frames[0].chains[0];
    const VectorChain& b = back.motion.frames[0].chains[0];
    REQUIRE(b.R_WR);
    CHECK(b.R_WR->isApprox(*a.R_WR, 1e-15));
    for (std::size_t i = 0; i < 4; ++i) {
      CHECK(b.vectors[i].coords.isApprox(a.vectors[i].coords, 1e-15));
      CHECK(b.vectors[i].pos.isApprox(a.vectors[i].pos, 1e-15));
      CHECK(b.vectors[i].angles == a.vectors[i].angles);
    }
  }
  // In metres the text is the same twice over.
  std::string text = format_vec(motion);
  CHECK(format_vec(parse_vec("again.vec", text).motion) == text);
}

TEST_CASE(
    "the motion format's unit tag sets the unit, and fields that disagree are resolved or "
    "refused") {
  VecFile metres = parse_vec("t.vec", one_vector("3 0 4", "0.927295218 1.570796327 0.643501109",
                                                 "1 1 1", "4 1 5", "<unit=m>\n"));
  CHECK(metres.warnings.empty());
  CHECK(metres.motion.frames[0].chains[0].vectors[0].coords == Eigen::Vector3d(3, 0, 4));
  // dcosines off: recomputed from coords, with a warning.
  VecFile angles = parse_vec("t.vec", one_vector("3 0 4", "1 1 1", "1 1 1", "4 1 5"));
  REQUIRE(angles.warnings.size() == 1);
  CHECK(angles.warnings[0] ==
        "t.vec:5: warning: in 1 vector (the first here), dcosines disagree with coords and pos; "
        "recomputed them from coords");
  // pos off: the endnode is rebuilt from the first pos and coords.
  VecFile points = parse_vec(
      "t.vec", one_vector("3 0 4", "0.927295218 1.570796327 0.643501109", "1 1 1", "9 9 9"));
  REQUIRE(points.warnings.size() == 1);
  CHECK(
      points.motion.frames[0].chains[0].endnode.isApprox(Eigen::Vector3d(0.04, 0.01, 0.05), 1e-15));
  CHECK(error_of(one_vector("3 0 4", "1 1 1", "1 1 1", "9 9 9")) ==
        "t.vec:5: this vector's coords, pos and dcosines disagree with one another");
}

TEST_CASE("motion format errors name the file and line") {
  CHECK(error_of("") == "t.vec:1: empty file");
  CHECK(error_of("\n\n") == "t.vec:1: empty file");
  CHECK(error_of(one_vector("0 0 0", "1 1 1", "1 1 1", "1 1 1")) ==
        "t.vec:5: a zero-length vector");
  CHECK(error_of(one_vector("3 0 nan", "1 1 1", "1 1 1", "4 1 5")) ==
        "t.vec:7: coords: 'nan' is not a finite number");
  CHECK(error_of(one_vector("3 0", "1 1 1", "1 1 1", "4 1 5")) ==
        "t.vec:7: coords: expected three numbers, found 2");
  CHECK(error_of(one_vector("3 0 4", "1 1 1", "1 1 1", "4 1 5", "<unit=ft>\n")) ==
        "t.vec:2: unit: 'ft' is not one of m, cm, mm");
  CHECK(error_of("<motion>\n<frame=1>\n<vectorchain>\n<vector>\n<coords>\n") ==
        "t.vec:5: expected the three numbers of coords, found end of file");
  std::string frame = one_vector("3 0 4", "0.927295218 1.570796327 0.643501109", "1 1 1", "4 1 5");
  std::string body = frame.substr(9, frame.size() - 9 - 10);  // without <motion> and </motion>
  CHECK(error_of("<motion>\n" + body + body + "</motion>\n") ==
        "t.vec:21: frame 1 after frame 1: frame numbers must increase");
  std::string rotated =
      "<motion>\n<frame=1>\n<vectorchain>\n<rootframe>\n1 0 0\n0 2 0\n0 0 1\n</rootframe>\n" +
      body.substr(body.find("<vector>"));
  CHECK(error_of(rotated + "</motion>\n") ==
        "t.vec:4: rootframe: the three axes are not an orthonormal right-handed frame");
}
