#include <catch2/catch.hpp>

#include "formats/mus.h"
#include "tests/unit/error_text.h"
#include "tests/unit/forefinger_sample.h"

using namespace sinew;
using sinew::test::error_text;
using sinew::test::sample_path;

namespace {

std::string mus_error(const std::string& text) {
  return error_text([&] { parse_mus("t.mus", text); });
}

std::string locator(const std::string& tag, int order, const std::string& extra = "") {
  return "<" + tag + ">\norder=" + std::to_string(order) + "\nsegment=Bone\n" + extra +
         "<matrix>\n1 0 0 0\n0 1 0 0\n0 0 1 0\n1 2 3 1\n</matrix>\n</" + tag + ">\n";
}

// A set of one group of one strand: origin (lines 4–13), intermediate (14–23), insertion (24–33).
std::string muscle_set(const std::string& strand) {
  return "<muscleset>\n<musclegroup id=G>\n<muscle>\n" + strand +
         "</muscle>\n</musclegroup>\n</muscleset>\n";
}

const std::string kStrand =
    locator("origin", 0) + locator("intermediate", 1) + locator("insertion", 2);

std::string with(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

bool same(const LocatorRecord& a, const LocatorRecord& b) {
  return a.kind == b.kind && a.order == b.order && a.segment == b.segment && a.height == b.height &&
         a.matrix == b.matrix;
}

}  // namespace

TEST_CASE("appendix C's extensors parse, </muscleaset> and blank lines in matrices included") {
  std::vector<MuscleGroupRecord> groups = read_mus_file(sample_path("appendix-c-extensors.mus"));
  REQUIRE(groups.size() == 3);
  CHECK(groups[0].id == "muscleGrp_distalEXT");
  REQUIRE(groups[0].strands.size() == 1);
  const std::vector<LocatorRecord>& path = groups[0].strands[0].locators;
  REQUIRE(path.size() == 7);
  CHECK(path[0].kind == LocatorKind::Origin);
  CHECK(path[3].kind == LocatorKind::Intermediate);
  CHECK(path[6].kind == LocatorKind::Insertion);
  CHECK(path[6].segment == "DistalPhalange");
  CHECK(path[3].matrix[4] == -0.290725145);  // after two blank lines
  CHECK(path[3].matrix[12] == -8.8494893);
  CHECK_FALSE(path[0].height);
  CHECK(groups[1].strands[0].locators.size() == 5);
  CHECK(groups[2].strands[0].locators.size() == 3);
  CHECK(groups[2].strands[0].locators[1].segment_source.line == 150);
}

TEST_CASE("the sample's eight muscles are those of table 6.3") {
  std::vector<MuscleGroupRecord> groups = sinew::test::forefinger_muscles();
  std::vector<std::string> ids;
  for (const MuscleGroupRecord& group : groups) ids.push_back(group.id);
  CHECK(ids == std::vector<std::string>{"muscleGrp_distalEXT", "muscleGrp_interEXT",
                                        "muscleGrp_proxiEXT", "muscleGrp_distalFLEX",
                                        "muscleGrp_interFLEX", "muscleGrp_proxiFLEX",
                                        "muscleGrp_ABD", "muscleGrp_ADD"});
  // Each flexor follows its extensor's path, bone by bone.
  for (int k = 0; k < 3; ++k) {
    const std::vector<LocatorRecord>& extensor = groups[k].strands[0].locators;
    const std::vector<LocatorRecord>& flexor = groups[k + 3].strands[0].locators;
    REQUIRE(flexor.size() == extensor.size());
    for (std::size_t i = 0; i < flexor.size(); ++i) CHECK(flexor[i].segment == extensor[i].segment);
  }
}

TEST_CASE("a muscle file written and read again gives the same muscles") {
  std::vector<MuscleGroupRecord> groups = sinew::test::forefinger_muscles();
  groups[1].strands[0].locators[2].height = 0.25;
  groups[1].strands.push_back(groups[2].strands[0]);  // a second strand
  std::vector<MuscleGroupRecord> again = parse_mus("again.mus", format_mus(groups));
  REQUIRE(again.size() == groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    CHECK(again[g].id == groups[g].id);
    REQUIRE(again[g].strands.size() == groups[g].strands.size());
    for (std::size_t s = 0; s < groups[g].strands.size(); ++s) {
      const std::vector<LocatorRecord>& a = groups[g].strands[s].locators;
      const std::vector<LocatorRecord>& b = again[g].strands[s].locators;
      REQUIRE(a.size() == b.size());
      for (std::size_t i = 0; i < a.size(); ++i) CHECK(same(a[i], b[i]));
    }
  }
  CHECK(again[1].strands[0].locators[2].height == 0.25);
  CHECK(format_mus(again) == format_mus(groups));
}

TEST_CASE("locators are sorted by order; height= is read") {
  std::vector<MuscleGroupRecord> groups =
      parse_mus("t.mus", muscle_set(locator("insertion", 2) + locator("origin", 0) +
                                    locator("intermediate", 1, "height=0.3\n")));
  const std::vector<LocatorRecord>& path = groups.at(0).strands.at(0).locators;
  CHECK(path[0].kind == LocatorKind::Origin);
  CHECK(path[1].height == 0.3);
  CHECK(path[2].kind == LocatorKind::Insertion);
  CHECK(path[2].source.line == 4);
}

TEST_CASE("malformed muscle files are errors at their line") {
  CHECK(mus_error("") == "t.mus:1: empty file");
  CHECK(mus_error(with(muscle_set(kStrand), "</muscleset>\n", "")) ==
        "t.mus:35: expected <musclegroup> or </muscleset>, found end of file");
  CHECK(mus_error(with(muscle_set(kStrand), "</muscle>\n", "")) ==
        "t.mus:34: expected <origin>, <intermediate>, <insertion> or </muscle> (for the <muscle> "
        "of line 3), found "
        "</musclegroup>");
  CHECK(mus_error(with(muscle_set(kStrand), "</intermediate>\n", "")) ==
        "t.mus:23: expected order=, segment=, height=, <matrix>, or </intermediate> (for the "
        "<intermediate> of line 14), "
        "found <insertion>");
  CHECK(mus_error(with(muscle_set(kStrand), "<musclegroup id=G>", "<musclegroup>")) ==
        "t.mus:2: <musclegroup> without an id=");
  CHECK(mus_error(with(muscle_set(kStrand), "<intermediate>", "<via>")) ==
        "t.mus:14: expected <origin>, <intermediate>, <insertion> or </muscle> (for the <muscle> "
        "of line 3), found <via>");
  CHECK(mus_error(with(muscle_set(kStrand), "1 2 3 1", "1 nan 3 1")) ==
        "t.mus:11: number: 'nan' is not a finite number");
  CHECK(mus_error(with(muscle_set(kStrand), "1 2 3 1", "1 2 -inf 1")) ==
        "t.mus:11: number: '-inf' is not a finite number");
  CHECK(mus_error(with(muscle_set(kStrand), "order=1", "order=one")) ==
        "t.mus:15: order: 'one' is not an integer");
  CHECK(mus_error(with(muscle_set(kStrand), "order=1", "order=3")) ==
        "t.mus:14: order=3: the 3 locators of this <muscle> have orders 0 to 2");
  CHECK(mus_error(with(muscle_set(kStrand), "order=2", "order=0")) ==
        "t.mus:24: order=0: a second locator of this <muscle> with this order");
  CHECK(mus_error(muscle_set(locator("origin", 1) + locator("intermediate", 0) +
                             locator("insertion", 2))) == "t.mus:14: order=0 must be the <origin>");
  CHECK(mus_error(muscle_set(locator("origin", 0) + locator("insertion", 1) +
                             locator("intermediate", 2))) ==
        "t.mus:14: the <insertion> must have the last order");
  CHECK(mus_error(muscle_set(locator("origin", 0))) ==
        "t.mus:3: a <muscle> needs an <origin> and an <insertion>");
  CHECK(mus_error(muscle_set(locator("origin", 0) + locator("insertion", 1, "height=-1\n"))) ==
        "t.mus:17: height: must not be negative");
  CHECK(mus_error(with(muscle_set(kStrand), "segment=Bone\n", "")) ==
        "t.mus:4: <origin> without segment=");
  CHECK(mus_error("<muscleset>\n<musclegroup id=G>\n</musclegroup>\n</muscleset>\n") ==
        "t.mus:2: muscle group 'G' has no <muscle>");
  std::string group = "<musclegroup id=G>\n<muscle>\n" + kStrand + "</muscle>\n</musclegroup>\n";
  CHECK(mus_error("<muscleset>\n" + group + group + "</muscleset>\n") ==
        "t.mus:36: a second muscle group 'G'");
  CHECK(mus_error(muscle_set(kStrand) + "<muscleset>\n") == "t.mus:37: text after </muscleset>");
}
