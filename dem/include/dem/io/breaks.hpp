#pragma once
/// \file breaks.hpp
/// breaks.csv: the bond break events of a run, one row each, written
/// atomically (temporary file, then rename). Columns:
///   time_s, id_a, id_b           when, and the two particles' ids
///   x_m, y_m, z_m                bond centre at the break
///   mode                         tension or shear (which strength was exceeded)
///   bond_type                    e.g. shell-shell
///   region                       the region tag there (-1: none)
///   sigma_Pa, tau_Pa             the bond's normal and shear stress at the break
/// Used by clamdem (run, drop) and by the OpenFOAM coupling.
#include "dem/sim/simulation.hpp"

#include <filesystem>

namespace dem::io {

/// Writes every break event of s so far to file.
void write_breaks(const Simulation& s, const std::filesystem::path& file);

}  // namespace dem::io
