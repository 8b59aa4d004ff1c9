// The ABI stamp that a program built outside CMake checks libclamdem against.
#include "dem/core/abi.hpp"
#include "dem/core/abi_stamp.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <stdexcept>
#include <string>

TEST_CASE("ABI stamp: the library's equals the headers', and another one is refused", "[core][abi]")
{
    const std::string stamp = dem::abi_stamp();
    CHECK(stamp == CLAMDEM_ABI_STAMP);
    REQUIRE(stamp.size() == 16);
    CHECK(stamp.find_first_not_of("0123456789abcdef") == std::string::npos);
    CHECK_NOTHROW(dem::check_abi(CLAMDEM_ABI_STAMP, "test"));
    std::string other = stamp;
    other[0] = other[0] == '0' ? '1' : '0';
    CHECK_THROWS_WITH(dem::check_abi(other.c_str(), "libtest"),
                      Catch::StartsWith("libtest was compiled against other dem/ headers (ABI stamp " + other + ")") &&
                          Catch::Contains("(ABI stamp " + other + ")") && Catch::Contains("(ABI stamp " + stamp + ")") &&
                          Catch::Contains("./Allwmake"));
    CHECK_THROWS_AS(dem::check_abi(nullptr, "test"), std::runtime_error);
}
