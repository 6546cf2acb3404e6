#include <catch2/catch.hpp>
TEST_CASE("placeholder", "[placeholder]") { REQUIRE(true); }
