#pragma once
/// \file drop_test.hpp
/// The free-fall drop test of a clam model onto a stainless-steel plate
/// (the seed paper's calibration experiment, section 2.4).
///
/// Set-up. The clam is turned to the chosen orientation (R below, model
/// frame of model.hpp: x anterior->posterior, y valve to valve, z
/// ventral->dorsal) and placed with its lowest particle `gap` above the
/// plate z = 0, every particle moving at v0 = -sqrt(2 g h) e_z: the speed
/// of a fall from height h without air drag. Bonds form at t = 0.
///   flat      valve down   (model -y -> world -z)
///   anterior  anterior end down (model -x -> -z)
///   posterior posterior end down (model +x -> -z)
///   dorsal    dorsal margin down (model +z -> -z)
///   ventral   ventral margin down (model frame = world frame)
///   random    uniformly random rotation (seeded)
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
#include "dem/clam/model.hpp"
#include "dem/experiments/measurement_chain.hpp"
#include "dem/sim/simulation.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace dem::experiments {

struct DropSettings {
    double height = 1.30;              ///< m, [0.01, 10]
    std::string orientation = "flat";  ///< see the doc block
    std::uint64_t seed = 1;            ///< for orientation: random
    double gap = 0.2e-3;               ///< m above the plate at t = 0
    double settle_time = 2e-4;         ///< s after separation
    double max_time = 3e-3;            ///< s
    double force_interval = 1e-6;      ///< s, recording interval of F
    double crack_length = 3e-3;        ///< m, fracture criterion
    std::string plate_material = "stainless_steel";
    MeasurementChain chain;
};

/// Rotation of the model for an orientation name; InputError lists the names.
Eigen::Matrix3d drop_orientation(const std::string& name, std::uint64_t seed);

/// Writes `dir/case.yaml` and `dir/particles.csv`: the model's physics (with
/// `physics_override`, a YAML map merged over it, may be empty), the placed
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
};

/// Runs an initialised simulation made by write_drop_case + load_case.
/// `each_step` is called after every step (output, progress); may be empty.
DropResult run_drop(Simulation& sim, const DropSettings& s,
                    const std::function<void(const Simulation&)>& each_step = {});

}  // namespace dem::experiments
