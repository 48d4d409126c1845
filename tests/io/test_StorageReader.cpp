// Reading real OpenSim .sto/.mot files (tests/data/storage, see its CREDITS.md)
// and synthetic snippets of each header variant and each error path.
// Expected values come from the file text: literals copied from the quoted
// line, or StorageTestFiles.h's std::istringstream look at the line.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "io/Storage.h"
#include "tests/io/StorageTestFiles.h"

using sinew::Storage;
using namespace sinew::test;

namespace {

// Row `row` of `s` equals the numbers on line `line` of its file (time first).
void checkRowMatchesLine(const Storage& s, const std::filesystem::path& file, int row, int line) {
  const std::vector<double> expected = numbersOnLine(file, line);
  REQUIRE(expected.size() == static_cast<std::size_t>(s.getNumColumns() + 1));
  CHECK(s.getTime(row) == doctest::Approx(expected[0]).epsilon(1e-15));
  for (int c = 0; c < s.getNumColumns(); ++c)
    CHECK(s.getValue(row, c) ==
          doctest::Approx(expected[static_cast<std::size_t>(c) + 1]).epsilon(1e-15));
}

std::string readError(const std::filesystem::path& p) {
  try {
    Storage::read(p);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  FAIL("reading " << p << " did not throw");
  return {};
}

}  // namespace

TEST_CASE("Storage reads OpenSim 4.5.2's 4.x states table with state-path labels") {
  const auto file = storageData("arm26_exc0.5_acc1e-5_states.sto");
  const Storage s = Storage::read(file);
  CHECK(s.getName() == "states");
  CHECK(s.getNumRows() == countDataLines(file));
  CHECK(s.getNumRows() == 215);  // nRows=215 on line 4
  CHECK(s.getNumColumns() == 16);
  CHECK_FALSE(s.isInDegrees());
  CHECK(s.getHeaderValue("OpenSimVersion") == "4.5.2--");
  CHECK(s.getHeaderValue("DataType") == "double");
  CHECK(s.getColumnLabel(0) == "/jointset/r_shoulder/r_shoulder_elev/value");
  CHECK(s.getColumnLabel(15) == "/forceset/BRA/fiber_length");

  // Line 120 starts "0.2494952685228089	-0.1070101109562244	-1.662579307504725".
  const int elbow = s.findCoordinateValueColumn("r_elbow_flex");
  CHECK(elbow == 2);
  CHECK(s.findCoordinateSpeedColumn("r_shoulder_elev") == 1);
  CHECK(s.getTime(110) == 0.2494952685228089);
  CHECK(s.getValue(110, 1) == -1.662579307504725);
  CHECK(s.findStateColumn("/forceset/TRIlong/activation") == 4);
  checkRowMatchesLine(s, file, 0, 10);
  checkRowMatchesLine(s, file, 110, 120);
  checkRowMatchesLine(s, file, 214, 224);
}

TEST_CASE("Storage reads a legacy SIMM .mot header and takes it as degrees") {
  const auto file = storageData("arm26_InverseKinematics.mot");
  const Storage s = Storage::read(file);
  CHECK(s.getName() == "inverse kinematics");
  CHECK(s.getNumRows() == 121);
  CHECK(s.getNumRows() == countDataLines(file));
  CHECK(s.getNumColumns() == 11);
  CHECK(s.isInDegrees());  // no version line, .mot: the SIMM convention
  CHECK(s.getHeaderValue("datarows") == "121");
  CHECK(s.getHeaderValue("range") == "0.000000 1.000000");
  // Line 60: "      0.39166667	     -0.00453331	     30.10538322 ..."
  CHECK(s.getTime(47) == 0.39166667);
  CHECK(s.getValue(47, s.findCoordinateValueColumn("r_elbow_flex")) == 30.10538322);
  checkRowMatchesLine(s, file, 47, 60);
  checkRowMatchesLine(s, file, 120, 133);
}

TEST_CASE("Storage reads a CRLF file with blank and free-text header lines") {
  const auto file = storageData("gait10dof18musc_ik_CRLF_line_ending.mot");
  REQUIRE(fileText(file).find("\r\n") != std::string::npos);
  const Storage s = Storage::read(file);
  CHECK(s.getName() == "Coordinates");
  CHECK(s.getNumRows() == 15);
  CHECK(s.getNumColumns() == 10);
  CHECK(s.isInDegrees());
  CHECK(s.getColumnLabel(9) == "lumbar_extension");  // no stray '\r'
  // Line 12: "      0.00000000	     10.32995988	      0.61213494 ..."
  CHECK(s.getValue(0, s.requireColumn("pelvis_tilt")) == 10.32995988);
  checkRowMatchesLine(s, file, 14, 26);
}

TEST_CASE("Storage reads a version-1 file in degrees and converts it to radians") {
  const auto file = storageData("std_SpringActuatedLeg_states_degrees.mot");
  Storage s = Storage::read(file);
  CHECK(s.getNumRows() == 240);
  CHECK(s.getNumColumns() == 6);
  CHECK(s.isInDegrees());
  CHECK(s.findCoordinateSpeedColumn("q2") == s.findColumn("q2_u"));

  // Line 100: "8.49142029  -66.73974360  133.47948714  -28.75109745  -44.55152380 ..."
  const std::vector<double> line = numbersOnLine(file, 100);
  s.convertToRadians({"q1", "q2", "q3"});
  CHECK_FALSE(s.isInDegrees());
  const double k = std::numbers::pi / 180.0;
  CHECK(s.getValue(92, s.findColumn("q1")) == doctest::Approx(-66.73974360 * k).epsilon(1e-14));
  CHECK(s.getValue(92, s.findColumn("q1_u")) == doctest::Approx(-44.55152380 * k).epsilon(1e-14));
  for (int c = 0; c < 6; ++c)
    CHECK(s.getValue(92, c) ==
          doctest::Approx(line[static_cast<std::size_t>(c) + 1] * k).epsilon(1e-14));
}

TEST_CASE("Storage reads a spreadsheet-edited file with trailing tabs and quoted text") {
  const auto file = storageData("std_tugOfWar_forces.mot");
  const Storage s = Storage::read(file);
  CHECK(s.getName() == "ModelForces");
  CHECK(s.getNumRows() == 1036);
  CHECK(s.getNumRows() == countDataLines(file));
  CHECK(s.getColumnLabels() == std::vector<std::string>{"fatigable", "original"});
  // version=1 and inDegrees=no: the "Angles are in degrees." line does not apply.
  CHECK_FALSE(s.isInDegrees());
  // Line 500: "5.31086282	462.7799667	462.7554765"
  CHECK(s.getTime(484) == 5.31086282);
  CHECK(s.getValue(484, 1) == 462.7554765);
  checkRowMatchesLine(s, file, 1035, 1051);
}

TEST_CASE("Storage reads files with no version line, empty label fields and padded labels") {
  const Storage pin = Storage::read(storageData("SinglePin_InitialStates.sto"));
  CHECK(pin.getName() == "S26pre_CMC_states");
  CHECK(pin.getColumnLabels() == std::vector<std::string>{"r1_z", "r1_z_u"});
  CHECK(pin.getNumRows() == 1);
  CHECK_FALSE(pin.isInDegrees());  // .sto without inDegrees
  CHECK(pin.getValue(0, pin.findCoordinateValueColumn("r1_z")) == 1.0);
  CHECK(pin.getValue(0, pin.findCoordinateSpeedColumn("r1_z")) == 0.0);

  const auto file = storageData("block_hanging_from_muscle_controls.sto");
  const Storage block = Storage::read(file);
  CHECK(block.getName() == "block_hanging_from_muscle_controls.sto");
  CHECK(block.getColumnLabels() == std::vector<std::string>{"muscle.excitation"});
  CHECK(block.getNumRows() == 1002);
  CHECK(block.getNumRows() == countDataLines(file));
  // Line 506: "          0.52800000	          0.19997760	"
  CHECK(block.getTime(499) == 0.528);
  CHECK(block.getValue(499, 0) == 0.1999776);

  const Storage empty = Storage::read(storageData("DoublePendulum3D_controls.sto"));
  CHECK(empty.getName() == "controls");
  CHECK(empty.getNumRows() == 0);
  CHECK(empty.getNumColumns() == 0);
}

TEST_CASE("Storage header variants decide the units") {
  TempDir dir;
  const std::string body = "endheader\ntime\ta\n0\t1\n";
  CHECK(Storage::read(dir.write("v0.mot", "m\n" + body)).isInDegrees());
  CHECK_FALSE(Storage::read(dir.write("v0.sto", "m\n" + body)).isInDegrees());
  CHECK_FALSE(
      Storage::read(dir.write("rad.mot", "m\nAngles are in radians.\n" + body)).isInDegrees());
  CHECK(Storage::read(dir.write("deg.sto", "m\nAngles are in degrees.\n" + body)).isInDegrees());
  CHECK_FALSE(Storage::read(dir.write("v1.mot", "m\nversion=1\nnRows=1\n" + body)).isInDegrees());
  CHECK_FALSE(Storage::read(dir.write("v1deg.mot", "m\nversion=1\nAngles are in degrees.\n" + body))
                  .isInDegrees());
  CHECK(Storage::read(dir.write("v3.sto", "x\ninDegrees=yes\nDataType=double\nversion=3\n" + body))
            .isInDegrees());
  CHECK_FALSE(
      Storage::read(dir.write("v3.mot", "x\nDataType=double\nversion=3\n" + body)).isInDegrees());
}

TEST_CASE("Storage reads mixed CRLF, trailing tabs, blank lines and special numbers") {
  TempDir dir;
  const auto p = dir.write("mixed.sto",
                           "version=1\t\r\nnRows=3\t\t\r\nnColumns=3\r\ninDegrees=no\t\r\n\r\n"
                           "endheader\t\r\n\r\n\r\ntime\ta\tb\t\r\n"
                           "0\t+1.5\t-Inf\t\r\n\r\n0.5\tnan\t1e-300\r\n1\t2\t3");
  const Storage s = Storage::read(p);
  CHECK(s.getName().empty());  // the first line was a key, not a name
  CHECK(s.getColumnLabels() == std::vector<std::string>{"a", "b"});
  REQUIRE(s.getNumRows() == 3);
  CHECK(s.getValue(0, 0) == 1.5);
  CHECK(s.getValue(0, 1) == -HUGE_VAL);
  CHECK(std::isnan(s.getValue(1, 0)));
  CHECK(s.getValue(1, 1) == 1e-300);
  CHECK(s.getTime(2) == 1.0);
  CHECK(s.getValue(2, 1) == 3.0);
}

TEST_CASE("Storage without a time label uses the row index as time") {
  TempDir dir;
  const Storage s =
      Storage::read(dir.write("notime.sto", "n\nnColumns=2\nendheader\na\tb\n5\t6\n7\t8\n"));
  CHECK(s.getColumnLabels() == std::vector<std::string>{"a", "b"});
  CHECK(s.getTime(0) == 0.0);
  CHECK(s.getTime(1) == 1.0);
  CHECK(s.getValue(1, 0) == 7.0);
}

TEST_CASE("Storage read errors name the file, the line and the problem") {
  TempDir dir;
  auto check = [&](const std::string& name, const std::string& text,
                   const std::vector<std::string>& parts) {
    const auto p = dir.write(name, text);
    const std::string msg = readError(p);
    CAPTURE(msg);
    CHECK(msg.find(p.string()) != std::string::npos);
    for (const std::string& part : parts) CHECK(msg.find(part) != std::string::npos);
  };
  check("noend.sto", "name\nversion=1\nnRows=1\ntime\ta\n0\t1\n",
        {"line 5", "without an 'endheader' line"});
  check("empty.sto", "", {"empty.sto: the file is empty"});
  check("nolabels.sto", "n\nversion=1\nendheader\n\n\n",
        {"line 5", "no column labels after 'endheader' (line 3)"});
  check("nan.sto", "n\nversion=1\nendheader\ntime\ta\tb\n0\t1\t2\n0.1\t1\tabc\n",
        {", line 6:", "value 'abc' in column 'b' is not a number"});
  check("badtime.sto", "n\nendheader\ntime\ta\n0x\t1\n",
        {", line 4:", "value '0x' in column 'time'"});
  check("short.sto", "n\nendheader\ntime\ta\tb\n0\t1\t2\n0.1\t1\n",
        {", line 5:", "row has 2 values, expected 3 (one per label on line 3)"});
  check("long.sto", "n\nendheader\n\ntime\ta\n0\t1\t2\t\n",
        {", line 5:", "row has 3 values, expected 2"});
  check("vec3.sto", "n\nDataType=Vec3\nversion=3\nendheader\ntime\ta\n",
        {", line 2:", "DataType=Vec3 is not supported; expected DataType=double"});
  check("deg.sto", "n\ninDegrees=maybe\nendheader\ntime\n",
        {", line 2:", "inDegrees='maybe'; expected yes or no"});
  check("rows.sto", "n\nnRows=many\nendheader\ntime\n",
        {", line 2:", "nRows 'many' is not a non-negative integer"});
  check("version.sto", "n\nversion=one\nendheader\ntime\n", {", line 2:", "version 'one'"});
  check("order.sto", "n\nendheader\ntime\ta\n0\t1\n0.2\t1\n0.1\t1\n",
        {", line 6:",
         "time 0.10000000000000001 is less than the previous row's time 0.20000000000000001"});
  check("inftime.sto", "n\nendheader\ntime\ta\ninf\t1\n",
        {", line 4:", "time 'inf' is not a finite number"});

  const auto missing = dir.path() / "missing.sto";
  const std::string msg = readError(missing);
  CHECK(msg.find(missing.string()) != std::string::npos);
  CHECK(msg.find("cannot open the file for reading") != std::string::npos);
}
