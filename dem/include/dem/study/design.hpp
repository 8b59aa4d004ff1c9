#pragma once
/// \file design.hpp
/// Experimental designs in coded units (rows = runs, columns = factors).
///
/// - Plackett-Burman (Plackett & Burman 1946), N = 12, 20, 24: rows 1..N-1 are
///   the cyclic shifts of the published generator row, row N is all -1:
///     N=12: + + - + + + - - - + -
///     N=20: + + - - + + + + - + - + - - - - + + -
///     N=24: + + + + + - + - + + - - + + - - + - + - - - -
///   The first k columns are the factors; the other N-1-k columns are kept in
///   `unused` (the "dummy" columns that estimate the error).
/// - Two-level full factorial 2^k in standard (Yates) order, A fastest.
/// - Fractional factorial 2^(k-p): a full factorial in the first k-p letters
///   plus p generated columns, each given as a string "D=ABC" or "E=-ABD".
///   The defining relation and the resolution (shortest word) are reported.
/// - Box-Behnken (Box & Behnken 1960), k = 3..7, then n_centre centre points:
///   k = 3, 4, 5: every pair of factors at (+-1, +-1), the others at 0
///                (12, 24, 40 runs);
///   k = 6: six 2^3 blocks on the triples {1,2,4} {2,3,5} {3,4,6} {1,4,5}
///          {2,5,6} {1,3,6} (48 runs), the published design;
///   k = 7: seven 2^3 blocks on the triples {4,5,6} {1,6,7} {2,5,7} {1,2,4}
///          {3,4,7} {1,3,5} {2,3,6} (56 runs), a balanced incomplete block.
/// - Central composite: 2^k factorial + 2k axial points at +-alpha + centre;
///   face-centred alpha = 1, rotatable alpha = (2^k)^(1/4).

#include <string>
#include <vector>

namespace dem::study {

using Rows = std::vector<std::vector<double>>;

struct Design {
    std::string kind;                  ///< e.g. "plackett_burman", "box_behnken"
    Rows coded;                        ///< runs x factors
    std::vector<std::string> point;    ///< per run: "factorial", "edge", "axial", "centre"
    Rows unused;                       ///< PB: the dummy columns (runs x (N-1-k)); else empty
    std::string defining_relation;     ///< fractional factorials: "I = ABCD = ..."
    int resolution = 0;                ///< fractional factorials (0: full)
    double alpha = 1;                  ///< CCD axial distance
    std::size_t factors() const { return coded.empty() ? 0 : coded[0].size(); }
};

/// PB design of `runs` (12, 20 or 24) runs for 1 <= factors <= runs - 1.
Design plackett_burman(int runs, int factors);
/// 2^k, k = 1..12.
Design full_factorial(int k);
/// 2^(k-p) from generators such as {"D=ABC", "E=-AB"}: the letters after the
/// first k-p, in order. Throws std::invalid_argument naming a bad generator.
Design fractional_factorial(int k, const std::vector<std::string>& generators);
/// Box-Behnken, k = 3..7, with n_centre >= 0 centre points at the end.
Design box_behnken(int k, int n_centre);
enum class CcdType { face_centred, rotatable };
Design central_composite(int k, CcdType type, int n_centre);

/// Factor letters A, B, C ... for factor index j (j < 26).
char factor_letter(std::size_t j);

}  // namespace dem::study
