// The DEM side of the coupling (C++17; see dem_bridge.hpp).
#include "dem_bridge.hpp"

#include "surface_load_map.hpp"

#include "dem/core/abi.hpp"
#include "dem/core/abi_stamp.hpp"

#include "dem/io/breaks.hpp"
#include "dem/io/config.hpp"
#include "dem/io/csv.hpp"
#include "dem/io/frames.hpp"
#include "dem/io/vtk.hpp"
#include "dem/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <omp.h>
#include <sstream>
#include <stdexcept>

namespace clamfoam {

namespace fs = std::filesystem;
using dem::Index;
using dem::Vec3;

struct DemBridge::Impl {
    DemBridgeSettings settings;
    dem::Simulation sim;
    dem::io::RunSettings run;
    MomentCorrection correction = MomentCorrection::couple;
    std::vector<Index> surface;   // storage indices of the surface particles
    std::vector<Index> fixed;     // held particles (fixedParticles holder)
    int holder_wall = -1;         // index into wall_loads() (wall holder)
    Vec3 centre = Vec3::Zero();
    double mass = 0;
    double case_dt = 0;
    // The step and bond count of the last time-step check. Broken bonds only
    // lengthen the allowed step (their stiffness leaves the sums), so a step
    // once allowed stays allowed until the step changes or bonds form.
    double checked_dt = 0;
    std::size_t checked_bonds = 0;
    double min_radius = 0;
    // Nearest-particle grid and the positions it was built from.
    NearestPointLocator locator;
    std::vector<double> located_x;
    std::unique_ptr<dem::io::PvdSeries> pvd_particles, pvd_bonds;
    std::string output_dir;

    // Scratch of the per-fluid-step calls (assign, accumulate, apply), sized
    // once: no allocation in the coupling loop.
    mutable std::vector<double> xs;  // surface positions, 3 per particle
    mutable std::vector<std::size_t> util_at;  // bond_utilisation(): the bond of each type's maximum
    std::vector<double> F, T;        // mapped particle loads

    /// The surface particles' positions, into `xs`.
    const std::vector<double>& surface_x() const
    {
        xs.resize(3 * surface.size());
        for (std::size_t s = 0; s < surface.size(); ++s)
            for (int k = 0; k < 3; ++k) xs[3 * s + k] = sim.particles.x[surface[s]][k];
        return xs;
    }
};

namespace {

std::string fmt(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

// The model's `surface` flags, by particle id.
std::map<dem::Id, int> read_surface_flags(const fs::path& model_dir)
{
    const fs::path csv = fs::is_directory(model_dir) ? model_dir / "particles.csv" : model_dir;
    if (!fs::exists(csv)) throw std::runtime_error("clam model: no particle file " + csv.string());
    const dem::io::CsvRecords rows(csv);
    rows.require({"id", "surface"});
    std::map<dem::Id, int> flags;
    for (std::size_t r = 0; r < rows.size(); ++r)
        flags[static_cast<dem::Id>(rows.number(r, "id"))] = rows.number(r, "surface") != 0 ? 1 : 0;
    return flags;
}

}  // namespace

// libclamdem is checked against the headers this file was compiled with
// before anything of it is constructed (a stale libdemCoupling would
// otherwise misread its layout).
DemBridge::DemBridge(const DemBridgeSettings& settings) : impl_((dem::check_abi(CLAMDEM_ABI_STAMP, "libdemCoupling"), new Impl))
{
    Impl& m = *impl_;
    m.settings = settings;
    try {
        m.run = dem::io::load_case(settings.case_file, m.sim);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("DEM case: ") + e.what());
    }
    dem::Simulation& sim = m.sim;
    dem::ParticleStore& p = sim.particles;
    if (p.size() == 0) throw std::runtime_error("DEM case " + settings.case_file + " has no particles");

    // Surface flags from the clam model, matched by id (none without a model:
    // every particle is the case's own, none on the surface).
    const bool has_model = !settings.model_dir.empty();
    std::map<dem::Id, int> flags;
    if (has_model) flags = read_surface_flags(settings.model_dir);
    else
        for (std::size_t i = 0; i < p.size(); ++i) flags[p.id[i]] = 0;
    if (has_model && flags.size() != p.size())
        throw std::runtime_error("the DEM case has " + std::to_string(p.size()) + " particles, the clam model "
                                 + settings.model_dir + " " + std::to_string(flags.size())
                                 + ": the case's particles.file must be the model's particles.csv");
    // Placement: x = R x_model + position (model origin = centre of mass).
    Eigen::Matrix3d R;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) R(a, b) = settings.rotation[3 * a + b];
    if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-9 || R.determinant() < 0)
        throw std::runtime_error("clam placement: the orientation is not a rotation");
    m.centre = Vec3(settings.position[0], settings.position[1], settings.position[2]);
    const Vec3 lo(settings.holder_box_min[0], settings.holder_box_min[1], settings.holder_box_min[2]);
    const Vec3 hi(settings.holder_box_max[0], settings.holder_box_max[1], settings.holder_box_max[2]);
    m.min_radius = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto it = flags.find(p.id[i]);
        if (it == flags.end())
            throw std::runtime_error("particle " + std::to_string(p.id[i]) + " is not in the clam model "
                                     + settings.model_dir);
        const Vec3 xm = p.x[i];
        if (settings.holder_type == "fixedParticles" && settings.holder_box_given)
            p.fixed[i] = (xm.array() >= lo.array()).all() && (xm.array() <= hi.array()).all();
        p.x[i] = R * xm + m.centre;
        p.v[i] = R * p.v[i];
        if (it->second) m.surface.push_back(static_cast<Index>(i));
        if (p.fixed[i]) m.fixed.push_back(static_cast<Index>(i));
        m.min_radius = std::min(m.min_radius, p.radius[i]);
    }
    if (has_model && m.surface.empty())
        throw std::runtime_error("the clam model has no surface particles (column 'surface')");
    if (settings.threads > 0) omp_set_num_threads(settings.threads);
    else if (m.run.threads > 0) omp_set_num_threads(m.run.threads);
    try {
        sim.initialise();
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("DEM initialisation: ") + e.what());
    }
    for (std::size_t i = 0; i < p.size(); ++i) m.mass += p.mass[i];
    m.case_dt = sim.settings.time_step;

    if (settings.holder_type == "fixedParticles") {
        if (m.fixed.empty())
            throw std::runtime_error(settings.holder_box_given
                                         ? "holder: the box selects no particle (the box is in the model frame)"
                                         : "holder fixedParticles: give a box, or a 'fixed' column in the particle file");
    } else if (settings.holder_type == "wall") {
        const auto names = sim.wall_names();
        for (std::size_t w = 0; w < names.size(); ++w)
            if (names[w] == settings.holder_wall) m.holder_wall = static_cast<int>(w);
        if (m.holder_wall < 0) {
            std::string valid;
            for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
            throw std::runtime_error("holder: no wall '" + settings.holder_wall + "' in the DEM case; walls: "
                                     + (valid.empty() ? "(none)" : valid));
        }
    } else if (settings.holder_type != "none") {
        throw std::runtime_error("holder type '" + settings.holder_type
                                 + "' unknown; valid: fixedParticles, wall, none");
    }
}

DemBridge::~DemBridge() = default;

std::size_t DemBridge::n_surface() const { return impl_->surface.size(); }
double DemBridge::time() const { return impl_->sim.time(); }
long DemBridge::step_index() const { return impl_->sim.step_index(); }
double DemBridge::case_time_step() const { return impl_->case_dt; }
double DemBridge::allowed_time_step() const { return impl_->sim.time_step_report().allowed; }
std::string DemBridge::time_step_limit() const
{
    const auto r = impl_->sim.time_step_report();
    const dem::TimeStepLimit& l = r.limit();
    return r.limiting + (l.set_by.empty() ? "" : " (" + l.set_by + ")");
}
double DemBridge::centre(int k) const { return impl_->centre[k]; }
double DemBridge::clam_mass() const { return impl_->mass; }

std::vector<std::string> DemBridge::bond_type_names() const
{
    std::vector<std::string> n;
    for (const auto& t : impl_->sim.bond_types) n.push_back(t.name);
    return n;
}

std::string DemBridge::describe() const
{
    const Impl& m = *impl_;
    std::ostringstream o;
    o << "    DEM case " << m.settings.case_file << ", clam model "
      << (m.settings.model_dir.empty() ? std::string("(none)") : m.settings.model_dir) << "\n"
      << "    particles " << m.sim.particles.size() << " (surface " << m.surface.size() << ", held "
      << m.fixed.size() << "), bonds " << m.sim.bonds.size() << ", clam mass " << fmt(m.mass) << " kg\n"
      << "    DEM time step " << fmt(m.case_dt) << " s (allowed " << fmt(allowed_time_step()) << " s, set by "
      << time_step_limit() << ")\n"
      << "    holder: " << m.settings.holder_type
      << (m.holder_wall >= 0 ? " '" + m.settings.holder_wall + "'" : std::string()) << "; OpenMP threads " << omp_get_max_threads();
    return o.str();
}

void DemBridge::set_moment_correction(const std::string& name)
{
    try {
        impl_->correction = moment_correction_from_name(name);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("momentCorrection: ") + e.what());
    }
}

std::vector<double> DemBridge::surface_positions() const { return impl_->surface_x(); }  // a copy

void DemBridge::assign(const double* points, std::size_t n, std::vector<std::size_t>& nearest)
{
    Impl& m = *impl_;
    const std::vector<double>& x = m.surface_x();
    bool rebuild = m.located_x.size() != x.size();
    const double tol2 = std::pow(0.25 * m.min_radius, 2);
    for (std::size_t s = 0; !rebuild && s < m.surface.size(); ++s) {
        const double dx = x[3 * s] - m.located_x[3 * s], dy = x[3 * s + 1] - m.located_x[3 * s + 1],
                     dz = x[3 * s + 2] - m.located_x[3 * s + 2];
        rebuild = dx * dx + dy * dy + dz * dz > tol2;
    }
    const bool same_points = !rebuild && nearest.size() == n;
    if (rebuild) {
        m.locator.build(x.data(), m.surface.size());
        m.located_x = x;
    }
    if (same_points) return;  // the face set and the grid are unchanged
    nearest.resize(n);
    for (std::size_t f = 0; f < n; ++f) nearest[f] = m.locator.nearest(points + 3 * f);
}

void DemBridge::accumulate(const double* face_centres, const double* face_forces, std::size_t n_faces,
                           const std::size_t* nearest, double* force_acc, double* couple_acc, double* scales) const
{
    const std::vector<double>& x = impl_->surface_x();
    const double c[3] = {impl_->centre[0], impl_->centre[1], impl_->centre[2]};
    accumulate_face_loads(face_centres, face_forces, n_faces, nearest, x.data(), c, force_acc, couple_acc, scales);
}

AppliedLoad DemBridge::apply(const double* force_acc, const double* couple_acc, const double* target_force,
                             const double* target_moment, const double* scales)
{
    Impl& m = *impl_;
    const std::size_t ns = m.surface.size();
    const std::vector<double>& x = m.surface_x();
    const double c[3] = {m.centre[0], m.centre[1], m.centre[2]};
    std::vector<double>& F = m.F;
    std::vector<double>& T = m.T;
    F.resize(3 * ns);
    T.resize(3 * ns);
    const MappingDefect d = finish_surface_loads(m.correction, ns, x.data(), c, force_acc, couple_acc,
                                                 target_force, target_moment, scales, F.data(), T.data());
    AppliedLoad out;
    out.force_defect = d.force;
    out.moment_defect = d.moment;
    particle_load_totals(ns, x.data(), c, F.data(), T.data(), out.force, out.moment);
    // The load holds over the fluid step. The force of the last evaluation
    // (used by the first half kick of the next step) is brought up to date
    // with it, so the new load acts from the first substep on.
    dem::ParticleStore& p = m.sim.particles;
    for (std::size_t s = 0; s < ns; ++s) {
        const Index i = m.surface[s];
        const Vec3 fn(F[3 * s], F[3 * s + 1], F[3 * s + 2]), tn(T[3 * s], T[3 * s + 1], T[3 * s + 2]);
        p.f[i] += fn - p.f_ext[i];
        p.torque[i] += tn - p.t_ext[i];
        p.f_ext[i] = fn;
        p.t_ext[i] = tn;
    }
    return out;
}

double DemBridge::gravity(int k) const { return impl_->sim.settings.gravity[k]; }

void DemBridge::particle_state(std::vector<double>& x, std::vector<double>& v, std::vector<double>& radius) const
{
    const dem::ParticleStore& p = impl_->sim.particles;
    const std::size_t n = p.size();
    x.resize(3 * n);
    v.resize(3 * n);
    radius.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) {
            x[3 * i + k] = p.x[i][k];
            v[3 * i + k] = p.v[i][k];
        }
        radius[i] = p.radius[i];
    }
}

void DemBridge::set_particle_forces(const double* force)
{
    // As in apply(): the force of the last evaluation (used by the first
    // half kick of the next step) is brought up to date with the new load.
    dem::ParticleStore& p = impl_->sim.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3 fn(force[3 * i], force[3 * i + 1], force[3 * i + 2]);
        p.f[i] += fn - p.f_ext[i];
        p.torque[i] -= p.t_ext[i];
        p.f_ext[i] = fn;
        p.t_ext[i] = Vec3::Zero();
    }
}

void DemBridge::advance(long n, double dt)
{
    Impl& m = *impl_;
    if (n <= 0) return;
    if (dt != m.checked_dt || m.sim.bonds.size() != m.checked_bonds) {
        const double allowed = allowed_time_step();
        if (dt > allowed * (1 + 1e-12) && !m.sim.settings.allow_unsafe_time_step)
            throw std::runtime_error("DEM step " + fmt(dt) + " s exceeds the allowed " + fmt(allowed) + " s (set by "
                                     + time_step_limit() + ")");
        m.checked_dt = dt;
        m.checked_bonds = m.sim.bonds.size();
    }
    if (dt != m.sim.settings.time_step) m.sim.settings.time_step_source.clear();  // no longer the case file's
    m.sim.settings.time_step = dt;
    m.sim.advance(n);  // n steps, as step() gives them
    try {
        m.sim.check_finite();
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("DEM: ") + e.what());
    }
}

void DemBridge::holder_reaction(double* force, double* moment) const
{
    const Impl& m = *impl_;
    Vec3 F = Vec3::Zero(), M = Vec3::Zero();
    if (m.holder_wall >= 0) {
        // Load on the wall: force, torque about its reference point r0.
        const dem::WallLoad& L = m.sim.wall_loads()[m.holder_wall];
        const std::size_t np = m.sim.planes.size();
        const Vec3 r0 = static_cast<std::size_t>(m.holder_wall) < np
            ? m.sim.planes[m.holder_wall].point(m.sim.time())
            : m.sim.meshes[m.holder_wall - np].centre(m.sim.time());
        F = -L.force;
        M = -(L.torque + (r0 - m.centre).cross(L.force));
    } else {
        // A held particle is in equilibrium: the holder supplies -f, -torque.
        const dem::ParticleStore& p = m.sim.particles;
        for (Index i : m.fixed) {
            F -= p.f[i];
            M -= (p.x[i] - m.centre).cross(p.f[i]) + p.torque[i];
        }
    }
    for (int k = 0; k < 3; ++k) {
        force[k] = F[k];
        moment[k] = M[k];
    }
}

void DemBridge::bond_utilisation(std::vector<BondUtilisation>& u) const
{
    const Impl& m = *impl_;
    const dem::BondStore& b = m.sim.bonds;
    const dem::ParticleStore& p = m.sim.particles;
    const std::size_t nt = m.sim.bond_types.size();
    u.resize(nt);  // sized by the first call (the number of types is fixed)
    m.util_at.assign(nt, b.size());
    for (std::size_t t = 0; t < nt; ++t) {
        u[t].type = m.sim.bond_types[t].name;  // the same text: no reallocation
        u[t].utilisation = 0;
        u[t].broken = 0;
        for (double& c : u[t].position) c = 0;
        u[t].region = -1;
    }
    std::vector<std::size_t>& at = m.util_at;
    for (std::size_t k = 0; k < b.size(); ++k) {
        const int t = b.type[k];
        if (b.broken[k]) {
            ++u[t].broken;
        } else if (at[t] == b.size() || b.utilisation[k] > u[t].utilisation) {
            u[t].utilisation = b.utilisation[k];
            at[t] = k;
        }
    }
    for (std::size_t t = 0; t < nt; ++t) {
        if (at[t] == b.size()) continue;
        const Index i = b.a[at[t]], j = b.b[at[t]];
        const Vec3 c = 0.5 * (p.x[i] + p.x[j]);
        for (int k = 0; k < 3; ++k) u[t].position[k] = c[k];
        u[t].region = p.region[i] >= 0 ? p.region[i] : p.region[j];
    }
}

std::size_t DemBridge::broken_bonds() const { return impl_->sim.break_events().size(); }

void DemBridge::open_output(const std::string& dir_name, bool resume, double time)
{
    Impl& m = *impl_;
    m.output_dir = dir_name;
    const fs::path dir(dir_name);
    fs::create_directories(dir / "vtk");
    m.pvd_particles.reset(new dem::io::PvdSeries(dir / "particles.pvd", resume));
    m.pvd_bonds.reset(new dem::io::PvdSeries(dir / "bonds.pvd", resume));
    if (resume) {
        m.pvd_particles->drop_after(time);
        m.pvd_bonds->drop_after(time);
    }
}

void DemBridge::write_output(const std::string& tag, double time)
{
    Impl& m = *impl_;
    if (!m.pvd_particles) throw std::logic_error("DemBridge::write_output before open_output");
    const fs::path dir(m.output_dir);
    const dem::Simulation& s = m.sim;
    const dem::ParticleStore& p = s.particles;
    const std::size_t n = p.size();
    std::vector<std::uint8_t> surf(n, 0);
    for (Index i : m.surface) surf[i] = 1;
    {
        // The shared frame plus what the coupling adds: the surface flag and the fluid loads.
        dem::io::VtpData d = dem::io::particle_frame(s);
        d.time = time;
        d.point_data.push_back(dem::io::VtkArray::uint8("surface", 1, surf));
        d.point_data.push_back(dem::io::VtkArray::uint8("fixed", 1, p.fixed));
        d.point_data.push_back(dem::io::VtkArray::vectors("fluid_force", p.f_ext));
        d.point_data.push_back(dem::io::VtkArray::vectors("fluid_torque", p.t_ext));
        const std::string name = "particles_" + tag + ".vtp";
        dem::io::write_vtp(dir / "vtk" / name, d);
        m.pvd_particles->add(time, fs::path("vtk") / name);
    }
    {
        const std::string name = "bonds_" + tag + ".vtp";
        dem::io::VtpData d = dem::io::bond_frame(s);
        d.time = time;
        dem::io::write_vtp(dir / "vtk" / name, d);
        m.pvd_bonds->add(time, fs::path("vtk") / name);
    }
    dem::io::write_breaks(s, dir / "breaks.csv");
}

void DemBridge::write_checkpoint(const std::string& file) const
{
    fs::create_directories(fs::path(file).parent_path());
    impl_->sim.write_checkpoint(file);
}

void DemBridge::read_checkpoint(const std::string& file, bool warn)
{
    try {
        std::ostringstream dropped;
        impl_->sim.read_checkpoint(file, warn ? std::cerr : dropped);
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("DEM restart: ") + e.what());
    }
    // The holder's particles come from demCouplingProperties, the flags
    // from the checkpoint: a holder changed since would hold the one set
    // and report the reaction of the other.
    const auto& fixed = impl_->sim.particles.fixed;
    const auto held = static_cast<std::size_t>(std::count_if(fixed.begin(), fixed.end(), [](std::uint8_t f) { return f != 0; }));
    bool same = held == impl_->fixed.size();
    for (std::size_t k = 0; same && k < impl_->fixed.size(); ++k) same = fixed[impl_->fixed[k]] != 0;
    if (!same)
        throw std::runtime_error("DEM restart: " + file + ": the checkpoint holds " + std::to_string(held)
                                 + " particles fixed, the holder in demCouplingProperties selects "
                                 + std::to_string(impl_->fixed.size())
                                 + (held == impl_->fixed.size() ? " others" : "")
                                 + ": the holder was changed after the checkpoint was written. Restore it, or start"
                                   " again from the initial time");
    impl_->located_x.clear();
    impl_->checked_dt = 0;  // the intact bonds may differ: check the step again
}

long DemBridge::checkpoint_step(const std::string& file)
{
    try {
        return dem::Simulation::read_checkpoint_header(file).step;
    } catch (const std::exception& e) {
        throw std::runtime_error(std::string("DEM restart: ") + e.what());
    }
}

}  // namespace clamfoam
