// The diagnosis core (diagnosis.hpp) on closed-form cases: signatures and
// sensitivities are fixed vectors, the data a known combination plus unit
// Gaussian noise, so every verdict has a known right answer.
#include "dem/study/diagnosis.hpp"
#include "dem/study/distributions.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace dem::study;

namespace {

// A design of 40 standardised records: 10 conditions (x in [-1, 1]) x 4
// observables, with smooth but distinct signature shapes.
constexpr int n_cond = 10, n_obs = 4, N = n_cond * n_obs;

Eigen::VectorXd shape(double a0, const double (&obs)[n_obs], double slope, double curve)
{
    Eigen::VectorXd v(N);
    for (int c = 0; c < n_cond; ++c) {
        const double x = -1 + 2.0 * c / (n_cond - 1);
        for (int o = 0; o < n_obs; ++o) v[c * n_obs + o] = obs[o] * (a0 + slope * x + curve * x * x);
    }
    return v;
}

struct Case {
    Eigen::MatrixXd J;
    std::vector<std::string> params{"stiffness", "restitution"};
    std::vector<Candidate> cands;
};

Case make_case()
{
    Case k;
    k.J.resize(N, 2);
    k.J.col(0) = shape(1, {8, 0, -6, 1}, 0.2, 0);   // stiffness: peak up, duration down
    k.J.col(1) = shape(1, {1, 5, 0, 7}, 0.1, 0);    // restitution: impulse and rebound
    k.cands.push_back({"chain", shape(1, {-9, 0, 0, 0}, -0.5, 0.3), 0, 10});        // peak only, height-dependent
    k.cands.push_back({"drag", shape(0.2, {-1, -1, 0.3, -2}, 1.0, 0.5), 0, 10});     // grows with height
    k.cands.push_back({"damping", shape(1, {0, -1, 3, -8}, -0.3, 0.8), 0, 10});      // rebound mostly
    k.cands.push_back({"compliance", shape(1, {-6, 0, 1, 4}, 0.4, 0), 0, 10});    // peak down, rebound up
    k.cands.push_back({"scatter", shape(0.5, {0.05, 0, 0, 0}, 0, 1), 0, 10});        // nearly nothing
    return k;
}

Eigen::VectorXd noise(std::uint64_t seed)
{
    std::mt19937_64 g(seed);
    std::normal_distribution<double> z(0, 1);
    Eigen::VectorXd v(N);
    for (int i = 0; i < N; ++i) v[i] = z(g);
    return v;
}

// Largest |cos| between two candidates' signatures once the parameters are
// projected out: the fixture's premise is that the four hidden-effect
// candidates differ ('scatter', which cannot move the data by even 2 sigma,
// is left out).
double max_projected_cosine(const Case& k)
{
    const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(k.J).householderQ() * Eigen::MatrixXd::Identity(N, 2);
    double worst = 0;
    for (std::size_t a = 0; a < 4; ++a)
        for (std::size_t b = a + 1; b < 4; ++b) {
            const Eigen::VectorXd pa = k.cands[a].signature - Q * (Q.transpose() * k.cands[a].signature);
            const Eigen::VectorXd pb = k.cands[b].signature - Q * (Q.transpose() * k.cands[b].signature);
            worst = std::max(worst, std::abs(pa.dot(pb)) / (pa.norm() * pb.norm()));
        }
    return worst;
}

}  // namespace

TEST_CASE("the fixture's candidates are distinct after recalibration", "[study][diagnosis]")
{
    CHECK(max_projected_cosine(make_case()) < 0.8);
}

TEST_CASE("chi-square upper tail matches printed quantiles", "[study][diagnosis]")
{
    CHECK(chi2_upper_p(18.307, 10) == Approx(0.05).margin(2e-5));
    CHECK(chi2_upper_p(6.635, 1) == Approx(0.01).margin(2e-5));
    CHECK(chi2_upper_p(3.841, 1) == Approx(0.05).margin(2e-5));
    CHECK(chi2_upper_p(63.691, 40) == Approx(0.01).margin(2e-5));
    CHECK(chi2_upper_p(0, 3) == 1);
    // 2 dof: exact exp(-x/2).
    CHECK(chi2_upper_p(5.0, 2) == Approx(std::exp(-2.5)).epsilon(1e-12));
}

TEST_CASE("uncertainty from a range and the replicate variance factor", "[study][diagnosis]")
{
    // n = 10: d2 = 3.078.
    CHECK(uncertainty_from_range(2.6, 10) == Approx(2.6 / (3.078 * std::sqrt(10.0))));
    CHECK(replicate_variance_factor(10) == Approx(9.0 / 7.0));
    CHECK_THROWS(uncertainty_from_range(1, 1));
}

TEST_CASE("each hidden effect is found, with its strength inside the interval", "[study][diagnosis]")
{
    const Case k = make_case();
    const double truth[] = {0.8, 2.5, 0.6, 0.9};  // each 10-20 sigma after recalibration
    int covered = 0;
    for (int h = 0; h < 4; ++h) {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            // Truth: the effect plus a parameter offset the recalibration must remove.
            const Eigen::VectorXd r = truth[h] * k.cands[static_cast<std::size_t>(h)].signature + 0.7 * k.J.col(0) + noise(seed + 100 * static_cast<std::uint64_t>(h));
            const Diagnosis d = diagnose(r, k.J, k.params, k.cands);
            INFO("hidden " << k.cands[static_cast<std::size_t>(h)].name << " seed " << seed);
            CHECK(d.p_recalibrated < 0.01);
            CHECK(d.verdict == Verdict::explained);
            REQUIRE(d.ranked[0].name == k.cands[static_cast<std::size_t>(h)].name);
            CHECK(d.ranked[0].inclusion >= 0.8);
            for (std::size_t j = 1; j < d.ranked.size(); ++j) {
                INFO("candidate " << d.ranked[j].name);
                CHECK(d.ranked[j].inclusion <= 0.2);
            }
            CHECK(d.ranked[0].strength > 0);
            covered += (d.ranked[0].lo <= truth[h] && d.ranked[0].hi >= truth[h]) ? 1 : 0;
            CHECK(d.recalibration_with_selected[0] == Approx(0.7).margin(0.2));
        }
    }
    // 95 % intervals: 12 cases, at least 10 covered (probability 0.98).
    CHECK(covered >= 10);
}

TEST_CASE("the 95 % strength interval covers the truth at its nominal rate", "[study][diagnosis]")
{
    const Case k = make_case();
    int covered = 0, n = 0;
    for (std::uint64_t seed = 100; seed < 180; ++seed) {
        const Eigen::VectorXd r = 1.0 * k.cands[1].signature + 0.3 * k.J.col(1) + noise(seed);
        DiagnosisOptions o;
        o.bootstrap = 50;
        const Diagnosis d = diagnose(r, k.J, k.params, k.cands, o);
        for (const auto& c : d.ranked)
            if (c.name == "drag") {
                ++n;
                covered += (c.lo <= 1.0 && c.hi >= 1.0) ? 1 : 0;
            }
    }
    REQUIRE(n == 80);
    // Binomial(80, 0.95): at least 70 covered with probability > 0.99.
    CHECK(covered >= 70);
}

TEST_CASE("null case: no hidden effect, nothing is claimed", "[study][diagnosis]")
{
    const Case k = make_case();
    int claims = 0;
    for (std::uint64_t seed = 11; seed < 21; ++seed) {
        const Diagnosis d = diagnose(noise(seed), k.J, k.params, k.cands);
        if (d.verdict == Verdict::explained) ++claims;
        CHECK(d.verdict != Verdict::explained);
    }
    CHECK(claims == 0);
}

TEST_CASE("omission: the true effect is not in the library, the answer is unexplained", "[study][diagnosis]")
{
    Case k = make_case();
    const Candidate truth = k.cands[1];  // drag
    k.cands.erase(k.cands.begin() + 1);
    for (std::uint64_t seed : {4u, 5u, 6u}) {
        const Eigen::VectorXd r = 2.0 * truth.signature + noise(seed);
        const Diagnosis d = diagnose(r, k.J, k.params, k.cands);
        CHECK(d.verdict == Verdict::unexplained);
    }
}

TEST_CASE("confounding: an effect a parameter can absorb is reported as confounded", "[study][diagnosis]")
{
    Case k = make_case();
    // 'gain' looks exactly like a change of the stiffness parameter.
    k.cands.push_back({"gain", -1.0 * k.J.col(0), 0, 10});
    const Eigen::VectorXd r = 0.5 * k.cands.back().signature + noise(7);
    const Diagnosis d = diagnose(r, k.J, k.params, k.cands);
    CHECK(d.p_baseline < 0.01);
    CHECK(d.verdict == Verdict::confounded);
    REQUIRE(d.confounded.size() >= 1);
    CHECK(std::find(d.confounded.begin(), d.confounded.end(), "gain~stiffness") != d.confounded.end());
    for (const auto& c : d.ranked)
        if (c.name == "gain") CHECK(c.identifiability < 1e-6);
}

TEST_CASE("diagnose rejects inconsistent input", "[study][diagnosis]")
{
    const Case k = make_case();
    CHECK_THROWS_AS(diagnose(Eigen::VectorXd::Zero(3), k.J, k.params, k.cands), std::invalid_argument);
    CHECK_THROWS_AS(diagnose(noise(1), k.J, {"one"}, k.cands), std::invalid_argument);
}
