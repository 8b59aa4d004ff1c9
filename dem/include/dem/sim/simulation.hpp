#pragma once
/// \file simulation.hpp
/// The DEM system and its time integration.
///
/// Integration is velocity Verlet for translation and rotation (spheres:
/// isotropic inertia, so omega is integrated directly; the orientation
/// quaternion, when settings.orientation asks for it, follows by the exact
/// rotation of |omega| dt):
///   v(t+dt/2) = v(t) + dt/2 F(t)/m,        w(t+dt/2) = w(t) + dt/2 T(t)/I
///   x(t+dt)   = x(t) + dt v(t+dt/2),       q(t+dt) = exp(dt w/2) q(t)
///   F(t+dt), T(t+dt) from x(t+dt), v(t+dt/2), w(t+dt/2)
///   v(t+dt)   = v(t+dt/2) + dt/2 F(t+dt)/m, w likewise.
/// The scheme is time-reversible and symplectic for conservative forces;
/// velocity-dependent forces (damping, friction) use the half-step
/// velocities. Fixed particles keep their velocity (zero by default).
/// The quaternion increment dq = (cos x, sin(x)/x dt/2 w), x = |w| dt/2, is
/// evaluated from x^2 by its Taylor series where x < 1e-2 (exact to double
/// precision there: the first omitted term is below 1e-24), else by libm.
///
/// The force on a particle starts from gravity and the external (fluid)
/// load, m g + f_ext; the per-pair results are added to it in the order of
/// the partner's global id (contacts, then bonds), then the walls'. Each pair and bond is computed independently,
/// so the results are bit-identical for any OpenMP thread count and any
/// storage order of the particles. Wall loads and the external work are
/// summed over fixed blocks of 256 particles and then over the blocks in
/// order, so they are thread-count independent too. Contact constants
/// (contact_coeffs()) are cached per pair when the neighbour list is built;
/// the contact elastic energy is evaluated by energies(), not every step.
///
/// Dissipation tally (Energies::dissipated_*, fracture; only with
/// settings.dissipation_tally, which is off by default). The work of the
/// non-conservative parts of the loads is summed every step from the forces
/// actually applied, independently of the energy balance. Velocity Verlet
/// applies the load F_n of step n (evaluated at x_n with the half-step
/// velocities v_{n-1/2}) as two half-kicks, so its exact discrete work is
///   W_n = dt F_n . v_n,   v_n = (v_{n-1/2} + v_{n+1/2}) / 2,
/// the on-step velocity after the second half-kick (the sum of the two
/// half-kick works h F_n.(v_{n-1/2}+v_n)/2 + h F_n.(v_n+v_{n+1/2})/2). The
/// tally therefore evaluates the dissipated powers P_n with the relative
/// velocities at v_n, w_n (same contact geometry as the force), after the
/// kick, and sums them by the trapezoid W += dt/2 (P_{n-1} + P_n), so that
/// at t_n it holds the work applied up to t_n (the half-kick of F_n still to
/// come is not counted yet) to O(dt^2):
///   normal      P = D_n v.n             D_n: applied dashpot part of F_n
///   tangential  P = -F_td . v_t         F_td: tangential dashpot force
///   friction    P = -(F_t - F_td) . v_t, minus per step the change of the
///                 total tangential spring energy E_s = sum S_t/2 |xi|^2
///                 (Coulomb slip: the work of the spring part minus the
///                 energy the springs took up; this also takes in the
///                 change of S_t with the overlap and the spring energy
///                 left when a contact opens; zero to O(dt^2) while
///                 sticking elastically)
///   rolling     P = -M . (w_i - w_j)    (the whole rolling torque; the
///                 spring of a rolling law is not counted as stored)
///   bond        P = -(F_d . v + M_d . w) bond dashpots (parallel_bond.hpp)
///   fracture    the elastic energy parallel_bond_energy() that a broken bond
///                 takes out of the stored energy: the mean of its energies in
///                 the states before and in the step it broke in (it acted
///                 over the first half-kick of that step only).
/// Walls enter with their velocity at the contact point. Sums go over pairs
/// in list order in fixed blocks of 2048 pairs (particles and walls: blocks
/// of 256 particles; bonds: 2048 bonds), then over blocks in order, so the
/// tally is bit-identical for any thread count; it reads the state only and
/// does not change the trajectory. Budget: mech(0) + work_in = mech(t) +
/// dissipated_tally() + O(dt^2).
///
/// Time-step guard (time_step_report()): the Rayleigh step
///   dt_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766)   (smallest r per material),
/// the translational bond limit dt_b = 2 sqrt(m_i / sum_k max(S_n, S_t) A_k) f
/// and the rotational one dt_r = 2 sqrt(I_i / sum_k (max(S_n I_k, S_t J_k)
/// + max(S_n, S_t) A_k l_k^2)) f (l_k: lever arm), with the stiffnesses summed
/// over each particle's intact bonds, and f = sqrt(1 + (4 zeta)^2) - 4 zeta
/// for the largest bond damping ratio zeta at the particle (1 undamped).
/// A one-degree-of-freedom oscillator under central differences has
/// f = sqrt(1 + zeta^2) - zeta; the bonds' dashpots act on the half-step
/// velocities, both ends move and the shear dashpot also damps the rotation
/// through the lever arm, so the step falls faster. Measured critical steps
/// of bonded pairs, simple-cubic and FCC clusters (S_t/S_n 0.3-3; dem/README.md,
/// "Time-step guard") are 0.73-2.5 x the limits above for zeta = 0 to 1 (the
/// smallest, 0.73, an undamped pair; damped, 0.9 or more), so safety <= max_safety_factor = 0.6
/// keeps each measured case stable with a margin of 1.2 or more. A dt above
/// safety * min(...) is refused with an InputError that names the limit and
/// what sets it, unless allow_unsafe_time_step is set (then it warns on
/// stderr).
#include "dem/bond/bonds.hpp"
#include "dem/bond/parallel_bond.hpp"
#include "dem/contact/hertz_mindlin.hpp"
#include "dem/contact/rolling.hpp"
#include "dem/core/materials.hpp"
#include "dem/core/particles.hpp"
#include "dem/neighbour/cell_list.hpp"
#include "dem/walls/walls.hpp"

#include <cmath>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dem {

/// The largest time-step safety factor accepted (see the guard above).
constexpr double max_safety_factor = 0.6;

struct SimulationSettings {
    Vec3 gravity{0, 0, -9.81};       ///< m/s^2
    double time_step = 0;            ///< s
    /// Where time_step was read ("case.yaml:44: time.step", set by
    /// io::load_case), for the time-step guard's messages; empty: "time.step";
    /// a command-line option ("--dt") drops the time.allow_unsafe hint.
    std::string time_step_source;
    double safety_factor = 0.5;      ///< fraction of the critical step allowed, (0, max_safety_factor]
    bool allow_unsafe_time_step = false;
    double skin = 0;                 ///< Verlet skin, m (0: 0.1 of the largest radius)
    bool edem_damping = false;       ///< EDEM's restitution formula instead of the exact one
    std::string rolling_law = "none";
    std::vector<std::pair<std::string, double>> rolling_coeffs;
    ParallelBondOptions bond_options;
    /// Sum the dissipated work every step (Energies::dissipated_*, fracture;
    /// see the file comment). Off by default: it costs a second pass over the
    /// pairs and bonds (about 1.2-1.9x the step time of `clamdem bench`).
    /// Switch it on before initialise(); the drop test does.
    bool dissipation_tally = false;
    /// Integrate each particle's orientation quaternion (particles.q, see the
    /// file comment). No force law, output or coupling of clamdem reads it:
    /// the contact and bond laws work from the spins (omega), and the
    /// frames show spins. So it is off by default (q then keeps its initial
    /// value), which saves about 4 % of the step time of `clamdem bench`
    /// (a); switch it on for code of your own that reads particles.q.
    bool orientation = false;
    /// Time the phases of each step (Simulation::phase_times(); a few clock
    /// reads a step). `clamdem bench` and `clamdem run` switch it on.
    bool phase_timers = false;
    bool form_bonds = false;         ///< create bonds at bond_formation_time
    double bond_formation_time = 0;  ///< s
};

/// Wall-clock seconds spent in each phase of the force evaluations and steps,
/// summed while settings.phase_timers is on (Simulation::phase_times()).
/// For finding where a run's time goes; the results do not depend on it.
struct PhaseTimes {
    double first_pass = 0;  ///< half-kick, drift, rotation, loads started (drift_block.hpp)
    double rebuild = 0;     ///< neighbour-list and mesh-candidate rebuilds
    double pairs = 0;       ///< particle-particle contacts (pack, kernel, commit, waiting loads; bond index and thread parts when they change)
    double bonds = 0;       ///< parallel bonds (update_parallel_bonds)
    double walls = 0;       ///< walls, the second half-kick, wall loads and peaks
    double tally = 0;       ///< the dissipation tally and break records
    double total() const { return first_pass + rebuild + pairs + bonds + walls + tally; }
};

struct TimeStepLimit {
    double value = 0;      ///< s (infinity when nothing sets it)
    std::string set_by;    ///< material or bond type, with the particle id
};

struct TimeStepReport {
    TimeStepLimit rayleigh, bond_translational, bond_rotational;
    double safety_factor = 0;
    double allowed = 0;    ///< safety * min of the three
    std::string limiting;  ///< which of the three sets `allowed`, in words
    /// The limit that sets `allowed` (the one `limiting` names).
    const TimeStepLimit& limit() const
    {
        if (bond_rotational.value < bond_translational.value && bond_rotational.value < rayleigh.value)
            return bond_rotational;
        return bond_translational.value < rayleigh.value ? bond_translational : rayleigh;
    }
};

/// The steps of dt from time t to t_end (none if t_end <= t). A count within
/// 1e-6 of a whole number is that number: the clock sums the steps, so after
/// thousands of them the time lies some 1e-9 steps off step x dt, and a
/// restart would run one step more than the uninterrupted run.
inline long steps_until(double t_end, double t, double dt)
{
    const double n = (t_end - t) / dt;
    return n > 1e-6 ? static_cast<long>(std::ceil(n - 1e-6)) : 0;
}

struct Energies {
    double kinetic_translational = 0, kinetic_rotational = 0;
    double bond_elastic = 0, contact_elastic = 0;
    double gravity_potential = 0;  ///< -sum m g.x
    double work_in = 0;            ///< cumulative work of walls and external loads
    double dissipated = 0;         ///< work_in + initial - current mechanical energy (the residual)
    // The independent tally (see the file comment), cumulative, J:
    double dissipated_normal = 0;      ///< normal contact dashpots
    double dissipated_tangential = 0;  ///< tangential contact dashpots
    double dissipated_friction = 0;    ///< Coulomb slip
    double dissipated_rolling = 0;     ///< rolling resistance
    double dissipated_bond = 0;        ///< bond dashpots
    double fracture = 0;               ///< elastic energy released by broken bonds
    double mechanical() const
    {
        return kinetic_translational + kinetic_rotational + bond_elastic + contact_elastic + gravity_potential;
    }
    /// Sum of the tally: what left the mechanical energy by dissipation and fracture.
    double dissipated_tally() const
    {
        return dissipated_normal + dissipated_tangential + dissipated_friction + dissipated_rolling + dissipated_bond
               + fracture;
    }
};

class Simulation {
public:
    MaterialTable materials;
    ParticleStore particles;
    std::vector<BondType> bond_types;
    /// Bonds from create_bonds(), a checkpoint, or BondStore::add; the
    /// store is kept in (id_a, id_b) order, so bonds added through the API
    /// are sorted into place (and indexed) at the next force evaluation.
    BondStore bonds;
    std::vector<PlaneWall> planes;
    std::vector<MeshWall> meshes;
    SimulationSettings settings;

    /// Validates the input, derives masses and pair constants, and forms the
    /// bonds due at the start; no time-step guard and no forces. After it,
    /// time_step_report() describes the case as it starts (clamdem run
    /// --check). initialise() calls it.
    void prepare();
    /// "" when every pair of materials that can meet (particle-particle
    /// among the particles' materials, particle-wall) has an interaction;
    /// else what is missing, e.g. "no entry for the material pair [a, b]".
    std::string missing_interaction() const;
    /// prepare(), then checks the time step, builds the neighbour lists and
    /// evaluates the first forces.
    void initialise();
    /// Advances one step dt (forming bonds when their time has come).
    void step();
    /// Advances n steps, with the same results as n calls of step(), to the
    /// bit. Faster: without the dissipation tally, each step's second
    /// half-kick is applied in the next step's first pass over the particles
    /// (one pass fewer per step), so between the n steps the velocities are
    /// those of the half-step, and the external loads (f_ext, t_ext) are
    /// read as they are at the call. Use it where nothing looks at the
    /// particles between the steps; wall_peaks() sees every step. If a step
    /// throws (a time-step refusal at bond formation, a broken list), the
    /// state is that of step() at the same point: f then holds the loads
    /// the step had started (m g + f_ext), not the last evaluation.
    void advance(long n);
    /// The largest |F| of each wall's load, and when, since the last
    /// reset_wall_peaks() or initialise(); kept in checkpoints, so
    /// read_checkpoint() restores them (a file without them resets them).
    const std::vector<WallPeak>& wall_peaks() const { return wall_peaks_; }
    void reset_wall_peaks();
    /// Creates bonds between all pairs within their contact radii whose
    /// materials have a bond type and that belong to the same body
    /// (particles.body); returns how many. Re-checks the time step.
    std::size_t create_bonds();

    double time() const { return time_; }
    long step_index() const { return step_; }
    TimeStepReport time_step_report() const;
    Energies energies() const;
    /// Loads on the walls in the last step: planes first, then meshes.
    const std::vector<WallLoad>& wall_loads() const { return wall_loads_; }
    std::vector<std::string> wall_names() const;
    const std::vector<BreakEvent>& break_events() const { return events_; }
    std::size_t intact_bonds() const;
    /// Broken bonds per bond type.
    std::vector<std::size_t> broken_by_type() const;
    /// Pairs currently in physical contact.
    std::size_t contacts_in_touch() const;
    /// Whether the last force evaluation added the pair and bond loads
    /// straight onto the particles (true), or stored them for the gather
    /// (false: on several threads, when the threads' parts of the lists share
    /// many particles). Both give the same bits; for tests and diagnostics.
    bool direct_loads() const { return direct_; }
    /// The pair and bond terms that wait for an earlier thread's part (at
    /// most; see compute_forces), for tests and diagnostics.
    std::size_t waiting_loads() const { return waiting_; }
    /// How often the neighbour lists have been built (initialise() and each
    /// Verlet rebuild), for tests and diagnostics.
    std::size_t list_builds() const { return list_builds_; }
    /// Time spent per phase since initialise(), with settings.phase_timers
    /// on (else all zero).
    const PhaseTimes& phase_times() const { return phase_times_; }
    /// Bond type index for a material pair, -1 when the pair does not bond.
    int bond_type_of(int mat_a, int mat_b) const;

    /// Writes the full state (atomic); read_checkpoint() then continues to
    /// the same state, bit for bit, as an uninterrupted run.
    void write_checkpoint(const std::filesystem::path& file) const;
    /// Replaces the dynamic state by a checkpoint's; the configuration
    /// (materials, bond types, walls, settings) must be the same. Refused,
    /// before any state is replaced (InputError naming the particle or bond
    /// type and both values), when a particle's id, material, radius, contact
    /// radius, mass or inertia differs from the checkpoint's (so also a
    /// density of a material that particles are of), or the bond types
    /// (by position) do; another material, interaction, bond-type or gravity
    /// parameter is named in a warning on stderr and the run continues with
    /// the case's value. Files written before these were stored restart
    /// unchecked.
    void read_checkpoint(const std::filesystem::path& file);
    /// The same, with the parameter warnings written to `warnings` (a
    /// parallel run shows them from one rank).
    void read_checkpoint(const std::filesystem::path& file, std::ostream& warnings);

    /// The DEM time [s] and step count of a checkpoint, read from its
    /// header alone (InputError if it is not one this build reads).
    struct CheckpointHeader {
        double time = 0;
        long step = 0;
    };
    static CheckpointHeader read_checkpoint_header(const std::filesystem::path& file);

    /// Throws StateError naming the first particle with a non-finite state.
    void check_finite() const;

private:
    /// Evaluates all forces at the current state. With `in_step` (called
    /// from step_once(), after the drift pass, which has set F = m g + f_ext
    /// and T = t_ext for the direct path; the gather path starts them
    /// itself), the wall loop and a vector pass also apply the second
    /// half-kick of velocity Verlet, unless `defer_kick` leaves it to the
    /// next step. Without it (initialise()), the loads start here and no
    /// velocity changes.
    void compute_forces(bool in_step, bool defer_kick = false);
    /// One step; `pre_kick`: the last step's second half-kick is pending
    /// (defer_kick), `defer_kick`: leave this step's pending.
    void step_once(bool pre_kick, bool defer_kick);
    void pair_forces(bool direct, int parts);  // the pair contacts of compute_forces
    void update_owners(int parts);  // pair_owner_, bond_owner_ and direct_ for `parts` parts
    /// Advances the dissipation tally by this evaluation (after the kick);
    /// `in_step` as for compute_forces (without it only the powers are kept).
    void tally_step(bool in_step);
    /// Adds the pair and bond dissipation powers (and the spring energies) of this evaluation.
    void tally_pairs_and_bonds(double* power, double& state);
    void rebuild_lists();
    /// InputError naming two particles whose centres coincide (initialise()).
    void check_coincident() const;
    void set_pair_coeffs();  // coeff_table_ and pair_cidx_ for the current pairs
    void index_bonds();  // sort bonds by id pair, build the gather lists
    bool bonds_changed() const { return bonds.edits != indexed_edits_; }  // since index_bonds()
    void record_breaks();
    double mechanical_energy() const;
    void check_time_step() const;

    double time_ = 0;
    long step_ = 0;
    bool initialised_ = false;
    bool bonds_formed_ = false;
    std::unique_ptr<RollingLaw> rolling_;

    // Neighbour search and the contact pairs (ordered by global id pair).
    CellList cells_;
    VerletTracker tracker_;
    std::vector<double> search_radius_;
    std::vector<Pair> pairs_;
    std::vector<ContactCoeffs> coeff_table_;    // pair constants, set at list rebuild (set_pair_coeffs)
    std::vector<int> pair_cidx_;                // each pair's entry in coeff_table_
    std::vector<int> particle_class_;           // same material, radius, mass and inertia: same class
    // The rolling law's constants of each coeff_table_ entry: mu_r, R*, I_roll,
    // I_spin (as rolling_input); empty without a rolling law.
    struct RollingConsts {
        double mu_r, R_star, I_roll, I_spin;
    };
    std::vector<RollingConsts> roll_table_;
    std::vector<std::uint8_t> pair_touch_;      // 1: in contact at the last evaluation
    std::vector<Vec3> pair_xi_, pair_mr_;       // tangential and rolling history
    std::vector<Vec3> pair_f_, pair_ti_, pair_tj_;
    std::vector<Pair> prev_pairs_;              // the previous list, for carrying histories
    std::vector<Vec3> prev_xi_, prev_mr_;
    std::vector<std::uint8_t> prev_touch_;
    std::vector<int> pgather_off_, pgather_;    // CSR per particle: 2*k + side
    std::vector<int> bgather_off_, bgather_;
    // Direct loads (compute_forces, DirectLoads in parallel_bond.hpp): per
    // particle, the part (one per thread) that adds its pair terms and its
    // bond terms; the later parts' terms wait in deferred_.
    std::vector<int> pair_owner_, bond_owner_;
    std::vector<std::vector<DeferredLoad>> deferred_;  // per part, room for its waiting terms
    std::vector<std::size_t> deferred_n_;              // per part, the pair terms waiting
    bool direct_ = true;                 // false: too many deferred terms, use the gather
    std::size_t waiting_ = 0;            // terms that may wait (over all pairs and bonds)
    long list_version_ = 0;              // bumped when the pair list or the bonds change
    long owner_key_[5] = {-1, -1, -1, -1, -1};  // parts, list version, n, pairs, bonds
    // Plane contacts: history per particle and plane.
    std::vector<Vec3> plane_xi_, plane_mr_;
    std::vector<std::uint8_t> plane_hist_;  // 1: the history may be non-zero (cleared when apart)
    // Mesh contacts: candidates (particle, triangle) per mesh, CSR by particle.
    struct MeshCandidates {
        std::vector<Index> particle;
        std::vector<int> tri;
        std::vector<Vec3> xi, mr;
        std::vector<double> delta;  // overlap of an accepted contact, 0 otherwise
        std::vector<int> off;       // per particle
    };
    std::vector<MeshCandidates> mesh_cand_;
    struct MeshCandidate {  // rebuild_lists(): one (particle, triangle) with its history
        Id pid;
        Index p;
        int tri;
        Vec3 xi, mr;
    };
    std::vector<MeshCandidate> cand_old_, cand_now_;  // rebuild_lists()' buffers
    std::size_t list_builds_ = 0;                      // rebuild_lists() calls
    PhaseTimes phase_times_;
    std::vector<double> mesh_extent_;  // max vertex distance from the centre (rigid: constant)
    double mesh_time_at_build_ = 0;
    // Wall loads and external work, summed per fixed block of particles and
    // then over blocks in order: the same sums for any thread count.
    static constexpr std::size_t block_ = 256;
    std::vector<WallLoad> block_wall_;  // blocks x walls
    std::vector<double> block_work_;    // external work per block
    std::vector<double> block_kick_work_;  // the deferred second kick's, per block
    double pending_work_ = 0;           // a step's work whose kick is deferred
    bool no_ext_loads_ = false;         // in advance(): f_ext and t_ext are all +0.0
    std::vector<long> owner_wait_;      // update_owners(): waiting terms per part, pairs then bonds
    // Per part, its last pair and its last bond with a particle that an
    // earlier part owns (-1: none); the blocks after them skip the owner tests.
    std::vector<long> pair_last_shared_, bond_last_shared_;
    std::uint64_t indexed_edits_ = 0;   // bonds.edits after the last index_bonds()
    std::vector<WallPeak> wall_peaks_;
    std::vector<WallLoad> wall_loads_;
    std::vector<BreakEvent> events_;
    double work_in_ = 0;
    double mech0_ = 0;
    // Dissipation tally: normal, tangential, friction, rolling, bond, fracture.
    enum { t_normal, t_tangential, t_friction, t_rolling, t_bond, t_fracture, n_tally };
    double tally_[n_tally] = {0, 0, 0, 0, 0, 0};
    double tally_power_[5] = {0, 0, 0, 0, 0};  // powers of the last evaluation, W (t_normal..t_bond)
    double tally_spring_ = 0;                  // total tangential spring energy of the last evaluation, J
    static constexpr std::size_t pair_block_ = 2048;
    std::vector<double> block_tally_;   // particle blocks x 5 (walls: 4 powers, sum E_s)
    std::vector<double> pblock_tally_;  // pair blocks x 5, then bond blocks
    std::vector<double> pair_dn_, pair_es_;  // per pair: D_n, spring energy E_s
    std::vector<Vec3> pair_ft_, pair_ftd_, pair_m_; // per pair: F_t, dashpot F_td, rolling M on i
    std::vector<Vec3> bond_fd_, bond_md_;         // per bond: dashpot force and moment on b
    std::vector<double> bond_u_before_;           // per bond: energy before the step it broke in
    std::vector<Index> scratch_;
    std::vector<double> inv_mass_, inv_inertia_;  // set in initialise()
};

}  // namespace dem
