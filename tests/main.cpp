// The doctest runner shared by Sinew's test executables; the tests themselves
// live in tests/<area>/ and tests/oracle/.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
