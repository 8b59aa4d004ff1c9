#pragma once
// Output shared by the clamdem commands: ParaView frames and the progress
// clock (break tables: dem/io/breaks.hpp).
#include "dem/io/vtk.hpp"
#include "dem/sim/simulation.hpp"

#include <filesystem>
#include <string>

namespace clamdem {

/// Writes particles_NNNNNN.vtp and bonds_NNNNNN.vtp under dir/vtk and adds
/// them to the two .pvd series.
void write_vtk(const dem::Simulation& s, const std::filesystem::path& dir, int frame, dem::io::PvdSeries& pp,
               dem::io::PvdSeries& pb);
/// Removes the frames write_vtk() wrote under dir/vtk in an earlier run
/// (particles_NNNNNN.vtp, bonds_NNNNNN.vtp; nothing else) and the series
/// dir/particles.pvd, dir/bonds.pvd that list them, so that a new run into
/// the same folder leaves none of them beside its own series (or, when it
/// writes no frames, a series of files that are gone).
void remove_frames(const std::filesystem::path& dir);
/// h:mm:ss.
std::string hms(double seconds);

}  // namespace clamdem
