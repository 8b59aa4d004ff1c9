// The measurement chain against closed forms: static gain, impulse
// preservation, the Butterworth -3 dB point and the damped oscillator's
// impulse response.
#include "../support.hpp"
#include "dem/experiments/measurement_chain.hpp"
#include "dem/io/yaml_node.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace dem::experiments;

TEST_CASE("Load cell: static gain 1 and the impulse is preserved", "[measurement]")
{
    MeasurementChain c;
    c.gauge.filter_order = 0;
    const double dt = 1e-6;
    // A slow constant load: the cell reads it.
    std::vector<double> F(200000, 3.0);
    auto m = apply_chain(c, 0, dt, F);
    CHECK(m.cell[F.size() - 1] == Approx(3.0).epsilon(1e-3));
    // A short pulse of impulse J: the area under the cell output is J.
    std::vector<double> pulse(500, 0.0);
    for (int i = 100; i < 300; ++i) pulse[i] = 500.0;  // 0.2 ms at 500 N: J = 0.1 N s
    m = apply_chain(c, 0, dt, pulse);
    double area = 0;
    for (double v : m.cell) area += v * dt;
    CHECK(area == Approx(0.1).epsilon(2e-3));
}

TEST_CASE("Load cell impulse response matches the damped oscillator", "[measurement]")
{
    MeasurementChain c;
    c.gauge.filter_order = 0;
    c.load_cell.natural_frequency = 500;
    c.load_cell.damping_ratio = 0.1;
    const double dt = 1e-7, J = 0.1, tp = 1e-5;  // pulse much shorter than 1/f_n
    std::vector<double> F(static_cast<std::size_t>(tp / dt), J / tp);
    const auto m = apply_chain(c, 0, dt, F);
    double peak = 0;
    for (double v : m.cell) peak = std::max(peak, v);
    // h(t) = J w/sqrt(1-z^2) e^{-z w t} sin(w_d t), peak at w_d t* = atan(sqrt(1-z^2)/z).
    const double w = 2 * M_PI * 500, z = 0.1, wd = w * std::sqrt(1 - z * z);
    const double ts = std::atan(std::sqrt(1 - z * z) / z) / wd;
    const double expect = J * w / std::sqrt(1 - z * z) * std::exp(-z * w * ts) * std::sin(wd * ts);
    CHECK(peak == Approx(expect).epsilon(0.01));
}

TEST_CASE("Butterworth filter: unit DC gain and -3 dB at the cutoff", "[measurement]")
{
    const double dt = 1e-5, fc = 100;
    for (int order : {1, 2, 3, 4}) {
        std::vector<double> x(100000);
        for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * M_PI * fc * i * dt);
        const auto y = butterworth_lowpass(x, dt, order, fc);
        double amp = 0;
        for (std::size_t i = x.size() / 2; i < x.size(); ++i) amp = std::max(amp, std::abs(y[i]));
        INFO("order " << order);
        CHECK(amp == Approx(1 / std::sqrt(2.0)).epsilon(0.01));
        const auto d = butterworth_lowpass(std::vector<double>(20000, 2.0), dt, order, fc);
        CHECK(d.back() == Approx(2.0).epsilon(1e-6));
    }
}

TEST_CASE("Gauge sampling and peak hold; bad parameters are refused", "[measurement]")
{
    MeasurementChain c;
    c.load_cell.enabled = false;
    c.gauge.filter_order = 0;
    c.gauge.sample_rate = 1000;
    std::vector<double> F(5000, 0.0);  // 5 ms at 1 us
    for (int i = 2000; i < 2600; ++i) F[i] = 10;  // between samples 2 and 3 ms? covers t = 2.0..2.6 ms
    auto m = apply_chain(c, 0, 1e-6, F);
    CHECK(m.peak_raw == 10);
    CHECK(m.peak_measured == Approx(10));  // the sample at 2 ms lands in the pulse
    c.gauge.phase = 0.7;                   // samples at 0.7, 1.7, 2.7 ms miss it
    m = apply_chain(c, 0, 1e-6, F);
    CHECK(m.peak_measured == Approx(0).margin(1e-12));
    c.gauge.phase = 1.5;
    CHECK_THROWS_WITH(apply_chain(c, 0, 1e-6, F), Catch::Contains("gauge.phase") && Catch::Contains("[0, 1)"));
}

TEST_CASE("A gauge filter at or above the sampling's Nyquist frequency is read with a warning", "[measurement]")
{
    // What read_chain prints on stderr for a `measurement` section.
    auto read = [](const std::string& yaml, MeasurementChain& c) {
        const dem::test::CerrCapture err;
        c = read_chain(dem::io::YamlNode::parse(yaml, "drop.yaml"));
        return err.str();
    };
    MeasurementChain c;
    CHECK(read("gauge: {filter_order: 2, cutoff: 100, sample_rate: 1000}\n", c).empty());
    CHECK(c.gauge.cutoff == 100);
    const std::string w = read("gauge: {filter_order: 2, cutoff: 900, sample_rate: 1000}\n", c);
    CHECK_THAT(w, Catch::Contains("drop.yaml:1") && Catch::Contains("gauge.cutoff 900 Hz is at or above the Nyquist "
                                                                     "frequency of gauge.sample_rate 1000 Hz (500 Hz)"));
    CHECK(c.gauge.cutoff == 900);  // read as given
    CHECK(read("gauge: {filter_order: 0, cutoff: 900, sample_rate: 1000}\n", c).empty());  // no filter: no word
}
