#include "dem/core/materials.hpp"

#include "dem/contact/restitution.hpp"

#include <cmath>

namespace dem {

int MaterialTable::add(const Material& m)
{
    if (find(m.name) >= 0) throw InputError("material '" + m.name + "' is defined twice");
    const int n = size();
    std::vector<std::optional<Interaction>> grown((n + 1) * (n + 1));
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) grown[a * (n + 1) + b] = interactions_[a * n + b];
    interactions_ = std::move(grown);
    materials_.push_back(m);
    return n;
}

int MaterialTable::find(const std::string& name) const
{
    for (int i = 0; i < size(); ++i)
        if (materials_[i].name == name) return i;
    return -1;
}

int MaterialTable::require(const std::string& name, const std::string& context) const
{
    const int i = find(name);
    if (i < 0)
        throw InputError(context + ": unknown material '" + name + "'; defined materials: " + names());
    return i;
}

std::string MaterialTable::names() const
{
    std::string s;
    for (const auto& m : materials_) s += (s.empty() ? "" : ", ") + m.name;
    return s.empty() ? "(none)" : s;
}

void MaterialTable::set_interaction(int a, int b, const Interaction& in)
{
    interactions_[a * size() + b] = in;
    interactions_[b * size() + a] = in;
}

bool MaterialTable::has_interaction(int a, int b) const
{
    return interactions_[a * size() + b].has_value();
}

const Interaction& MaterialTable::interaction(int a, int b) const
{
    return *interactions_[a * size() + b];
}

void MaterialTable::finalise(bool edem_damping)
{
    const int n = size();
    pairs_.assign(n * n, PairConstants{});
    for (int a = 0; a < n; ++a) {
        for (int b = a; b < n; ++b) {
            if (!has_interaction(a, b)) continue;  // checked lazily: pairs may never meet
            const Material& ma = materials_[a];
            const Material& mb = materials_[b];
            const Interaction& in = interaction(a, b);
            PairConstants pc;
            pc.E_star = 1.0 / ((1 - ma.poisson_ratio * ma.poisson_ratio) / ma.youngs_modulus()
                               + (1 - mb.poisson_ratio * mb.poisson_ratio) / mb.youngs_modulus());
            pc.G_star = 1.0 / ((2 - ma.poisson_ratio) / ma.shear_modulus
                               + (2 - mb.poisson_ratio) / mb.shear_modulus);
            pc.gamma_n = edem_damping ? edem_gamma_n(in.restitution)
                                      : gamma_n_for_restitution(in.restitution);
            pc.gamma_t = 2.0 * std::sqrt(5.0 / 6.0) * std::fabs(restitution_beta(in.restitution));
            pc.mu_s = in.static_friction;
            pc.mu_r = in.rolling_friction;
            pc.restitution = in.restitution;
            pairs_[a * n + b] = pc;
            pairs_[b * n + a] = pc;
        }
    }
}

}  // namespace dem
