// placeholder: to be written
#include <catch2/catch.hpp>
TEST_CASE("placeholder", "[.]") {}
