#include "dem/study/design.hpp"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <stdexcept>

namespace dem::study {

char factor_letter(std::size_t j) { return static_cast<char>('A' + j); }

Design plackett_burman(int runs, int factors)
{
    std::string gen;
    if (runs == 12) gen = "++-+++---+-";
    else if (runs == 20) gen = "++--++++-+-+----++-";
    else if (runs == 24) gen = "+++++-+-++--++--+-+----";
    else throw std::invalid_argument("Plackett-Burman: runs must be 12, 20 or 24, got " + std::to_string(runs));
    if (factors < 1 || factors > runs - 1)
        throw std::invalid_argument("Plackett-Burman with " + std::to_string(runs) + " runs takes 1 to " +
                                    std::to_string(runs - 1) + " factors, got " + std::to_string(factors));
    const int m = runs - 1;
    Design d;
    d.kind = "plackett_burman";
    for (int r = 0; r < runs; ++r) {
        std::vector<double> row(m);
        for (int c = 0; c < m; ++c) row[c] = r == m ? -1.0 : (gen[(c - r + m) % m] == '+' ? 1.0 : -1.0);
        d.coded.emplace_back(row.begin(), row.begin() + factors);
        d.unused.emplace_back(row.begin() + factors, row.end());
        d.point.push_back("factorial");
    }
    return d;
}

Design full_factorial(int k)
{
    if (k < 1 || k > 12) throw std::invalid_argument("full factorial: k must be 1..12, got " + std::to_string(k));
    Design d;
    d.kind = "full_factorial";
    for (int r = 0; r < (1 << k); ++r) {
        std::vector<double> row(k);
        for (int j = 0; j < k; ++j) row[j] = (r >> j) & 1 ? 1.0 : -1.0;
        d.coded.push_back(row);
        d.point.push_back("factorial");
    }
    return d;
}

Design fractional_factorial(int k, const std::vector<std::string>& gens)
{
    const int p = static_cast<int>(gens.size());
    if (k < 2 || k > 20 || p < 1 || p >= k)
        throw std::invalid_argument("fractional factorial: need 2 <= k <= 20 and 1 <= generators < k");
    const int base = k - p;
    Design d = full_factorial(base);
    d.kind = "fractional_factorial";
    std::vector<unsigned> words;  // bitmask of letters per defining word
    for (int g = 0; g < p; ++g) {
        std::string s;
        for (char ch : gens[g])
            if (ch != ' ') s += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        const auto bad = [&](const std::string& why) {
            throw std::invalid_argument("fractional factorial: generator '" + gens[g] + "': " + why);
        };
        const char target = factor_letter(base + g);
        if (s.size() < 3 || s[0] != target || s[1] != '=')
            bad(std::string("expected the form ") + target + "=<product of base letters A.." + factor_letter(base - 1) + ">");
        std::size_t i = 2;
        double sign = 1;
        if (s[i] == '-' || s[i] == '+') sign = s[i++] == '-' ? -1 : 1;
        unsigned mask = 0;
        for (; i < s.size(); ++i) {
            const int j = s[i] - 'A';
            if (j < 0 || j >= base) bad(std::string("'") + s[i] + "' is not a base factor (A.." + factor_letter(base - 1) + ")");
            if (mask & (1u << j)) bad(std::string("letter '") + s[i] + "' repeated");
            mask |= 1u << j;
        }
        if (std::bitset<32>(mask).count() < 2) bad("a generated factor must be a product of two or more base factors");
        for (auto& row : d.coded) {
            double v = sign;
            for (int j = 0; j < base; ++j)
                if (mask & (1u << j)) v *= row[j];
            row.push_back(v);
        }
        words.push_back(mask | (1u << (base + g)));
    }
    // Defining contrast subgroup: all products of the generator words.
    std::vector<unsigned> group;
    for (unsigned s = 1; s < (1u << p); ++s) {
        unsigned w = 0;
        for (int g = 0; g < p; ++g)
            if (s & (1u << g)) w ^= words[g];
        group.push_back(w);
    }
    std::sort(group.begin(), group.end(), [](unsigned a, unsigned b) {
        const auto ca = std::bitset<32>(a).count(), cb = std::bitset<32>(b).count();
        return ca != cb ? ca < cb : a < b;
    });
    d.resolution = static_cast<int>(std::bitset<32>(group.front()).count());
    d.defining_relation = "I";
    for (unsigned w : group) {
        std::string s;
        for (int j = 0; j < k; ++j)
            if (w & (1u << j)) s += factor_letter(j);
        d.defining_relation += " = " + s;
    }
    return d;
}

Design box_behnken(int k, int n_centre)
{
    if (k < 3 || k > 7) throw std::invalid_argument("Box-Behnken: k must be 3..7, got " + std::to_string(k));
    if (n_centre < 0) throw std::invalid_argument("Box-Behnken: centre points must be >= 0");
    std::vector<std::vector<int>> blocks;
    if (k <= 5) {
        for (int i = 0; i < k; ++i)
            for (int j = i + 1; j < k; ++j) blocks.push_back({i, j});
    } else if (k == 6) {
        blocks = {{0, 1, 3}, {1, 2, 4}, {2, 3, 5}, {0, 3, 4}, {1, 4, 5}, {0, 2, 5}};
    } else {
        blocks = {{3, 4, 5}, {0, 5, 6}, {1, 4, 6}, {0, 1, 3}, {2, 3, 6}, {0, 2, 4}, {1, 2, 5}};
    }
    Design d;
    d.kind = "box_behnken";
    for (const auto& b : blocks) {
        const int m = static_cast<int>(b.size());
        for (int r = 0; r < (1 << m); ++r) {
            std::vector<double> row(k, 0.0);
            for (int t = 0; t < m; ++t) row[b[t]] = (r >> (m - 1 - t)) & 1 ? 1.0 : -1.0;
            d.coded.push_back(row);
            d.point.push_back("edge");
        }
    }
    for (int c = 0; c < n_centre; ++c) {
        d.coded.emplace_back(k, 0.0);
        d.point.push_back("centre");
    }
    return d;
}

Design central_composite(int k, CcdType type, int n_centre)
{
    if (k < 2 || k > 10) throw std::invalid_argument("central composite: k must be 2..10, got " + std::to_string(k));
    if (n_centre < 0) throw std::invalid_argument("central composite: centre points must be >= 0");
    Design d = full_factorial(k);
    d.kind = type == CcdType::rotatable ? "central_composite_rotatable" : "central_composite_face_centred";
    d.alpha = type == CcdType::rotatable ? std::pow(std::pow(2.0, k), 0.25) : 1.0;
    for (int j = 0; j < k; ++j)
        for (double s : {-1.0, 1.0}) {
            std::vector<double> row(k, 0.0);
            row[j] = s * d.alpha;
            d.coded.push_back(row);
            d.point.push_back("axial");
        }
    for (int c = 0; c < n_centre; ++c) {
        d.coded.emplace_back(k, 0.0);
        d.point.push_back("centre");
    }
    return d;
}

}  // namespace dem::study
