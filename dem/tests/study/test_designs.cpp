// Design generators: run counts, levels, orthogonality, rank, resolution.
#include "dem/study/design.hpp"
#include "dem/study/design_check.hpp"
#include "dem/study/factor.hpp"
#include "dem/study/model_fit.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace dem::study;

namespace {
std::vector<std::string> xnames(std::size_t k)
{
    std::vector<std::string> n;
    for (std::size_t j = 0; j < k; ++j) n.push_back("X" + std::to_string(j + 1));
    return n;
}
}  // namespace

TEST_CASE("Plackett-Burman designs are orthogonal two-level designs", "[study][design]")
{
    for (int N : {12, 20, 24}) {
        const Design d = plackett_burman(N, N - 1);
        REQUIRE(d.coded.size() == std::size_t(N));
        CHECK(check_two_level(d.coded, {}, xnames(N - 1)).ok());
        for (double v : d.coded.back()) CHECK(v == -1);
        const Design s = plackett_burman(N, 5);
        CHECK(s.coded[0].size() == 5);
        CHECK(s.unused[0].size() == std::size_t(N - 6));
    }
    CHECK_THROWS_WITH(plackett_burman(16, 3), Catch::Contains("12, 20 or 24"));
    CHECK_THROWS_WITH(plackett_burman(12, 12), Catch::Contains("1 to 11 factors"));
}

TEST_CASE("Full and fractional factorials", "[study][design]")
{
    const Design f = full_factorial(3);
    REQUIRE(f.coded.size() == 8);
    CHECK(f.coded[1] == std::vector<double>{1, -1, -1});  // Yates order, A fastest
    const Design h = fractional_factorial(5, {"D=AB", "E=-AC"});
    REQUIRE(h.coded.size() == 8);
    CHECK(h.resolution == 3);
    CHECK(h.defining_relation == "I = ABD = ACE = BCDE");
    for (const auto& r : h.coded) {
        CHECK(r[3] == r[0] * r[1]);
        CHECK(r[4] == -r[0] * r[2]);
    }
    const Design r4 = fractional_factorial(4, {"D=ABC"});
    CHECK(r4.resolution == 4);
    CHECK(check_two_level(r4.coded, {}, xnames(4)).ok());
    CHECK_THROWS_WITH(fractional_factorial(4, {"D=ABD"}), Catch::Contains("'D' is not a base factor"));
    CHECK_THROWS_WITH(fractional_factorial(4, {"E=ABC"}), Catch::Contains("expected the form D="));
}

TEST_CASE("Box-Behnken designs for 3 to 7 factors", "[study][design]")
{
    const std::size_t runs[] = {12, 24, 40, 48, 56};
    for (int k = 3; k <= 7; ++k) {
        const Design d = box_behnken(k, 3);
        CHECK(d.coded.size() == runs[k - 3] + 3);
        // Three levels per factor, balanced, and the full quadratic is estimable.
        for (int j = 0; j < k; ++j) {
            std::set<double> lv;
            double s = 0;
            for (const auto& r : d.coded) {
                lv.insert(r[j]);
                s += r[j];
            }
            CHECK(lv == std::set<double>{-1, 0, 1});
            CHECK(s == 0);
        }
        CHECK(aliased_terms(d.coded, quadratic_terms(k), xnames(k)).empty());
        CHECK(check_against(d.coded, d, 3, {}, xnames(k)).ok());
        // No point has more than 3 factors away from 0, none is a corner.
        for (const auto& r : d.coded) {
            int nz = 0;
            for (double v : r) nz += v != 0;
            CHECK(nz <= 3);
        }
    }
    CHECK_THROWS(box_behnken(2, 1));
    CHECK_THROWS(box_behnken(8, 1));
}

TEST_CASE("Central composite designs", "[study][design]")
{
    const Design r = central_composite(3, CcdType::rotatable, 6);
    CHECK(r.coded.size() == 8 + 6 + 6);
    CHECK(r.alpha == Approx(std::pow(8.0, 0.25)));
    CHECK(r.coded[8][0] == Approx(-1.6818).margin(1e-4));
    const Design f = central_composite(4, CcdType::face_centred, 2);
    CHECK(f.coded.size() == 16 + 8 + 2);
    CHECK(f.alpha == 1);
    CHECK(aliased_terms(f.coded, quadratic_terms(4), xnames(4)).empty());
}

TEST_CASE("Factor coding, linear and log", "[study][design]")
{
    Factor x{"X1", "k", 1e11, 4.6e11, Coding::linear, ""};
    CHECK(x.to_coded(1e11) == Approx(-1));
    CHECK(x.to_coded(2.8e11) == Approx(0));
    CHECK(x.to_actual(1) == Approx(4.6e11));
    Factor l{"X5", "k", 1e11, 9e12, Coding::log, ""};
    CHECK(l.to_actual(0) == Approx(std::sqrt(1e11 * 9e12)));
    CHECK(l.to_coded(9e12) == Approx(1));
    Factor bad{"B", "k", 2, 1, Coding::linear, ""};
    CHECK_THROWS_WITH(bad.check(), Catch::Contains("factor 'B'"));
}
