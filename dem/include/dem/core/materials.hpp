#pragma once
/// \file materials.hpp
/// Materials (bulk properties) and material-pair interaction properties.
///
/// A material has density rho [kg/m^3], shear modulus G [Pa] and Poisson's
/// ratio nu [-]; Young's modulus is E = 2 G (1 + nu).
/// A pair has a coefficient of restitution e [-], static (sliding) friction
/// mu_s [-] and rolling friction mu_r [-].
///
/// Effective pair moduli (Hertz-Mindlin):
///   1/E* = (1 - nu_1^2)/E_1 + (1 - nu_2^2)/E_2
///   1/G* = (2 - nu_1)/G_1   + (2 - nu_2)/G_2
#include "dem/core/types.hpp"

#include <optional>
#include <string>
#include <vector>

namespace dem {

struct Material {
    std::string name;
    double density = 0;        ///< kg/m^3
    double shear_modulus = 0;  ///< Pa
    double poisson_ratio = 0;  ///< -
    double youngs_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson_ratio); }
};

struct Interaction {
    double restitution = 0;       ///< e in (0, 1]
    double static_friction = 0;   ///< mu_s >= 0
    double rolling_friction = 0;  ///< mu_r >= 0
};

/// Derived, per-pair constants used by the contact kernel.
struct PairConstants {
    double E_star = 0;     ///< effective Young's modulus, Pa
    double G_star = 0;     ///< effective shear modulus, Pa
    double gamma_n = 0;    ///< normal damping factor (see contact/restitution.hpp)
    double gamma_t = 0;    ///< tangential damping factor
    double mu_s = 0;
    double mu_r = 0;
    double restitution = 1;
};

/// Named materials and a symmetric table of pair interactions.
class MaterialTable {
public:
    /// Adds a material; throws InputError on a duplicate name.
    int add(const Material& m);
    /// Index of a material by name, or -1.
    int find(const std::string& name) const;
    /// Index by name; throws InputError listing the known names.
    int require(const std::string& name, const std::string& context) const;
    const Material& operator[](int i) const { return materials_[i]; }
    int size() const { return static_cast<int>(materials_.size()); }

    void set_interaction(int a, int b, const Interaction& in);
    bool has_interaction(int a, int b) const;
    const Interaction& interaction(int a, int b) const;

    /// Computes PairConstants for every pair; throws InputError naming the
    /// first pair of materials without an interaction entry.
    /// `edem_damping` selects EDEM's damping formula instead of the exact
    /// restitution mapping (see contact/restitution.hpp).
    void finalise(bool edem_damping);
    const PairConstants& pair(int a, int b) const { return pairs_[a * size() + b]; }

    std::string names() const;  ///< comma-separated list for messages

private:
    std::vector<Material> materials_;
    std::vector<std::optional<Interaction>> interactions_;  // n*n, symmetric
    std::vector<PairConstants> pairs_;
};

}  // namespace dem
