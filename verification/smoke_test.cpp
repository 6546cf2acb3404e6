#include <catch2/catch.hpp>
#include "reference/scene/scene.hpp"
TEST_CASE("default scene parses") { REQUIRE(granrad::default_scene().faces[0].size() == 41); }
