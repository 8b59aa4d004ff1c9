// clamdem build CLAM.yaml [--output DIR]: builds a dual-layer clam model.
//
// Input keys (SI; every key optional, defaults are the seed paper's 15.2 g
// adult M. veneriformis; the resolved file is written as build.yaml):
//   name: mactra_veneriformis
//   geometry: {type: parametric|stl,
//              length: 37e-3, height: 32e-3, width: 24e-3, umbo_position: 0.45,
//              outline_exponent: 2.3, inflation_exponent: 1.8, subdivisions: 5,
//              outer_stl: FILE, flesh_stl: FILE, scale: 1}
//   shell: {radius: 0.6e-3, thickness: 2.4e-3, packing: 0.50}
//   flesh: {radius: 0.4e-3}
//   contact_radius_factor: 1.1
//   packing: {target_bulk_density: 580, tolerance: 0.02, change_stop: 0.01,
//             overlap_depth_limit: 0.01, overlap_ratio_limit: 0.005,
//             max_iterations: 20, relax_sweeps: 300, seed: 1}
//   mass: {measured: 15.2e-3, match: false}
//   physics_file: FILE     (materials, interactions, contact, bonds; default:
//                           the paper's calibrated model, see default_physics_yaml)
//   output: {directory: model}
// Writes into the output directory: model.yaml, particles.csv,
// outer_surface.stl (ASCII), build.yaml, summary.json, iterations.csv,
// density.svg, vtk/particles.vtp.
#include "commands.hpp"

#include "dem/clam/builder.hpp"
#include "dem/io/atomic_file.hpp"
#include "dem/io/config.hpp"
#include "dem/io/errors.hpp"
#include "dem/io/json.hpp"
#include "dem/io/stl.hpp"
#include "dem/io/svg_plot.hpp"
#include "dem/io/vtk.hpp"
#include "dem/io/yaml_node.hpp"

#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

namespace clamdem {

namespace {

using namespace dem;

std::string read_text(const std::filesystem::path& p)
{
    std::ifstream in(p);
    if (!in) throw InputError(p.string() + ": cannot open the file");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

clam::BuildSettings read_settings(const std::filesystem::path& file, std::filesystem::path& out_dir,
                                  std::string& resolved)
{
    const io::YamlNode top = io::YamlNode::load(file);
    top.keys({"name", "geometry", "shell", "flesh", "contact_radius_factor", "packing", "mass", "physics_file", "output"});
    const std::filesystem::path base = file.parent_path();
    clam::BuildSettings s;
    s.name = top.get_str("name", s.name);
    {
        const io::YamlNode g = top.section("geometry");
        g.keys({"type", "length", "height", "width", "umbo_position", "outline_exponent", "inflation_exponent",
                "subdivisions", "outer_stl", "flesh_stl", "scale"});
        const std::string type = g.get_choice("type", "parametric", {"parametric", "stl"});
        if (type == "parametric") {
            for (const char* k : {"outer_stl", "flesh_stl", "scale"})
                if (g.has(k)) g.child(k).fail("only for type: stl");
            s.shape.length = g.get("length", s.shape.length, 1e-3, 1.0);
            s.shape.height = g.get("height", s.shape.height, 1e-3, 1.0);
            s.shape.width = g.get("width", s.shape.width, 1e-3, 1.0);
            s.shape.umbo_position = g.get("umbo_position", s.shape.umbo_position, 0.25, 0.75);
            s.shape.outline_exponent = g.get("outline_exponent", s.shape.outline_exponent, 1.5, 4.0);
            s.shape.inflation_exponent = g.get("inflation_exponent", s.shape.inflation_exponent, 1.2, 3.0);
            s.surface_subdivisions = static_cast<int>(g.get_int("subdivisions", 5, 2, 7));
        } else {
            s.outer_stl = base / g.required("outer_stl").str();
            if (!std::filesystem::is_regular_file(s.outer_stl)) g.child("outer_stl").fail("no such file: " + s.outer_stl.string());
            if (g.has("flesh_stl")) {
                s.flesh_stl = base / g.child("flesh_stl").str();
                if (!std::filesystem::is_regular_file(s.flesh_stl)) g.child("flesh_stl").fail("no such file: " + s.flesh_stl.string());
            }
            s.stl_scale = g.get("scale", 1.0, 0, 1e3, true);
            // The surfaces as the builder will take them, checked here so
            // that the messages name the keys: a clam between 1 mm and 1 m
            // across (the range of the parametric sizes; an STL in mm read
            // as m would ask for millions of particles), closed, outward.
            auto check_surface = [&](const char* key, const std::filesystem::path& stl) {
                const io::YamlNode at = g.child(key);
                io::TriangleMesh mesh;
                try {
                    mesh = io::read_stl(stl);
                } catch (const io::IoError& e) {
                    at.fail(e.what());
                }
                Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
                for (const auto& v : mesh.vertices) {
                    lo = lo.cwiseMin(s.stl_scale * v);
                    hi = hi.cwiseMax(s.stl_scale * v);
                }
                const double size = mesh.vertices.empty() ? 0.0 : (hi - lo).maxCoeff();
                if (!(size >= 1e-3 && size <= 1.0)) {
                    std::ostringstream m;
                    m << stl.string() << " is " << size << " m across with scale " << s.stl_scale
                      << " (the largest side of its bounding box; accepted 0.001 to 1 m)";
                    if (size > 1.0) m << "; an STL in millimetres needs scale: 1e-3";
                    at.fail(m.str());
                }
                if (!io::mesh_is_closed(mesh)) at.fail(stl.string() + ": the surface is not closed");
                if (std::string(key) == "outer_stl" && io::mesh_volume(mesh) <= 0)
                    at.fail(stl.string() + ": the surface has inward normals (negative volume)");
            };
            check_surface("outer_stl", s.outer_stl);
            if (g.has("flesh_stl")) check_surface("flesh_stl", s.flesh_stl);
        }
    }
    {
        const io::YamlNode sh = top.section("shell");
        sh.keys({"radius", "thickness", "packing"});
        s.shell_radius = sh.get("radius", s.shell_radius, 1e-5, 1e-2);
        s.shell_thickness = sh.get("thickness", s.shell_thickness, 2 * s.shell_radius, 0.1);
        s.shell_packing = sh.get("packing", s.shell_packing, 0.1, 0.66);
        const io::YamlNode fl = top.section("flesh");
        fl.keys({"radius"});
        s.flesh_radius = fl.get("radius", s.flesh_radius, 1e-5, 1e-2);
    }
    s.contact_radius_factor = top.get("contact_radius_factor", s.contact_radius_factor, 1.0, 1.5);
    {
        const io::YamlNode p = top.section("packing");
        p.keys({"target_bulk_density", "tolerance", "change_stop", "overlap_depth_limit", "overlap_ratio_limit",
                "max_iterations", "relax_sweeps", "seed"});
        s.target_bulk_density = p.get("target_bulk_density", s.target_bulk_density, 1, 1e5);
        s.density_tolerance = p.get("tolerance", s.density_tolerance, 1e-4, 0.5);
        s.density_change_stop = p.get("change_stop", s.density_change_stop, 1e-5, 0.5);
        s.overlap_depth_limit = p.get("overlap_depth_limit", s.overlap_depth_limit, 1e-5, 0.5);
        s.overlap_ratio_limit = p.get("overlap_ratio_limit", s.overlap_ratio_limit, 0, 1);
        s.max_iterations = static_cast<int>(p.get_int("max_iterations", s.max_iterations, 1, 1000));
        s.relax_sweeps = static_cast<int>(p.get_int("relax_sweeps", s.relax_sweeps, 10, 100000));
        s.seed = static_cast<std::uint64_t>(p.get_int("seed", 1, 0, 1L << 53));
    }
    {
        const io::YamlNode m = top.section("mass");
        m.keys({"measured", "match"});
        s.measured_mass = m.get("measured", s.measured_mass, 0, 100, true);
        s.match_mass = m.get_bool("match", false);
    }
    if (top.has("physics_file") && !std::filesystem::is_regular_file(base / top.child("physics_file").str()))
        top.child("physics_file").fail("no such file: " + (base / top.child("physics_file").str()).string());
    s.physics_yaml = top.has("physics_file") ? read_text(base / top.child("physics_file").str())
                                             : clam::default_physics_yaml();
    {
        const std::string name = top.has("physics_file") ? (base / top.child("physics_file").str()).string() : "default physics";
        const io::YamlNode phys = io::YamlNode::parse(s.physics_yaml, name);
        phys.keys({"materials", "interactions", "contact", "bonds"});
        for (const char* mat : {"shell", "flesh"}) {
            const io::YamlNode m = phys.required("materials").required(mat);
            (std::strcmp(mat, "shell") == 0 ? s.shell_density : s.flesh_density) = m.required("density").num(0, 1e5, true);
        }
        // The physics as the drop test and `clamdem run` will read it, now
        // rather than after the build: a case of one shell and one flesh
        // particle (apart: no bond) after the file's own lines.
        Simulation probe;
        io::load_case_text(s.physics_yaml + "\nparticles:\n  blocks:\n"
                               "    - {material: shell, radius: 1.0e-3, spacing: 1.0, origin: [0, 0, 0], counts: [1, 1, 1]}\n"
                               "    - {material: flesh, radius: 1.0e-3, spacing: 1.0, origin: [1, 0, 0], counts: [1, 1, 1]}\n"
                               "time: {step: 1.0e-12, end: 1.0e-12}\n",
                           name, base, probe);
        probe.prepare();
    }
    const io::YamlNode o = top.section("output");
    o.keys({"directory"});
    out_dir = base / o.get_str("directory", "model");
    resolved = top.emit();
    return s;
}

void write_outputs(const std::filesystem::path& dir, const clam::ClamModel& m, const clam::BuildReport& r,
                   const clam::BuildSettings& s, const io::TriangleMesh& outer, const std::string& resolved)
{
    clam::write_model(dir, m);
    io::write_stl_ascii(dir / m.outer_surface_file, outer, m.name + "_outer");
    io::write_file_atomic(dir / "build.yaml", resolved);
    {
        std::string csv = "iteration,shell,flesh,bulk_density_kg_m3,overlap_ratio,max_overlap_of_rc\n";
        for (const auto& it : r.iterations) {
            std::ostringstream l;
            l.precision(10);
            l << it.iteration << "," << it.shell << "," << it.flesh << "," << it.bulk_density << "," << it.overlap_ratio
              << "," << it.max_overlap << "\n";
            csv += l.str();
        }
        io::write_file_atomic(dir / "iterations.csv", csv);
    }
    {
        plot::Figure f;
        f.title = "Clam build: flesh bulk density per iteration";
        f.x_axis.label = "iteration";
        f.y_axis.label = "bulk density (kg/m^3)";
        plot::Series ser;
        ser.label = "flesh mass / flesh volume";
        ser.style = plot::Style::line_markers;
        for (const auto& it : r.iterations) {
            ser.x.push_back(it.iteration);
            ser.y.push_back(it.bulk_density);
        }
        f.series.push_back(ser);
        f.ref_lines.push_back(plot::RefLine::horizontal(s.target_bulk_density * (1 + s.density_tolerance), "target +- tolerance"));
        f.ref_lines.push_back(plot::RefLine::horizontal(s.target_bulk_density * (1 - s.density_tolerance)));
        plot::write_svg(dir / "density.svg", f);
    }
    {
        io::VtpData d;
        d.points = m.x;
        std::vector<std::int64_t> id(m.id.begin(), m.id.end());
        d.point_data.push_back(io::VtkArray::int64("id", 1, id));
        d.point_data.push_back(io::VtkArray::int32("material", 1, std::vector<std::int32_t>(m.material.begin(), m.material.end())));
        d.point_data.push_back(io::VtkArray::int32("region", 1, std::vector<std::int32_t>(m.region.begin(), m.region.end())));
        d.point_data.push_back(io::VtkArray::uint8("surface", 1, m.surface));
        d.point_data.push_back(io::VtkArray::float64("radius", 1, m.radius));
        d.field_strings.emplace_back("material_names", m.material_names);  // `material` indexes it, as in run frames
        std::vector<std::string> regions{"-1 flesh"};
        for (int k = 0; k < clam::n_regions; ++k) regions.push_back(std::to_string(k) + " " + clam::region_name(k));
        d.field_strings.emplace_back("region_names", regions);  // `region` value and name
        io::write_vtp(dir / "vtk" / "particles.vtp", d);
    }
    io::Json j = io::Json::object();
    j["name"] = m.name;
    j["particles"]["shell"] = r.shell;
    j["particles"]["flesh"] = r.flesh;
    j["particles"]["surface"] = r.surface;
    j["particles"]["total"] = m.size();
    for (int k = 0; k < clam::n_regions; ++k) j["shell_regions"][clam::region_name(k)] = r.region_count[k];
    j["bonds"]["shell-shell"] = r.bonds_shell_shell;
    j["bonds"]["shell-flesh"] = r.bonds_shell_flesh;
    j["bonds"]["flesh-flesh"] = r.bonds_flesh_flesh;
    j["mass"]["model_kg"] = r.mass;
    j["mass"]["model_unscaled_kg"] = r.mass_unscaled;
    j["mass"]["measured_kg"] = s.measured_mass;
    j["mass"]["density_scale"] = r.density_scale;
    j["mass"]["shell_kg"] = r.shell_mass;
    j["mass"]["flesh_kg"] = r.flesh_mass;
    j["bounding_box_m"]["min"] = io::Json::Array{r.box_lo.x(), r.box_lo.y(), r.box_lo.z()};
    j["bounding_box_m"]["max"] = io::Json::Array{r.box_hi.x(), r.box_hi.y(), r.box_hi.z()};
    j["bounding_box_m"]["size"] = io::Json::Array{(r.box_hi - r.box_lo).x(), (r.box_hi - r.box_lo).y(), (r.box_hi - r.box_lo).z()};
    j["packing"]["bulk_density_kg_m3"] = r.bulk_density;
    j["packing"]["bulk_density_definition"] = "flesh particle mass / flesh region volume";
    j["packing"]["target_bulk_density_kg_m3"] = s.target_bulk_density;
    j["packing"]["bulk_density_bounding_box_kg_m3"] = r.bulk_density_bounding_box;
    j["packing"]["shell_solid_fraction"] = r.shell_packing;
    j["packing"]["flesh_solid_fraction"] = r.flesh_packing;
    j["packing"]["volumes_m3"]["outer"] = r.outer_volume;
    j["packing"]["volumes_m3"]["shell_band"] = r.shell_band_volume;
    j["packing"]["volumes_m3"]["flesh"] = r.flesh_volume;
    j["packing"]["converged"] = r.converged;
    j["packing"]["iterations"] = r.iterations.size();
    j["packing"]["closure_added"] = r.closure_added;
    j["packing"]["closure_gaps"] = r.closure_gaps;
    j["closure"]["closed"] = r.closed;
    j["closure"]["definition"] =
        "no flesh particle's contact sphere can leave the outer surface along a straight line (its shortest way out "
        "or one of the 26 lattice directions) without meeting a shell contact sphere";
    j["closure"]["probe_radius_m"] = r.closure_probe;
    j["closure"]["flesh_reachable"]["shortest_way"] = r.reachable_shortest;
    j["closure"]["flesh_reachable"]["shortest_way_or_lattice"] = r.reachable_any;
    j["closure"]["point_rays_reachable"]["shortest_way"] = r.reachable_point_shortest;
    j["closure"]["point_rays_reachable"]["shortest_way_or_lattice"] = r.reachable_point_any;
    j["overlap"]["ratio"] = r.overlap_ratio;
    j["overlap"]["ratio_definition"] = "fraction of particles whose deepest overlap exceeds overlap_depth_limit of r_c";
    j["overlap"]["max_of_contact_radius"] = r.max_overlap;
    j["overlap"]["mean_of_contact_radius"] = r.mean_overlap;
    j["build_seconds"] = r.seconds;
    io::write_json(dir / "summary.json", j);
}

}  // namespace

int cmd_build(int argc, char** argv)
{
    std::filesystem::path file, out_override;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--output")) out_override = option_value("build", argc, argv, i);
        else if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help")) {
            std::cout << "usage: clamdem build CLAM.yaml [--output DIR]\n"
                         "Builds a dual-layer clam model (keys: dem/apps/clamdem/build.cpp, physics: "
                         "dem/include/dem/clam/builder.hpp).\n";
            return 0;
        } else if (file.empty()) file = argv[i];
        else throw UsageError(std::string("clamdem build: unexpected argument '") + argv[i] + "'");
    }
    if (file.empty()) throw UsageError("clamdem build: give the clam YAML file (see --help)");
    std::filesystem::path dir;
    std::string resolved;
    const clam::BuildSettings s = read_settings(file, dir, resolved);
    if (!out_override.empty()) dir = out_override;
    clam::BuildReport rep;
    io::TriangleMesh outer;
    const clam::ClamModel m = build_clam(s, rep, outer, [](const std::string& msg) { std::cerr << "build: " << msg << "\n"; });
    write_outputs(dir, m, rep, s, outer, resolved);
    std::cout << "clam model '" << m.name << "' in " << dir.string() << ": " << rep.shell << " shell + " << rep.flesh
              << " flesh particles, " << rep.bonds_shell_shell + rep.bonds_shell_flesh + rep.bonds_flesh_flesh
              << " bonds, mass " << rep.mass * 1e3 << " g (measured " << s.measured_mass * 1e3 << " g), bulk density "
              << rep.bulk_density << " kg/m^3, overlap ratio " << 100 * rep.overlap_ratio << "%, "
              << (rep.converged ? "converged" : "NOT converged") << ", shell "
              << (rep.closed ? "closed" : "NOT closed") << ", " << rep.seconds << " s\n";
    if (!rep.closed)
        std::cerr << "clamdem build: warning: the shell is not closed: " << rep.reachable_any
                  << " flesh particles can leave along a straight line (shortest way or a lattice direction) without "
                     "their contact sphere meeting a shell contact sphere (summary.json, closure). A shell "
                     "thickness of at least 4 shell radii (two layers; "
                  << 4 * s.shell_radius << " m here, " << s.shell_thickness << " m given) closes it.\n";
    return rep.converged ? 0 : 4;
}

}  // namespace clamdem
