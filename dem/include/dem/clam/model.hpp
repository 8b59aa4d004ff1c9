#pragma once
/// \file model.hpp
/// The clam model: what `clamdem build` writes and what the drop test and
/// the OpenFOAM solver read.
///
/// A model is a directory:
///   model.yaml         format tag, name, counts, mass, centre of mass,
///                      bounding box, file names (below); `physics` holds the
///                      materials, interactions, contact and bond types in the
///                      case-file format of io/config.hpp
///   particles.csv      id,material,x,y,z,radius,contact_radius,region,surface
///                      (m; model frame: x anterior->posterior along the length,
///                      y across the width (valve to valve), z ventral->dorsal
///                      along the height; origin at the centre of mass)
///   outer_surface.stl  the closed outer surface of the shell layer (m, same
///                      frame), for meshing the fluid around the clam
///   summary.json       build report (counts, density, overlaps, timings)
///
/// Region tags (shell particles; flesh is -1) follow the paper's fracture
/// map (Fig. 10): 0 anterior, 1 dorsal margin, 2 posterior.
/// `surface` is 1 for the shell particles of the outer layer, the ones that
/// receive fluid surface loads.
#include "dem/core/types.hpp"

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace dem {
class Simulation;
}

namespace dem::clam {

enum Region : int { flesh_region = -1, anterior = 0, dorsal_margin = 1, posterior = 2 };
/// "anterior", "dorsal_margin", "posterior" or "flesh".
const char* region_name(int region);
constexpr int n_regions = 3;

struct ClamModel {
    std::string name;
    std::vector<std::string> material_names;  ///< e.g. {"shell", "flesh"}
    // One entry per particle (model frame, SI).
    std::vector<Id> id;
    std::vector<int> material;                ///< index into material_names
    std::vector<Vec3> x;
    std::vector<double> radius, contact_radius;
    std::vector<int> region;
    std::vector<std::uint8_t> surface;
    Vec3 centre_of_mass = Vec3::Zero();       ///< m
    double mass = 0;                          ///< kg, from the densities in `physics_yaml`
    std::string physics_yaml;                 ///< materials, interactions, contact, bonds (YAML text)
    std::string outer_surface_file = "outer_surface.stl";
    std::filesystem::path directory;          ///< where it was read from

    std::size_t size() const { return x.size(); }
};

/// Reads a model directory (or its model.yaml); InputError names the file.
ClamModel read_model(const std::filesystem::path& dir_or_yaml);
/// Writes model.yaml and particles.csv into `dir` (atomic files); the STL and
/// summary are written by the builder.
void write_model(const std::filesystem::path& dir, const ClamModel& model);

}  // namespace dem::clam
