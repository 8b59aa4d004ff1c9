// The ParaView frames (dem/io/frames.hpp): the arrays of the particle and
// bond frames, and the names that their integer codes index.
#include "dem/io/config.hpp"
#include "dem/io/frames.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

using namespace dem;

namespace {
std::vector<std::string> names(const io::VtpData& d, const std::string& field)
{
    for (const auto& [n, v] : d.field_strings)
        if (n == field) return v;
    FAIL("no field " << field);
    return {};
}

bool has(const std::vector<io::VtkArray>& a, const std::string& name)
{
    return std::any_of(a.begin(), a.end(), [&](const io::VtkArray& x) { return x.name == name; });
}
}  // namespace

TEST_CASE("ParaView frames: their arrays, and the names behind material and bond_type", "[io]")
{
    Simulation s;
    io::load_case_text(R"(materials:
  steel: {density: 7800, shear_modulus: 7.8e10, poisson_ratio: 0.3}
  shell: {density: 2600, shear_modulus: 1.5e9, poisson_ratio: 0.28}
  flesh: {density: 1050, shear_modulus: 2.0e4, poisson_ratio: 0.48}
interactions:
  - {pair: [shell, shell], restitution: 0.22, static_friction: 0.41, rolling_friction: 0}
  - {pair: [shell, flesh], restitution: 0.08, static_friction: 0.65, rolling_friction: 0}
  - {pair: [flesh, flesh], restitution: 0.15, static_friction: 0.45, rolling_friction: 0}
bonds:
  formation_time: 0
  types:
    - {pair: [flesh, flesh], normal_stiffness: 1e12, shear_stiffness: 1e12, normal_strength: 1e7, shear_strength: 1e7}
    - {pair: [shell, flesh], normal_stiffness: 1e12, shear_stiffness: 1e12, normal_strength: 1e7, shear_strength: 1e7}
particles:
  blocks:
    - {material: shell, radius: 0.5e-3, spacing: 0.999e-3, origin: [0, 0, 0], counts: [2, 1, 1]}
    - {material: flesh, radius: 0.5e-3, spacing: 0.999e-3, origin: [0, 0.999e-3, 0], counts: [2, 1, 1]}
time: {step: 1e-8, end: 1e-7}
)", "frames.yaml", ".", s);
    s.initialise();
    s.step();
    const io::VtpData p = io::particle_frame(s);
    CHECK(p.points.size() == 4);
    CHECK(p.time == s.time());
    for (const char* a : {"id", "material", "region", "body", "radius", "velocity", "angular_velocity", "force",
                          "broken_bonds"})
        CHECK(has(p.point_data, a));
    // `material` indexes material_names, in the case file's order.
    CHECK(names(p, "material_names") == std::vector<std::string>{"steel", "shell", "flesh"});
    for (const auto& a : p.point_data)
        if (a.name == "material") CHECK(a.i32 == std::vector<std::int32_t>{1, 1, 2, 2});

    const io::VtpData b = io::bond_frame(s);
    REQUIRE(s.bonds.size() > 0);
    CHECK(b.lines.size() == s.bonds.size());
    for (const char* a : {"broken", "utilisation", "bond_type"}) CHECK(has(b.cell_data, a));
    const std::vector<std::string> bt = names(b, "bond_type_names");
    REQUIRE(static_cast<int>(bt.size()) == static_cast<int>(s.bond_types.size()));
    for (const auto& a : b.cell_data)
        if (a.name == "bond_type")
            for (std::size_t k = 0; k < a.i32.size(); ++k) CHECK(bt.at(a.i32[k]) == s.bond_types[s.bonds.type[k]].name);
}
