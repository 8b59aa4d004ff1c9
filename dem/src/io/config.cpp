#include "dem/io/config.hpp"

#include "dem/io/csv.hpp"
#include "dem/io/errors.hpp"
#include "dem/io/stl.hpp"
#include "dem/io/yaml_node.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace dem::io {

namespace {

// Strict YAML reading (file:line: key.path() messages) lives in yaml_node.hpp.
using Ctx = YamlNode;

Ctx required(const Ctx& c, const std::string& key) { return c.required(key); }

// Optional numerical setting: reads it or records the default in the node.
double opt_num(const Ctx& c, const std::string& key, double def, double lo, double hi, bool lo_open = false)
{
    return c.get(key, def, lo, hi, lo_open);
}
std::string opt_str(const Ctx& c, const std::string& key, const std::string& def, std::initializer_list<const char*> valid)
{
    return c.get_choice(key, def, valid);
}

std::pair<int, int> read_pair(const Ctx& c, const MaterialTable& mats)
{
    const Ctx p = required(c, "pair");
    if (!p.node().IsSequence() || p.node().size() != 2) p.fail("expected [materialA, materialB]");
    return {mats.require(p.item(0).str(), p.where()), mats.require(p.item(1).str(), p.where())};
}

// A list entry named by its pair, as a calibration key names it
// ("bonds.types[pair=shell,flesh]"): in messages about its values, the entry
// is found by what it is, not by its place in the list.
Ctx by_pair(const Ctx& list, const Ctx& entry, const std::string& a, const std::string& b)
{
    return Ctx(entry.file(), entry.node(), list.path() + "[pair=" + a + "," + b + "]");
}

std::string fmt_num(double v)
{
    std::ostringstream o;
    o.precision(17);
    o << v;
    return o.str();
}

void read_particles_file(const Ctx& c, const std::filesystem::path& file, double rc_factor, Simulation& sim)
{
    const CsvRecords rows = [&] {
        try {
            return CsvRecords(file);
        } catch (const IoError& e) {
            c.fail(e.what());  // a missing file, named with the case's key
        }
    }();
    std::map<Id, std::string> first_row;  // id -> file:line, for duplicates
    for (const char* need : {"id", "material", "x", "y", "z", "radius"})
        if (!rows.has(need)) c.fail("particle file " + file.string() + " has no column '" + need + "'");
    // Every column is one this reader knows (a misspelt `contact_radus`
    // would otherwise be dropped, and the particle get the default), and
    // the velocity is all three components or none. `surface` (a clam
    // model's outer-shell flag, clam/model.hpp) is read by the OpenFOAM
    // coupling, which takes a model's particles.csv as its case's file.
    static const char* const known[] = {"id", "material", "x",  "y",      "z",      "radius", "contact_radius",
                                        "vx", "vy",       "vz", "region", "fixed", "body",   "surface"};
    for (const std::string& h : rows.header())
        if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return h == k; }) == std::end(known)) {
            std::string list;
            for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
            throw InputError(rows.header_where() + ": unknown column '" + h + "'; valid columns: " + list);
        }
    const int n_v = rows.has("vx") + rows.has("vy") + rows.has("vz");
    if (n_v != 0 && n_v != 3)
        throw InputError(rows.header_where() + ": the velocity needs all three columns vx, vy, vz (the header has "
                         + std::to_string(n_v) + " of them)");
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::string here = rows.where(r);
        // Every number finite: a NaN or inf here would stop the run later,
        // far from its cause.
        auto num = [&](const char* name) {
            const double v = rows.number(r, name);
            if (!std::isfinite(v))
                throw InputError(here + ": column '" + name + "': " + rows.text(r, name) + " is not a finite number");
            return v;
        };
        auto whole = [&](const char* name, double lo, double hi) {
            const double v = num(name);
            if (!(v >= lo && v <= hi && v == std::floor(v)))
                throw InputError(here + ": column '" + name + "' must be a whole number in [" + fmt_num(lo) + ", "
                                 + fmt_num(hi) + "], got " + rows.text(r, name));
            return v;
        };
        const int mat = sim.materials.require(rows.text(r, "material"), here);
        const double rad = num("radius");
        if (!(rad > 0)) throw InputError(here + ": radius " + rows.text(r, "radius") + " m is outside (0, inf)");
        const double rc = rows.has("contact_radius") ? num("contact_radius") : rc_factor * rad;
        if (!(rc >= rad))
            throw InputError(here + ": column 'contact_radius': " + rows.text(r, "contact_radius")
                             + " m must be >= the radius " + rows.text(r, "radius") + " m");
        const Id id = static_cast<Id>(whole("id", 0, 9007199254740992.0));  // 2^53: exact in a double
        const auto [seen, fresh] = first_row.emplace(id, here);
        if (!fresh) throw InputError(here + ": particle id " + rows.text(r, "id") + " is used twice (also at " + seen->second + ")");
        const Index i = sim.particles.add(id, mat, Vec3(num("x"), num("y"), num("z")), rad, rc);
        if (rows.has("vx")) sim.particles.v[i] = Vec3(num("vx"), num("vy"), num("vz"));
        if (rows.has("region")) sim.particles.region[i] = static_cast<int>(whole("region", -1, 1e6));
        if (rows.has("fixed")) sim.particles.fixed[i] = whole("fixed", 0, 1) != 0.0;
        if (rows.has("body")) sim.particles.body[i] = static_cast<int>(whole("body", 0, 1e9));
    }
}

}  // namespace

// The case from its YAML (relative files are taken from `base`).
static RunSettings load_case_node(const Ctx& top, const std::filesystem::path& base, Simulation& sim);

RunSettings load_case(const std::filesystem::path& file, Simulation& sim)
{
    return load_case_node(Ctx::load(file), file.parent_path(), sim);
}

RunSettings load_case_text(const std::string& text, const std::string& name, const std::filesystem::path& base,
                           Simulation& sim)
{
    return load_case_node(Ctx::parse(text, name), base, sim);
}

static RunSettings load_case_node(const Ctx& top, const std::filesystem::path& base, Simulation& sim)
{
    const std::string& fname = top.file();
    YAML::Node root = top.node();
    top.keys({"materials", "interactions", "contact", "bonds", "particles", "walls", "gravity", "time", "neighbour",
              "output", "threads"});

    // Materials.
    const Ctx mats = required(top, "materials");
    if (!mats.node().IsMap() || mats.node().size() == 0) mats.fail("expected at least one named material");
    for (const auto& kv : mats.node()) {
        const std::string name = kv.first.as<std::string>();
        const Ctx m = mats.child(name);
        m.keys({"density", "shear_modulus", "poisson_ratio"});
        Material mat{name, required(m, "density").num(0, 1e5, true), required(m, "shear_modulus").num(0, 1e15, true),
                     required(m, "poisson_ratio").num(-1, 0.5, true)};
        sim.materials.add(mat);
    }
    // Interactions.
    const Ctx inter = required(top, "interactions");
    if (!inter.node().IsSequence()) inter.fail("expected a list of material pairs");
    for (std::size_t k = 0; k < inter.node().size(); ++k) {
        const Ctx at = inter.item(k);
        const auto [a, b] = read_pair(at, sim.materials);
        if (sim.materials.has_interaction(a, b))
            at.fail("the pair [" + sim.materials[a].name + ", " + sim.materials[b].name + "] is given twice");
        const Ctx c = by_pair(inter, at, sim.materials[a].name, sim.materials[b].name);
        c.keys({"pair", "restitution", "static_friction", "rolling_friction"});
        sim.materials.set_interaction(a, b, Interaction{required(c, "restitution").num(0, 1, true),
                                                        required(c, "static_friction").num(0, 10),
                                                        required(c, "rolling_friction").num(0, 10)});
    }
    // Contact model.
    {
        const Ctx c = top.has("contact") ? top.child("contact") : Ctx(fname, root["contact"] = YAML::Node(YAML::NodeType::Map), "contact");
        c.keys({"law", "damping", "rolling", "rolling_coeffs"});
        opt_str(c, "law", "hertz_mindlin", {"hertz_mindlin"});
        sim.settings.edem_damping = opt_str(c, "damping", "exact", {"exact", "edem"}) == "edem";
        const std::string roll = c.has("rolling") ? c.child("rolling").str() : "none";
        if (!c.has("rolling")) c.node()["rolling"] = "none";
        sim.settings.rolling_law = roll;
        if (c.has("rolling_coeffs")) {
            const Ctx rc = c.child("rolling_coeffs");
            if (!rc.node().IsMap()) rc.fail("expected a mapping of coefficient: value");
            for (const auto& kv : rc.node())
                sim.settings.rolling_coeffs.push_back({kv.first.as<std::string>(), rc.child(kv.first.as<std::string>()).num()});
        }
        make_rolling_law(roll, sim.settings.rolling_coeffs, c.child("rolling").where());  // validate now
    }
    // Bonds.
    if (top.has("bonds")) {
        const Ctx b = top.child("bonds");
        b.keys({"formation_time", "tension", "scatter_seed", "types"});
        sim.settings.form_bonds = true;
        sim.settings.bond_formation_time = opt_num(b, "formation_time", 0.0, 0.0, 1e9);
        sim.settings.bond_options.absolute_tension = opt_str(b, "tension", "signed", {"signed", "absolute"}) == "absolute";
        sim.settings.bond_options.scatter_seed = static_cast<std::uint64_t>(b.get_int("scatter_seed", 1, 0, 1L << 53));
        const Ctx types = required(b, "types");
        if (!types.node().IsSequence()) types.fail("expected a list of bond types");
        for (std::size_t k = 0; k < types.node().size(); ++k) {
            const Ctx at = types.item(k);
            BondType bt;
            std::tie(bt.material_a, bt.material_b) = read_pair(at, sim.materials);
            bt.name = sim.materials[bt.material_a].name + "-" + sim.materials[bt.material_b].name;
            if (sim.bond_type_of(bt.material_a, bt.material_b) >= 0) at.fail("bond type " + bt.name + " is defined twice");
            const Ctx t = by_pair(types, at, sim.materials[bt.material_a].name, sim.materials[bt.material_b].name);
            t.keys({"pair", "normal_stiffness", "shear_stiffness", "normal_strength", "shear_strength", "radius_factor",
                    "damping_ratio", "strength_weibull_modulus", "rate_coefficient", "reference_rate"});
            bt.normal_stiffness = required(t, "normal_stiffness").num(0, 1e30, true);
            bt.shear_stiffness = required(t, "shear_stiffness").num(0, 1e30, true);
            bt.normal_strength = required(t, "normal_strength").num(0, 1e40, true);
            bt.shear_strength = required(t, "shear_strength").num(0, 1e40, true);
            bt.radius_factor = opt_num(t, "radius_factor", 1.0, 0.0, 10.0, true);
            bt.damping_ratio = opt_num(t, "damping_ratio", 0.0, 0.0, 1.0);
            bt.strength_weibull_modulus = opt_num(t, "strength_weibull_modulus", 0.0, 0.0, 100.0);
            if (bt.strength_weibull_modulus > 0.0 && bt.strength_weibull_modulus < 1.0)
                t.child("strength_weibull_modulus").fail("expected 0 (off) or a Weibull modulus in [1, 100]");
            bt.rate_coefficient = opt_num(t, "rate_coefficient", 0.0, 0.0, 10.0);
            bt.reference_rate = opt_num(t, "reference_rate", 1.0, 0.0, 1e12, true);
            sim.bond_types.push_back(bt);
        }
    }
    // Particles.
    {
        const Ctx p = required(top, "particles");
        p.keys({"contact_radius_factor", "file", "blocks"});
        const double rcf = opt_num(p, "contact_radius_factor", 1.1, 1.0, 3.0);
        if (!p.has("file") && !p.has("blocks")) p.fail("give 'file' or 'blocks' (or both)");
        if (p.has("file")) read_particles_file(p.child("file"), base / p.child("file").str(), rcf, sim);
        if (p.has("blocks")) {
            const Ctx bl = p.child("blocks");
            if (!bl.is_sequence()) bl.fail("expected a list of blocks");
            Id next = 1;
            for (Id id : sim.particles.id) next = std::max(next, id + 1);
            for (std::size_t k = 0; k < bl.node().size(); ++k) {
                const Ctx c = bl.item(k);
                c.keys({"material", "radius", "spacing", "origin", "counts", "velocity", "region", "body"});
                const int mat = sim.materials.require(required(c, "material").str(), c.where());
                const double r = required(c, "radius").num(0, 10, true);
                const double a = required(c, "spacing").num(0, 100, true);
                const Vec3 o = required(c, "origin").vec3();
                const Ctx cn = required(c, "counts");
                if (!cn.is_sequence() || cn.size() != 3) cn.fail("expected a list of three whole numbers [nx, ny, nz]");
                const Vec3 n(cn.item(0).integer(1, 1000000), cn.item(1).integer(1, 1000000), cn.item(2).integer(1, 1000000));
                const Vec3 v = c.has("velocity") ? c.child("velocity").vec3() : Vec3::Zero();
                const int region = c.has("region") ? static_cast<int>(c.child("region").integer(-1, 1000000)) : -1;
                const int body = c.has("body") ? static_cast<int>(c.child("body").integer(0, 1000000000)) : 0;
                for (int iz = 0; iz < static_cast<int>(n.z()); ++iz)
                    for (int iy = 0; iy < static_cast<int>(n.y()); ++iy)
                        for (int ix = 0; ix < static_cast<int>(n.x()); ++ix) {
                            const Index i = sim.particles.add(next++, mat, o + a * Vec3(ix, iy, iz), r, rcf * r);
                            sim.particles.v[i] = v;
                            sim.particles.region[i] = region;
                            sim.particles.body[i] = body;
                        }
            }
        }
        if (sim.particles.size() == 0) p.fail("the case defines no particles");
    }
    // Walls.
    if (top.has("walls")) {
        const Ctx w = top.child("walls");
        if (!w.is_sequence()) w.fail("expected a list of walls");
        std::map<std::string, std::string> named;  // name -> where, for a name given twice
        for (std::size_t k = 0; k < w.node().size(); ++k) {
            const Ctx c = w.item(k);
            const std::string type = required(c, "type").str();
            const std::string name = required(c, "name").str();
            // The name keys the wall's force columns and its holder role.
            if (const auto [at, fresh] = named.emplace(name, c.child("name").where()); !fresh)
                c.child("name").fail("the wall name '" + name + "' is given twice (also at " + at->second + ")");
            const int mat = sim.materials.require(required(c, "material").str(), c.where());
            if (type == "plane") {
                c.keys({"name", "type", "material", "point", "normal", "velocity"});
                const Vec3 nrm = required(c, "normal").vec3();
                if (!(nrm.norm() > 0)) c.child("normal").fail("the normal must not be zero");
                sim.planes.push_back(PlaneWall{name, mat, required(c, "point").vec3(), nrm.normalized(),
                                               c.has("velocity") ? c.child("velocity").vec3() : Vec3::Zero()});
            } else if (type == "stl") {
                c.keys({"name", "type", "material", "file", "scale", "translate", "velocity", "angular_velocity"});
                const Ctx f = required(c, "file");
                TriangleMesh mesh;
                try {
                    mesh = read_stl(base / f.str());
                } catch (const IoError& e) {
                    f.fail(e.what());
                }
                const double scale = opt_num(c, "scale", 1.0, 0.0, 1e6, true);
                const Vec3 tr = c.has("translate") ? c.child("translate").vec3() : Vec3::Zero();
                MeshWall mw;
                mw.name = name;
                mw.material = mat;
                for (const auto& v : mesh.vertices) mw.vertices0.push_back(scale * v + tr);
                mw.triangles = mesh.triangles;
                Vec3 c0 = Vec3::Zero();
                for (const auto& v : mw.vertices0) c0 += v;
                mw.centre0 = c0 / static_cast<double>(std::max<std::size_t>(1, mw.vertices0.size()));
                mw.velocity = c.has("velocity") ? c.child("velocity").vec3() : Vec3::Zero();
                mw.angular_velocity = c.has("angular_velocity") ? c.child("angular_velocity").vec3() : Vec3::Zero();
                sim.meshes.push_back(mw);
            } else {
                c.child("type").fail("unknown wall type '" + type + "'; valid: plane, stl");
            }
        }
    }
    // Every pair of materials that can meet has an interaction.
    if (const std::string m = sim.missing_interaction(); !m.empty()) inter.fail(m);
    sim.settings.gravity = top.has("gravity") ? top.child("gravity").vec3() : Vec3(0, 0, -9.81);
    if (!top.has("gravity")) root["gravity"] = std::vector<double>{0, 0, -9.81};

    RunSettings rs;
    const Ctx t = required(top, "time");
    t.keys({"step", "end", "safety_factor", "allow_unsafe", "orientation"});
    const Ctx step = required(t, "step");
    sim.settings.time_step = step.num(0, 1, true);
    sim.settings.time_step_source = step.where();
    rs.end_time = required(t, "end").num(0, 1e9, true);
    sim.settings.safety_factor = opt_num(t, "safety_factor", 0.5, 0, max_safety_factor, true);
    sim.settings.allow_unsafe_time_step = t.has("allow_unsafe") ? t.child("allow_unsafe").boolean() : false;
    sim.settings.orientation = t.get_bool("orientation", false);
    if (top.has("neighbour")) {
        const Ctx nb = top.child("neighbour");
        nb.keys({"skin"});
        sim.settings.skin = opt_num(nb, "skin", 0.0, 0.0, 1.0);
    }
    {
        const Ctx o = top.has("output") ? top.child("output") : Ctx(fname, root["output"] = YAML::Node(YAML::NodeType::Map), "output");
        o.keys({"directory", "vtk_interval", "csv_interval", "checkpoint_interval", "dissipation_tally"});
        sim.settings.dissipation_tally = o.get_bool("dissipation_tally", false);
        const std::string dir = o.has("directory") ? o.child("directory").str() : "results";
        if (!o.has("directory")) o.node()["directory"] = dir;
        rs.output_dir = base / dir;
        rs.vtk_interval = opt_num(o, "vtk_interval", rs.end_time / 50, 0, 1e9, true);
        rs.csv_interval = opt_num(o, "csv_interval", rs.end_time / 1000, 0, 1e9, true);
        rs.checkpoint_interval = opt_num(o, "checkpoint_interval", 0.0, 0, 1e9);
    }
    rs.threads = top.has("threads") ? static_cast<int>(top.child("threads").integer(0, 1024)) : 0;
    YAML::Emitter em;
    em << root;
    rs.resolved_yaml = std::string(em.c_str()) + "\n";
    return rs;
}

}  // namespace dem::io
