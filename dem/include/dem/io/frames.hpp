#pragma once
/// \file frames.hpp
/// The ParaView frames of a simulation state, shared by every writer
/// (clamdem, the OpenFOAM coupling): particles as points with id, material,
/// region, body, radius, velocity, angular velocity, force and broken-bond
/// count; bonds as lines with broken, utilisation and bond_type (no cell
/// arrays when there are no bonds). The integer codes name what they index in
/// FieldData String arrays: `material_names` (particles), `bond_type_names`
/// (bonds). Callers may append their own arrays.
#include "dem/io/vtk.hpp"
#include "dem/sim/simulation.hpp"

namespace dem::io {

VtpData particle_frame(const Simulation& s);
VtpData bond_frame(const Simulation& s);

}  // namespace dem::io
