// breaks.csv (see breaks.hpp).
#include "dem/io/breaks.hpp"

#include "dem/io/atomic_file.hpp"

namespace dem::io {

void write_breaks(const Simulation& s, const std::filesystem::path& file)
{
    AtomicOfstream b(file);
    b << "time_s,id_a,id_b,x_m,y_m,z_m,mode,bond_type,region,sigma_Pa,tau_Pa\n";
    b.precision(17);
    for (const auto& e : s.break_events())
        b << e.time << ',' << e.id_a << ',' << e.id_b << ',' << e.position.x() << ',' << e.position.y() << ','
          << e.position.z() << ',' << (e.mode == BreakMode::tension ? "tension" : "shear") << ','
          << s.bond_types[e.bond_type].name << ',' << e.region << ',' << e.sigma << ',' << e.tau << '\n';
    b.commit();
}

}  // namespace dem::io
