// ParaView frames of a simulation state (see frames.hpp).
#include "dem/io/frames.hpp"

namespace dem::io {

VtpData particle_frame(const Simulation& s)
{
    const ParticleStore& p = s.particles;
    VtpData d;
    d.time = s.time();
    d.points = p.x;
    d.point_data.push_back(VtkArray::int64("id", 1, std::vector<std::int64_t>(p.id.begin(), p.id.end())));
    d.point_data.push_back(VtkArray::int32("material", 1, std::vector<std::int32_t>(p.material.begin(), p.material.end())));
    d.point_data.push_back(VtkArray::int32("region", 1, std::vector<std::int32_t>(p.region.begin(), p.region.end())));
    d.point_data.push_back(VtkArray::int32("body", 1, std::vector<std::int32_t>(p.body.begin(), p.body.end())));
    d.point_data.push_back(VtkArray::float64("radius", 1, p.radius));
    d.point_data.push_back(VtkArray::vectors("velocity", p.v));
    d.point_data.push_back(VtkArray::vectors("angular_velocity", p.omega));
    d.point_data.push_back(VtkArray::vectors("force", p.f));
    d.point_data.push_back(
        VtkArray::int32("broken_bonds", 1, std::vector<std::int32_t>(p.broken_bonds.begin(), p.broken_bonds.end())));
    std::vector<std::string> names;
    for (int m = 0; m < s.materials.size(); ++m) names.push_back(s.materials[m].name);
    d.field_strings.emplace_back("material_names", names);  // `material` indexes it
    return d;
}

VtpData bond_frame(const Simulation& s)
{
    VtpData d;
    d.time = s.time();
    d.points = s.particles.x;
    d.point_vertices = false;
    std::vector<std::uint8_t> broken;
    std::vector<double> util;
    std::vector<std::int32_t> type;
    for (std::size_t k = 0; k < s.bonds.size(); ++k) {
        d.lines.push_back({static_cast<std::int64_t>(s.bonds.a[k]), static_cast<std::int64_t>(s.bonds.b[k])});
        broken.push_back(s.bonds.broken[k] ? 1 : 0);
        util.push_back(s.bonds.utilisation[k]);
        type.push_back(s.bonds.type[k]);
    }
    if (!d.lines.empty()) {  // a model without bonds writes an empty bond file
        d.cell_data.push_back(VtkArray::uint8("broken", 1, broken));
        d.cell_data.push_back(VtkArray::float64("utilisation", 1, util));
        d.cell_data.push_back(VtkArray::int32("bond_type", 1, type));
    }
    std::vector<std::string> names;
    for (const BondType& t : s.bond_types) names.push_back(t.name);
    d.field_strings.emplace_back("bond_type_names", names);  // `bond_type` indexes it
    return d;
}

}  // namespace dem::io
