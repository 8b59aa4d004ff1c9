#pragma once
/// \file config.hpp
/// YAML case file -> a ready Simulation plus run settings, in one place.
///
/// Every key is checked: an unknown key, a missing required key or a value
/// outside its range is an InputError that names the file, the line and the
/// key path, and lists the valid keys. Physical parameters have no silent
/// defaults; numerical ones do, and the resolved file (input plus applied
/// defaults) is written next to the results. Units are SI throughout.
///
/// Case file (keys; [req] = required):
///   materials: {NAME: {density [req] kg/m^3, shear_modulus [req] Pa, poisson_ratio [req]}}
///   interactions: [{pair: [A, B] [req], restitution [req], static_friction [req],
///                   rolling_friction [req]}]   # Table 2's "dynamic friction" is rolling friction
///   contact: {law: hertz_mindlin, damping: exact|edem, rolling: none|constant_directional_torque|epsd_type_c,
///             rolling_coeffs: {damping_ratio: 0.3}}
///   bonds: {formation_time: 0 s, tension: signed|absolute, scatter_seed: 1,
///           types: [{pair: [A, B], normal_stiffness N/m^3, shear_stiffness N/m^3,
///                    normal_strength Pa, shear_strength Pa, radius_factor 1, damping_ratio 0,
///                    strength_weibull_modulus: 0 (off; else [1, 100], strength_scatter.hpp),
///                    rate_coefficient: 0 ([0, 10], rate_strength.hpp), reference_rate: 1 1/s}]}
///   particles:
///     contact_radius_factor: 1.1
///     file: particles.csv            # columns id,material,x,y,z,radius[,contact_radius][,vx,vy,vz][,region][,fixed][,body][,surface]; others are refused
///     blocks: [{material, radius, spacing, origin: [x,y,z], counts: [nx,ny,nz], velocity: [..], region: -1, body: 0}]
///     # body: a whole number >= 0 (default 0); bonds form only between particles of the same body
///   walls: [{name, type: plane, material, point: [..], normal: [..], velocity: [0,0,0]}
///           {name, type: stl, material, file, scale: 1, translate: [..], velocity: [..], angular_velocity: [..]}]
///   gravity: [0, 0, -9.81]
///   time: {step [req] s, end [req] s, safety_factor: 0.5 (0, 0.6], allow_unsafe: false,
///          orientation: false   integrate the particles' orientation quaternions
///                               (read by none of clamdem's laws or outputs)}
///   neighbour: {skin: 0 (-> 0.1 r_max) m}
///   output: {directory: results, vtk_interval: 0 (-> end/50) s, csv_interval: 0 (-> end/1000) s,
///            checkpoint_interval: 0 (off) s,
///            dissipation_tally: false   sum the dissipated work per step
///                                       (series.csv diss_*_J, fracture_J; zero
///                                       when off; sim/simulation.hpp)}
///   threads: 0 (OpenMP default)
#include "dem/sim/simulation.hpp"

#include <filesystem>
#include <string>

namespace dem::io {

struct RunSettings {
    double end_time = 0;
    std::filesystem::path output_dir;
    double vtk_interval = 0, csv_interval = 0, checkpoint_interval = 0;
    int threads = 0;
    std::string resolved_yaml;  ///< the input with the applied defaults
};

/// Reads a case file into `sim` (not yet initialised) and returns the run settings.
RunSettings load_case(const std::filesystem::path& file, Simulation& sim);
/// The same from YAML text: messages name `name` and the text's lines;
/// relative files (particles.file, STL walls) are taken from `base`.
RunSettings load_case_text(const std::string& text, const std::string& name, const std::filesystem::path& base,
                           Simulation& sim);

}  // namespace dem::io
