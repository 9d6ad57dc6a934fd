// The test runner's entry point (doctest). Each TEST_CASE is registered with ctest separately.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
