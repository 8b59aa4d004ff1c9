// Checkpoint and restart of a Simulation: the full dynamic state in a
// versioned little-endian binary file, written atomically.
//
// What is stored: time, step, the particle state (with the body tags),
// every bond with its history, the contact pairs in touch with their
// histories (keyed by global ids), the plane and mesh contact histories, the energy accounts, the
// break events, and in trailing blocks the dissipation tally, the wall peaks
// and the case the state belongs to (CASE, below, checked first on restart).
// The neighbour lists are rebuilt on restart; since forces are
// gathered in global-id order and only touching pairs contribute, the
// continued run is bit-identical to an uninterrupted one (same thread count
// or not: results do not depend on it).
#include "dem/io/atomic_file.hpp"
#include "dem/sim/simulation.hpp"

#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace dem {

namespace {

// Version 2 added the body tags.
constexpr char magic[8] = {'C', 'L', 'A', 'M', 'D', 'E', 'M', '2'};

struct Out {
    std::ostringstream s;
    template <class T> void put(const T& v) { s.write(reinterpret_cast<const char*>(&v), sizeof(T)); }
    void vec(const Vec3& v) { put(v.x()); put(v.y()); put(v.z()); }
    template <class T> void arr(const std::vector<T>& a)
    {
        put<std::uint64_t>(a.size());
        if (!a.empty()) s.write(reinterpret_cast<const char*>(a.data()), static_cast<std::streamsize>(a.size() * sizeof(T)));
    }
    void varr(const std::vector<Vec3>& a)
    {
        put<std::uint64_t>(a.size());
        for (const auto& v : a) vec(v);
    }
    void str(const std::string& t)
    {
        put<std::uint64_t>(t.size());
        s.write(t.data(), static_cast<std::streamsize>(t.size()));
    }
};

struct In {
    std::istringstream s;
    std::string file;
    template <class T> T get()
    {
        T v;
        if (!s.read(reinterpret_cast<char*>(&v), sizeof(T)))
            throw InputError(file + ": checkpoint is truncated or corrupt");
        return v;
    }
    Vec3 vec() { const double x = get<double>(), y = get<double>(), z = get<double>(); return {x, y, z}; }
    template <class T> void arr(std::vector<T>& a, std::size_t expect, const char* what)
    {
        const auto n = get<std::uint64_t>();
        if (expect != static_cast<std::size_t>(-1) && n != expect)
            throw InputError(file + ": checkpoint " + what + " has " + std::to_string(n) + " entries, the model "
                             + std::to_string(expect));
        a.resize(n);
        if (n && !s.read(reinterpret_cast<char*>(a.data()), static_cast<std::streamsize>(n * sizeof(T))))
            throw InputError(file + ": checkpoint is truncated or corrupt");
    }
    void varr(std::vector<Vec3>& a, std::size_t expect, const char* what)
    {
        const auto n = get<std::uint64_t>();
        if (expect != static_cast<std::size_t>(-1) && n != expect)
            throw InputError(file + ": checkpoint " + what + " has " + std::to_string(n) + " entries, the model "
                             + std::to_string(expect));
        a.resize(n);
        for (auto& v : a) v = vec();
    }
    std::string str()
    {
        const auto n = get<std::uint64_t>();
        if (n > (1u << 20)) throw InputError(file + ": checkpoint is truncated or corrupt");
        std::string t(n, '\0');
        if (n && !s.read(t.data(), static_cast<std::streamsize>(n)))
            throw InputError(file + ": checkpoint is truncated or corrupt");
        return t;
    }
};

constexpr std::size_t any = static_cast<std::size_t>(-1);

// The case a checkpoint belongs to (the CASE block, trailing, found through
// the footer: its offset and "CASEEND!"; files without it restart
// unchecked). It is compared with the case before any state is replaced:
//   - the particles (materials by name, radius, contact radius, mass,
//     inertia; their ids and order are those of the state, checked first)
//     and the bond types by position (the stored bonds refer to
//     them by index): a difference is refused, since the stored state is of
//     those particles and bonds;
//   - the physical parameters (materials, interactions, bond types,
//     gravity): a difference is named in a warning on stderr and allowed, a
//     change made on purpose at a restart continuing with the case's values.
// Pairs are named with their materials in alphabetical order, so that the
// order of a `pair:` entry does not matter.
constexpr char case_footer[8] = {'C', 'A', 'S', 'E', 'E', 'N', 'D', '!'};

struct ParticleProperty {
    const char* name;
    const char* unit;
    const std::vector<double>& (*values)(const ParticleStore&);
};
const ParticleProperty particle_properties[] = {
    {"radius", "m", [](const ParticleStore& p) -> const std::vector<double>& { return p.radius; }},
    {"contact radius", "m", [](const ParticleStore& p) -> const std::vector<double>& { return p.contact_radius; }},
    {"mass", "kg", [](const ParticleStore& p) -> const std::vector<double>& { return p.mass; }},
    {"moment of inertia", "kg m^2", [](const ParticleStore& p) -> const std::vector<double>& { return p.inertia; }},
};

std::string pair_key(const std::string& a, const std::string& b) { return a < b ? a + "-" + b : b + "-" + a; }

std::string bond_key(const MaterialTable& mt, const BondType& t)
{
    const bool named = t.material_a >= 0 && t.material_a < mt.size() && t.material_b >= 0 && t.material_b < mt.size();
    return named ? pair_key(mt[t.material_a].name, mt[t.material_b].name) : t.name;
}

struct CaseParameter {
    std::string key;    // stored, order-free ("bonds.flesh-shell.normal_strength")
    std::string label;  // in messages, as the case names it ("bonds.shell-flesh.normal_strength")
    double value;
};

std::vector<CaseParameter> case_parameters(const Simulation& sim)
{
    const MaterialTable& mt = sim.materials;
    std::vector<CaseParameter> c;
    auto add = [&](const std::string& key, const std::string& label, const char* name, double v) {
        c.push_back({key + "." + name, label + "." + name, v});
    };
    for (int m = 0; m < mt.size(); ++m) {
        const std::string k = "materials." + mt[m].name;
        add(k, k, "density", mt[m].density);
        add(k, k, "shear_modulus", mt[m].shear_modulus);
        add(k, k, "poisson_ratio", mt[m].poisson_ratio);
    }
    for (int a = 0; a < mt.size(); ++a)
        for (int b = a; b < mt.size(); ++b) {
            if (!mt.has_interaction(a, b)) continue;
            const Interaction& in = mt.interaction(a, b);
            const std::string k = "interactions." + pair_key(mt[a].name, mt[b].name);
            const std::string l = "interactions.[" + mt[a].name + ", " + mt[b].name + "]";
            add(k, l, "restitution", in.restitution);
            add(k, l, "static_friction", in.static_friction);
            add(k, l, "rolling_friction", in.rolling_friction);
        }
    for (const BondType& t : sim.bond_types) {
        const std::string k = "bonds." + bond_key(mt, t), l = "bonds." + t.name;
        add(k, l, "normal_stiffness", t.normal_stiffness);
        add(k, l, "shear_stiffness", t.shear_stiffness);
        add(k, l, "normal_strength", t.normal_strength);
        add(k, l, "shear_strength", t.shear_strength);
        add(k, l, "radius_factor", t.radius_factor);
        add(k, l, "damping_ratio", t.damping_ratio);
        add(k, l, "strength_weibull_modulus", t.strength_weibull_modulus);
        add(k, l, "rate_coefficient", t.rate_coefficient);
        add(k, l, "reference_rate", t.reference_rate);
    }
    for (int k = 0; k < 3; ++k) {
        const std::string g = "gravity[" + std::to_string(k) + "]";
        c.push_back({g, g, sim.settings.gravity[k]});
    }
    return c;
}

void write_case(Out& o, const Simulation& sim)
{
    const auto at = static_cast<std::uint64_t>(o.s.tellp());
    const ParticleStore& p = sim.particles;
    o.s.write("CASE.", 5);
    o.put<std::uint64_t>(static_cast<std::uint64_t>(sim.materials.size()));
    for (int m = 0; m < sim.materials.size(); ++m) o.str(sim.materials[m].name);
    o.arr(p.material);
    for (const ParticleProperty& q : particle_properties) o.arr(q.values(p));
    o.put<std::uint64_t>(sim.bond_types.size());
    for (const BondType& t : sim.bond_types) o.str(bond_key(sim.materials, t));
    const auto params = case_parameters(sim);
    o.put<std::uint64_t>(params.size());
    for (const CaseParameter& c : params) {
        o.str(c.key);
        o.put(c.value);
    }
    o.put(at);
    o.s.write(case_footer, 8);
}

// Compares the CASE block of the checkpoint `bytes` (if it has one) with the
// case of `sim`, whose particle ids are the checkpoint's (checked before):
// throws InputError on a particle or bond type that differs, warns of
// parameters on `warnings`.
void check_case(const std::string& bytes, const std::string& file, const Simulation& sim, std::ostream& warnings)
{
    const std::size_t tail = sizeof(std::uint64_t) + sizeof case_footer;
    if (bytes.size() < tail || bytes.compare(bytes.size() - 8, 8, case_footer, 8) != 0) return;  // older file
    std::uint64_t at = 0;
    std::memcpy(&at, bytes.data() + bytes.size() - tail, sizeof at);
    if (at >= bytes.size() - tail) throw InputError(file + ": checkpoint is truncated or corrupt");
    In in{std::istringstream(bytes.substr(at, bytes.size() - tail - at)), file};
    char tag[5];
    if (!in.s.read(tag, 5) || std::memcmp(tag, "CASE.", 5) != 0) throw InputError(file + ": checkpoint is truncated or corrupt");

    const ParticleStore& p = sim.particles;
    const MaterialTable& materials = sim.materials;
    const std::size_t n = p.size();
    const std::string restore = "; a restart continues the case that wrote the checkpoint: restore that case, or "
                                "run from the start";
    const auto nm = in.get<std::uint64_t>();
    if (nm > (1u << 20)) throw InputError(file + ": checkpoint is truncated or corrupt");
    std::vector<std::string> names(nm);
    for (auto& t : names) t = in.str();
    std::vector<int> mat;
    in.arr(mat, n, "materials");
    for (std::size_t i = 0; i < n; ++i) {
        if (mat[i] < 0 || static_cast<std::size_t>(mat[i]) >= names.size())
            throw InputError(file + ": checkpoint is truncated or corrupt");
        const std::string& now = materials[p.material[i]].name;
        if (names[mat[i]] != now)
            throw InputError(file + ": written for another case: particle " + std::to_string(p.id[i]) + " is of material '"
                             + names[mat[i]] + "' in the checkpoint and '" + now + "' in the case" + restore);
    }
    std::vector<double> was;
    for (const ParticleProperty& q : particle_properties) {
        in.arr(was, n, q.name);
        const std::vector<double>& now = q.values(p);
        for (std::size_t i = 0; i < n; ++i) {
            if (was[i] == now[i]) continue;
            std::ostringstream m;
            m.precision(10);
            m << file << ": written for another case: particle " << p.id[i] << " has " << q.name << " " << was[i]
              << " " << q.unit << " in the checkpoint and " << now[i] << " " << q.unit << " in the case" << restore;
            throw InputError(m.str());
        }
    }
    const auto nb = in.get<std::uint64_t>();
    if (nb > (1u << 20)) throw InputError(file + ": checkpoint is truncated or corrupt");
    for (std::uint64_t k = 0; k < nb; ++k) {
        const std::string t = in.str();
        const std::string now = k < sim.bond_types.size() ? bond_key(materials, sim.bond_types[k]) : "none";
        if (t != now)
            throw InputError(file + ": written for another case: bond type " + std::to_string(k + 1) + " is " + t
                             + " in the checkpoint and " + now + " in the case (the stored bonds refer to their "
                             "types by position)" + restore);
    }
    std::map<std::string, double> stored;
    const auto np = in.get<std::uint64_t>();
    if (np > (1u << 24)) throw InputError(file + ": checkpoint is truncated or corrupt");
    for (std::uint64_t k = 0; k < np; ++k) {
        std::string key = in.str();
        stored[key] = in.get<double>();
    }
    std::vector<std::string> changes;
    for (const CaseParameter& c : case_parameters(sim)) {
        const auto it = stored.find(c.key);
        if (it != stored.end() && it->second == c.value) {
            stored.erase(it);
            continue;
        }
        std::ostringstream m;
        m.precision(10);
        if (it == stored.end()) {
            m << c.label << " = " << c.value << " is new (not in the checkpoint)";
        } else {
            m << c.label << " = " << it->second << " in the checkpoint, " << c.value << " in the case";
            stored.erase(it);
        }
        changes.push_back(m.str());
    }
    for (const auto& kv : stored) changes.push_back(kv.first + " (in the checkpoint) is not in the case");
    const std::size_t shown = 8;
    for (std::size_t k = 0; k < changes.size() && k < shown; ++k)
        warnings << "warning: " << file << ": " << changes[k] << "; the run continues with the case's values\n";
    if (changes.size() > shown)
        warnings << "warning: " << file << ": and " << changes.size() - shown << " more parameters differ\n";
}

}  // namespace

void Simulation::write_checkpoint(const std::filesystem::path& file) const
{
    Out o;
    o.s.write(magic, 8);
    o.put(time_);
    o.put(step_);
    o.put<std::uint8_t>(bonds_formed_);
    o.put(work_in_);
    o.put(mech0_);
    const ParticleStore& p = particles;
    o.arr(p.id);
    o.varr(p.x);
    o.varr(p.v);
    o.varr(p.omega);
    o.put<std::uint64_t>(p.q.size());
    for (const auto& q : p.q) { o.put(q.w()); o.put(q.x()); o.put(q.y()); o.put(q.z()); }
    o.varr(p.f);
    o.varr(p.torque);
    o.varr(p.f_ext);
    o.varr(p.t_ext);
    o.arr(p.broken_bonds);
    o.arr(p.fixed);
    o.arr(p.body);
    // Bonds, with ids (storage indices are not part of the state).
    o.put<std::uint64_t>(bonds.size());
    for (std::size_t k = 0; k < bonds.size(); ++k) {
        o.put(p.id[bonds.a[k]]);
        o.put(p.id[bonds.b[k]]);
        o.put(bonds.type[k]);
        o.put(bonds.broken[k]);
        o.put(bonds.radius[k]);
        o.put(bonds.length0[k]);
        o.put(bonds.Fn[k]);
        o.vec(bonds.Fs.get(k));
        o.put(bonds.Mt[k]);
        o.vec(bonds.Mb.get(k));
        o.vec(bonds.n_prev.get(k));
        o.put(bonds.utilisation[k]);
    }
    // Contact histories of pairs in the list (non-zero ones suffice).
    std::uint64_t nh = 0;
    for (std::size_t k = 0; k < pairs_.size(); ++k) nh += !(pair_xi_[k].isZero(0) && pair_mr_[k].isZero(0));
    o.put(nh);
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        if (pair_xi_[k].isZero(0) && pair_mr_[k].isZero(0)) continue;
        o.put(p.id[pairs_[k].i]);
        o.put(p.id[pairs_[k].j]);
        o.vec(pair_xi_[k]);
        o.vec(pair_mr_[k]);
    }
    o.varr(plane_xi_);
    o.varr(plane_mr_);
    o.put<std::uint64_t>(mesh_cand_.size());
    for (const auto& mc : mesh_cand_) {
        std::uint64_t c = 0;
        for (std::size_t e = 0; e < mc.tri.size(); ++e) c += !(mc.xi[e].isZero(0) && mc.mr[e].isZero(0));
        o.put(c);
        for (std::size_t e = 0; e < mc.tri.size(); ++e) {
            if (mc.xi[e].isZero(0) && mc.mr[e].isZero(0)) continue;
            o.put(p.id[mc.particle[e]]);
            o.put(mc.tri[e]);
            o.vec(mc.xi[e]);
            o.vec(mc.mr[e]);
        }
    }
    o.put<std::uint64_t>(events_.size());
    for (const auto& e : events_) {
        o.put(e.time); o.put(e.id_a); o.put(e.id_b); o.vec(e.position);
        o.put(e.mode); o.put(e.bond_type); o.put(e.region); o.put(e.sigma); o.put(e.tau);
    }
    o.put<std::uint64_t>(wall_loads_.size());
    for (const auto& w : wall_loads_) {
        o.vec(w.force);
        o.vec(w.torque);
    }
    // Optional trailing block (older files end before it): the dissipation tally.
    o.s.write("TALLY", 5);
    o.put<std::uint64_t>(n_tally + 6);
    for (double v : tally_) o.put(v);
    for (double v : tally_power_) o.put(v);
    o.put(tally_spring_);
    // Optional trailing block (older files end before it): the wall peaks.
    o.s.write("PEAKS", 5);
    o.put<std::uint64_t>(wall_peaks_.size());
    for (const WallPeak& P : wall_peaks_) {
        o.put(P.magnitude);
        o.vec(P.force);
        o.put(P.time);
    }
    // Optional trailing block (older files end before it): the case.
    write_case(o, *this);
    io::write_file_atomic(file, o.s.str());
}

void Simulation::read_checkpoint(const std::filesystem::path& file)
{
    read_checkpoint(file, std::cerr);
}

namespace {

// The magic, checked with a message for another format version.
void read_magic(In& in)
{
    char m[8];
    if (in.s.read(m, 8) && std::memcmp(m, magic, 7) == 0 && m[7] != magic[7])
        throw InputError(in.file + ": checkpoint format version " + std::string(1, m[7]) + ", this clamdem reads version "
                         + std::string(1, magic[7]) + "; rerun from the start");
    if (!in.s || std::memcmp(m, magic, 8) != 0) throw InputError(in.file + ": not a clamdem checkpoint (bad magic)");
}

}  // namespace

Simulation::CheckpointHeader Simulation::read_checkpoint_header(const std::filesystem::path& file)
{
    std::ifstream f(file, std::ios::binary);
    if (!f) throw InputError(file.string() + ": cannot open checkpoint");
    char head[8 + sizeof(double) + sizeof(long)];
    f.read(head, sizeof head);
    In in{std::istringstream(std::string(head, static_cast<std::size_t>(f.gcount()))), file.string()};
    read_magic(in);
    CheckpointHeader h;
    h.time = in.get<double>();
    h.step = in.get<long>();
    return h;
}

void Simulation::read_checkpoint(const std::filesystem::path& file, std::ostream& warnings)
{
    if (!initialised_) initialise();
    std::ifstream f(file, std::ios::binary);
    if (!f) throw InputError(file.string() + ": cannot open checkpoint");
    std::ostringstream buf;
    buf << f.rdbuf();
    const std::string bytes = buf.str();
    In in{std::istringstream(bytes), file.string()};
    read_magic(in);
    const double time = in.get<double>();
    const long step = in.get<long>();
    const bool bonds_formed = in.get<std::uint8_t>() != 0;
    const double work_in = in.get<double>(), mech0 = in.get<double>();
    ParticleStore& p = particles;
    const std::size_t n = p.size();
    std::vector<Id> ids;
    in.arr(ids, n, "particle count");
    if (ids != p.id) throw InputError(file.string() + ": checkpoint particle ids differ from the model's");
    check_case(bytes, file.string(), *this, warnings);  // the particles in the same order: before any state is replaced
    time_ = time;
    step_ = step;
    bonds_formed_ = bonds_formed;
    work_in_ = work_in;
    mech0_ = mech0;
    in.varr(p.x, n, "positions");
    in.varr(p.v, n, "velocities");
    in.varr(p.omega, n, "angular velocities");
    if (in.get<std::uint64_t>() != n) throw InputError(file.string() + ": checkpoint orientation count differs");
    for (auto& q : p.q) {
        const double w = in.get<double>(), x = in.get<double>(), y = in.get<double>(), z = in.get<double>();
        q = Quat(w, x, y, z);
    }
    in.varr(p.f, n, "forces");
    in.varr(p.torque, n, "torques");
    in.varr(p.f_ext, n, "external forces");
    in.varr(p.t_ext, n, "external torques");
    in.arr(p.broken_bonds, n, "broken-bond counts");
    in.arr(p.fixed, n, "fixed flags");
    in.arr(p.body, n, "body tags");
    std::map<Id, Index> index;
    for (std::size_t i = 0; i < n; ++i) index[p.id[i]] = static_cast<Index>(i);
    auto idx = [&](Id gid) {
        auto it = index.find(gid);
        if (it == index.end()) throw InputError(file.string() + ": checkpoint names unknown particle " + std::to_string(gid));
        return it->second;
    };
    bonds.clear();
    const auto nb = in.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < nb; ++k) {
        const Id ga = in.get<Id>(), gb = in.get<Id>();
        const Index a = idx(ga), b = idx(gb);
        if (a == b)
            throw InputError(file.string() + ": checkpoint bond " + std::to_string(k) + " joins particle "
                             + std::to_string(ga) + " to itself");
        const int t = in.get<int>();
        if (t < 0 || t >= static_cast<int>(bond_types.size()))
            throw InputError(file.string() + ": checkpoint bond type out of range");
        bonds.add(a, b, t, 0.0, p.x[a], p.x[b]);
        bonds.broken[k] = in.get<std::uint8_t>();
        bonds.radius[k] = in.get<double>();
        bonds.length0[k] = in.get<double>();
        bonds.Fn[k] = in.get<double>();
        bonds.Fs.set(k, in.vec());
        bonds.Mt[k] = in.get<double>();
        bonds.Mb.set(k, in.vec());
        bonds.n_prev.set(k, in.vec());
        bonds.utilisation[k] = in.get<double>();
    }
    index_bonds();
    // Contact histories: rebuild the lists from scratch (nothing carried over
    // from the model's own first evaluation), then place the stored histories.
    pairs_.clear();
    pair_xi_.clear();
    pair_mr_.clear();
    pair_touch_.clear();
    for (auto& mc : mesh_cand_) mc = MeshCandidates{};
    rebuild_lists();
    std::map<std::pair<Id, Id>, std::size_t> where;
    for (std::size_t k = 0; k < pairs_.size(); ++k) where[{p.id[pairs_[k].i], p.id[pairs_[k].j]}] = k;
    const auto nh = in.get<std::uint64_t>();
    for (std::uint64_t h = 0; h < nh; ++h) {
        const Id a = in.get<Id>(), b = in.get<Id>();
        const Vec3 xi = in.vec(), mr = in.vec();
        auto it = where.find({a, b});
        if (it == where.end())
            throw InputError(file.string() + ": checkpoint contact " + std::to_string(a) + "-" + std::to_string(b)
                             + " is not within the neighbour search");
        pair_xi_[it->second] = xi;
        pair_mr_[it->second] = mr;
        pair_touch_[it->second] = 1;  // so that the history is cleared if the pair has parted
    }
    in.varr(plane_xi_, n * planes.size(), "plane histories");
    in.varr(plane_mr_, n * planes.size(), "plane rolling histories");
    plane_hist_.assign(n * planes.size(), 0);
    for (std::size_t e = 0; e < plane_hist_.size(); ++e)
        plane_hist_[e] = !(plane_xi_[e].isZero(0) && plane_mr_[e].isZero(0));
    const auto nm = in.get<std::uint64_t>();
    if (nm != meshes.size()) throw InputError(file.string() + ": checkpoint mesh count differs from the model's");
    for (auto& mc : mesh_cand_) {
        std::map<std::pair<Id, int>, std::size_t> wh;
        for (std::size_t e = 0; e < mc.tri.size(); ++e) wh[{p.id[mc.particle[e]], mc.tri[e]}] = e;
        const auto c = in.get<std::uint64_t>();
        for (std::uint64_t e = 0; e < c; ++e) {
            const Id pid = in.get<Id>();
            const int tri = in.get<int>();
            const Vec3 xi = in.vec(), mr = in.vec();
            auto it = wh.find({pid, tri});
            if (it == wh.end()) throw InputError(file.string() + ": checkpoint mesh contact not found");
            mc.xi[it->second] = xi;
            mc.mr[it->second] = mr;
        }
    }
    events_.clear();
    const auto ne = in.get<std::uint64_t>();
    for (std::uint64_t e = 0; e < ne; ++e) {
        BreakEvent ev;
        ev.time = in.get<double>(); ev.id_a = in.get<Id>(); ev.id_b = in.get<Id>(); ev.position = in.vec();
        ev.mode = in.get<BreakMode>(); ev.bond_type = in.get<int>(); ev.region = in.get<int>();
        ev.sigma = in.get<double>(); ev.tau = in.get<double>();
        events_.push_back(ev);
    }
    if (in.get<std::uint64_t>() != wall_loads_.size())
        throw InputError(file.string() + ": checkpoint wall count differs from the model's");
    for (auto& w : wall_loads_) {
        w.force = in.vec();
        w.torque = in.vec();
    }
    // A file without the block (older clamdem) restarts the tally at zero;
    // its first step is then approximate.
    for (double& v : tally_) v = 0.0;
    for (double& v : tally_power_) v = 0.0;
    tally_spring_ = 0.0;
    char tag[5];
    if (in.s.read(tag, 5) && std::memcmp(tag, "TALLY", 5) == 0) {
        const auto nt = in.get<std::uint64_t>();
        for (std::uint64_t c = 0; c < nt; ++c) {
            const double v = in.get<double>();
            if (c < static_cast<std::uint64_t>(n_tally)) tally_[c] = v;
            else if (c < static_cast<std::uint64_t>(n_tally + 5)) tally_power_[c - n_tally] = v;
            else if (c == static_cast<std::uint64_t>(n_tally + 5)) tally_spring_ = v;
        }
    }
    for (auto& mesh : meshes) mesh.move_to(time_);
    // A file without the block (older clamdem) starts the peaks again here.
    reset_wall_peaks();
    if (in.s.read(tag, 5) && std::memcmp(tag, "PEAKS", 5) == 0) {
        if (in.get<std::uint64_t>() != wall_peaks_.size())
            throw InputError(file.string() + ": checkpoint wall count differs from the model's");
        for (WallPeak& P : wall_peaks_) {
            P.magnitude = in.get<double>();
            P.force = in.vec();
            P.time = in.get<double>();
        }
    }
}

}  // namespace dem
