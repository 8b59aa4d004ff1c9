// Output shared by the clamdem commands (see output.hpp).
#include "output.hpp"

#include "dem/io/frames.hpp"

#include <cctype>
#include <cstdio>
#include <system_error>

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

void remove_frames(const std::filesystem::path& dir)
{
    std::error_code ec;
    for (const char* series : {"particles.pvd", "bonds.pvd"}) std::filesystem::remove(dir / series, ec);
    std::filesystem::directory_iterator it(dir / "vtk", ec), end;
    if (ec) return;  // no folder: nothing to remove
    std::vector<std::filesystem::path> old;
    for (; it != end; it.increment(ec)) {
        const std::string n = it->path().filename().string();
        for (const std::string prefix : {"particles_", "bonds_"}) {  // write_vtk's names: prefix, 6 digits, .vtp
            const std::size_t p = prefix.size();
            if (n.size() != p + 10 || n.compare(0, p, prefix) != 0 || n.compare(p + 6, 4, ".vtp") != 0) continue;
            bool digits = true;
            for (std::size_t k = p; k < p + 6; ++k) digits = digits && std::isdigit(static_cast<unsigned char>(n[k]));
            if (digits) old.push_back(it->path());
        }
    }
    for (const auto& f : old) std::filesystem::remove(f, ec);
}

std::string hms(double s)
{
    char b[32];
    const long t = static_cast<long>(s + 0.5);
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    return b;
}

}  // namespace clamdem
