// fieldstar/parse.hpp: the one parser of typed-in numbers and of "X,Y" cells.
#include <catch2/catch.hpp>

#include "fieldstar/parse.hpp"

#include <cmath>

using fieldstar::Cell;
using fieldstar::parseCellPair;
using fieldstar::parseStrictNumber;

TEST_CASE("parseStrictNumber takes the whole text as a number, nothing around it", "[parse]") {
  CHECK(parseStrictNumber("2") == 2.0);
  CHECK(parseStrictNumber("-0.5") == -0.5);
  CHECK(parseStrictNumber("1e3") == 1000.0);
  CHECK(parseStrictNumber("+7") == 7.0);
  const auto huge = parseStrictNumber("1e999");  // overflow: +inf, for the caller to refuse
  REQUIRE(huge);
  CHECK(std::isinf(*huge));
  for (const char* bad : {"", " 2", "\t2", "2 ", "2x", "x", "1,5", "--1", "0x"}) {
    INFO("'" << bad << "'");
    CHECK_FALSE(parseStrictNumber(bad));
  }
}

TEST_CASE("parseCellPair takes X,Y with whole numbers within the bound", "[parse]") {
  CHECK(parseCellPair("3,4") == Cell{3, 4});
  CHECK(parseCellPair("-3,+4") == Cell{-3, 4});
  CHECK(parseCellPair("1000000000,-1000000000") == Cell{1000000000, -1000000000});
  CHECK(parseCellPair("20,30", 25.0) == std::nullopt);
  for (const char* bad :
       {"", ",", "3", "3,", ",4", "3,4,5", "3 ,4", "3, 4", "3.0,4", "a,b", "-,4", "1000000001,0", "99999999999999999999,0"}) {
    INFO("'" << bad << "'");
    CHECK_FALSE(parseCellPair(bad));
  }
}
