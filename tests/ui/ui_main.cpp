// fieldstar UI tests: Catch2's main (the tests are the ui_*.cpp beside it).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
