// The measurement chain from a drop input's `measurement` section.
#include "dem/experiments/measurement_chain.hpp"

#include "dem/io/yaml_node.hpp"

#include <iostream>

namespace dem::experiments {

MeasurementChain read_chain(const io::YamlNode& m)
{
    MeasurementChain c;
    m.keys({"load_cell", "gauge"});
    const io::YamlNode lc = m.section("load_cell");
    lc.keys({"enabled", "natural_frequency", "damping_ratio"});
    auto& L = c.load_cell;
    L.enabled = lc.get_bool("enabled", L.enabled);
    L.natural_frequency = lc.get("natural_frequency", L.natural_frequency, 0, 1e7, true);
    L.damping_ratio = lc.get("damping_ratio", L.damping_ratio, 0, 2, true);
    const io::YamlNode g = m.section("gauge");
    g.keys({"filter_order", "cutoff", "sample_rate", "phase", "averaging"});
    auto& G = c.gauge;
    G.filter_order = static_cast<int>(g.get_int("filter_order", G.filter_order, 0, 8));
    G.cutoff = g.get("cutoff", G.cutoff, 0, 1e7, true);
    G.sample_rate = g.get("sample_rate", G.sample_rate, 0, 1e8, true);
    G.phase = g.get("phase", G.phase, 0, 0.999999);
    G.averaging = static_cast<int>(g.get_int("averaging", G.averaging, 1, 100000));
    // A filter that passes what the sampling cannot resolve: allowed (a
    // gauge may alias), but rarely meant.
    if (G.filter_order > 0 && G.cutoff >= 0.5 * G.sample_rate)
        std::cerr << "warning: " << (g.has("cutoff") ? g.child("cutoff").where() : g.where()) << ": gauge.cutoff "
                  << G.cutoff << " Hz is at or above the Nyquist frequency of gauge.sample_rate " << G.sample_rate
                  << " Hz (" << 0.5 * G.sample_rate
                  << " Hz): the samples alias and the peak hold can miss the peak; a gauge's anti-aliasing "
                     "filter sits below it\n";
    return c;
}

}  // namespace dem::experiments
