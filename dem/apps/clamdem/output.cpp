// Output shared by the clamdem commands (see output.hpp).
#include "output.hpp"

#include "dem/io/atomic_file.hpp"
#include "dem/io/frames.hpp"

#include <cstdio>

namespace clamdem {

using namespace dem;

void write_vtk(const Simulation& s, const std::filesystem::path& dir, int frame, io::PvdSeries& pp,
               io::PvdSeries& pb)
{
    char name[64];
    std::snprintf(name, sizeof name, "particles_%06d.vtp", frame);
    io::write_vtp(dir / "vtk" / name, io::particle_frame(s));
    pp.add(s.time(), std::filesystem::path("vtk") / name);
    std::snprintf(name, sizeof name, "bonds_%06d.vtp", frame);
    io::write_vtp(dir / "vtk" / name, io::bond_frame(s));
    pb.add(s.time(), std::filesystem::path("vtk") / name);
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
