#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "io/osim/OsimDiagnostics.h"
#include "io/osim/XmlValues.h"

using namespace sinew::io;

TEST_CASE("XmlValues: every spelling of infinity in OpenSim files reads as infinite") {
  const double inf = std::numeric_limits<double>::infinity();
  for (const char* s : {"Inf", "inf", "infinity", "+Inf", "INF"}) CHECK(tryParseDouble(s) == inf);
  for (const char* s : {"-Inf", "-infinity", "-INFINITY"}) CHECK(tryParseDouble(s) == -inf);
  CHECK(tryParseDouble("1e-3") == doctest::Approx(1e-3));
  CHECK(tryParseDouble("+2.5") == 2.5);
  CHECK_FALSE(tryParseDouble("1.0.0"));
  CHECK_FALSE(tryParseDouble(""));
  CHECK(formatDouble(inf) == "Inf");
  CHECK(formatDouble(-inf) == "-Inf");
  CHECK(tryParseDouble(formatDouble(0.1 + 0.2)) == 0.1 + 0.2);  // shortest round trip
}

TEST_CASE("XmlValues: NaN is rejected with a message naming the file, line and element") {
  CHECK_FALSE(tryParseDouble("nan"));
  CHECK_FALSE(tryParseDouble("-NaN"));
  const XmlElement e("mass", 12, "NaN");
  try {
    readDouble(e, {"m.osim", "Body 'b'"});
    FAIL("expected OsimError");
  } catch (const OsimError& error) {
    const std::string m = error.what();
    CHECK(m.find("m.osim, line 12, Body 'b', <mass>") == 0);
    CHECK(m.find("NaN") != std::string::npos);
    CHECK(error.line() == 12);
  }
}

TEST_CASE("XmlValues: whitespace lists with padding, counts checked with a message") {
  std::vector<double> v;
  CHECK(tryParseDoubleList("  -0.05  \t 1e2\n Inf ", v));
  REQUIRE(v.size() == 3);
  CHECK(v[0] == -0.05);
  CHECK(v[1] == 100);
  CHECK(std::isinf(v[2]));
  CHECK_FALSE(tryParseDoubleList("1 x 2", v));
  const XmlElement range("range", 7, " -1 ");
  CHECK_THROWS_WITH_AS(readDoubleList(range, {"f.osim", "Coordinate 'q'"}, 2),
                       doctest::Contains("got 1 numbers, expected 2"), OsimError);
  const XmlElement bad("location", 8, "0 abc 0");
  CHECK_THROWS_WITH_AS(readDoubleList(bad, {"f.osim", ""}), doctest::Contains("value 2 is 'abc'"),
                       OsimError);
  CHECK(splitTokens("  a b\tc ") == std::vector<std::string>{"a", "b", "c"});
}

TEST_CASE("XmlValues: booleans true/false in any case, anything else named") {
  CHECK(tryParseBool("true") == true);
  CHECK(tryParseBool("FALSE") == false);
  CHECK_FALSE(tryParseBool("yes"));
  const XmlElement e("locked", 3, "maybe");
  CHECK_THROWS_WITH_AS(readBool(e, {"f.osim", ""}), doctest::Contains("expected true or false"),
                       OsimError);
  CHECK(tryParseInteger("42") == 42);
  CHECK_FALSE(tryParseInteger("4.2"));
}
