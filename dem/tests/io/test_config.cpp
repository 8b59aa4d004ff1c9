// Bad input in a case file gets an error naming the file, line and key.
#include "dem/io/config.hpp"
#include "dem/io/yaml_node.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

using namespace dem;

namespace {

const char* good = R"(materials:
  shell: {density: 2600, shear_modulus: 1.5e9, poisson_ratio: 0.28}
  steel: {density: 7800, shear_modulus: 7.8e10, poisson_ratio: 0.3}
interactions:
  - {pair: [shell, shell], restitution: 0.22, static_friction: 0.41, rolling_friction: 0.23}
  - {pair: [shell, steel], restitution: 0.28, static_friction: 0.62, rolling_friction: 0.16}
particles:
  blocks:
    - {material: shell, radius: 0.6e-3, spacing: 1.2e-3, origin: [0, 0, 1e-3], counts: [2, 2, 2]}
walls:
  - {name: plate, type: plane, material: steel, point: [0, 0, 0], normal: [0, 0, 1]}
time: {step: 1.0e-7, end: 1.0e-5}
)";

std::filesystem::path write(const std::string& text)
{
    static int n = 0;
    const auto p = std::filesystem::temp_directory_path() / ("clamdem_cfg_" + std::to_string(++n) + ".yaml");
    std::ofstream(p) << text;
    return p;
}

std::string replace(std::string s, const std::string& a, const std::string& b)
{
    const auto k = s.find(a);
    REQUIRE(k != std::string::npos);
    return s.replace(k, a.size(), b);
}

}  // namespace

TEST_CASE("A valid case file loads and runs", "[io][config]")
{
    Simulation s;
    const auto rs = io::load_case(write(good), s);
    CHECK(s.particles.size() == 8);
    CHECK(rs.end_time == 1e-5);
    CHECK(rs.resolved_yaml.find("safety_factor: 0.5") != std::string::npos);  // defaults recorded
    s.initialise();
    for (int k = 0; k < 10; ++k) s.step();
    CHECK(s.time() == Approx(1e-6));
}

TEST_CASE("Bad case files give errors with file, line and key", "[io][config]")
{
    auto err = [](const std::string& text) {
        Simulation s;
        const auto p = write(text);
        try {
            io::load_case(p, s);
            s.initialise();
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    SECTION("malformed YAML")
    {
        const auto m = err(replace(good, "counts: [2, 2, 2]}", "counts: [2, 2, 2]"));
        CHECK_THAT(m, Catch::Contains("clamdem_cfg_") && Catch::Contains("YAML syntax error"));
    }
    SECTION("unknown key, with the valid keys listed")
    {
        const auto m = err(replace(good, "density: 2600", "densty: 2600"));
        CHECK_THAT(m, Catch::Contains(":2:") && Catch::Contains("materials.shell.densty")
                          && Catch::Contains("valid keys: density, shear_modulus, poisson_ratio"));
    }
    SECTION("missing material")
    {
        const auto m = err(replace(good, "material: steel, point", "material: iron, point"));
        CHECK_THAT(m, Catch::Contains(":11:") && Catch::Contains("unknown material 'iron'")
                          && Catch::Contains("shell, steel"));
    }
    SECTION("negative radius")
    {
        const auto m = err(replace(good, "radius: 0.6e-3", "radius: -0.6e-3"));
        CHECK_THAT(m, Catch::Contains(":9:") && Catch::Contains("radius") && Catch::Contains("outside the accepted range"));
    }
    SECTION("a time step too large")
    {
        const auto m = err(replace(good, "step: 1.0e-7", "step: 1.0e-5"));
        CHECK_THAT(m, Catch::Contains("clamdem_cfg_") && Catch::Contains(":12: time.step = 1e-05 s exceeds")
                          && Catch::Contains("Rayleigh") && Catch::Contains("material 'shell'"));
    }
    SECTION("missing required key")
    {
        const auto m = err(replace(good, "restitution: 0.22, ", ""));
        CHECK_THAT(m, Catch::Contains(":5:") && Catch::Contains("missing required key 'restitution'"));
    }
    SECTION("a key given twice, also in a map of free names")
    {
        const auto m = err(replace(good, "density: 2600", "density: 2600, density: 2700"));
        CHECK_THAT(m, Catch::Contains(":2:") && Catch::Contains("materials.shell.density: key 'density' is given twice"));
        const auto r = err(replace(good, "time: {step: 1.0e-7, end: 1.0e-5}", "time: {step: 1.0e-7, end: 1.0e-5}\ncontact: {rolling_coeffs: {a: 1, a: 2}}"));
        CHECK_THAT(r, Catch::Contains(":13:") && Catch::Contains("contact.rolling_coeffs.a: key 'a' is given twice"));
    }
    SECTION("a material defined twice")
    {
        const auto m = err(replace(good, "  steel:", "  shell: {density: 1, shear_modulus: 1, poisson_ratio: 0.3}\n  steel:"));
        CHECK_THAT(m, Catch::Contains(":3:") && Catch::Contains("materials.shell: key 'shell' is given twice"));
    }
    SECTION("a list that is not a list")
    {
        const auto m = err(replace(good, "walls:\n  - {name: plate, type: plane, material: steel, point: [0, 0, 0], normal: [0, 0, 1]}",
                                   "walls: 3"));
        CHECK_THAT(m, Catch::Contains(":10:") && Catch::Contains("walls: expected a list of walls"));
        const auto d = err(replace(good, "  - {name: plate, type: plane, material: steel, point: [0, 0, 0], normal: [0, 0, 1]}",
                                   "  - {name: plate, type: plane, material: steel, point: [0, 0, 0], normal: [0, 0, 1]}\n"
                                   "  - {name: plate, type: plane, material: steel, point: [0, 0, 1], normal: [0, 0, -1]}"));
        CHECK_THAT(d, Catch::Contains(":12: walls[1].name: the wall name 'plate' is given twice (also at ")
                          && Catch::Contains(":11: walls[0].name)"));
        const auto b = err(replace(good, "  blocks:\n    - {material: shell, radius: 0.6e-3, spacing: 1.2e-3, origin: [0, 0, 1e-3], counts: [2, 2, 2]}",
                                   "  blocks: 5"));
        CHECK_THAT(b, Catch::Contains(":8:") && Catch::Contains("particles.blocks: expected a list of blocks"));
    }
    SECTION("counts that are not whole numbers >= 1, and no particles")
    {
        const auto m = err(replace(good, "counts: [2, 2, 2]", "counts: [2, 2, 1.5]"));
        CHECK_THAT(m, Catch::Contains(":9:") && Catch::Contains("particles.blocks[0].counts[2]: expected a whole number"));
        const auto z = err(replace(good, "counts: [2, 2, 2]", "counts: [2, 0, 2]"));
        CHECK_THAT(z, Catch::Contains("counts[1]: value 0 is outside the accepted range [1, 1e+06]"));
        const auto e = err(replace(good, "  blocks:\n    - {material: shell, radius: 0.6e-3, spacing: 1.2e-3, origin: [0, 0, 1e-3], counts: [2, 2, 2]}",
                                   "  blocks: []"));
        CHECK_THAT(e, Catch::Contains(":7: particles: the case defines no particles"));  // the line of `particles:`
    }
    SECTION("a missing interaction, and one given twice")
    {
        const auto m = err(replace(good, "  - {pair: [shell, steel], restitution: 0.28, static_friction: 0.62, rolling_friction: 0.16}\n", ""));
        CHECK_THAT(m, Catch::Contains(":4: interactions: no entry for the material pair [shell, steel] (particle on wall)"));
        const auto d = err(replace(good, "interactions:\n", "interactions:\n  - {pair: [shell, shell], restitution: 0.3, static_friction: 0.4, rolling_friction: 0.2}\n"));
        CHECK_THAT(d, Catch::Contains(":6:") && Catch::Contains("interactions[1]: the pair [shell, shell] is given twice"));
    }
    SECTION("an interaction's and a bond type's values name the entry by its pair (as calibration keys do)")
    {
        const auto m = err(replace(good, "restitution: 0.28", "restitution: 1.5"));
        CHECK_THAT(m, Catch::Contains(":6: interactions[pair=shell,steel].restitution: value 1.5 is outside the accepted "
                                      "range (0, 1]"));
        const std::string bonds = "bonds:\n  types:\n    - {pair: [shell, shell], normal_stiffness: 1e12, "
                                  "shear_stiffness: 1e12, normal_strength: -5, shear_strength: 1e7}\n";
        CHECK_THAT(err(std::string(good) + bonds),
                   Catch::Contains(":15: bonds.types[pair=shell,shell].normal_strength: value -5 is outside"));
        CHECK_THAT(err(std::string(good) + replace(bonds, "normal_strength: -5", "normal_strenth: 5")),
                   Catch::Contains(":15: bonds.types[pair=shell,shell].normal_strenth: unknown key 'normal_strenth'"));
    }
}

TEST_CASE("Bad particle files give errors with file, line and column", "[io][config]")
{
    const auto dir = std::filesystem::temp_directory_path();
    // The case reads particles.file; the CSV's line 2 is its first particle.
    const std::string with_file = replace(good, "  blocks:\n    - {material: shell, radius: 0.6e-3, spacing: 1.2e-3, origin: [0, 0, 1e-3], counts: [2, 2, 2]}",
                                          "  file: clamdem_cfg_particles.csv");
    auto err = [&](const std::string& rows) {
        std::ofstream(dir / "clamdem_cfg_particles.csv") << "id,material,x,y,z,radius,contact_radius,vx,vy,vz\n" << rows;
        Simulation s;
        try {
            io::load_case(write(with_file), s);
            s.initialise();
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string b = "2,shell,0.0013,0,0.001,0.0006,0.00066,0,0,-1\n";
    CHECK(err("1,shell,0,0,0.001,0.0006,0.00066,0,0,-1\n" + b) == "no error");
    CHECK_THAT(err("1,shell,0,0,nan,0.0006,0.00066,0,0,-1\n" + b),
               Catch::Contains("clamdem_cfg_particles.csv:2: column 'z': nan is not a finite number"));
    CHECK_THAT(err(b + "1,shell,0,0,0.001,0.0006,0.00066,inf,0,-1\n"),
               Catch::Contains("clamdem_cfg_particles.csv:3: column 'vx': inf is not a finite number"));
    CHECK_THAT(err("1.5,shell,0,0,0.001,0.0006,0.00066,0,0,-1\n" + b),
               Catch::Contains("clamdem_cfg_particles.csv:2: column 'id' must be a whole number in [0, 9007199254740992], got 1.5"));
    CHECK_THAT(err(b + "2,shell,0,0,0.001,0.0006,0.00066,0,0,-1\n"),
               Catch::Contains("clamdem_cfg_particles.csv:3: particle id 2 is used twice (also at ")
                   && Catch::Contains("clamdem_cfg_particles.csv:2)"));
    CHECK_THAT(err("1,shell,0,0,0.001,0.0006,0.0001,0,0,-1\n" + b),
               Catch::Contains("clamdem_cfg_particles.csv:2: column 'contact_radius': 0.0001 m must be >= the radius 0.0006 m"));
    // Two centres at one point: named, not a 0/0 force.
    CHECK_THAT(err("1,shell,0,0,0.001,0.0006,0.00066,0,0,-1\n3,shell,0,0,0.001,0.0006,0.00066,0,0,-1\n" + b),
               Catch::Contains("particles 1 and 3 (materials 'shell', 'shell') have their centres at one point (0, 0, 0.001) m"));
    // The header: a column this reader does not know, or a partial velocity,
    // would drop values silently.
    auto header_err = [&](const std::string& header, const std::string& row) {
        std::ofstream(dir / "clamdem_cfg_particles.csv") << "# comment\n" << header << "\n" << row << "\n";
        Simulation s;
        try {
            io::load_case(write(with_file), s);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(header_err("id,material,x,y,z,radius,contact_radus", "1,shell,0,0,0.001,0.0006,0.00066"),
               Catch::Contains("clamdem_cfg_particles.csv:2: unknown column 'contact_radus'; valid columns: id, material, x, y, z, radius, contact_radius, vx, vy, vz, region, fixed, body, surface"));
    CHECK_THAT(header_err("id,material,x,y,z,radius,vz", "1,shell,0,0,0.001,0.0006,-3"),
               Catch::Contains("clamdem_cfg_particles.csv:2: the velocity needs all three columns vx, vy, vz (the header has 1 of them)"));
    CHECK(header_err("id,material,x,y,z,radius,vx,vy,vz,region,fixed,body", "1,shell,0,0,0.001,0.0006,0,0,-3,2,0,1") == "no error");
    std::filesystem::remove(dir / "clamdem_cfg_particles.csv");
    Simulation s;
    CHECK_THROWS_WITH(io::load_case(write(with_file), s),
                      Catch::Contains(":8: particles.file: ") && Catch::Contains("clamdem_cfg_particles.csv: cannot open for reading"));
}

TEST_CASE("YamlNode: typed reads name the file, line and key path", "[io][config]")
{
    const auto y = io::YamlNode::parse("a: [x, 'y z', 3]\nb: {c: 2.5}\nn: 4\nm: text\n", "in.yaml");
    CHECK(y.child("a").strings() == std::vector<std::string>{"x", "y z", "3"});
    CHECK(y.child("n").integer(0, 10) == 4);
    CHECK(y.child("b").child("c").num(0, 3) == 2.5);
    CHECK(y.child("m").choice({"text", "other"}) == "text");
    CHECK_THROWS_WITH(y.child("a").str(), Catch::Contains("in.yaml:1: a: expected a text value"));
    CHECK_THROWS_WITH(y.child("b").strings(), Catch::Contains("in.yaml:2: b: expected a list"));
    CHECK_THROWS_WITH(y.child("b").child("c").integer(0, 10), Catch::Contains("in.yaml:2: b.c: expected a whole number"));
    CHECK_THROWS_WITH(y.child("b").child("c").num(0, 1), Catch::Contains("b.c: value 2.5 is outside the accepted range [0, 1]"));
    CHECK_THROWS_WITH(y.child("m").choice({"x", "w"}), Catch::Contains("in.yaml:4: m: 'text' is not accepted; valid: x, w"));
    CHECK_THROWS_WITH(y.required("q"), Catch::Contains("in.yaml:1: (top): missing required key 'q'"));
    CHECK_THROWS_WITH(y.keys({"a", "b", "n"}), Catch::Contains("in.yaml:4: m: unknown key 'm'; valid keys: a, b, n"));
}

TEST_CASE("YamlNode: a block mapping or list is named at its key's line", "[io][config]")
{
    // yaml-cpp marks a block mapping at its first key: without the key's line
    // an error about `physics` would name line 3, the line of `bonds:`.
    const auto y = io::YamlNode::parse("# comment\nphysics:\n  bonds:\n    - 1\n    - x\nflow: {k: 1}\n", "in.yaml");
    CHECK_THROWS_WITH(y.child("physics").required("model"),
                      Catch::Contains("in.yaml:2: physics: missing required key 'model'"));
    CHECK_THROWS_WITH(y.child("physics").child("bonds").str(), Catch::Contains("in.yaml:3: physics.bonds: expected a text value"));
    // Items and scalars keep their own line.
    CHECK_THROWS_WITH(y.child("physics").child("bonds").item(1).num(), Catch::Contains("in.yaml:5: physics.bonds[1]: expected a number"));
    CHECK_THROWS_WITH(y.child("flow").required("q"), Catch::Contains("in.yaml:6: flow: missing required key 'q'"));
    CHECK_THROWS_WITH(y.child("flow").child("k").str().empty() ? 0 : y.child("flow").child("k").integer(2, 3),
                      Catch::Contains("in.yaml:6: flow.k: value 1 is outside"));
}
