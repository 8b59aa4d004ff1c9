// Output shared by the clamdem commands (see output.hpp).
#include "output.hpp"

#include "dem/io/atomic_file.hpp"

#include <cstdio>

namespace clamdem {

using namespace dem;

void write_vtk(const Simulation& s, const std::filesystem::path& dir, int frame, io::PvdSeries& pp,
               io::PvdSeries& pb)
{
    const ParticleStore& p = s.particles;
    char name[64];
    {
        io::VtpData d;
        d.time = s.time();
        d.points = p.x;
        std::vector<std::int64_t> id(p.id.begin(), p.id.end());
        d.point_data.push_back(io::VtkArray::int64("id", 1, id));
        d.point_data.push_back(io::VtkArray::int32("material", 1, std::vector<std::int32_t>(p.material.begin(), p.material.end())));
        d.point_data.push_back(io::VtkArray::int32("region", 1, std::vector<std::int32_t>(p.region.begin(), p.region.end())));
        d.point_data.push_back(io::VtkArray::int32("body", 1, std::vector<std::int32_t>(p.body.begin(), p.body.end())));
        d.point_data.push_back(io::VtkArray::float64("radius", 1, p.radius));
        d.point_data.push_back(io::VtkArray::vectors("velocity", p.v));
        d.point_data.push_back(io::VtkArray::vectors("angular_velocity", p.omega));
        d.point_data.push_back(io::VtkArray::vectors("force", p.f));
        d.point_data.push_back(io::VtkArray::int32("broken_bonds", 1, std::vector<std::int32_t>(p.broken_bonds.begin(), p.broken_bonds.end())));
        std::snprintf(name, sizeof name, "particles_%06d.vtp", frame);
        io::write_vtp(dir / "vtk" / name, d);
        pp.add(s.time(), std::filesystem::path("vtk") / name);
    }
    {
        io::VtpData d;
        d.time = s.time();
        d.points = p.x;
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
            d.cell_data.push_back(io::VtkArray::uint8("broken", 1, broken));
            d.cell_data.push_back(io::VtkArray::float64("utilisation", 1, util));
            d.cell_data.push_back(io::VtkArray::int32("bond_type", 1, type));
        }
        std::snprintf(name, sizeof name, "bonds_%06d.vtp", frame);
        io::write_vtp(dir / "vtk" / name, d);
        pb.add(s.time(), std::filesystem::path("vtk") / name);
    }
}

std::string hms(double s)
{
    char b[32];
    const long t = static_cast<long>(s + 0.5);
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    return b;
}

void write_breaks(const Simulation& s, const std::filesystem::path& file)
{
    io::AtomicOfstream b(file);
    b << "time_s,id_a,id_b,x_m,y_m,z_m,mode,bond_type,region,sigma_Pa,tau_Pa\n";
    b.precision(17);
    for (const auto& e : s.break_events())
        b << e.time << ',' << e.id_a << ',' << e.id_b << ',' << e.position.x() << ',' << e.position.y() << ','
          << e.position.z() << ',' << (e.mode == BreakMode::tension ? "tension" : "shear") << ','
          << s.bond_types[e.bond_type].name << ',' << e.region << ',' << e.sigma << ',' << e.tau << '\n';
    b.commit();
}

}  // namespace clamdem
