#pragma once
/// \file builder.hpp
/// The dual-layer clam model builder (the seed paper, section 2.3.1).
///
/// Layers. With T the shell thickness and depth measured inward from the
/// closed outer surface S (parametric, see geometry.hpp, or an STL):
///   shell particles (r_s, contact radius f r_s) have centres at depths in
///     [r_s, T - r_s]: they fill the band 0 <= depth <= T;
///   flesh particles (r_f, f r_f) have centres at depths >= T (kept off the
///     shell particles by the relaxation), or at depths >= r_f
///     inside the separate flesh surface when one is given.
/// Packing. Each layer is seeded by random sequential addition (seeded
/// 64-bit Mersenne twister, so the same seed gives the same model) and then
/// compacted by overlap relaxation (radii grown from 0.6 r to r over the
/// first sweeps): a Jacobi sweep moves every particle by
///   dx_i = omega sum_j w_ij max(0, r_i + r_j - d_ij) n_ji,
///   w_ij = 1/2 (both free) or 1 (j frozen), omega = 0.8,
/// and projects it back into its depth band. The shell is packed first, then
/// closed: at every sample point of the surface (spacing r_s/4) the line
/// through the band along the inward normal, and eight lines tilted 40 deg
/// from it, must pass through a shell contact sphere; where one does not, a shell particle is added on it at the depth
/// with the most clearance and the shell is relaxed again (up to 10 rounds).
/// One layer of non-overlapping spheres cannot close a surface (equal disks
/// cover at most 90.7% of a plane), so the default thickness T = 4 r_s holds
/// two staggered layers. The shell is then frozen and the flesh packed.
/// Closure check. The finished model is put through the ray test
/// (unshielded_flesh) with the flesh contact sphere as the probe, along each
/// flesh particle's shortest way out and the 26 lattice directions; the
/// shell is `closed` when no flesh particle is reachable. Point rays (probe
/// 0) are reported as well: with r_c = 1.1 r and overlaps below 1 % of r_c
/// no random packing, and not even a perfect two-layer lattice, stops every
/// point ray (dem/README.md, "Closure of the shell").
/// Density control. The paper (2.3.1) takes "the ratio of the total mass of
/// the filled particles to their bounding volume". The filled particles are
/// the flesh particles and their bounding volume is the flesh region they
/// fill (depth >= T, or the flesh surface), so here
///   rho_bulk = (sum of flesh particle masses) / V_flesh,
/// with V_flesh by seeded Monte Carlo. 580 kg/m^3 with rho_flesh = 1050
/// kg/m^3 is a solid fraction of 0.552, a random loose packing. (Over the
/// bounding box of the whole clam, 580 kg/m^3 would need a solid fraction
/// above random close packing for a 37 x 32 x 24 mm clam; that value is
/// reported as well, as `bulk_density_bounding_box`.)
/// Each iteration adds (or removes) flesh particles in proportion to the
/// deficit rho_target - rho_bulk and re-relaxes. It stops when |rho_bulk -
/// rho_target| <= tolerance rho_target (2%), rho_bulk changed by less than 1%
/// since the previous iteration and the overlap ratio (the fraction of
/// particles whose deepest overlap exceeds 1% of their contact radius) is
/// below 0.5%; or after max_iterations (20), reported as not converged.
/// Packing fractions of the shell band and of the flesh region are reported
/// too (volumes by seeded Monte Carlo).
/// Regions. Shell particles are tagged by the direction theta =
/// atan2(z, x - x_umbo) from the centre in the x-z plane: dorsal margin for
/// theta in [60, 120] deg, else anterior for x < x_umbo and posterior for
/// x >= x_umbo (the three regions of the paper's fracture map, Fig. 10).
/// Surface particles are the shell particles with centre depth < 1.5 r_s.
/// Mass. The model mass follows from the packing and the material densities.
/// With match_mass, both densities are scaled by m_measured / m_model, so the
/// model weighs what the specimen weighed (stated in the summary).
#include "dem/clam/geometry.hpp"
#include "dem/clam/model.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace dem::clam {

struct BuildSettings {
    std::string name = "mactra_veneriformis";
    ShellShape shape;                       ///< used when outer_stl is empty
    int surface_subdivisions = 5;           ///< icosphere level of the parametric mesh
    std::filesystem::path outer_stl;        ///< closed outer surface (optional)
    std::filesystem::path flesh_stl;        ///< closed flesh surface (optional)
    double stl_scale = 1.0;                 ///< STL units -> m
    double shell_radius = 0.6e-3;           ///< m
    double flesh_radius = 0.4e-3;           ///< m
    double contact_radius_factor = 1.1;     ///< r_c / r, [1, 1.5]
    double shell_thickness = 2.4e-3;        ///< T, m, >= 2 r_s (4 r_s: two staggered layers)
    double shell_packing = 0.50;            ///< seeded solid fraction of the shell band (closure adds more)
    double target_bulk_density = 580;       ///< kg/m^3, flesh mass over the flesh volume
    double density_tolerance = 0.02;        ///< relative
    double density_change_stop = 0.01;      ///< relative change between iterations
    double overlap_depth_limit = 0.01;      ///< of the contact radius
    double overlap_ratio_limit = 0.005;     ///< fraction of particles
    int max_iterations = 20;
    int relax_sweeps = 300;                 ///< per iteration, at most
    std::uint64_t seed = 1;
    double measured_mass = 15.2e-3;         ///< kg
    bool match_mass = false;
    double shell_density = 2600, flesh_density = 1050;  ///< kg/m^3 (from the physics)
    std::string physics_yaml;               ///< materials, interactions, contact, bonds
};

struct BuildIteration {
    int iteration = 0;
    std::size_t shell = 0, flesh = 0;
    double bulk_density = 0;    ///< kg/m^3 (flesh over the flesh volume)
    double overlap_ratio = 0;   ///< fraction of particles
    double max_overlap = 0;     ///< of the contact radius
};

struct BuildReport {
    std::size_t shell = 0, flesh = 0, surface = 0;
    std::size_t bonds_shell_shell = 0, bonds_shell_flesh = 0, bonds_flesh_flesh = 0;
    std::size_t region_count[n_regions] = {0, 0, 0};
    double mass = 0, shell_mass = 0, flesh_mass = 0;   ///< kg (after match_mass)
    double mass_unscaled = 0;                          ///< kg, before match_mass
    double density_scale = 1;                          ///< applied to both densities
    Vec3 box_lo = Vec3::Zero(), box_hi = Vec3::Zero(); ///< particle bounding box, m
    double bulk_density = 0;                           ///< kg/m^3, flesh mass / flesh volume
    double bulk_density_bounding_box = 0;              ///< kg/m^3, all mass / box volume
    double outer_volume = 0, shell_band_volume = 0, flesh_volume = 0;  ///< m^3
    double shell_packing = 0, flesh_packing = 0;       ///< solid fractions
    double overlap_ratio = 0, max_overlap = 0, mean_overlap = 0;  ///< max/mean of contact radius
    std::size_t closure_added = 0;                     ///< shell particles added to close gaps
    std::size_t closure_gaps = 0;                      ///< closure lines left open
    /// The ray test on the finished model (unshielded_flesh), flesh particles
    /// reachable by the shortest way out, and by it or one of the 26 lattice
    /// directions: with the flesh contact sphere as the probe (closure) and
    /// with point rays (the strict geometric test, for information).
    double closure_probe = 0;                          ///< m, the flesh contact radius
    std::size_t reachable_shortest = 0, reachable_any = 0;
    std::size_t reachable_point_shortest = 0, reachable_point_any = 0;
    bool closed = false;                               ///< reachable_any == 0
    bool converged = false;
    std::vector<BuildIteration> iterations;
    double seconds = 0;
};

/// Progress: a message per stage.
using BuildProgress = std::function<void(const std::string&)>;

/// Builds the model. The outer surface actually used is returned in `outer`.
ClamModel build_clam(const BuildSettings& s, BuildReport& report, io::TriangleMesh& outer,
                     const BuildProgress& progress = {});

/// The paper's materials, interactions, contact law and bond types (Tables 1
/// and 2, with the calibrated X1, X3, X6, X7 and the fixed mid-levels), as
/// YAML in the case-file format. The steel shear modulus is 7.8e10 Pa, not
/// the printed 7.8e12 (see the reference README).
std::string default_physics_yaml();

/// Counts the pairs within the sum of the contact radii per type
/// (shell-shell, shell-flesh, flesh-flesh), as create_bonds() would bond them.
void count_bonds(const ClamModel& m, std::size_t& ss, std::size_t& sf, std::size_t& ff);

/// Closure of the shell layer, the ray test. A flesh particle is reachable
/// along the unit direction d when a sphere of radius `probe`, moved from the
/// particle's centre x_f along d,
///   x(t) = x_f + t d,  t >= 0,
/// leaves the outer surface without meeting a shell contact sphere, i.e. no
/// shell particle j has  |(x_j - x_f) - ((x_j - x_f).d) d| < r_c,j + probe
/// with (x_j - x_f).d >= 0. Returned are the flesh particles reachable along
/// at least one of `directions`; an empty `directions` means, per particle,
/// the shortest way out (towards the closest point of the outer surface).
/// probe = 0 is the strict point ray; probe = the flesh contact radius asks
/// whether the flesh particle's own contact sphere can pass the shell.
std::vector<Index> unshielded_flesh(const ClamModel& m, const SurfaceDepth& outer,
                                    const std::vector<Vec3>& directions, double probe = 0.0);

/// The 26 lattice directions (i, j, k) in {-1, 0, 1}^3 \ {0} of the ray test.
std::vector<Vec3> lattice_directions();

}  // namespace dem::clam
