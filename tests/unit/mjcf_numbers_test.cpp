// rig-import's check of an MJCF file's numbers before MuJoCo reads them (formats/mjcf_numbers.h).

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "formats/mjcf_numbers.h"
#include "tests/unit/error_text.h"

using namespace sinew;

namespace {

std::filesystem::path scratch() {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "sinew_mjcf_numbers_test";
  std::filesystem::create_directories(folder / "parts");
  return folder;
}

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace

TEST_CASE("an MJCF attribute with a nan or an inf among its numbers is refused where it is") {
  const std::filesystem::path folder = scratch();
  write(folder / "parts" / "arm.xml",
        "<mujocoinclude>\n  <body name=\"arm\" pos=\"0 -INF 0\"/>\n</mujocoinclude>\n");
  write(folder / "top.xml",
        "<mujoco model=\"nan\">\n<!-- pos=\"nan\" in a comment -->\n"
        "<worldbody><body name=\"inf\" pos=\"0 0 1\"><include file=\"parts/arm.xml\"/></body>"
        "</worldbody>\n</mujoco>\n");
  CHECK_THAT(test::error_text([&] { check_mjcf_numbers((folder / "top.xml").string()); }),
             Catch::Contains("parts/arm.xml:2: <body name=\"arm\"> pos=\"0 -INF 0\": not a finite "
                             "number"));
  write(folder / "parts" / "arm.xml", "<mujocoinclude><body name=\"nan\"/></mujocoinclude>\n");
  CHECK(test::error_text([&] { check_mjcf_numbers((folder / "top.xml").string()); }) == "no error");
}

TEST_CASE("a mesh's long vertex list is read without recursion, a negative mass refused") {
  const std::filesystem::path folder = scratch();
  std::string vertices;
  for (int i = 0; i < 200000; ++i) vertices += "0.5 ";
  write(folder / "mesh.xml", "<mujoco><asset><mesh name=\"m\" vertex=\"" + vertices +
                                 "nan\"/></asset>\n<geom mass='-1'/></mujoco>\n");
  const std::string error =
      test::error_text([&] { check_mjcf_numbers((folder / "mesh.xml").string()); });
  CHECK_THAT(error, Catch::Contains("<mesh name=\"m\"> vertex=\"0.5 0.5"));
  CHECK_THAT(error, Catch::Contains("...\": not a finite number"));
  write(folder / "mesh.xml", "<mujoco>\n<geom mass='-1'/></mujoco>\n");
  CHECK_THAT(
      test::error_text([&] { check_mjcf_numbers((folder / "mesh.xml").string()); }),
      Catch::Contains("mesh.xml:2: <geom> mass=\"-1\": a mass or density must not be negative"));
}
