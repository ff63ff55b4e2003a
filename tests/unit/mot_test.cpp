#include <catch2/catch.hpp>

#include "formats/mot.h"
#include "lib/core/error.h"
#include "tests/unit/test_support.h"

using namespace sinew;

namespace {

const char* kTable =
    "index_flexion\nversion=1\nnRows=3\nnColumns=3\ninDegrees=yes\nendheader\n"
    "time\tKnuckle_flexion\tTip\n"
    "0\t0\t0\n0.1\t90\t0\n0.2\t90\t45\n";

std::string error_of(const std::string& text) {
  return error_text([&] { parse_mot("t.mot", text); });
}

}  // namespace

TEST_CASE("OpenSim tables read their header, labels and rows") {
  MotFile file = parse_mot("t.mot", kTable);
  CHECK(file.warnings.empty());
  const CoordinateTable& table = file.table;
  CHECK(table.in_degrees);
  CHECK(table.columns == std::vector<std::string>{"Knuckle_flexion", "Tip"});
  CHECK(table.times == std::vector<double>{0, 0.1, 0.2});
  CHECK(table.rows[2] == std::vector<double>{90, 45});
  // The old header (datarows, datacolumns), CRLF, no inDegrees: radians, with a warning.
  MotFile old = parse_mot(
      "old.mot", "Coordinates\r\ndatacolumns 2\r\ndatarows 1\r\nendheader\r\ntime q\r\n0 1.5\r\n");
  CHECK_FALSE(old.table.in_degrees);
  CHECK(old.warnings ==
        std::vector<std::string>{
            "old.mot: warning: no inDegrees in the header; angles read as radians"});
}

TEST_CASE("OpenSim table errors name the file and line") {
  CHECK(error_of("") == "t.mot:1: empty file");
  CHECK(error_of("nRows=1\ntime a\n0 1\n") == "t.mot:3: no endheader line");
  CHECK(error_of("inDegrees=maybe\nendheader\ntime a\n") ==
        "t.mot:1: inDegrees: 'maybe' is neither yes nor no");
  CHECK(error_of("endheader\nframe a\n0 1\n") ==
        "t.mot:2: the first column must be time, found 'frame'");
  CHECK(error_of("nColumns=3\nendheader\ntime a\n0 1\n") ==
        "t.mot:3: 2 column labels, but the header says 3 columns");
  CHECK(error_of("endheader\ntime a\n0 1 2\n") ==
        "t.mot:3: a row of 3 values under 2 column labels");
  CHECK(error_of("endheader\ntime a\n0 nan\n") == "t.mot:3: 'nan' is not a finite number");
  CHECK(error_of("endheader\ntime a\n0 1\n0 2\n") == "t.mot:4: time 0 does not come after 0");
  CHECK(error_of("nRows=3\nendheader\ntime a\n0 1\n") ==
        "t.mot: the header says 3 rows, the file has 1");
  CHECK(error_of("endheader\ntime a a\n") == "t.mot:2: column 'a' appears twice");
}

TEST_CASE("OpenSim tables remember where their labels and rows were") {
  const CoordinateTable table = parse_mot("t.mot", kTable).table;
  CHECK(table.label_line == 7);
  CHECK(table.row_lines == std::vector<int>{8, 9, 10});
}

TEST_CASE("a table written as a storage file reads back the same") {
  CoordinateTable table;
  table.columns = {"flexor.activation", "extensor.activation"};
  table.times = {0, 1.0 / 30};
  table.rows = {{0.25, 1}, {0.1, 0}};
  const std::string text = format_mot(table, "activations");
  CHECK(text ==
        "activations\nversion=1\nnRows=2\nnColumns=3\ninDegrees=no\nendheader\n"
        "time\tflexor.activation\textensor.activation\n0\t0.25\t1\n0.03333333333333333\t0.1\t0\n");
  const MotFile back = parse_mot("a.sto", text);
  CHECK(back.warnings.empty());
  CHECK(back.table.columns == table.columns);
  CHECK(back.table.times == table.times);
  CHECK(back.table.rows == table.rows);
  CHECK_FALSE(back.table.in_degrees);
}
