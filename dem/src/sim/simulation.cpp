#include "dem/sim/simulation.hpp"

#include "dem/bond/strength_scatter.hpp"
#include "dem/contact/hertz_mindlin.hpp"
#include "dem/core/vec3_columns.hpp"

#include "src/contact/contact_block.hpp"
#include "src/sim/drift_block.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <limits>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <set>
#include <sstream>
#include <type_traits>

namespace dem {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// +0.0, bit for bit (-0.0 would give other bits in F = m g + f_ext).
inline bool positive_zero(double v) { return v == 0.0 && !std::signbit(v); }

std::string fmt(double v)
{
    std::ostringstream s;
    s.precision(4);
    s << v;
    return s.str();
}

}  // namespace

int Simulation::bond_type_of(int ma, int mb) const
{
    for (std::size_t k = 0; k < bond_types.size(); ++k) {
        const BondType& t = bond_types[k];
        if ((t.material_a == ma && t.material_b == mb) || (t.material_a == mb && t.material_b == ma))
            return static_cast<int>(k);
    }
    return -1;
}

std::vector<std::string> Simulation::wall_names() const
{
    std::vector<std::string> n;
    for (const auto& p : planes) n.push_back(p.name);
    for (const auto& m : meshes) n.push_back(m.name);
    return n;
}

std::string Simulation::missing_interaction() const
{
    std::set<int> used;
    for (int m : particles.material) used.insert(m);
    std::set<int> wall_mats;
    for (const auto& p : planes) wall_mats.insert(p.material);
    for (const auto& m : meshes) wall_mats.insert(m.material);
    for (int a : used) {
        for (int b : used)
            if (!materials.has_interaction(a, b))
                return "no entry for the material pair [" + materials[a].name + ", " + materials[b].name + "]";
        for (int w : wall_mats)
            if (!materials.has_interaction(a, w))
                return "no entry for the material pair [" + materials[a].name + ", " + materials[w].name
                       + "] (particle on wall)";
    }
    return "";
}

void Simulation::prepare()
{
    const std::size_t n = particles.size();
    if (materials.size() == 0) throw InputError("no materials are defined");
    if (particles.body.size() != n || particles.region.size() != n || particles.fixed.size() != n)
        throw InputError("particle store: the body, region and fixed arrays must have one entry per particle (use ParticleStore::add)");
    for (std::size_t i = 0; i < n; ++i) {
        const std::string who = "particle " + std::to_string(particles.id[i]);
        if (!(particles.radius[i] > 0.0) || !std::isfinite(particles.radius[i]))
            throw InputError(who + ": radius " + fmt(particles.radius[i]) + " m is outside the accepted range (0, inf)");
        if (!(particles.contact_radius[i] >= particles.radius[i]) || !std::isfinite(particles.contact_radius[i]))
            throw InputError(who + ": contact radius " + fmt(particles.contact_radius[i])
                             + " m must be finite and >= the radius " + fmt(particles.radius[i]) + " m");
        if (particles.material[i] < 0 || particles.material[i] >= materials.size())
            throw InputError(who + ": material index out of range");
    }
    {
        std::vector<Id> ids = particles.id;
        std::sort(ids.begin(), ids.end());
        const auto dup = std::adjacent_find(ids.begin(), ids.end());
        if (dup != ids.end()) throw InputError("particle id " + std::to_string(*dup) + " is used twice");
    }
    if (const std::string m = missing_interaction(); !m.empty()) throw InputError("interactions: " + m);
    materials.finalise(settings.edem_damping);
    particles.finalise(materials);
    inv_mass_.resize(n);
    inv_inertia_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        inv_mass_[i] = 1.0 / particles.mass[i];
        inv_inertia_[i] = 1.0 / particles.inertia[i];
    }
    rolling_ = make_rolling_law(settings.rolling_law, settings.rolling_coeffs, "contact.rolling");
    if (settings.skin <= 0.0) {
        double rmax = 0.0;
        for (double r : particles.radius) rmax = std::max(rmax, r);
        settings.skin = 0.1 * rmax;
    }
    search_radius_ = particles.radius;
    for (auto& m : meshes) m.move_to(time_);
    plane_xi_.assign(n * planes.size(), Vec3::Zero());
    plane_mr_.assign(n * planes.size(), Vec3::Zero());
    plane_hist_.assign(n * planes.size(), 0);
    mesh_cand_.assign(meshes.size(), MeshCandidates{});
    mesh_extent_.assign(meshes.size(), 0.0);
    for (std::size_t m = 0; m < meshes.size(); ++m)
        for (const auto& v : meshes[m].vertices0)
            mesh_extent_[m] = std::max(mesh_extent_[m], (v - meshes[m].centre0).norm());
    const std::size_t nw = planes.size() + meshes.size();
    const std::size_t nblocks = (n + block_ - 1) / block_;
    block_wall_.assign(nblocks * nw, WallLoad{});
    block_work_.assign(nblocks, 0.0);
    block_kick_work_.assign(nblocks, 0.0);
    block_tally_.assign(nblocks * 5, 0.0);
    wall_loads_.assign(nw, WallLoad{});
    wall_peaks_.assign(nw, WallPeak{});
    if (bonds_changed()) index_bonds();  // bonds added through the API
    if (settings.form_bonds && !bonds_formed_ && time_ >= settings.bond_formation_time) create_bonds();
}

void Simulation::initialise()
{
    prepare();
    check_time_step();  // once: create_bonds() checks only after initialisation
    initialised_ = true;
    rebuild_lists();
    check_coincident();
    compute_forces(false);
    check_finite();
    mech0_ = mechanical_energy();
    phase_times_ = PhaseTimes{};  // the steps' phases only
}

void Simulation::check_coincident() const
{
    // Two centres at one point have no contact normal: the first force
    // would be 0/0. Any pair that close is among the neighbour pairs.
    for (const Pair& p : pairs_) {
        const Vec3 d = particles.x[p.j] - particles.x[p.i];
        const double r = std::min(particles.radius[p.i], particles.radius[p.j]);
        if (d.norm() <= 1e-9 * r) {
            std::ostringstream m;
            m << "particles " << particles.id[p.i] << " and " << particles.id[p.j] << " (materials '"
              << materials[particles.material[p.i]].name << "', '" << materials[particles.material[p.j]].name
              << "') have their centres at one point (" << particles.x[p.i].x() << ", " << particles.x[p.i].y() << ", "
              << particles.x[p.i].z() << ") m, " << d.norm() << " m apart: a particle given twice?";
            throw InputError(m.str());
        }
    }
}

std::size_t Simulation::create_bonds()
{
    std::vector<Pair> cand;
    CellList cl;
    cl.find_pairs(particles.x, particles.contact_radius, particles.id, 0.0, cand);
    // Existing bonds (e.g. read from a model file) are kept, not doubled.
    std::set<std::pair<Id, Id>> existing;
    for (std::size_t k = 0; k < bonds.size(); ++k)
        existing.insert({particles.id[bonds.a[k]], particles.id[bonds.b[k]]});
    std::size_t made = 0;
    for (const Pair& p : cand) {
        if (particles.body[p.i] != particles.body[p.j]) continue;
        const int t = bond_type_of(particles.material[p.i], particles.material[p.j]);
        if (t < 0) continue;
        if (existing.count({particles.id[p.i], particles.id[p.j]})) continue;
        const double rb = bond_types[t].radius_factor * std::min(particles.radius[p.i], particles.radius[p.j]);
        bonds.add(p.i, p.j, t, rb, particles.x[p.i], particles.x[p.j]);
        ++made;
    }
    index_bonds();
    bonds_formed_ = true;
    if (initialised_) check_time_step();
    return made;
}

void Simulation::index_bonds()
{
    // Keep bonds in global-id order (a, b) so gathers are order-independent.
    std::vector<std::size_t> order(bonds.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    auto lo = [&](std::size_t k) { return std::min(particles.id[bonds.a[k]], particles.id[bonds.b[k]]); };
    auto hi = [&](std::size_t k) { return std::max(particles.id[bonds.a[k]], particles.id[bonds.b[k]]); };
    std::sort(order.begin(), order.end(), [&](std::size_t u, std::size_t v) {
        return lo(u) != lo(v) ? lo(u) < lo(v) : hi(u) < hi(v);
    });
    // A bond added through the API with the higher id first is turned round:
    // the loads on b become those on a (F_s, M_b and the normal change sign;
    // F_n and the twist M_t n do not).
    BondStore sorted;
    for (std::size_t k : order) {
        const bool turn = particles.id[bonds.a[k]] > particles.id[bonds.b[k]];
        const Index ia = turn ? bonds.b[k] : bonds.a[k], ib = turn ? bonds.a[k] : bonds.b[k];
        const double sign = turn ? -1.0 : 1.0;
        sorted.add(ia, ib, bonds.type[k], bonds.radius[k], particles.x[ia], particles.x[ib]);
        const std::size_t s = sorted.size() - 1;
        sorted.length0[s] = bonds.length0[k];
        sorted.broken[s] = bonds.broken[k];
        sorted.Fn[s] = bonds.Fn[k];
        sorted.Fs.set(s, sign * bonds.Fs.get(k));
        sorted.Mt[s] = bonds.Mt[k];
        sorted.Mb.set(s, sign * bonds.Mb.get(k));
        sorted.n_prev.set(s, sign * bonds.n_prev.get(k));
        sorted.utilisation[s] = bonds.utilisation[k];
    }
    sorted.edits = bonds.edits + 1;  // a store of its own: counted on from the old one
    bonds = std::move(sorted);
    // Weibull strength factors, from the ids (strength_scatter.hpp); only
    // stored when some bond type has scatter.
    bool scatter = false;
    for (const BondType& t : bond_types) scatter = scatter || t.strength_weibull_modulus > 0.0;
    if (scatter) {
        bonds.strength_factor.resize(bonds.size());
        for (std::size_t k = 0; k < bonds.size(); ++k)
            bonds.strength_factor[k] = bond_strength_factor(settings.bond_options.scatter_seed, particles.id[bonds.a[k]],
                                                            particles.id[bonds.b[k]],
                                                            bond_types[bonds.type[k]].strength_weibull_modulus);
    }
    // Bond gather CSR: filled in bond order, so each particle's partners come
    // out in increasing id (the argument of rebuild_lists()).
    const std::size_t n = particles.size();
    bgather_off_.assign(n + 1, 0);
    ++list_version_;
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        ++bgather_off_[bonds.a[k] + 1];
        ++bgather_off_[bonds.b[k] + 1];
    }
    for (std::size_t i = 0; i < n; ++i) bgather_off_[i + 1] += bgather_off_[i];
    bgather_.assign(bgather_off_[n], 0);
    std::vector<int> next(bgather_off_.begin(), bgather_off_.end() - 1);
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        bgather_[next[bonds.b[k]]++] = static_cast<int>(2 * k + 1);
        bgather_[next[bonds.a[k]]++] = static_cast<int>(2 * k);
    }
    indexed_edits_ = bonds.edits;
}

TimeStepReport Simulation::time_step_report() const
{
    TimeStepReport r;
    r.rayleigh.value = r.bond_translational.value = r.bond_rotational.value = inf;
    const std::size_t n = particles.size();
    // The limiting particles are found first and described once.
    std::size_t ray = n, trans = n, rot = n;
    for (std::size_t i = 0; i < n; ++i) {
        const Material& m = materials[particles.material[i]];
        const double rad = particles.radius[i];
        const double dt = pi * rad * std::sqrt(m.density / m.shear_modulus) / (0.1631 * m.poisson_ratio + 0.8766);
        if (dt < r.rayleigh.value) {
            r.rayleigh.value = dt;
            ray = i;
        }
    }
    if (ray < n)
        r.rayleigh.set_by = "material '" + materials[particles.material[ray]].name + "' (particle "
                            + std::to_string(particles.id[ray]) + ", r = " + fmt(particles.radius[ray]) + " m)";
    std::vector<double> kt(n, 0.0), kr(n, 0.0), zeta(n, 0.0);
    std::vector<int> stiffest(n, -1);
    std::vector<double> kmax(n, 0.0);
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        if (bonds.broken[k]) continue;
        const BondType& t = bond_types[bonds.type[k]];
        for (Index q : {bonds.a[k], bonds.b[k]}) zeta[q] = std::max(zeta[q], t.damping_ratio);
        const double rb = bonds.radius[k];
        const double A = pi * rb * rb, I = 0.25 * pi * rb * rb * rb * rb, J = 2 * I;
        const double s = std::max(t.normal_stiffness, t.shear_stiffness);
        const double krot = std::max(t.normal_stiffness * I, t.shear_stiffness * J);
        const Index ia = bonds.a[k], ib = bonds.b[k];
        const double L = bonds.length0[k];
        const double la = L * particles.radius[ia] / (particles.radius[ia] + particles.radius[ib]);
        const double lb = L - la;
        kt[ia] += s * A;
        kt[ib] += s * A;
        kr[ia] += krot + s * A * la * la;
        kr[ib] += krot + s * A * lb * lb;
        for (Index q : {ia, ib})
            if (s * A > kmax[q]) {
                kmax[q] = s * A;
                stiffest[q] = bonds.type[k];
            }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (kt[i] <= 0.0) continue;
        // The bond dashpots lower the critical step (see the header).
        const double damped = std::sqrt(1.0 + 16.0 * zeta[i] * zeta[i]) - 4.0 * zeta[i];
        const double dtt = 2.0 * std::sqrt(particles.mass[i] / kt[i]) * damped;
        const double dtr = 2.0 * std::sqrt(particles.inertia[i] / kr[i]) * damped;
        if (dtt < r.bond_translational.value) {
            r.bond_translational.value = dtt;
            trans = i;
        }
        if (dtr < r.bond_rotational.value) {
            r.bond_rotational.value = dtr;
            rot = i;
        }
    }
    const auto bonded_at = [&](std::size_t i) {
        return "bond type '" + bond_types[stiffest[i]].name + "' at particle " + std::to_string(particles.id[i])
               + " (material '" + materials[particles.material[i]].name + "')";
    };
    if (trans < n) r.bond_translational.set_by = bonded_at(trans);
    if (rot < n) r.bond_rotational.set_by = bonded_at(rot);
    r.safety_factor = settings.safety_factor;
    const TimeStepLimit& lim = r.limit();
    r.limiting = &lim == &r.rayleigh               ? "Rayleigh time step"
                 : &lim == &r.bond_translational ? "translational bond limit"
                                                 : "rotational bond limit";
    r.allowed = settings.safety_factor * lim.value;
    return r;
}

void Simulation::check_time_step() const
{
    const double dt = settings.time_step;
    const std::string key = settings.time_step_source.empty() ? "time.step" : settings.time_step_source;
    if (!(dt > 0.0) || !std::isfinite(dt))
        throw InputError(key + " = " + fmt(dt) + " s is outside the accepted range (0, inf)");
    if (!(settings.safety_factor > 0.0 && settings.safety_factor <= max_safety_factor))
        throw InputError("time.safety_factor = " + fmt(settings.safety_factor) + " is outside (0, "
                         + fmt(max_safety_factor) + "] (the bond limits are single-particle estimates; a bonded "
                           "pair's critical step is about 0.7 of them)");
    const TimeStepReport r = time_step_report();
    if (dt <= r.allowed) return;
    const TimeStepLimit& lim = r.limit();
    const std::string msg = key + " = " + fmt(dt) + " s exceeds the allowed " + fmt(r.allowed) + " s = "
                            + fmt(r.safety_factor) + " x the " + r.limiting + " " + fmt(lim.value)
                            + " s, set by " + lim.set_by;
    if (!settings.allow_unsafe_time_step)  // a command-line step (--dt) has no time.allow_unsafe beside it
        throw InputError(msg + (key.rfind("--", 0) == 0 ? "; give a smaller " + key
                                                        : "; reduce time.step or set time.allow_unsafe: true"));
    std::cerr << "warning: " << msg << " (allowed by time.allow_unsafe)\n";
}

void Simulation::rebuild_lists()
{
    const std::size_t n = particles.size();
    // Keep the old pairs and their history to carry it over (the buffers
    // swap, so a rebuild allocates nothing once they have grown).
    std::vector<Pair>& old_pairs = prev_pairs_;
    std::vector<Vec3>& old_xi = prev_xi_;
    std::vector<Vec3>& old_mr = prev_mr_;
    std::vector<std::uint8_t>& old_touch = prev_touch_;
    old_pairs.swap(pairs_);
    old_xi.swap(pair_xi_);
    old_mr.swap(pair_mr_);
    old_touch.swap(pair_touch_);
    cells_.find_pairs(particles.x, search_radius_, particles.id, settings.skin, pairs_);
    const std::size_t np = pairs_.size();
    pair_xi_.assign(np, Vec3::Zero());
    pair_mr_.assign(np, Vec3::Zero());
    pair_touch_.assign(np, 0);
    pair_f_.resize(np);
    pair_ti_.resize(np);
    pair_tj_.resize(np);
    pair_dn_.resize(np);
    pair_es_.resize(np);
    pair_ft_.resize(np);
    pair_ftd_.resize(np);
    pair_m_.resize(np);
    set_pair_coeffs();
    {
        const auto& id = particles.id;
        std::size_t o = 0;
        for (std::size_t k = 0; k < np && o < old_pairs.size(); ++k) {
            const Id a = id[pairs_[k].i], b = id[pairs_[k].j];
            while (o < old_pairs.size()) {
                const Id oa = id[old_pairs[o].i], ob = id[old_pairs[o].j];
                if (oa < a || (oa == a && ob < b)) { ++o; continue; }
                if (oa == a && ob == b) {
                    pair_xi_[k] = old_xi[o];
                    pair_mr_[k] = old_mr[o];
                    pair_touch_[k] = old_touch[o];
                }
                break;
            }
        }
    }
    // Gather CSR: in pair order each particle meets first the pairs where it
    // is j (partner id lower, increasing) and then those where it is i
    // (partner id higher, increasing): the segment comes out sorted.
    pgather_off_.assign(n + 1, 0);
    for (const Pair& p : pairs_) {
        ++pgather_off_[p.i + 1];
        ++pgather_off_[p.j + 1];
    }
    for (std::size_t i = 0; i < n; ++i) pgather_off_[i + 1] += pgather_off_[i];
    pgather_.resize(pgather_off_[n]);
    scratch_.assign(pgather_off_.begin(), pgather_off_.end() - 1);
    for (std::size_t k = 0; k < np; ++k) {
        pgather_[scratch_[pairs_[k].i]++] = static_cast<int>(2 * k);
        pgather_[scratch_[pairs_[k].j]++] = static_cast<int>(2 * k + 1);
    }
    // Mesh candidates: (particle, triangle) within r + skin.
    double rmax = 0.0;
    for (double r : particles.radius) rmax = std::max(rmax, r);
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const MeshWall& w = meshes[m];
        MeshCandidates& mc = mesh_cand_[m];
        // The buffers keep their room from one rebuild to the next: no allocation
        // once they have grown (std::sort allocates nothing; std::stable_sort would).
        using Cand = MeshCandidate;
        std::vector<Cand>& old = cand_old_;
        std::vector<Cand>& now = cand_now_;
        old.clear();
        now.clear();
        for (std::size_t i = 0; i < n; ++i)
            for (int c = mc.off.empty() ? 0 : mc.off[i]; !mc.off.empty() && c < mc.off[i + 1]; ++c)
                old.push_back(Cand{particles.id[i], static_cast<Index>(i), mc.tri[c], mc.xi[c], mc.mr[c]});
        for (std::size_t t = 0; t < w.triangles.size(); ++t) {
            const Vec3& a = w.vertices[w.triangles[t][0]];
            const Vec3& b = w.vertices[w.triangles[t][1]];
            const Vec3& c = w.vertices[w.triangles[t][2]];
            const Vec3 pad = Vec3::Constant(rmax + settings.skin);
            scratch_.clear();
            cells_.query_box(a.cwiseMin(b).cwiseMin(c) - pad, a.cwiseMax(b).cwiseMax(c) + pad, scratch_);
            for (Index i : scratch_) {
                TriFeature f;
                const Vec3 cp = closest_point_on_triangle(particles.x[i], a, b, c, f);
                const double lim = particles.radius[i] + settings.skin;
                if ((cp - particles.x[i]).squaredNorm() < lim * lim)
                    now.push_back(Cand{particles.id[i], i, static_cast<int>(t), Vec3::Zero(), Vec3::Zero()});
            }
        }
        auto less = [](const Cand& u, const Cand& v) { return u.pid != v.pid ? u.pid < v.pid : u.tri < v.tri; };
        std::sort(now.begin(), now.end(), less);
        std::sort(old.begin(), old.end(), less);
        std::size_t o = 0;
        for (Cand& c : now) {
            while (o < old.size() && less(old[o], c)) ++o;
            if (o < old.size() && old[o].pid == c.pid && old[o].tri == c.tri) {
                c.xi = old[o].xi;
                c.mr = old[o].mr;
            }
        }
        // CSR by storage index; within a particle, triangles ascending.
        std::sort(now.begin(), now.end(),
                  [](const Cand& u, const Cand& v) { return u.p != v.p ? u.p < v.p : u.tri < v.tri; });
        mc.off.assign(n + 1, 0);
        mc.particle.resize(now.size());
        mc.tri.resize(now.size());
        mc.xi.resize(now.size());
        mc.mr.resize(now.size());
        mc.delta.assign(now.size(), 0.0);
        for (std::size_t c = 0; c < now.size(); ++c) {
            ++mc.off[now[c].p + 1];
            mc.particle[c] = now[c].p;
            mc.tri[c] = now[c].tri;
            mc.xi[c] = now[c].xi;
            mc.mr[c] = now[c].mr;
        }
        for (std::size_t i = 0; i < n; ++i) mc.off[i + 1] += mc.off[i];
    }
    mesh_time_at_build_ = time_;
    tracker_.reset(particles.x);
    ++list_version_;
    ++list_builds_;
}

void Simulation::set_pair_coeffs()
{
    // Particles of the same material, radius, mass and inertia share a class. With
    // few classes the table holds the constants of each pair of classes, so
    // the pair loop reads them from a table in L1 instead of 48 bytes per
    // pair from memory; otherwise it holds one entry per pair. The entries
    // are the same values either way: contact_coeffs of the same inputs.
    constexpr int max_classes = 8;
    const ParticleStore& p = particles;
    const std::size_t n = p.size(), np = pairs_.size();
    auto coeffs = [&](Index i, Index j) {
        return contact_coeffs(materials.pair(p.material[i], p.material[j]),
                              p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]),
                              p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]));
    };
    // The rolling constants, as the pair loop computed them for each contact.
    auto rolling = [&](Index i, Index j) {
        const double Ii = p.inertia[i] + p.mass[i] * p.radius[i] * p.radius[i];
        const double Ij = p.inertia[j] + p.mass[j] * p.radius[j] * p.radius[j];
        return RollingConsts{materials.pair(p.material[i], p.material[j]).mu_r,
                             p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]), Ii * Ij / (Ii + Ij),
                             p.inertia[i] * p.inertia[j] / (p.inertia[i] + p.inertia[j])};
    };
    const bool roll = rolling_ != nullptr;
    Index rep[max_classes];
    int nc = 0;
    particle_class_.resize(n);
    for (std::size_t i = 0; i < n && nc <= max_classes; ++i) {
        int c = 0;
        while (c < nc && !(p.material[rep[c]] == p.material[i] && p.radius[rep[c]] == p.radius[i]
                           && p.mass[rep[c]] == p.mass[i] && p.inertia[rep[c]] == p.inertia[i]))
            ++c;
        if (c == nc) {
            if (nc == max_classes) {
                nc = max_classes + 1;  // too many: one entry per pair
                break;
            }
            rep[nc++] = static_cast<Index>(i);
        }
        particle_class_[i] = c;
    }
    pair_cidx_.resize(np);
    if (nc <= max_classes) {
        coeff_table_.resize(static_cast<std::size_t>(nc) * nc);
        roll_table_.resize(roll ? coeff_table_.size() : 0);
        for (int a = 0; a < nc; ++a)
            for (int b = 0; b < nc; ++b) {
                coeff_table_[a * nc + b] = coeffs(rep[a], rep[b]);
                if (roll) roll_table_[a * nc + b] = rolling(rep[a], rep[b]);
            }
        for (std::size_t k = 0; k < np; ++k)
            pair_cidx_[k] = particle_class_[pairs_[k].i] * nc + particle_class_[pairs_[k].j];
    } else {
        if (np > static_cast<std::size_t>(std::numeric_limits<int>::max() / contact_kernel::kCoeffs))
            throw StateError("too many contact pairs for the pair kernel's index (" + std::to_string(np) + ")");
        coeff_table_.resize(np);
        roll_table_.resize(roll ? np : 0);
        for (std::size_t k = 0; k < np; ++k) {
            coeff_table_[k] = coeffs(pairs_[k].i, pairs_[k].j);
            if (roll) roll_table_[k] = rolling(pairs_[k].i, pairs_[k].j);
            pair_cidx_[k] = static_cast<int>(k);
        }
    }
}

namespace {

// The rolling-law input of one contact: pair (i, j) or a wall (I_j, m_j
// infinite: I_roll = I_i + m_i r_i^2, I_spin = I_i).
inline RollingInput rolling_input(const Vec3& n, const Vec3& w_rel, const HertzMindlinResult& hm, double R_star,
                                  double I_roll, double I_spin, double mu_r, double dt)
{
    RollingInput in;
    in.n = n;
    in.w_rel = w_rel;
    in.F_n = hm.F_n;
    in.S_n = hm.S_n;
    in.R_star = R_star;
    in.I_roll = I_roll;
    in.I_spin = I_spin;
    in.mu_r = mu_r;
    in.dt = dt;
    return in;
}

// The vertices of the feature a closest point lies on (-1: none), lower first.
inline void feature_vertices(TriFeature f, const std::array<int, 3>& tri, int& va, int& vb)
{
    va = vb = -1;
    switch (f) {
    case TriFeature::edge01: va = tri[0]; vb = tri[1]; break;
    case TriFeature::edge12: va = tri[1]; vb = tri[2]; break;
    case TriFeature::edge20: va = tri[2]; vb = tri[0]; break;
    case TriFeature::vertex0: va = tri[0]; break;
    case TriFeature::vertex1: va = tri[1]; break;
    case TriFeature::vertex2: va = tri[2]; break;
    case TriFeature::face: break;
    }
    if (vb >= 0 && va > vb) std::swap(va, vb);
}

inline bool shares_vertex(const std::array<int, 3>& a, const std::array<int, 3>& b)
{
    for (int u : a)
        for (int v : b)
            if (u == v) return true;
    return false;
}

}  // namespace

namespace {

// Adds the wall-clock time since the last lap to a phase's total (nothing
// when off).
class PhaseClock {
public:
    explicit PhaseClock(bool on) : on_(on), t_(on ? now() : 0.0) {}
    void lap(double& total)
    {
        if (!on_) return;
        const double t = now();
        total += t - t_;
        t_ = t;
    }

private:
    static double now()
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    }
    bool on_;
    double t_;
};

}  // namespace

void Simulation::compute_forces(bool in_step, bool defer_kick)
{
    PhaseClock clock(settings.phase_timers);
    // With defer_kick, the second half-kick is left to the next step's drift
    // pass (advance()); the loads are those of a kick now.
    const bool kick_now = in_step && !defer_kick;
    const bool tally = settings.dissipation_tally;
    ParticleStore& p = particles;
    const double dt = settings.time_step;
    const RollingLaw* roll = rolling_.get();
    const Vec3 g = settings.gravity;
    // Bonds added through the API (BondStore::add) since the last index:
    // into id order, with their gather lists and strength factors, and the
    // time step checked again (as create_bonds() does).
    if (bonds_changed()) {
        index_bonds();
        if (initialised_) check_time_step();
    }
    // The pair and bond loads go straight onto the particles (direct), in
    // pair order and then bond order, each particle's terms in that order:
    // the pairs and bonds are split into one part per thread, and a term for
    // a particle that an earlier part also loads waits until that part is
    // done (DirectLoads, parallel_bond.hpp). Each particle then receives the
    // same terms in the same order as from the gather below (whose lists are
    // built in that order), so both give the same bits, and so does any
    // thread count. The gather serves when the parts share many particles
    // (storage orders far from spatial).
#ifdef _OPENMP
    const int parts = omp_get_max_threads();
#else
    const int parts = 1;
#endif
    update_owners(parts);
    const bool direct = direct_;
    if (direct && !in_step) {  // in a step, the drift pass has started the loads
        // Raw pointers: Eigen's vector stores may alias anything, so the
        // vectors' own pointers would be reloaded after each one.
        Vec3* const f = p.f.data();
        Vec3* const t = p.torque.data();
        const Vec3* const fe = p.f_ext.data();
        const Vec3* const te = p.t_ext.data();
        const double* const mass = p.mass.data();
        const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static) if (parts > 1)
        for (long i = 0; i < n; ++i) {
            f[i] = mass[i] * g + fe[i];
            t[i] = te[i];
        }
    }

    pair_forces(direct, parts);
    clock.lap(phase_times_.pairs);

    bool bond_damping = false;
    for (const BondType& bt : bond_types) bond_damping = bond_damping || bt.damping_ratio > 0.0;
    bond_damping = bond_damping && tally;  // the dashpot parts are wanted for the tally only
    if (!bond_damping) {
        bond_fd_.clear();
        bond_md_.clear();
    }
    DirectLoads dl;
    dl.force = p.f.data();
    dl.torque = p.torque.data();
    dl.owner = bond_owner_.data();
    dl.parts = parts;
    dl.deferred = deferred_.data();
    dl.last_shared = parts > 1 ? bond_last_shared_.data() : nullptr;
    const std::size_t n_broke = update_parallel_bonds(bonds, p, bond_types, dt, settings.bond_options,
                                                      bond_damping ? &bond_fd_ : nullptr,
                                                      bond_damping ? &bond_md_ : nullptr,
                                                      tally ? &bond_u_before_ : nullptr,
                                                      direct && bonds.size() > 0 ? &dl : nullptr);
    clock.lap(phase_times_.bonds);

    const std::size_t n = p.size();
    const std::size_t npl = planes.size(), nw = npl + meshes.size();
    const double t_now = time_;
    const double h = 0.5 * dt;
    const long nblocks = static_cast<long>((n + block_ - 1) / block_);
    const bool has_bonds = !bgather_off_.empty();
    // Raw pointers for the loads and the kick (Eigen's vector stores may
    // alias anything, so the vectors' own pointers would be reloaded).
    Vec3* const PF = p.f.data();
    Vec3* const PT = p.torque.data();
    Vec3* const PV = p.v.data();
    Vec3* const PW = p.omega.data();
    const Vec3* const PFE = p.f_ext.data();
    const Vec3* const PTE = p.t_ext.data();
    const double* const PIM = inv_mass_.data();
    const double* const PII = inv_inertia_.data();
    const std::uint8_t* const PFIX = p.fixed.data();
    const double* const flat_x = flat(p.x);
    const double* const PR = p.radius.data();
    drift_kernel::DriftArrays kick_arrays{};
    kick_arrays.v = flat(p.v);
    kick_arrays.w = flat(p.omega);
    kick_arrays.f = flat(p.f);
    kick_arrays.t = flat(p.torque);
    kick_arrays.f_ext = no_ext_loads_ ? nullptr : flat(p.f_ext);  // null: all +0.0 (advance())
    kick_arrays.t_ext = no_ext_loads_ ? nullptr : flat(p.t_ext);
    kick_arrays.inv_mass = inv_mass_.data();
    kick_arrays.inv_inertia = inv_inertia_.data();
    kick_arrays.fixed = p.fixed.data();

#pragma omp parallel for schedule(static)
    for (long blk = 0; blk < nblocks; ++blk) {
        WallLoad* bw = nw ? &block_wall_[blk * nw] : nullptr;
        for (std::size_t w = 0; w < nw; ++w) bw[w] = WallLoad{};
        double work = 0.0;
        // Wall contacts: powers (normal, tangential, friction, rolling) and sum E_s.
        double tal[5] = {0, 0, 0, 0, 0};
        const std::size_t i0 = blk * block_;
        const std::size_t i_end = std::min(n, (blk + 1) * block_);
        // The particles whose loads are all in place (direct) and that touch
        // no wall (and have no wall history to clear) are kicked by a vector
        // pass after this loop (drift_block.hpp); the loop does the rest.
        std::uint8_t vec_kick[block_];
        double lane_work[block_];
        const int nb = static_cast<int>(i_end - i0);
        for (int q = 0; q < nb; ++q) vec_kick[q] = direct;
        for (const MeshCandidates& mc : mesh_cand_)
            for (int q = 0; !mc.off.empty() && q < nb; ++q)
                if (mc.off[i0 + q] != mc.off[i0 + q + 1]) vec_kick[q] = 0;
        for (std::size_t w = 0; direct && w < npl; ++w) {
            const Vec3 pt = planes[w].point(t_now);
            drift_kernel::mark_off_plane(flat_x, PR, i0, nb, pt.data(), planes[w].normal.data(),
                                         plane_hist_.data() + w, npl, vec_kick);
        }
        for (std::size_t i = i0; i < i_end; ++i) {
            if (vec_kick[i - i0]) continue;
            // Wall-contact tally terms, linear in (v_i, w_i) at the end of the
            // step: normal D_n n.(v_i - u) -> An.v_i - cn; the tangential
            // force F (F_t or F_td) at lever a: F.(v_i + a w_i x n - u) ->
            // B.v_i + C.w_i - c; rolling -M.(w_i - W), W the wall's spin:
            // -Mr.w_i + mw (mw = sum M.W).
            bool wall_touch = false;
            Vec3 An = Vec3::Zero(), Bt = Vec3::Zero(), Ct = Vec3::Zero(), Bd = Vec3::Zero(), Cd = Vec3::Zero(),
                 Mr = Vec3::Zero();
            double cn = 0, ct = 0, cd = 0, Es = 0, mw_spin = 0;
            auto wall_tally = [&](const HertzMindlinResult& hm, const Vec3& nrm, double ai, const Vec3& u,
                                  const Vec3& M, const Vec3& spin) {
                wall_touch = true;
                An += hm.D_n * nrm;
                cn += hm.D_n * nrm.dot(u);
                Bt += hm.F_t;
                Ct += ai * nrm.cross(hm.F_t);
                ct += hm.F_t.dot(u);
                Bd += hm.F_td;
                Cd += ai * nrm.cross(hm.F_td);
                cd += hm.F_td.dot(u);
                Mr += M;
                mw_spin += M.dot(spin);
                Es += hm.E_s;
            };
            Vec3 f = direct ? PF[i] : Vec3(p.mass[i] * g + PFE[i]);
            Vec3 t = direct ? PT[i] : PTE[i];
            for (int e = pgather_off_[i]; !direct && e < pgather_off_[i + 1]; ++e) {
                const int k = pgather_[e] >> 1;
                if (!pair_touch_[k]) continue;
                if (pgather_[e] & 1) {
                    f -= pair_f_[k];
                    t += pair_tj_[k];
                } else {
                    f += pair_f_[k];
                    t += pair_ti_[k];
                }
            }
            if (has_bonds && !direct)
                for (int e = bgather_off_[i]; e < bgather_off_[i + 1]; ++e) {
                    const int k = bgather_[e] >> 1;
                    if (bonds.broken[k]) continue;
                    if (bgather_[e] & 1) {
                        f += bonds.force_b[k];
                        t += bonds.torque_b[k];
                    } else {
                        f -= bonds.force_b[k];
                        t += bonds.torque_a[k];
                    }
                }
            const double r = p.radius[i];
            // Planes.
            for (std::size_t w = 0; w < npl; ++w) {
                const PlaneWall& pl = planes[w];
                Vec3& xi = plane_xi_[i * npl + w];
                Vec3& mr = plane_mr_[i * npl + w];
                std::uint8_t& hist = plane_hist_[i * npl + w];
                const Vec3 pt = pl.point(t_now);
                const double s = (p.x[i] - pt).dot(pl.normal);
                const double delta = r - s;
                if (!(delta > 0.0)) {
                    if (hist) {  // clear the history once, not on every step apart
                        xi.setZero();
                        mr.setZero();
                        hist = 0;
                    }
                    continue;
                }
                hist = 1;
                const Vec3 nrm = -pl.normal;  // from particle to wall
                const double ai = r - delta;  // contact point on the plane
                const Vec3 v_rel = p.v[i] + ai * p.omega[i].cross(nrm) - pl.velocity;
                const PairConstants& pc = materials.pair(p.material[i], pl.material);
                const HertzMindlinResult hm = hertz_mindlin(contact_coeffs(pc, r, p.mass[i]), nrm, delta, v_rel, dt, xi);
                const Vec3 F = -hm.F_n * nrm + hm.F_t;
                Vec3 M = Vec3::Zero();
                if (roll && pc.mu_r > 0.0)
                    M = roll->torque(rolling_input(nrm, p.omega[i], hm, r, p.inertia[i] + p.mass[i] * r * r,
                                                   p.inertia[i], pc.mu_r, dt),
                                     mr);
                f += F;
                t += ai * nrm.cross(hm.F_t) + M;
                if (tally) wall_tally(hm, nrm, ai, pl.velocity, M, Vec3::Zero());
                const Vec3 cp = p.x[i] + ai * nrm;
                bw[w].force -= F;
                bw[w].torque += (cp - pt).cross(-F) - M;
            }
            // Meshes: one contact per touched feature (see walls.hpp).
            for (std::size_t m = 0; m < meshes.size(); ++m) {
                MeshCandidates& mc = mesh_cand_[m];
                if (mc.off.empty() || mc.off[i] == mc.off[i + 1]) continue;
                const MeshWall& mw = meshes[m];
                WallLoad& L = bw[npl + m];
                constexpr int max_local = 32;
                int acc_c[max_local];
                int acc_v[max_local][2];
                TriFeature acc_f[max_local];
                Vec3 acc_cp[max_local];
                int nacc = 0;
                const double tol2 = 1e-16 * r * r;  // coincident contact points: (1e-8 r)^2
                // Faces first, then edges, then vertices; a lower feature is
                // dropped when it belongs to an accepted one or lies at the
                // same point.
                for (int pass = 0; pass < 3; ++pass) {
                    for (int c = mc.off[i]; c < mc.off[i + 1]; ++c) {
                        const auto& tri = mw.triangles[mc.tri[c]];
                        TriFeature feat;
                        const Vec3 cp = closest_point_on_triangle(p.x[i], mw.vertices[tri[0]], mw.vertices[tri[1]],
                                                                  mw.vertices[tri[2]], feat);
                        if (!((cp - p.x[i]).squaredNorm() < r * r)) continue;
                        const int level = feat == TriFeature::face ? 0
                                          : (feat == TriFeature::edge01 || feat == TriFeature::edge12
                                             || feat == TriFeature::edge20)
                                              ? 1
                                              : 2;
                        if (level != pass) continue;
                        int va, vb;
                        feature_vertices(feat, tri, va, vb);
                        bool covered = false;
                        for (int q = 0; q < nacc && !covered; ++q) {
                            if ((cp - acc_cp[q]).squaredNorm() <= tol2) covered = true;
                            if (level == 0) continue;  // distinct faces never cover each other
                            if (acc_f[q] == TriFeature::face) {
                                const auto& tq = mw.triangles[mc.tri[acc_c[q]]];
                                auto has = [&](int v) { return v < 0 || tq[0] == v || tq[1] == v || tq[2] == v; };
                                if (has(va) && has(vb)) covered = true;
                            } else if (acc_v[q][0] == va && acc_v[q][1] == vb) {
                                covered = true;  // the same edge or vertex from another triangle
                            } else if (vb < 0 && acc_v[q][1] >= 0 && (acc_v[q][0] == va || acc_v[q][1] == va)) {
                                covered = true;  // a vertex of an accepted edge
                            }
                        }
                        if (covered || nacc == max_local) continue;
                        acc_c[nacc] = c;
                        acc_v[nacc][0] = va;
                        acc_v[nacc][1] = vb;
                        acc_f[nacc] = feat;
                        acc_cp[nacc] = cp;
                        ++nacc;
                    }
                }
                auto accepted = [&](int c) {
                    for (int q = 0; q < nacc; ++q)
                        if (acc_c[q] == c) return q;
                    return -1;
                };
                // A contact that moves onto a neighbouring triangle (across an
                // edge, or from a face to its edge) keeps its history.
                for (int q = 0; q < nacc; ++q) {
                    const int c = acc_c[q];
                    if (!(mc.xi[c].isZero(0) && mc.mr[c].isZero(0))) continue;
                    for (int o = mc.off[i]; o < mc.off[i + 1]; ++o) {
                        if (mc.xi[o].isZero(0) && mc.mr[o].isZero(0)) continue;
                        if (accepted(o) >= 0) continue;
                        if (!shares_vertex(mw.triangles[mc.tri[c]], mw.triangles[mc.tri[o]])) continue;
                        mc.xi[c] = mc.xi[o];
                        mc.mr[c] = mc.mr[o];
                        mc.xi[o].setZero();
                        mc.mr[o].setZero();
                        break;
                    }
                }
                const Vec3 centre = mw.centre(t_now);
                for (int c = mc.off[i]; c < mc.off[i + 1]; ++c) {
                    const int qa = accepted(c);
                    if (qa < 0) {
                        mc.xi[c].setZero();
                        mc.mr[c].setZero();
                        mc.delta[c] = 0.0;
                        continue;
                    }
                    const Vec3 cp = acc_cp[qa];
                    const Vec3 dvec = cp - p.x[i];
                    const double dist = dvec.norm();
                    const double delta = r - dist;
                    mc.delta[c] = delta;
                    const Vec3 nrm = dvec / dist;
                    const double ai = dist;
                    const Vec3 v_rel = p.v[i] + ai * p.omega[i].cross(nrm) - mw.velocity_at(cp, t_now);
                    const PairConstants& pc = materials.pair(p.material[i], mw.material);
                    const HertzMindlinResult hm =
                        hertz_mindlin(contact_coeffs(pc, r, p.mass[i]), nrm, delta, v_rel, dt, mc.xi[c]);
                    const Vec3 F = -hm.F_n * nrm + hm.F_t;
                    Vec3 M = Vec3::Zero();
                    if (roll && pc.mu_r > 0.0)
                        // The spin relative to the (rotating) mesh.
                        M = roll->torque(rolling_input(nrm, p.omega[i] - mw.angular_velocity, hm, r,
                                                       p.inertia[i] + p.mass[i] * r * r,
                                                       p.inertia[i], pc.mu_r, dt),
                                         mc.mr[c]);
                    f += F;
                    t += ai * nrm.cross(hm.F_t) + M;
                    if (tally) wall_tally(hm, nrm, ai, mw.velocity_at(cp, t_now), M, mw.angular_velocity);
                    L.force -= F;
                    L.torque += (cp - centre).cross(-F) - M;
                }
            }
            PF[i] = f;
            PT[i] = t;
            if (kick_now && !PFIX[i]) {
                PV[i] += (h * PIM[i]) * f;
                PW[i] += (h * PII[i]) * t;
                lane_work[i - i0] = (PFE[i].dot(PV[i]) + PTE[i].dot(PW[i])) * h;
            }
            if (wall_touch) {
                const Vec3& vi = p.v[i];
                const Vec3& wi = p.omega[i];
                const double tang = -(Bd.dot(vi) + Cd.dot(wi) - cd);
                tal[0] += An.dot(vi) - cn;
                tal[1] += tang;
                tal[2] += -(Bt.dot(vi) + Ct.dot(wi) - ct) - tang;
                tal[3] += -Mr.dot(wi) + mw_spin;
                tal[4] += Es;
            }
        }
        if (kick_now) {
            drift_kernel::second_half_kick(kick_arrays, i0, nb, vec_kick, h, lane_work);
            for (int q = 0; q < nb; ++q)  // the work in particle order
                if (!PFIX[i0 + q]) work += lane_work[q];
        }
        block_work_[blk] = work;
        for (int c = 0; c < 5; ++c) block_tally_[blk * 5 + c] = tal[c];
    }
    for (std::size_t w = 0; w < nw; ++w) {
        WallLoad s;
        for (long blk = 0; blk < nblocks; ++blk) {
            s.force += block_wall_[blk * nw + w].force;
            s.torque += block_wall_[blk * nw + w].torque;
        }
        wall_loads_[w] = s;
        const double mag = s.force.norm();
        if (mag > wall_peaks_[w].magnitude) wall_peaks_[w] = WallPeak{mag, s.force, t_now};
    }
    if (kick_now)
        for (long blk = 0; blk < nblocks; ++blk) work_in_ += block_work_[blk];
    clock.lap(phase_times_.walls);
    if (tally) {
        if (defer_kick) throw StateError("Simulation: the dissipation tally needs each step's kick (internal error)");
        tally_step(in_step);
    }
    if (n_broke > 0) record_breaks();
    clock.lap(phase_times_.tally);
}

void Simulation::pair_forces(bool direct, int parts)
{
    namespace ck = contact_kernel;
    const bool tally = settings.dissipation_tally;
    ParticleStore& p = particles;
    const long np = static_cast<long>(pairs_.size());
    const double dt = settings.time_step;
    const RollingLaw* roll = rolling_.get();
    // The kernel's per-lane results (normal, F_n, F_t, ...) are wanted by the
    // rolling laws and the tally only.
    const bool detail = tally || roll != nullptr;
    static_assert(sizeof(ContactCoeffs) == ck::kCoeffs * sizeof(double) && offsetof(ContactCoeffs, k_n) == 0
                      && offsetof(ContactCoeffs, s_n) == 8 && offsetof(ContactCoeffs, s_t) == 16
                      && offsetof(ContactCoeffs, c_n) == 24 && offsetof(ContactCoeffs, c_t) == 32
                      && offsetof(ContactCoeffs, mu_s) == 40,
                  "ContactCoeffs must be the kernel's six doubles k_n, s_n, s_t, c_n, c_t, mu_s");
    const double* const coeffs = reinterpret_cast<const double*>(coeff_table_.data());
    // The pairs in contact, in pair order, fill blocks for the vector kernel
    // (contact_block.hpp); each full block is computed and then committed:
    // the new spring, the rolling torque (scalar: the laws are virtual) and
    // the loads, added onto the particles (direct: one part of the list per
    // thread, see compute_forces) or stored for the gather.
    constexpr long chunk = 4096;  // pairs per scheduling unit of the gather
    const long nchunks = (np + chunk - 1) / chunk;
#pragma omp parallel if (!direct || parts > 1)
    {
        ck::PairBlock b;
        RollingBlock rb;
        static_assert(RollingBlock::kSize >= ck::kBlock, "a rolling block holds a contact block");
        int lane[ck::kBlock];  // the rolling block's lanes in b
        const RollingConsts* const rtab = roll_table_.data();
        int m = 0;
        int part = -1;  // direct: the part being computed
        const int* const owner = pair_owner_.data();
        DeferredLoad* wait = nullptr;  // direct: the part's waiting terms (room for all, see update_owners)
        std::size_t n_wait = 0;
        // Raw pointers: byte stores (pair_touch_) and Eigen's vector stores
        // may alias anything, so the vectors' own pointers would be reloaded
        // after each one.
        const Pair* const pr = pairs_.data();
        const Vec3* const x = p.x.data();
        const Vec3* const v = p.v.data();
        const Vec3* const w = p.omega.data();
        const double* const rad = p.radius.data();
        const int* const cidx = pair_cidx_.data();
        Vec3* const xis = pair_xi_.data();
        Vec3* const mrs = pair_mr_.data();
        std::uint8_t* const touch = pair_touch_.data();
        double* const fpd = flat(p.f);
        double* const tpd = flat(p.torque);
        double* const xid = flat(pair_xi_);
        // `Shared`: several parts, so a particle may belong to another part.
        auto flush_as = [&](auto shared) {
            ck::hertz_mindlin_block(b, m, dt, coeffs, detail);
            // The tally terms; the contacts with rolling friction go to the
            // law's block form, and their torques are added onto the block's.
            int nr = 0;
            for (int q = 0; detail && q < m; ++q) {
                const long k = b.pair[q];
                const Index i = pr[k].i, j = pr[k].j;
                if (tally) {
                    pair_dn_[k] = b.D_n[q];
                    pair_es_[k] = b.E_s[q];
                    pair_ft_[k] = Vec3(b.F_t[0][q], b.F_t[1][q], b.F_t[2][q]);
                    pair_ftd_[k] = Vec3(b.F_td[0][q], b.F_td[1][q], b.F_td[2][q]);
                    pair_m_[k].setZero();
                }
                if (!roll) continue;
                const RollingConsts& rc = rtab[b.cc[q]];
                if (!(rc.mu_r > 0.0)) continue;
                lane[nr] = q;
                for (int e = 0; e < 3; ++e) {
                    rb.n[e][nr] = b.n[e][q];
                    rb.w_rel[e][nr] = w[i][e] - w[j][e];
                }
                rb.F_n[nr] = b.F_n[q];
                rb.S_n[nr] = b.S_n[q];
                rb.mu_r[nr] = rc.mu_r;
                rb.R_star[nr] = rc.R_star;
                rb.I_roll[nr] = rc.I_roll;
                rb.I_spin[nr] = rc.I_spin;
                rb.history[nr] = &mrs[k];
                ++nr;
            }
            if (nr > 0) {
                roll->torque_block(rb, nr, dt);
                for (int r = 0; r < nr; ++r) {
                    const int q = lane[r];
                    for (int e = 0; e < 3; ++e) {
                        b.ti[e][q] += rb.M[e][r];
                        b.tj[e][q] -= rb.M[e][r];
                    }
                    if (tally) pair_m_[b.pair[q]] = Vec3(rb.M[0][r], rb.M[1][r], rb.M[2][r]);
                }
            }
            // The new springs and the loads. Direct: the loads of a run of
            // pairs with the same i (the list is sorted by i) are summed onto
            // i's force and torque in registers, in pair order; j != i, so the
            // terms and their order are those of adding each one onto f_i and
            // t_i in turn. A particle that an earlier part owns gets its term
            // later, in order (the deferred loads).
            Index cur = 0;
            double fc[3] = {0, 0, 0}, tc[3] = {0, 0, 0};
            bool have = false;
            for (int q = 0; q < m; ++q) {
                const long k = b.pair[q];
                const Index i = pr[k].i, j = pr[k].j;
                for (int e = 0; e < 3; ++e) xid[3 * k + e] = b.xi[e][q];
                if (direct) {
                    if (shared && owner[i] != part) {
                        wait[n_wait++] =
                            DeferredLoad{i, {b.F[0][q], b.F[1][q], b.F[2][q]}, {b.ti[0][q], b.ti[1][q], b.ti[2][q]}};
                    } else {
                        if (!have || i != cur) {
                            for (int e = 0; have && e < 3; ++e) {
                                fpd[3 * cur + e] = fc[e];
                                tpd[3 * cur + e] = tc[e];
                            }
                            cur = i;
                            for (int e = 0; e < 3; ++e) {
                                fc[e] = fpd[3 * i + e];
                                tc[e] = tpd[3 * i + e];
                            }
                            have = true;
                        }
                        for (int e = 0; e < 3; ++e) {
                            fc[e] += b.F[e][q];
                            tc[e] += b.ti[e][q];
                        }
                    }
                    if (shared && owner[j] != part) {
                        wait[n_wait++] =
                            DeferredLoad{j, {-b.F[0][q], -b.F[1][q], -b.F[2][q]}, {b.tj[0][q], b.tj[1][q], b.tj[2][q]}};
                    } else {
                        // j is never the particle held in registers: pairs are
                        // sorted by (id_i, id_j) with id_i < id_j, so id[cur] <=
                        // id[i] < id[j].
                        for (int e = 0; e < 3; ++e) {
                            fpd[3 * j + e] -= b.F[e][q];
                            tpd[3 * j + e] += b.tj[e][q];
                        }
                    }
                } else {
                    pair_f_[k] = Vec3(b.F[0][q], b.F[1][q], b.F[2][q]);
                    pair_ti_[k] = Vec3(b.ti[0][q], b.ti[1][q], b.ti[2][q]);
                    pair_tj_[k] = Vec3(b.tj[0][q], b.tj[1][q], b.tj[2][q]);
                }
            }
            for (int e = 0; have && e < 3; ++e) {
                fpd[3 * cur + e] = fc[e];
                tpd[3 * cur + e] = tc[e];
            }
            m = 0;
        };
        // A block after the part's last pair with a particle of an earlier
        // part needs no owner tests (the same operations: every term is the
        // part's own).
        auto flush = [&]() {
            if (parts > 1 && (!direct || b.pair[0] <= pair_last_shared_[part]))
                flush_as(std::true_type{});
            else
                flush_as(std::false_type{});
        };
        // The work items: the parts (direct), or chunks of the list (gather).
        const long items = direct ? parts : nchunks;
#pragma omp for schedule(static)
        for (long it = 0; it < items; ++it) {
            const long k_begin = direct ? np * it / parts : it * chunk;
            const long k_end = direct ? np * (it + 1) / parts : std::min(np, (it + 1) * chunk);
            if (direct) {
                part = static_cast<int>(it);
                wait = deferred_[it].data();
                n_wait = 0;
            }
            for (long k = k_begin; k < k_end; ++k) {
                const Index i = pr[k].i, j = pr[k].j;
                const Vec3 d = x[j] - x[i];
                const double rsum = rad[i] + rad[j];
                if (!(d.squaredNorm() < rsum * rsum)) {
                    if (touch[k]) {
                        touch[k] = 0;
                        xis[k].setZero();
                        mrs[k].setZero();
                    }
                    continue;
                }
                if (!touch[k]) touch[k] = 1;
                for (int e = 0; e < 3; ++e) {
                    b.d[e][m] = d[e];
                    b.dv[e][m] = v[i][e] - v[j][e];
                    b.wi[e][m] = w[i][e];
                    b.wj[e][m] = w[j][e];
                    b.xi[e][m] = xis[k][e];
                }
                b.ri[m] = rad[i];
                b.rj[m] = rad[j];
                b.cc[m] = cidx[k];
                b.pair[m++] = static_cast<int>(k);
                if (m == ck::kBlock) flush();
            }
            if (direct && m > 0) flush();  // a part's last block is its own
            if (direct) deferred_n_[it] = n_wait;
        }
        if (m > 0) flush();
    }
    if (direct) add_waiting_loads(p.f.data(), p.torque.data(), deferred_.data(), deferred_n_.data(), parts);
}

void Simulation::update_owners(int parts)
{
    const long key[5] = {parts, list_version_, static_cast<long>(particles.size()),
                         static_cast<long>(pairs_.size()), static_cast<long>(bonds.size())};
    if (std::equal(key, key + 5, owner_key_)) return;
    std::copy(key, key + 5, owner_key_);
    waiting_ = 0;
    deferred_.resize(parts);
    deferred_n_.assign(parts, 0);
    if (parts == 1) {  // one part owns every particle: nothing waits
        direct_ = true;
        return;
    }
    const std::size_t n = particles.size();
    pair_owner_.assign(n, -1);
    bond_owner_.assign(n, -1);
    // The owner of a particle is the first part with a term for it; count
    // the terms that must wait for an earlier part, per part and list, and
    // make room for them.
    long terms = 0, waiting = 0;
    owner_wait_.assign(2 * static_cast<std::size_t>(parts), 0);  // keeps its room: no allocation after the first
    long* const pair_wait = owner_wait_.data();
    long* const bond_wait = pair_wait + parts;
    auto own = [&](std::vector<int>& owner, long* wait, Index q, int part) {
        if (owner[q] < 0) owner[q] = part;
        wait[part] += owner[q] != part;
        waiting += owner[q] != part;
        ++terms;
    };
    const long np = static_cast<long>(pairs_.size());
    pair_last_shared_.assign(parts, -1);
    for (int part = 0; part < parts; ++part)
        for (long k = np * part / parts; k < np * (part + 1) / parts; ++k) {
            own(pair_owner_, pair_wait, pairs_[k].i, part);
            own(pair_owner_, pair_wait, pairs_[k].j, part);
            if (pair_owner_[pairs_[k].i] != part || pair_owner_[pairs_[k].j] != part) pair_last_shared_[part] = k;
        }
    bond_last_shared_.assign(parts, -1);
    for (int part = 0; part < parts; ++part) {
        std::size_t first, last;
        bond_part_range(bonds.size(), parts, part, first, last);
        for (std::size_t k = first; k < last; ++k) {
            own(bond_owner_, bond_wait, bonds.a[k], part);
            own(bond_owner_, bond_wait, bonds.b[k], part);
            if (bond_owner_[bonds.a[k]] != part || bond_owner_[bonds.b[k]] != part)
                bond_last_shared_[part] = static_cast<long>(k);
        }
    }
    for (int part = 0; part < parts; ++part)
        deferred_[part].resize(static_cast<std::size_t>(std::max(pair_wait[part], bond_wait[part])));
    waiting_ = static_cast<std::size_t>(waiting);
    // The waiting terms are added on one thread after their phase: with
    // many of them (a storage order far from spatial) the gather is faster.
    direct_ = parts == 1 || 8 * waiting <= terms;
}

void Simulation::tally_step(bool in_step)
{
    // Powers at the on-step velocities: walls (from the gather), pairs, bonds.
    double power[5] = {0, 0, 0, 0, 0};  // normal, tangential, friction, rolling, bond; W
    double state = 0;                   // sum of the spring energies E_s of this evaluation, J
    const std::size_t nblocks = block_tally_.size() / 5;
    for (std::size_t blk = 0; blk < nblocks; ++blk) {
        for (int c = 0; c < 4; ++c) power[c] += block_tally_[blk * 5 + c];
        state += block_tally_[blk * 5 + 4];
    }
    tally_pairs_and_bonds(power, state);
    // Trapezoid over the on-step powers: W += dt/2 (P_{n-1} + P_n), so that the
    // tally at t_n is the work applied up to t_n to O(dt^2) (velocity Verlet
    // applies F_n as two half-kicks, dt F_n.v_n in all).
    const double h = 0.5 * settings.time_step;
    if (in_step) {
        for (int c = 0; c < 5; ++c) tally_[c] += h * (tally_power_[c] + power[c]);
        tally_[t_friction] -= state - tally_spring_;  // the spring energy taken up counts against slip
    }
    for (int c = 0; c < 5; ++c) tally_power_[c] = power[c];
    tally_spring_ = state;
}

void Simulation::tally_pairs_and_bonds(double* power, double& state)
{
    const ParticleStore& p = particles;
    const long np = static_cast<long>(pairs_.size());
    const long npb = (np + static_cast<long>(pair_block_) - 1) / static_cast<long>(pair_block_);
    const long nb = static_cast<long>(bond_fd_.size() == bonds.size() ? bonds.size() : 0);
    const long nbb = (nb + static_cast<long>(pair_block_) - 1) / static_cast<long>(pair_block_);
    if (pblock_tally_.size() < static_cast<std::size_t>(5 * npb + nbb)) pblock_tally_.resize(5 * npb + nbb);
    // Pairs: the relative velocity of i's contact point to j's at the end of
    // the step, with the geometry of the force evaluation (x is unchanged).
#pragma omp parallel for schedule(static)
    for (long blk = 0; blk < npb; ++blk) {
        double tal[5] = {0, 0, 0, 0, 0};
        const long k_end = std::min(np, (blk + 1) * static_cast<long>(pair_block_));
        for (long k = blk * static_cast<long>(pair_block_); k < k_end; ++k) {
            if (!pair_touch_[k]) continue;
            const Index i = pairs_[k].i, j = pairs_[k].j;
            const Vec3 d = p.x[j] - p.x[i];
            const double dist = d.norm();
            const double delta = p.radius[i] + p.radius[j] - dist;
            const Vec3 nn = d * (1.0 / dist);
            const double ai = p.radius[i] - 0.5 * delta, aj = p.radius[j] - 0.5 * delta;
            const Vec3 v_rel = p.v[i] - p.v[j] + (ai * p.omega[i] + aj * p.omega[j]).cross(nn);
            const double vn = v_rel.dot(nn);
            const Vec3 vt = v_rel - vn * nn;
            const double tang = -pair_ftd_[k].dot(vt);
            tal[0] += pair_dn_[k] * vn;
            tal[1] += tang;
            tal[2] += -pair_ft_[k].dot(vt) - tang;
            tal[3] += -pair_m_[k].dot(p.omega[i] - p.omega[j]);
            tal[4] += pair_es_[k];
        }
        for (int c = 0; c < 5; ++c) pblock_tally_[blk * 5 + c] = tal[c];
    }
    for (long blk = 0; blk < npb; ++blk) {
        for (int c = 0; c < 4; ++c) power[c] += pblock_tally_[blk * 5 + c];
        state += pblock_tally_[blk * 5 + 4];
    }
    // Bond dashpots: -(F_d . v + M_d . w), v and w as in parallel_bond.hpp.
    if (nb == 0) return;
    double* bt = pblock_tally_.data() + 5 * npb;
#pragma omp parallel for schedule(static)
    for (long blk = 0; blk < nbb; ++blk) {
        double sum = 0.0;
        const long k_end = std::min(nb, (blk + 1) * static_cast<long>(pair_block_));
        for (long k = blk * static_cast<long>(pair_block_); k < k_end; ++k) {
            if (bonds.broken[k]) continue;
            const Index ia = bonds.a[k], ib = bonds.b[k];
            const Vec3 d = p.x[ib] - p.x[ia];
            const double L = d.norm();
            const Vec3 nn = d * (1.0 / L);
            const double la = L * p.radius[ia] / (p.radius[ia] + p.radius[ib]);
            const double lb = L - la;
            const Vec3 v = p.v[ib] + p.omega[ib].cross(-lb * nn) - p.v[ia] - p.omega[ia].cross(la * nn);
            const Vec3 w = p.omega[ib] - p.omega[ia];
            sum += -(bond_fd_[k].dot(v) + bond_md_[k].dot(w));
        }
        bt[blk] = sum;
    }
    for (long blk = 0; blk < nbb; ++blk) power[4] += bt[blk];
}

void Simulation::record_breaks()
{
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        if (bonds.broken[k] != 1) continue;
        bonds.broken[k] = 2;
        const Index a = bonds.a[k], b = bonds.b[k];
        const BondStress s = parallel_bond_stress(bonds.Fn[k], bonds.Fs.get(k), bonds.Mt[k], bonds.Mb.get(k),
                                                  bonds.radius[k], bond_types[bonds.type[k]],
                                                  settings.bond_options.absolute_tension);
        BreakEvent e;
        e.time = time_;
        e.id_a = particles.id[a];
        e.id_b = particles.id[b];
        e.position = 0.5 * (particles.x[a] + particles.x[b]);
        e.mode = s.mode;
        e.bond_type = bonds.type[k];
        e.region = particles.region[a] >= 0 ? particles.region[a] : particles.region[b];
        e.sigma = s.sigma;
        e.tau = s.tau;
        events_.push_back(e);
        // The bond acted over the first half of the step it broke in: it
        // releases the mean of its energies before and in that step.
        if (settings.dissipation_tally)
            tally_[t_fracture] += 0.5 * (bond_u_before_[k] + parallel_bond_energy(bonds.Fn[k], bonds.Fs.get(k), bonds.Mt[k],
                                                                              bonds.Mb.get(k), bonds.radius[k],
                                                                              bond_types[bonds.type[k]]));
        ++particles.broken_bonds[a];
        ++particles.broken_bonds[b];
    }
}


void Simulation::step()
{
    if (!initialised_) throw StateError("Simulation::step() called before initialise()");
    step_once(false, false);
}

void Simulation::advance(long n)
{
    if (!initialised_) throw StateError("Simulation::advance() called before initialise()");
    // The tally's powers need the velocities at the end of each step.
    const bool fuse = !settings.dissipation_tally;
    // External loads that are all +0.0 (no fluid, no API loads) need not be
    // read on each step: they cannot change during the call.
    const double* const fe = flat(particles.f_ext);
    const double* const te = flat(particles.t_ext);
    const std::size_t n3 = 3 * particles.size();
    bool zero = particles.f_ext.size() == particles.size() && particles.t_ext.size() == particles.size();
    for (std::size_t k = 0; zero && k < n3; ++k) zero = positive_zero(fe[k]) && positive_zero(te[k]);
    no_ext_loads_ = n > 1 && zero;
    try {
        for (long k = 0; k < n; ++k) step_once(fuse && k > 0, fuse && k + 1 < n);
    } catch (...) {
        no_ext_loads_ = false;
        throw;
    }
    no_ext_loads_ = false;
}

void Simulation::reset_wall_peaks()
{
    wall_peaks_.assign(planes.size() + meshes.size(), WallPeak{});
}

void Simulation::step_once(bool pre_kick, bool defer_kick)
{
    PhaseClock clock(settings.phase_timers);
    ParticleStore& p = particles;
    const double dt = settings.time_step;
    const double h = 0.5 * dt;
    const std::size_t n = p.size();
    // Work of the walls over this step (first half with the current loads).
    double work = 0.0;
    for (std::size_t w = 0; w < planes.size(); ++w) work -= wall_loads_[w].force.dot(planes[w].velocity) * h;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const WallLoad& L = wall_loads_[planes.size() + m];
        work -= (L.force.dot(meshes[m].velocity) + L.torque.dot(meshes[m].angular_velocity)) * h;
    }
    // Verlet skin left for the particles once the walls have moved.
    double mesh_travel = 0.0;
    for (std::size_t m = 0; m < meshes.size(); ++m)
        mesh_travel = std::max(mesh_travel, (meshes[m].velocity.norm() + meshes[m].angular_velocity.norm() * mesh_extent_[m])
                                                * (time_ + dt - mesh_time_at_build_));
    const double eff_skin = settings.skin - 2.0 * mesh_travel;
    const double lim2 = 0.25 * eff_skin * eff_skin;
    const std::vector<Vec3>& x0 = tracker_.reference();
    const long nblocks = static_cast<long>((n + block_ - 1) / block_);
    int moved_far = x0.size() != n || eff_skin <= 0.0;
    // First half-kick, drift and rotation, with the displacement check for
    // the neighbour lists (src/sim/drift_block.hpp, a vector pass):
    // q(t+dt) = dq q with dq = (cos(|w| dt/2), sin(|w| dt/2) w/|w|).
    static_assert(sizeof(Vec3) == 3 * sizeof(double) && sizeof(Quat) == 4 * sizeof(double),
                  "Vec3 and Quat must be packed doubles");
    drift_kernel::DriftArrays arrays;
    arrays.x = flat(p.x);
    arrays.v = flat(p.v);
    arrays.w = flat(p.omega);
    arrays.q = settings.orientation ? reinterpret_cast<double*>(p.q.data()) : nullptr;
    arrays.f = flat(p.f);
    arrays.t = flat(p.torque);
    arrays.f_ext = no_ext_loads_ ? nullptr : flat(p.f_ext);
    arrays.t_ext = no_ext_loads_ ? nullptr : flat(p.t_ext);
    arrays.inv_mass = inv_mass_.data();
    arrays.inv_inertia = inv_inertia_.data();
    arrays.fixed = p.fixed.data();
    arrays.x0 = x0.size() == n && n > 0 ? flat(x0) : nullptr;
    arrays.mass = p.mass.data();
    for (int e = 0; e < 3; ++e) arrays.g[e] = settings.gravity[e];
    arrays.pre_kick = pre_kick;
#pragma omp parallel for schedule(static) reduction(| : moved_far)
    for (long blk = 0; blk < nblocks; ++blk) {
        const std::size_t i_end = std::min(n, (blk + 1) * block_);
        block_work_[blk] =
            drift_kernel::first_half_step(arrays, blk * block_, i_end, dt, lim2, moved_far, block_kick_work_[blk]);
    }
    if (pre_kick) {  // the last step's work, added as step() adds it
        for (long blk = 0; blk < nblocks; ++blk) work_in_ += block_kick_work_[blk];
        work_in_ += pending_work_;
    }
    for (long blk = 0; blk < nblocks; ++blk) work += block_work_[blk];
    time_ += dt;
    ++step_;
    for (auto& m : meshes) m.move_to(time_);
    if (settings.form_bonds && !bonds_formed_ && time_ >= settings.bond_formation_time) create_bonds();
    clock.lap(phase_times_.first_pass);
    if (moved_far) rebuild_lists();
    clock.lap(phase_times_.rebuild);
    compute_forces(true, defer_kick);  // times its own phases
    PhaseClock tail(settings.phase_timers);
    for (std::size_t w = 0; w < planes.size(); ++w) work -= wall_loads_[w].force.dot(planes[w].velocity) * h;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const WallLoad& L = wall_loads_[planes.size() + m];
        work -= (L.force.dot(meshes[m].velocity) + L.torque.dot(meshes[m].angular_velocity)) * h;
    }
    if (defer_kick)
        pending_work_ = work;
    else
        work_in_ += work;
    tail.lap(phase_times_.walls);
}

void Simulation::check_finite() const
{
    const ParticleStore& p = particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!std::isfinite(p.x[i].sum()) || !std::isfinite(p.v[i].sum()) || !std::isfinite(p.omega[i].sum())
            || !std::isfinite(p.f[i].sum()) || !std::isfinite(p.torque[i].sum()))
            throw StateError("non-finite state at t = " + fmt(time_) + " s, step " + std::to_string(step_)
                             + ": particle " + std::to_string(p.id[i]) + " (material '"
                             + materials[p.material[i]].name + "'); the run stops here");
    }
}

double Simulation::mechanical_energy() const
{
    return energies().mechanical();
}

Energies Simulation::energies() const
{
    Energies e;
    const ParticleStore& p = particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        e.kinetic_translational += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        e.kinetic_rotational += 0.5 * p.inertia[i] * p.omega[i].squaredNorm();
        e.gravity_potential -= p.mass[i] * settings.gravity.dot(p.x[i]);
    }
    // Contact elastic energy from the current overlaps and spring histories
    // (hertz_mindlin_energy), evaluated here rather than in the force loop.
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        const Index i = pairs_[k].i, j = pairs_[k].j;
        const double delta = p.radius[i] + p.radius[j] - (p.x[j] - p.x[i]).norm();
        if (delta > 0.0) e.contact_elastic += hertz_mindlin_energy(coeff_table_[pair_cidx_[k]], delta, pair_xi_[k]);
    }
    const std::size_t npl = planes.size();
    for (std::size_t i = 0; i < p.size() && initialised_; ++i) {
        for (std::size_t w = 0; w < npl; ++w) {
            const double delta = p.radius[i] - (p.x[i] - planes[w].point(time_)).dot(planes[w].normal);
            if (delta > 0.0)
                e.contact_elastic += hertz_mindlin_energy(
                    contact_coeffs(materials.pair(p.material[i], planes[w].material), p.radius[i], p.mass[i]), delta,
                    plane_xi_[i * npl + w]);
        }
    }
    for (std::size_t m = 0; m < meshes.size() && initialised_; ++m) {
        const MeshCandidates& mc = mesh_cand_[m];
        for (std::size_t c = 0; c < mc.tri.size(); ++c) {
            if (!(mc.delta[c] > 0.0)) continue;
            const Index i = mc.particle[c];
            e.contact_elastic += hertz_mindlin_energy(
                contact_coeffs(materials.pair(p.material[i], meshes[m].material), p.radius[i], p.mass[i]), mc.delta[c],
                mc.xi[c]);
        }
    }
    for (std::size_t k = 0; k < bonds.size(); ++k)
        if (!bonds.broken[k])
            e.bond_elastic += parallel_bond_energy(bonds.Fn[k], bonds.Fs.get(k), bonds.Mt[k], bonds.Mb.get(k),
                                                   bonds.radius[k], bond_types[bonds.type[k]]);
    e.work_in = work_in_;
    e.dissipated = mech0_ + work_in_ - e.mechanical();
    e.dissipated_normal = tally_[t_normal];
    e.dissipated_tangential = tally_[t_tangential];
    e.dissipated_friction = tally_[t_friction];
    e.dissipated_rolling = tally_[t_rolling];
    e.dissipated_bond = tally_[t_bond];
    e.fracture = tally_[t_fracture];
    return e;
}

std::size_t Simulation::intact_bonds() const
{
    std::size_t c = 0;
    for (auto b : bonds.broken) c += b == 0;
    return c;
}

std::vector<std::size_t> Simulation::broken_by_type() const
{
    std::vector<std::size_t> c(bond_types.size(), 0);
    for (std::size_t k = 0; k < bonds.size(); ++k)
        if (bonds.broken[k]) ++c[bonds.type[k]];
    return c;
}

std::size_t Simulation::contacts_in_touch() const
{
    std::size_t c = 0;
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        const double rsum = particles.radius[pairs_[k].i] + particles.radius[pairs_[k].j];
        c += (particles.x[pairs_[k].j] - particles.x[pairs_[k].i]).squaredNorm() < rsum * rsum;
    }
    return c;
}

}  // namespace dem
