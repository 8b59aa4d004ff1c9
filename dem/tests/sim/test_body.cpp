// Body tags: bonds form only between particles of the same body; the tags
// come from the case file and survive a checkpoint round trip.
#include "../support.hpp"
#include "dem/io/config.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

using namespace dem;

namespace {

// Two 2x2x2 simple-cubic blocks of spacing 2r side by side along x, the
// second touching the first (centre distance 2r across the interface).
// Contact radius 1.1 r bonds the 6 nearest neighbours only (diagonal 2.83 r
// > 2.2 r): 12 bonds inside each block, 4 across the interface.
Simulation two_blocks(bool separate_bodies)
{
    Simulation s;
    test::one_material(s, 2600, 1e8, 0.3, 0.5, 0.5, 0.0);
    const double r = 1e-3;
    Id id = 1;
    for (int body = 0; body < 2; ++body)
        for (int ix = 0; ix < 2; ++ix)
            for (int iy = 0; iy < 2; ++iy)
                for (int iz = 0; iz < 2; ++iz) {
                    const Index i = s.particles.add(id++, 0, Vec3((2 * body + ix) * 2 * r, iy * 2 * r, iz * 2 * r), r, 1.1 * r);
                    s.particles.body[i] = separate_bodies ? body : 0;
                }
    s.bond_types.push_back(test::bond_type(1e11, 5e10, 1e30, 1e30));
    s.settings.form_bonds = true;
    s.settings.gravity = Vec3::Zero();
    s.settings.time_step = 2e-8;
    return s;
}

}  // namespace

TEST_CASE("Two touching bodies form bonds only inside each body", "[sim][body]")
{
    Simulation one = two_blocks(false);
    one.initialise();
    CHECK(one.bonds.size() == 28);  // 12 + 12 + 4 across the interface

    Simulation two = two_blocks(true);
    two.initialise();
    REQUIRE(two.bonds.size() == 24);
    for (std::size_t k = 0; k < two.bonds.size(); ++k)
        CHECK(two.particles.body[two.bonds.a[k]] == two.particles.body[two.bonds.b[k]]);
}

TEST_CASE("Body tags are read from the case file and kept in checkpoints", "[sim][body][io]")
{
    const auto dir = std::filesystem::temp_directory_path() / "clamdem_test_body";
    std::filesystem::create_directories(dir);
    const auto yaml = dir / "case.yaml";
    std::ofstream(yaml) << R"(materials:
  m: {density: 2600, shear_modulus: 1e8, poisson_ratio: 0.3}
interactions:
  - {pair: [m, m], restitution: 0.5, static_friction: 0.5, rolling_friction: 0}
bonds:
  types:
    - {pair: [m, m], normal_stiffness: 1e11, shear_stiffness: 5e10, normal_strength: 1e30, shear_strength: 1e30}
particles:
  contact_radius_factor: 1.1
  blocks:
    - {material: m, radius: 1e-3, spacing: 2e-3, origin: [0, 0, 0], counts: [2, 2, 2], body: 3}
    - {material: m, radius: 1e-3, spacing: 2e-3, origin: [4e-3, 0, 0], counts: [2, 2, 2], body: 7}
gravity: [0, 0, 0]
time: {step: 2e-8, end: 1e-6}
)";
    Simulation s;
    io::load_case(yaml, s);
    REQUIRE(s.particles.size() == 16);
    CHECK(s.particles.body[0] == 3);
    CHECK(s.particles.body[15] == 7);
    s.initialise();
    CHECK(s.bonds.size() == 24);

    // A bad body tag is refused with the key path.
    {
        std::ifstream in(yaml);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        text.replace(text.find("body: 7"), 7, "body: 1.5");
        std::ofstream(dir / "bad.yaml") << text;
        Simulation b;
        CHECK_THROWS_WITH(io::load_case(dir / "bad.yaml", b),
                          Catch::Contains("particles.blocks[1].body") && Catch::Contains("whole number"));
    }

    // Checkpoint round trip: the tags come back even into a model without them.
    for (int k = 0; k < 10; ++k) s.step();
    s.write_checkpoint(dir / "checkpoint.bin");
    Simulation r;
    io::load_case(yaml, r);
    for (auto& b : r.particles.body) b = 0;
    r.settings.form_bonds = false;
    r.initialise();
    r.read_checkpoint(dir / "checkpoint.bin");
    CHECK(r.particles.body == s.particles.body);
    CHECK(r.bonds.size() == 24);
    std::filesystem::remove_all(dir);
}
