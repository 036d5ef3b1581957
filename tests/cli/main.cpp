// tests/cli: Catch2's main (kept apart: its implementation trips GCC 12's -Wmaybe-uninitialized
// inside <regex> under -O2 with the sanitizers, a known false positive).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
