#pragma once
// Private to dem/src: the block of particle pairs in contact that the pair
// loop of Simulation::compute_forces hands to the Hertz-Mindlin kernel, and
// its vector pass (contact_block.cpp). Like src/bond/bond_block.hpp, this
// header includes no Eigen and the pass uses plain doubles, so
// contact_block.cpp alone can be compiled for the build machine's widest
// vectors (CLAMDEM_NATIVE).
//
// The formulas are those of dem/include/dem/contact/hertz_mindlin.hpp
// (hertz_mindlin()) and of the pair loop, for a pair (i, j) with
// d = x_j - x_i, n = d/|d|, delta = r_i + r_j - |d| > 0:
//   a_i = r_i - delta/2, a_j = r_j - delta/2 (contact-point levers)
//   v_rel = (v_i - v_j) + (a_i w_i + a_j w_j) x n
//   F = -F_n n + F_t on i (and -F on j), torques a_i (n x F_t), a_j (n x F_t).
// Each lane computes one pair, operation for operation as the scalar
// hertz_mindlin() (the library is built without FMA contraction), and the
// branches of the scalar code are selects between values computed on every
// lane. So the results are the same bits as hertz_mindlin(), whatever the
// block, the vector width or the thread count. The arms of each select are
// finite on every lane (a division or root of the discarded arm gets a safe
// operand), so the pass raises no floating-point exception: OpenFOAM traps
// invalid operations, division by zero and overflow.
namespace dem::contact_kernel {

// Pairs per block: the block's scratch (39 doubles and 2 ints a pair,
// 20 kB) stays in L1.
constexpr int kBlock = 64;

// The constants of one pair (dem::ContactCoeffs: k_n, s_n, s_t, c_n, c_t,
// mu_s), six doubles in that order; the kernel reads them from a table by
// each lane's index.
constexpr int kCoeffs = 6;

struct PairBlock {
    // Gathered by the caller: d = x_j - x_i, the radii, v_i - v_j, the spins
    // of i and j, the index of the pair's constants in the table, and the
    // tangential spring xi.
    double d[3][kBlock], ri[kBlock], rj[kBlock];
    double dv[3][kBlock], wi[3][kBlock], wj[3][kBlock];
    int cc[kBlock];
    int pair[kBlock];      ///< the caller's pair index (not read by the kernel)
    double xi[3][kBlock];  ///< in: the spring of the last step; out: the new spring, m
    // Results, as in HertzMindlinResult (written only with `detail`), and the loads.
    double n[3][kBlock];                  ///< unit normal i -> j
    double F_n[kBlock], S_n[kBlock], D_n[kBlock], E_s[kBlock];
    double F_t[3][kBlock], F_td[3][kBlock];
    double F[3][kBlock];                  ///< force on i, N
    double ti[3][kBlock], tj[3][kBlock];  ///< contact torques on i and j, N m
};

/// Hertz-Mindlin for the first m pairs of the block (all in contact), time
/// step dt. Lane q's constants are coeffs[kCoeffs * b.cc[q] + 0 .. 5]. The
/// spring and the loads are always written; n, F_n, S_n, D_n, E_s, F_t and
/// F_td only when `detail` (for the rolling laws and the dissipation tally).
void hertz_mindlin_block(PairBlock& b, int m, double dt, const double* coeffs, bool detail);

}  // namespace dem::contact_kernel
