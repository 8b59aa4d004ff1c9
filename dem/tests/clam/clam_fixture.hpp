#pragma once
// A small, coarse clam built once per test run and shared by the clam and
// drop-test tests (a few seconds to build).
#include "dem/clam/builder.hpp"

namespace dem::test {

inline clam::BuildSettings small_clam_settings(std::uint64_t seed = 7)
{
    clam::BuildSettings s;
    s.name = "test_clam";
    s.shape.length = 20e-3;
    s.shape.height = 17e-3;
    s.shape.width = 13e-3;
    s.surface_subdivisions = 4;
    s.shell_radius = 0.9e-3;
    s.flesh_radius = 0.6e-3;
    s.shell_thickness = 3.6e-3;
    s.relax_sweeps = 200;
    s.seed = seed;
    return s;
}

struct BuiltClam {
    clam::ClamModel model;
    clam::BuildReport report;
    io::TriangleMesh outer;
};

inline const BuiltClam& small_clam()
{
    static const BuiltClam c = [] {
        BuiltClam b;
        b.model = clam::build_clam(small_clam_settings(), b.report, b.outer);
        return b;
    }();
    return c;
}

}  // namespace dem::test
