// Writing the version-1 format: the exact header, full-precision round trips,
// the refusal to overwrite, and the checks made before any file is touched.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/Storage.h"
#include "io/StorageWriter.h"
#include "tests/io/StorageTestFiles.h"

using sinew::Storage;
using sinew::WriteMode;
using namespace sinew::test;

namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Equality at full precision: same labels, flag and name, bit-identical numbers.
void checkIdentical(const Storage& a, const Storage& b) {
  CHECK(a.getName() == b.getName());
  CHECK(a.isInDegrees() == b.isInDegrees());
  CHECK(a.getColumnLabels() == b.getColumnLabels());
  REQUIRE(a.getNumRows() == b.getNumRows());
  for (std::size_t i = 0; i < a.getTimes().size(); ++i)
    CHECK(sameBits(a.getTimes()[i], b.getTimes()[i]));
  REQUIRE(a.getData().size() == b.getData().size());
  for (std::size_t i = 0; i < a.getData().size(); ++i) {
    CAPTURE(i);
    CHECK(sameBits(a.getData()[i], b.getData()[i]));
  }
}

}  // namespace

TEST_CASE("Storage writes the version-1 header OpenSim 4.5 reads") {
  Storage s({"/jointset/j/q/value", "/jointset/j/q/speed"}, "run_states");
  s.appendRow(0.0, std::array{0.1, -2.5});
  s.appendRow(0.5, std::array{1.0 / 3.0, 1e-300});
  s.setInDegrees(true);
  TempDir dir;
  const auto p = dir.path() / "out.sto";
  s.write(p);
  const std::vector<std::string> lines = fileLines(p);
  REQUIRE(lines.size() == 9);
  CHECK(lines[0] == "run_states");
  CHECK(lines[1] == "version=1");
  CHECK(lines[2] == "nRows=2");
  CHECK(lines[3] == "nColumns=3");
  CHECK(lines[4] == "inDegrees=yes");
  CHECK(lines[5] == "endheader");
  CHECK(lines[6] == "time\t/jointset/j/q/value\t/jointset/j/q/speed");
  CHECK(lines[7] == "0\t0.10000000000000001\t-2.5");
  CHECK(lines[8] == "0.5\t0.33333333333333331\t1e-300");
  CHECK(fileText(p).find('\r') == std::string::npos);

  Storage unnamed({"a"});
  const std::string text = sinew::formatStorage(unnamed);
  CHECK(text == "Storage\nversion=1\nnRows=0\nnColumns=2\ninDegrees=no\nendheader\ntime\ta\n");
}

TEST_CASE("Storage write then read gives the same table at full precision") {
  const double tiny = std::numeric_limits<double>::denorm_min();
  Storage s({"a", "b", "c"}, "roundtrip");
  s.appendRow(-2e-7, std::array{0.1, 1.0 / 3.0, std::numbers::pi});
  s.appendRow(0.0, std::array{-0.0, tiny, std::numeric_limits<double>::max()});
  s.appendRow(0.1 + 0.2,
              std::array{-1.2345678901234567e-200, 6.02214076e23, std::nextafter(1.0, 2.0)});
  s.appendRow(1e6 / 3.0, std::array{HUGE_VAL, -HUGE_VAL, 42.0});
  TempDir dir;
  for (bool degrees : {false, true}) {
    s.setInDegrees(degrees);
    const auto p = dir.path() / (degrees ? "deg.mot" : "rad.sto");
    s.write(p);
    checkIdentical(s, Storage::read(p));
  }
}

TEST_CASE("Storage round trip of a real 4.x file keeps every value") {
  const Storage original = Storage::read(storageData("arm26_exc0.5_acc1e-5_states.sto"));
  TempDir dir;
  const auto p = dir.path() / "copy.sto";
  original.write(p);
  checkIdentical(original, Storage::read(p));

  const Storage legacy = Storage::read(storageData("arm26_InverseKinematics.mot"));
  const auto q = dir.path() / "copy.mot";
  legacy.write(q);
  checkIdentical(legacy, Storage::read(q));
}

TEST_CASE("Storage write refuses to overwrite unless asked") {
  TempDir dir;
  const auto p = dir.write("existing.sto", "keep me\n");
  Storage s({"a"}, "new");
  s.appendRow(0.0, std::array{1.0});
  const std::string msg = errorOf<std::runtime_error>([&] { s.write(p); });
  CHECK(contains(msg, p.string() + ": the file already exists and was not overwritten"));
  CHECK(contains(msg, "WriteMode::Overwrite"));
  CHECK(fileText(p) == "keep me\n");

  s.write(p, WriteMode::Overwrite);
  CHECK(Storage::read(p).getName() == "new");
}

TEST_CASE("Storage write checks labels, name and path before writing") {
  TempDir dir;
  const auto p = dir.path() / "bad.sto";
  Storage spaced({"ok", "two words"}, "n");
  std::string msg = errorOf<std::invalid_argument>([&] { spaced.write(p); });
  CHECK(contains(msg, "column 1 label 'two words' is empty or contains whitespace"));
  Storage blank({""}, "n");
  msg = errorOf<std::invalid_argument>([&] { blank.write(p); });
  CHECK(contains(msg, "column 0 label '' is empty"));
  Storage badName({"a"}, "two\nlines");
  msg = errorOf<std::invalid_argument>([&] { badName.write(p); });
  CHECK(contains(msg, "contains a line break or '='"));
  CHECK_FALSE(std::filesystem::exists(p));

  const auto nowhere = dir.path() / "no_such_folder" / "x.sto";
  msg = errorOf<std::runtime_error>([&] { Storage({"a"}, "n").write(nowhere); });
  CHECK(contains(msg, nowhere.string() + ": cannot open the file for writing"));
}
