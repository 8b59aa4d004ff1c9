#!/bin/bash
# clamfoam verification test: the stagnation pressure of a round water jet
# on a rigid plate (tests/openfoam/jetPlate, see its README.md).
#
# Usage: tests/openfoam/run_jetPlate.sh
#   JETPLATE_SOLVER=pimpleFoam tests/openfoam/run_jetPlate.sh   (another solver)
#
# The case: a 1.5 mm straight nozzle, 5 MPa gauge inlet total pressure
# (uniformTotalPressure, kinematic p0 = 5009 m2/s2, exit speed 100 m/s,
# Re 1.5e5), the exit 2 nozzle diameters above the plate, axisymmetric
# (5 degree wedge), realizableKE with wall functions, the solver
# demPimpleFoam without constant/demCouplingProperties (which is
# pimpleFoam), 1 ms (about 70 flow times d/U).
#
# Expected value: inside the potential core of a round jet (standoff 2d,
# the core is 4-6 d long) the centreline streamline keeps its total
# pressure, and it comes to rest at the plate centre, so
#     p_plate / p0 = 1 - losses = 1.00
# Tolerance: +-3 %. The losses on the centreline are small (the nozzle's
# wall friction does not reach the core in 3d of pipe; the jet's shear
# layer does not reach the axis before 4d). The tolerance covers two
# things: (1) OpenFOAM's p in a k-epsilon model is the mean pressure plus
# 2/3 k (the isotropic part of the modelled Reynolds stress is not in
# divDevReff), and k in the stagnation cell is a few per cent of p0 (the
# stagnation-point anomaly of k-epsilon, reduced by realizableKE); (2) the
# discretisation (linearUpwind, d/12 cells, the cell centre 35 um above the
# plate) of order 1 %. The script prints (p - 2/3 k) / p0 as well.
#
# Checks, each of which fails the test:
#   - the solver reaches End;
#   - the plate-centre pressure is steady: over the last quarter of the run
#     it varies by less than 0.5 % of p0;
#   - p_plate / p0 (mean of the last quarter) is within expectTol of
#     expectRatio;
#   - the total pressure on the axis at the nozzle exit, (p + |U|^2/2) / p0,
#     is within expectTol of 1 (the nozzle's own loss).
# Cost: about 1,700 steps on 795 cells, 20-30 s of CPU (30-60 s wall).
cd "$(dirname "$0")" || exit 1
here=$(pwd -P)
repo=$(cd ../.. && pwd -P)
solver=${JETPLATE_SOLVER:-demPimpleFoam}
expectRatio=1.00
expectTol=0.03
steadyTol=0.005
p0=5009.0182      # kinematic inlet total pressure [m2/s2], system/controlDict

fail() { echo "run_jetPlate: FAILED: $*" >&2; exit 1; }

# shellcheck source=../../etc/bashrc
. "$repo/etc/bashrc" || fail "cannot source $repo/etc/bashrc"
command -v "$solver" >/dev/null || fail "$solver not found (run ./Allwmake)"
export OMP_NUM_THREADS=1

run=$here/run/jetPlate
rm -rf "$run" && mkdir -p "$run" || fail "cannot make $run"
cp -r "$here/jetPlate/0.orig" "$here/jetPlate/constant" "$here/jetPlate/system" "$run/" \
    || fail "cannot copy the case"
cp -r "$run/0.orig" "$run/0"
cd "$run" || exit 1
grep -q "^p0Kinematic *$p0;" system/controlDict || fail "p0Kinematic in system/controlDict is not $p0"
[ ! -e constant/demCouplingProperties ] || fail "the case must not have constant/demCouplingProperties"

for step in blockMesh checkMesh "$solver"; do
    "$step" > "log.$step" 2>&1 || { tail -n 20 "log.$step"; fail "$step (see $run/log.$step)"; }
done
grep -q "^Mesh OK" log.checkMesh || fail "checkMesh (see $run/log.checkMesh)"
grep -q "^End" "log.$solver" || fail "$solver did not reach End"
echo "run_jetPlate: $(awk '/cells:/ { print $2; exit }' log.checkMesh) cells," \
    "$(grep -c '^Time =' "log.$solver") steps, $(grep ExecutionTime "log.$solver" | tail -n 1)"

# Probe 0: the cell on the axis at the plate; probe 1: the nozzle exit
probes=postProcessing/probes/0
[ -s $probes/p ] && [ -s $probes/U ] && [ -s $probes/k ] || fail "no probe output in $run/$probes"
result=$(paste <(grep -v '^#' $probes/p) <(grep -v '^#' $probes/U | tr -d '()') \
              <(grep -v '^#' $probes/k) | awk -v p0="$p0" -v e="$expectRatio" \
                  -v tol="$expectTol" -v stol="$steadyTol" '
    # columns: 1 t, 2-4 p0 p1 p2 | 5 t, 6-14 U0 U1 U2 | 15 t, 16-18 k0 k1 k2
    { n++; t[n] = $1; ps[n] = $2; k[n] = $16
      pt[n] = $3 + 0.5 * ($9^2 + $10^2 + $11^2) }
    END {
        if (n < 8) { print "too few probe samples (" n ")"; exit 1 }
        t0 = t[n] - 0.25 * t[n]
        for (i = 1; i <= n; i++) if (t[i] >= t0) {
            m++; s += ps[i]; sk += k[i]; sx += pt[i]
            if (m == 1 || ps[i] < lo) lo = ps[i]; if (m == 1 || ps[i] > hi) hi = ps[i] }
        r = s / m / p0; rk = (s - 2 / 3 * sk) / m / p0; rx = sx / m / p0
        printf "p_plate / p0 = %.4f (expected %.2f +- %.2f); (p_plate - 2/3 k) / p0 = %.4f;", r, e, tol, rk
        printf " exit total pressure / p0 = %.4f; plate / exit = %.4f;", rx, r / rx
        printf " variation over the last quarter (t > %.3g s) %.2g p0\n", t0, (hi - lo) / p0
        bad = ""
        if ((hi - lo) / p0 > stol) bad = bad " not steady (> " stol " p0);"
        if (r < e - tol || r > e + tol) bad = bad " p_plate / p0 outside " e - tol " .. " e + tol ";"
        if (rx < 1 - tol || rx > 1 + tol) bad = bad " exit total pressure / p0 outside " 1 - tol " .. " 1 + tol ";"
        if (bad != "") { print "check failed:" bad; exit 1 }
    }') || fail "$result"
echo "run_jetPlate: $result"
echo "run_jetPlate: PASSED"
