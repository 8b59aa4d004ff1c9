// Output shared by the clamdem commands (see output.hpp).
#include "output.hpp"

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

}  // namespace clamdem
