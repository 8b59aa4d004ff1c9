#pragma once
/// \file dem_bridge.hpp
/// The narrow boundary between OpenFOAM code and the DEM engine (dem/).
///
/// C++11-clean and free of Eigen and yaml-cpp: OpenFOAM translation units
/// include only this header; dem_bridge.cpp (C++17) owns the
/// dem::Simulation behind a pointer. Data crosses in flat arrays of doubles,
/// 3 per point.
///
/// What the bridge does for the surface-load coupling (mode surface):
///   - builds the DEM from a case YAML (dem/include/dem/io/config.hpp) whose
///     particles are the clam model's (particles.file), reads the model's
///     `surface` column (dem/include/dem/clam/model.hpp), places the clam
///     (x = R x_model + position, the model frame's origin being its centre
///     of mass) and sets up the holder;
///   - assigns fluid faces to their nearest surface particle and maps face
///     loads to particle loads (surface_load_map.hpp);
///   - sets them as the particles' external loads and advances the DEM by
///     whole substeps;
///   - reports the holder reaction, broken bonds and bond utilisation, and
///     writes VTK series and checkpoints.
/// For the unresolved coupling (mode unresolved) the particles are the case
/// YAML's own (no clam model, model_dir empty, holder "none" allowed): the
/// bridge hands out their positions, velocities and radii and takes one
/// force per particle.
/// The calls of a fluid step (assign, accumulate, apply, advance,
/// holder_reaction) make no heap allocation once the first has sized their
/// scratch (tests/coupling/test_bridge_allocation.cpp).
/// Errors are thrown as std::exception subclasses (std::runtime_error and
/// dem's InputError/StateError; std::logic_error for a call out of order)
/// with a message meant for the user; the OpenFOAM side turns them into
/// FatalError.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace clamfoam {

struct DemBridgeSettings {
    std::string case_file;           ///< DEM case YAML
    std::string model_dir;           ///< clam model directory (particles.csv with `surface`); empty: none
                                     ///< (unresolved coupling: the case's particles, no surface)
    double rotation[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< R, row major (model -> world)
    double position[3] = {0, 0, 0};  ///< world position of the model origin (centre of mass), m
    std::string holder_type = "none";  ///< "fixedParticles", "wall" or "none" (as demCouplingProperties without holder)
    bool holder_box_given = false;   ///< fixedParticles: select by a model-frame box ...
    double holder_box_min[3] = {0, 0, 0}, holder_box_max[3] = {0, 0, 0};  ///< m, model frame
    std::string holder_wall;         ///< wall: its name in the case YAML
    int threads = 0;                 ///< OpenMP threads of the DEM (0: the case's / default)
};

/// Where the largest bond utilisation of one bond type occurs.
struct BondUtilisation {
    std::string type;       ///< e.g. "shell-shell"
    double utilisation = 0; ///< max over intact bonds of max(sigma/sigma_c, tau/tau_c)
    double position[3] = {0, 0, 0};  ///< bond centre, m
    int region = -1;        ///< region tag there (-1: none)
    std::size_t broken = 0; ///< bonds of this type broken so far
};

/// Result of applying a mapped load.
struct AppliedLoad {
    double force_defect = 0;   ///< |sum F_i - F| / sum_f |F_f|
    double moment_defect = 0;  ///< |sum (x_i - c) x F_i + T_i - M| / sum_f |c_f - c||F_f|
    double force[3] = {0, 0, 0}, moment[3] = {0, 0, 0};  ///< particle totals (N, N m about the centre)
};

class DemBridge {
public:
    explicit DemBridge(const DemBridgeSettings& settings);
    ~DemBridge();
    DemBridge(const DemBridge&) = delete;
    DemBridge& operator=(const DemBridge&) = delete;

    // Sizes and state
    std::size_t n_surface() const;
    double time() const;            ///< DEM time, s
    long step_index() const;
    double case_time_step() const;  ///< the step the case YAML asks for, s
    double allowed_time_step() const;  ///< safety x critical step, s
    std::string time_step_limit() const;  ///< what sets the critical step
    double centre(int k) const;     ///< clam centre (placement position), m
    double clam_mass() const;       ///< kg
    std::vector<std::string> bond_type_names() const;
    std::string describe() const;   ///< a few lines for the log

    /// "couple" or "minimumNorm" (surface_load_map.hpp); throws otherwise.
    void set_moment_correction(const std::string& name);

    /// Surface particle positions (3 per surface particle, current).
    std::vector<double> surface_positions() const;

    /// Nearest surface particle of each point (3 per point); the grid is
    /// rebuilt when a surface particle has moved by more than a quarter of
    /// the smallest radius since the last build.
    void assign(const double* points, std::size_t n, std::vector<std::size_t>& nearest);

    /// Adds this process's faces to the accumulators (3 per surface particle
    /// each, not cleared; Eq. 2 of surface_load_map.hpp) and their scales
    /// (2 values, not cleared).
    void accumulate(const double* face_centres, const double* face_forces, std::size_t n_faces,
                    const std::size_t* nearest, double* force_acc, double* couple_acc, double* scales) const;

    /// From the accumulators summed over all processes and the patch
    /// integrals (force, moment about the centre), sets the external loads of
    /// the surface particles (zero elsewhere). Returns the conservation check.
    AppliedLoad apply(const double* force_acc, const double* couple_acc, const double* target_force,
                      const double* target_moment, const double* scales);

    /// Gravity of the DEM case, m/s^2 (component k).
    double gravity(int k) const;

    /// Positions and velocities (3 per particle, m and m/s) and radii (m) of
    /// all particles, in storage order (the vectors are resized to fit).
    void particle_state(std::vector<double>& x, std::vector<double>& v, std::vector<double>& radius) const;

    /// Sets the external force of every particle (3 per particle, N, storage
    /// order) and zeroes the external torques; the loads hold until the next
    /// call (unresolved coupling).
    void set_particle_forces(const double* force);

    /// Advances n steps of dt (dt must not exceed allowed_time_step(); it is
    /// checked when dt or the number of bonds changes, since broken bonds
    /// only lengthen the allowed step).
    void advance(long n, double dt);

    /// Force and moment (about the centre) that the holder exerts on the clam
    /// in the last step, N and N m.
    void holder_reaction(double* force, double* moment) const;
    /// Per bond type (in the case's order): max utilisation of the intact
    /// bonds, where, and the broken count, into `u` (resized to the number of
    /// types; no allocation once it has that size).
    void bond_utilisation(std::vector<BondUtilisation>& u) const;
    std::size_t broken_bonds() const;

    /// Opens the ParaView series particles.pvd and bonds.pvd in `dir`; with
    /// `resume` (a restart) the existing entries up to `time` (the fluid's
    /// start time, s) are kept and later ones dropped.
    void open_output(const std::string& dir, bool resume, double time);
    /// Writes vtk/particles_<tag>.vtp and vtk/bonds_<tag>.vtp at `time` (the
    /// fluid's time, s: the series' time axis is the fluid's, whatever the
    /// DEM's own clock reads), adds them to the series, and rewrites
    /// breaks.csv (all events so far).
    void write_output(const std::string& tag, double time);
    void write_checkpoint(const std::string& file) const;
    /// Restores a checkpoint (Simulation::read_checkpoint); `warn` false
    /// drops its warnings of changed parameters (the ranks but one of a
    /// parallel run). Refused (std::runtime_error) when the checkpoint's
    /// held particles are not those the holder selects now.
    void read_checkpoint(const std::string& file, bool warn = true);
    /// The DEM step count of a checkpoint, from its header (0: the state
    /// a start wrote before any step).
    static long checkpoint_step(const std::string& file);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace clamfoam
