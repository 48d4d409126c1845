// Storage in memory: building rows, label lookup in both label generations,
// degree conversion and linear interpolation.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/StateLabels.h"
#include "io/Storage.h"
#include "tests/io/StorageTestFiles.h"

using sinew::Storage;
using sinew::test::contains;
using sinew::test::errorOf;

namespace {

// t: 0, 1, 1, 3 (a repeated time); columns a = 10 t, b = -t (but 7 at the second t = 1).
Storage makeTable() {
  Storage s({"a", "b"}, "table");
  s.appendRow(0.0, std::array{0.0, 0.0});
  s.appendRow(1.0, std::array{10.0, -1.0});
  s.appendRow(1.0, std::array{10.0, 7.0});
  s.appendRow(3.0, std::array{30.0, -3.0});
  return s;
}

}  // namespace

TEST_CASE("Storage stores rows flat and row-major") {
  const Storage s = makeTable();
  CHECK(s.getNumRows() == 4);
  CHECK(s.getNumColumns() == 2);
  CHECK(s.getData() == std::vector<double>{0, 0, 10, -1, 10, 7, 30, -3});
  CHECK(s.getTimes() == std::vector<double>{0, 1, 1, 3});
  CHECK(s.getColumn(1) == std::vector<double>{0, -1, 7, -3});
  CHECK(s.getRow(3)[0] == 30.0);
  CHECK(s.getValue(2, 1) == 7.0);
}

TEST_CASE("Storage appendRow and index errors say what is wrong") {
  Storage s = makeTable();
  CHECK(contains(errorOf<std::invalid_argument>([&] { s.appendRow(4.0, std::array{1.0}); }),
                 "got 1 values, expected 2"));
  CHECK(contains(errorOf<std::invalid_argument>([&] {
                   s.appendRow(2.0, std::array{1.0, 2.0});
                 }),
                 "time 2 is less than the last row's time 3"));
  CHECK(contains(errorOf<std::invalid_argument>([&] {
                   s.appendRow(NAN, std::array{1.0, 2.0});
                 }),
                 "time is nan; expected a finite number"));
  CHECK(contains(errorOf<std::invalid_argument>([&] { (void)s.getValue(4, 0); }),
                 "row index 4 is out of range; expected 0 to 3"));
  CHECK(contains(errorOf<std::invalid_argument>([&] { (void)s.getColumn(2); }),
                 "column index 2 is out of range; expected 0 to 1"));
  CHECK(s.getNumRows() == 4);  // nothing was appended
}

TEST_CASE("Storage finds coordinate columns by 4.x path and by 3.x name") {
  const Storage s({"/jointset/knee/knee_angle/value", "/jointset/knee/knee_angle/speed",
                   "/jointset/hip/xknee_angle/value", "hip_flexion", "hip_flexion_u",
                   "/forceset/soleus/activation", "gastroc.activation"},
                  "mixed");
  CHECK(s.findColumn("hip_flexion") == 3);
  CHECK(s.findColumn("knee_angle") == -1);
  CHECK(s.findCoordinateValueColumn("knee_angle") == 0);
  CHECK(s.findCoordinateSpeedColumn("knee_angle") == 1);
  CHECK(s.findCoordinateValueColumn("xknee_angle") == 2);
  CHECK(s.findCoordinateValueColumn("hip_flexion") == 3);
  CHECK(s.findCoordinateSpeedColumn("hip_flexion") == 4);
  CHECK(s.findCoordinateValueColumn("/jointset/knee/knee_angle/value") == 0);
  CHECK(s.findCoordinateSpeedColumn("/jointset/knee/knee_angle/speed") == 1);
  CHECK(s.findCoordinateValueColumn("angle") == -1);  // no partial-segment match
  CHECK(s.findCoordinateSpeedColumn("hip") == -1);
  CHECK(s.findCoordinateValueColumn("") == -1);
  CHECK(s.findStateColumn("/forceset/soleus/activation") == 5);
  CHECK(s.findStateColumn("/forceset/gastroc/activation") == 6);
  CHECK(s.findStateColumn("/jointset/hip/hip_flexion/value") == 3);
  CHECK(s.findStateColumn("/jointset/hip/hip_flexion/speed") == 4);
  CHECK(s.findStateColumn("/forceset/tibant/activation") == -1);

  const std::string msg = errorOf<std::invalid_argument>([&] { (void)s.requireColumn("ankle"); });
  CHECK(contains(msg, "Storage 'mixed': no column labelled 'ankle'"));
  CHECK(contains(msg, "'hip_flexion', 'hip_flexion_u'"));

  CHECK(sinew::stateLabels::legacyName("/forceset/m/fiber_length") == "m.fiber_length");
  CHECK(sinew::stateLabels::legacyName("/jointset/j/q/speed") == "q_u");
  CHECK(sinew::stateLabels::legacyName("q").empty());
}

TEST_CASE("Storage converts named rotational columns between degrees and radians") {
  Storage s({"/jointset/j/r/value", "/jointset/j/r/speed", "tx", "q2", "q2_u"}, "units");
  s.appendRow(0.0, std::array{180.0, 90.0, 0.5, -45.0, 360.0});
  s.setInDegrees(true);
  s.convertToRadians({"r", "q2", "/jointset/j/r/value"});  // r's value listed twice
  CHECK_FALSE(s.isInDegrees());
  const double pi = std::numbers::pi;
  CHECK(s.getValue(0, 0) == doctest::Approx(pi));
  CHECK(s.getValue(0, 1) == doctest::Approx(pi / 2));
  CHECK(s.getValue(0, 2) == 0.5);  // translational: untouched
  CHECK(s.getValue(0, 3) == doctest::Approx(-pi / 4));
  CHECK(s.getValue(0, 4) == doctest::Approx(2 * pi));

  s.convertToDegrees({"r", "q2"});
  CHECK(s.isInDegrees());
  CHECK(s.getValue(0, 0) == doctest::Approx(180.0).epsilon(1e-15));
  CHECK(s.getValue(0, 4) == doctest::Approx(360.0).epsilon(1e-15));

  std::string msg = errorOf<std::invalid_argument>([&] { s.convertToRadians({"r", "elbow"}); });
  CHECK(contains(msg, "no column matches rotational coordinate 'elbow'"));
  CHECK(contains(msg, "nothing was converted"));
  CHECK(s.isInDegrees());
  CHECK(s.getValue(0, 0) == doctest::Approx(180.0).epsilon(1e-15));  // r untouched

  msg = errorOf<std::invalid_argument>([&] { s.convertToDegrees({"r"}); });
  CHECK(contains(msg, "already in degrees"));
  s.convertToRadians({});
  msg = errorOf<std::invalid_argument>([&] { s.convertToRadians({"r"}); });
  CHECK(contains(msg, "already in radians"));
}

TEST_CASE("Storage interpolates linearly between rows and is exact at rows") {
  const Storage s = makeTable();
  CHECK(s.getValueAt(0, 0.0) == 0.0);
  CHECK(s.getValueAt(0, 0.25) == doctest::Approx(2.5));
  CHECK(s.getValueAt("b", 0.5) == doctest::Approx(-0.5));
  CHECK(s.getValueAt(1, 1.0) == 7.0);                   // a repeated time gives the later row
  CHECK(s.getValueAt(1, 2.0) == doctest::Approx(2.0));  // between (1, 7) and (3, -3)
  CHECK(s.getValueAt(0, 3.0) == 30.0);
  CHECK(s.getValueAt(0, 3.0 + 1e-13) == 30.0);  // within the end tolerance

  std::array<double, 2> row{};
  s.getRowAt(2.5, row);
  CHECK(row[0] == doctest::Approx(25.0));
  CHECK(row[1] == doctest::Approx(-0.5));
  CHECK(s.getRowAt(0.0) == std::vector<double>{0.0, 0.0});
}

TEST_CASE("Storage interpolation throws outside the time range") {
  const Storage s = makeTable();
  std::string msg = errorOf<std::invalid_argument>([&] { (void)s.getValueAt(0, 3.5); });
  CHECK(contains(msg,
                 "Storage::getValueAt on 'table': time 3.5 is outside the table's range [0, 3]"));
  msg = errorOf<std::invalid_argument>([&] { (void)s.getValueAt(0, -1e-6); });
  CHECK(contains(msg, "outside the table's range"));
  msg = errorOf<std::invalid_argument>([&] { (void)s.getValueAt(0, NAN); });
  CHECK(contains(msg, "time nan is outside"));
  msg = errorOf<std::invalid_argument>([&] { (void)s.getValueAt(5, 1.0); });
  CHECK(contains(msg, "column index 5 is out of range"));
  std::array<double, 3> wrong{};
  msg = errorOf<std::invalid_argument>([&] { s.getRowAt(1.0, wrong); });
  CHECK(contains(msg, "output has 3 entries, expected 2"));
  const Storage empty({"a"}, "empty");
  msg = errorOf<std::invalid_argument>([&] { (void)empty.getValueAt(0, 0.0); });
  CHECK(contains(msg, "'empty': the table has no rows"));
}
