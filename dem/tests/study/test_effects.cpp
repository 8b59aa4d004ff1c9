// The registry of physical effects (dem/effects/effect.hpp): every effect is
// complete, strength 0 is never applied, and each one edits the drop input
// (or the chain) the way its header comment says.
#include "dem/effects/effect.hpp"

#include "dem/core/types.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

using namespace dem;

namespace {
const char* physics_yaml = R"(
materials: {shell: {density: 2600}, flesh: {density: 1050}, stainless_steel: {density: 7800}}
interactions:
  - {pair: [shell, stainless_steel], restitution: 0.28, static_friction: 0.62, rolling_friction: 0.16}
  - {pair: [flesh, stainless_steel], restitution: 0.10, static_friction: 0.35, rolling_friction: 0.20}
  - {pair: [shell, shell], restitution: 0.22, static_friction: 0.41, rolling_friction: 0.23}
bonds:
  types:
    - {pair: [shell, shell], normal_stiffness: 4.55e12}
    - {pair: [shell, flesh], normal_stiffness: 1.48e13, damping_ratio: 0.1}
)";
}

TEST_CASE("the effect registry holds the issue's effects, each complete", "[effects]")
{
    const std::set<std::string> required = {"measurement_chain", "rolling_resistance", "bond_damping",
                                            "bond_strength_scatter", "rate_dependent_strength", "size_mass_scatter",
                                            "orientation_scatter", "air_drag", "plate_compliance"};
    std::set<std::string> names;
    for (const auto& e : effects::registry()) {
        INFO(e.name);
        names.insert(e.name);
        CHECK(!e.description.empty());
        CHECK(!e.strength_unit.empty());
        CHECK(!e.observables.empty());
        CHECK(e.reference_strength > 0);
        CHECK(e.reference_strength <= e.max_strength);
        CHECK(e.population >= 1);
        if (e.kind == effects::Kind::measurement) CHECK(e.edit_chain != nullptr);
        else CHECK(e.edit_drop != nullptr);
        if (e.kind == effects::Kind::specimen) CHECK(e.population > 1);
    }
    for (const auto& r : required) CHECK(names.count(r) == 1);
    CHECK(names.size() == effects::registry().size());  // unique names
    CHECK_THROWS_AS(effects::find("gremlins"), InputError);
    CHECK_THROWS_AS(effects::check_strength(effects::find("air_drag"), -0.1, "test"), InputError);
    CHECK_THROWS_AS(effects::check_strength(effects::find("air_drag"), 99, "test"), InputError);
}

TEST_CASE("process effects add to the model's values", "[effects]")
{
    const YAML::Node physics = YAML::Load(physics_yaml);
    YAML::Node drop = YAML::Load("{height: 1.3}");
    effects::find("bond_damping").edit_drop(drop, physics, 0.2, 0);
    CHECK(drop["physics"]["bonds"]["shell-shell"]["damping_ratio"].as<double>() == Approx(0.2));
    CHECK(drop["physics"]["bonds"]["shell-flesh"]["damping_ratio"].as<double>() == Approx(0.3));
    effects::find("rolling_resistance").edit_drop(drop, physics, 0.1, 0);
    CHECK(drop["physics"]["interactions"]["shell-stainless_steel"]["rolling_friction"].as<double>() == Approx(0.26));
    CHECK(drop["physics"]["interactions"]["flesh-stainless_steel"]["rolling_friction"].as<double>() == Approx(0.30));
    CHECK(!drop["physics"]["interactions"]["shell-shell"]);  // not a plate pair
    effects::find("air_drag").edit_drop(drop, physics, 0.8, 0);
    CHECK(drop["air_drag"]["drag_coefficient"].as<double>() == 0.8);
    effects::find("plate_compliance").edit_drop(drop, physics, 0.5, 0);
    CHECK(drop["plate"]["support"]["stiffness"].as<double>() == Approx(2e6));
    effects::find("bond_strength_scatter").edit_drop(drop, physics, 0.25, 0);
    CHECK(drop["physics"]["bonds"]["shell-shell"]["strength_weibull_modulus"].as<double>() == Approx(4));
    CHECK(drop["height"].as<double>() == 1.3);  // untouched
}

TEST_CASE("specimen effects make a population with the right moments", "[effects]")
{
    const YAML::Node physics = YAML::Load(physics_yaml);
    const auto& size = effects::find("size_mass_scatter");
    double m1 = 0, m2 = 0;
    for (int i = 0; i < size.population; ++i) {
        YAML::Node d = YAML::Load("{}");
        size.edit_drop(d, physics, 0.1, i);
        const double l = std::log(d["specimen"]["size_scale"].as<double>());
        m1 += l / size.population;
        m2 += l * l / size.population;
    }
    CHECK(m1 == Approx(0).margin(1e-15));
    CHECK(std::sqrt(m2) == Approx(0.1));  // the standard deviation of ln L
    const auto& ori = effects::find("orientation_scatter");
    double cx = 0, cy = 0, rms = 0;
    for (int i = 0; i < ori.population; ++i) {
        YAML::Node d = YAML::Load("{}");
        ori.edit_drop(d, physics, 10, i);
        const double a = d["tilt"]["angle"].as<double>(), az = d["tilt"]["azimuth"].as<double>() * 3.14159265358979 / 180;
        cx += a * std::cos(az);
        cy += a * std::sin(az);
        rms += a * a / ori.population;
    }
    CHECK(cx == Approx(0).margin(1e-9));
    CHECK(cy == Approx(0).margin(1e-9));
    CHECK(std::sqrt(rms) == Approx(10));
}

TEST_CASE("the measurement effect sets the load cell's response time", "[effects]")
{
    experiments::MeasurementChain c;
    effects::find("measurement_chain").edit_chain(c, 0.05);
    CHECK(c.load_cell.enabled);
    CHECK(1 / (2 * 3.14159265358979323846 * c.load_cell.natural_frequency) == Approx(0.05e-3));
}
