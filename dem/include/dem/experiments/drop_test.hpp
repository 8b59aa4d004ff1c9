#pragma once
/// \file drop_test.hpp
/// The free-fall drop test of a clam model onto a stainless-steel plate
/// (the seed paper's calibration experiment, section 2.4).
///
/// Set-up. The clam is scaled (specimen), turned to the chosen orientation
/// (R below, model frame of model.hpp: x anterior->posterior, y valve to
/// valve, z ventral->dorsal), tilted, and placed with its lowest particle
/// `gap` above the plate z = 0, every particle moving at -v0 e_z, v0 the
/// impact speed of a fall from height h (v0 = sqrt(2 g h) without air drag;
/// with drag see air_drag.hpp). Bonds form at t = 0.
///   flat      valve down   (model -y -> world -z)
///   anterior  anterior end down (model -x -> -z)
///   posterior posterior end down (model +x -> -z)
///   dorsal    dorsal margin down (model +z -> -z)
///   ventral   ventral margin down (model frame = world frame)
///   random    uniformly random rotation (seeded)
/// Tilt (tilt: {angle, azimuth}, degrees): R = R_tilt R_orientation with
///   R_tilt = rotation by `angle` about the horizontal axis
///            a = (cos azimuth, sin azimuth, 0)   (Rodrigues:
///   R_tilt u = u cos t + (a x u) sin t + a (a.u)(1 - cos t)).
/// Specimen (specimen: {size_scale s, density_scale d}): positions about the
/// centre of mass and both radii times s, the densities of the clam's
/// particle materials times d (after the physics override), so the mass is
/// s^3 d m_model; the plate's material is unchanged. Bond stiffness and
/// strength per unit area stay as given.
/// Plate support (plate.support): k = 0 is the fixed rigid plate; k > 0
/// makes the plate a mass on a spring-dashpot (walls/plane_support.hpp),
/// moved every step. F(t) below stays the contact force on the plate.
/// Run. The run goes through impact and rebound. Separation is the first
/// step after contact at which no particle touches the plate and the centre
/// of mass moves up; the run continues for `settle_time` after it, or stops
/// at `max_time`.
/// Observables (SI):
///   F(t)        plate contact force (normal reaction, N), recorded as the
///               mean over each `force_interval`, so the record keeps the
///               impulse exactly;
///   J = sum F dt, impulse (N s); it equals the momentum change of the clam
///               plus the gravity impulse, m (v_z,after - v_z,before) + m g t;
///               with a compliant plate, clam + plate momentum balances:
///               m (v_z,end - v_z,before) + m_p u'_end = -m g t + J_s;
///   e_eff = v_z,after / |v_z,before| (centre of mass);
///   contact duration = last minus first time with F > 0;
///   rebound height h_r = v_z,after^2 / (2 g) (ballistic, at separation);
///   broken bonds per type, and the crack map: broken shell-shell bonds per
///               shell region;
///   fractured   the largest cluster of broken shell-shell bonds (bonds
///               joined through a shared particle) spans at least
///               `crack_length` (extent = diagonal of the bounding box of
///               its bond centres; default 3 mm, 2.5 shell diameters).
///               A single broken bond is damage, not a fracture.
/// The measured force comes from the measurement chain (measurement_chain.hpp).
/// Energies: before and after the run (Simulation::energies); with
/// `dissipation_tally` (the default) the engine also sums the work of each
/// dissipation mechanism (settings.dissipation_tally, simulation.hpp), which
/// takes about 12 % of a quick drop's run and changes no other result.
#include "dem/clam/model.hpp"
#include "dem/experiments/air_drag.hpp"
#include "dem/experiments/measurement_chain.hpp"
#include "dem/sim/simulation.hpp"
#include "dem/walls/plane_support.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace dem::experiments {

/// The drop heights every reader accepts [m].
constexpr double min_drop_height = 0.01, max_drop_height = 10;

struct DropSettings {
    double height = 1.30;              ///< m, [min_drop_height, max_drop_height]
    std::string orientation = "flat";  ///< see the doc block
    std::uint64_t seed = 1;            ///< for orientation: random
    double gap = 0.2e-3;               ///< m above the plate at t = 0
    double settle_time = 2e-4;         ///< s after separation
    double max_time = 3e-3;            ///< s
    double force_interval = 1e-6;      ///< s, recording interval of F
    double crack_length = 3e-3;        ///< m, fracture criterion
    std::string plate_material = "stainless_steel";
    PlaneSupport plate_support;        ///< plate.support; stiffness 0: rigid
    AirDrag air_drag;                  ///< air_drag.hpp; C_d = 0: off
    double size_scale = 1;             ///< specimen.size_scale, [0.5, 2]
    double density_scale = 1;          ///< specimen.density_scale, [0.5, 2]
    double tilt_angle = 0;             ///< tilt.angle, degrees, [0, 90]
    double tilt_azimuth = 0;           ///< tilt.azimuth, degrees, [0, 360)
    MeasurementChain chain;
    bool dissipation_tally = true;     ///< output.dissipation_tally (below)
    bool allow_unsafe_time_step = false;  ///< time.allow_unsafe: a step above the guard's limit warns
};

/// Rotation of the model for an orientation name; InputError lists the names.
Eigen::Matrix3d drop_orientation(const std::string& name, std::uint64_t seed);

/// R_tilt (above) for angle and azimuth in degrees; InputError outside
/// angle [0, 90], azimuth [0, 360).
Eigen::Matrix3d drop_tilt(double angle_deg, double azimuth_deg);

/// The full rotation R_tilt R_orientation of the settings.
Eigen::Matrix3d drop_rotation(const DropSettings& s);

/// The impact state of the placed (scaled, rotated) clam.
struct DropImpact {
    double mass = 0;             ///< kg, from the case's densities
    double frontal_area = 0;     ///< m^2 used for the drag
    bool area_from_clam = false; ///< A was 0 in the input: pi/4 dx dy of the placed clam
    double terminal_speed = 0;   ///< m/s (infinity without drag)
    double free_fall_speed = 0;  ///< sqrt(2 g h), m/s
    double speed = 0;            ///< v0, m/s (air_drag.hpp)
};

/// The impact state that write_drop_case uses (same arguments).
DropImpact drop_impact(const clam::ClamModel& model, const DropSettings& s, const std::string& physics_override);

/// Writes `dir/case.yaml` and `dir/particles.csv`: the model's physics (with
/// `physics_override`, a YAML map merged over it, may be empty: maps merge
/// recursively; `bonds: {A-B: {...}}` updates the bond type of pair [A, B]
/// and `interactions: {A-B: {...}}` the interactions entry of pair [A, B],
/// either order; an unknown pair is an InputError naming it), the placed
/// and moving clam, the plate, gravity and time (`time_step` s). Returns the
/// case file; load it with io::load_case.
std::filesystem::path write_drop_case(const clam::ClamModel& model, const DropSettings& s,
                                      const std::string& physics_override, double time_step,
                                      const std::filesystem::path& dir);

struct DropResult {
    double v_before = 0, v_after = 0;    ///< centre-of-mass v_z, m/s
    double mass = 0;                     ///< kg
    double impulse = 0;                  ///< N s
    double contact_start = -1, contact_end = -1;  ///< s
    double rebound_height = 0;           ///< m
    double e_eff = 0;
    bool separated = false;
    double end_time = 0;                 ///< s
    long steps = 0;
    std::vector<double> force;           ///< plate force per force_interval, N
    double force_dt = 0;                 ///< s
    MeasuredForce measured;
    std::vector<std::size_t> broken_by_type;
    std::size_t broken_shell_by_region[clam::n_regions] = {0, 0, 0};
    double largest_crack = 0;            ///< m
    bool fractured = false;
    Energies energy_before, energy_after;
    double v_final = 0;                  ///< centre-of-mass v_z at the end, m/s
    // Compliant plate (zero for the rigid plate), along +z:
    double plate_velocity = 0;           ///< u' at the end, m/s
    double plate_min_displacement = 0;   ///< most negative u, m
    double support_impulse = 0;          ///< J_s, N s
};

/// Runs an initialised simulation made by write_drop_case + load_case.
/// `each_step` is called after every step (output, progress); may be empty.
DropResult run_drop(Simulation& sim, const DropSettings& s,
                    const std::function<void(const Simulation&)>& each_step = {});

}  // namespace dem::experiments
