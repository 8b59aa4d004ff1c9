#!/bin/bash
# clamfoam integration test: the unresolved (Model A) coupling of
# demPimpleFoam (src/demCoupling/demCouplingModels/unresolved).
#
# Usage: tests/openfoam/run_unresolved.sh
#
# The tutorials tutorials/demPimpleFoam/settlingSphere and packedBed, each
# run in fresh copies under tests/openfoam/run/unresolved/:
#
# 1. settlingSphere: one glass sphere (d = 1 mm, 2500 kg/m3) settles from
#    rest in a quiescent liquid (1000 kg/m3, nu = 1e-5 m2/s), one-way
#    coupled, once per drag law. Checks:
#    - Gidaspow (Wen-Yu branch at alpha ~ 1): the terminal velocity is the
#      Schiller-Naumann one, (rho_p - rho) V g = 1/2 C_d rho A u^2 with
#      C_d = 24/Re (1 + 0.15 Re^0.687), within 3 % (u = 0.0550 m/s,
#      Re = 5.5);
#    - every law (DiFelice, Gidaspow, KochHill): the terminal velocity
#      solves the law's own balance at the void fraction of the sphere's
#      cell, 1 - V_p/V_c, within 0.5 % (the formulas are coded here again,
#      independently of the C++);
#    - the velocity has converged: it changed by less than 0.1 % over the
#      last 50 ms;
#    - input guards: a misspelt keyword (top level, unresolvedCoeffs,
#      dividedCoeffs) or mode dictionary, a misspelt demStart value and a restart whose DEM
#      checkpoints are gone are refused at start-up; the
#      tutorial's Allrun stops on a mesh that fails checkMesh;
#    - a start over from t = 0 after an edit of the particle file builds
#      the DEM from the file, not from the first run's 0.bin.
# 2. packedBed: water (nu = 1e-6 m2/s) at a superficial 0.01 m/s through a
#    fixed simple-cubic bed of 1 mm spheres (void fraction 1 - pi/6),
#    two-way, Gidaspow (Ergun branch), divided void fraction, serial and on
#    2 MPI ranks (the processor boundary cuts the bed). Checks:
#    - the pressure gradient inside the bed is Ergun's,
#      dp/dz = 150 mu (1-a)^2 U/(a^3 d^2) + 1.75 rho (1-a) U^2/(a^3 d),
#      within 5 % (4.65 kPa/m);
#    - the fluid force on the bed (minus the holder reaction) equals the
#      pressure drop over the channel times its section, within 1 %;
#    - momentum: the fluid's loss sum rho V (Ksl U - KslUs) equals the drag
#      on the particles every step, relative defect <= 1e-12;
#    - serial and 2 ranks: pressure drop and bed force within 1e-6 relative;
#      also with voidFraction centre, whose points lie on the processor
#      boundary (2 steps: bed force and smallest void fraction);
#    - a restart after the particle file's `fixed` column changed is refused;
#    - two-way (Model A) coupling on a dynamic mesh is refused;
#    - the same bed with explicit momentum exchange (serial): Ergun within
#      5 %, momentum defect <= 1e-12.
# Exits non-zero with a message on the first failure.
cd "${0%/*}" || exit
here=$(pwd -P)
repo=$(cd ../.. && pwd -P)
cases=$repo/tutorials/demPimpleFoam
run=$here/run/unresolved

snTol=0.03          # Gidaspow terminal velocity against Schiller-Naumann
lawTol=0.005        # each law against its own balance
convTol=0.001       # change over the last 50 ms
ergunTol=0.05       # bed pressure gradient against Ergun
forceTol=0.01       # bed force against the channel pressure drop
defectTol=1e-12     # fluid-particle momentum balance
parallelTol=1e-6

fail() { echo "run_unresolved: FAILED: $*" >&2; exit 1; }

# shellcheck source=../../etc/bashrc
. "$repo/etc/bashrc" || fail "cannot source $repo/etc/bashrc"
command -v demPimpleFoam >/dev/null || fail "demPimpleFoam not found (run ./Allwmake)"
export OMP_NUM_THREADS=1

rm -rf "$run" && mkdir -p "$run" || fail "cannot make $run"

makeCase() {  # makeCase <source case> <dest>
    mkdir -p "$2"
    cp -r "$1/system" "$1/constant" "$2/" && cp -r "$1/0.orig" "$2/0" \
        || fail "cannot copy $1"
    rm -rf "$2/constant/polyMesh"
}
runIn() {  # runIn <dir> <log> <command...>
    local dir=$1 log=$2
    shift 2
    (cd "$dir" && "$@") > "$dir/$log" 2>&1 || { tail -n 20 "$dir/$log" >&2; fail "$* in $dir (see $dir/$log)"; }
}
lastRow() { grep -v '^#' "$1" | tail -n 1; }

# ---------------------------------------------------------------- settling
# Terminal velocity of a law: bisection on beta(alpha, u) u = (rho_p - rho) V g
terminal() {  # terminal <law> <alpha>
    awk -v law="$1" -v a="$2" 'function pw(x, y) { return exp(y * log(x)) }
    function beta(u,   Re, chi, Cd, phi, F0, F3, Vp, A) {
        Vp = pi * d^3 / 6; A = pi * d^2 / 4; Re = a * u * d / nu
        if (law == "DiFelice") {
            chi = 3.7 - 0.65 * exp(-0.5 * (1.5 - log(Re) / log(10))^2)
            Cd = (0.63 + 4.8 / sqrt(Re))^2
            return 0.5 * Cd * rho * A * pw(a, 2 - chi) * u
        }
        if (law == "Gidaspow") {
            Cd = Re < 1000 ? 24 / Re * (1 + 0.15 * pw(Re, 0.687)) : 0.44
            return Vp * 0.75 * Cd * rho * u / d * pw(a, -1.65)
        }
        phi = 1 - a
        F0 = (1 + 3 * sqrt(phi / 2) + 135 / 64 * phi * log(phi) + 16.14 * phi) \
             / (1 + 0.681 * phi - 8.48 * phi^2 + 8.16 * phi^3)
        F3 = 0.0673 + 0.212 * phi + 0.0232 / a^5
        return 3 * pi * rho * nu * d * a^2 * (F0 + 0.5 * F3 * Re)
    }
    BEGIN {
        pi = atan2(0, -1); d = 1e-3; rho = 1000; rhop = 2500; nu = 1e-5; g = 9.81
        W = (rhop - rho) * pi * d^3 / 6 * g
        lo = 1e-6; hi = 1
        for (k = 0; k < 200; ++k) { m = 0.5 * (lo + hi); if (beta(m) * m > W) hi = m; else lo = m }
        printf "%.10g\n", 0.5 * (lo + hi)
    }'
}
# Schiller-Naumann at alpha = 1 is the Gidaspow balance at alpha = 1
uSN=$(terminal Gidaspow 1)
alphaCell=$(awk 'BEGIN { printf "%.12g\n", 1 - atan2(0, -1) / 6 * 1e-9 / 125e-9 }')
echo "run_unresolved: Schiller-Naumann terminal velocity $uSN m/s; void fraction of the sphere's cell $alphaCell"

makeCase "$cases/settlingSphere" "$run/settlingMesh"
runIn "$run/settlingMesh" log.blockMesh blockMesh
for law in Gidaspow DiFelice KochHill; do
    c=$run/settling_$law
    cp -r "$run/settlingMesh" "$c"
    sed -i "s/^\( *drag \+\)[A-Za-z]\+;/\1$law;/" "$c/constant/demCouplingProperties"
    grep -q "drag *$law;" "$c/constant/demCouplingProperties" || fail "cannot set drag $law"
    runIn "$c" log.demPimpleFoam demPimpleFoam
    hist=$c/postProcessing/demCoupling/0/particles.dat
    [ -s "$hist" ] || fail "$law: no $hist"
    u=$(lastRow "$hist" | awk '{ printf "%.10g\n", -$5 }')
    u50=$(grep -v '^#' "$hist" | awk '$1 <= 0.15 + 1e-9 { v = -$5 } END { printf "%.10g\n", v }')
    uLaw=$(terminal "$law" "$alphaCell")
    awk -v law="$law" -v u="$u" -v u50="$u50" -v uLaw="$uLaw" -v uSN="$uSN" \
        -v lawTol="$lawTol" -v snTol="$snTol" -v convTol="$convTol" 'BEGIN {
        e = (u - uLaw) / uLaw; c = (u - u50) / u
        printf "run_unresolved: %-9s terminal %.6g m/s, law balance %.6g m/s (%+.3f %%), change over 50 ms %+.2e", law, u, uLaw, 100 * e, c
        bad = (e > lawTol || -e > lawTol || c > convTol || -c > convTol)
        if (law == "Gidaspow") {
            s = (u - uSN) / uSN
            printf ", Schiller-Naumann %.6g m/s (%+.3f %%)", uSN, 100 * s
            if (s > snTol || -s > snTol) bad = 1
        }
        printf "\n"
        exit bad }' || fail "$law: terminal velocity outside the tolerances"
done

# ---------------------------------------------------------------- input guards
# demPimpleFoam stops at start-up, naming the problem, on: an unknown
# keyword at the top level and in <mode>Coeffs (a misspelt keyword would
# keep its default), and a restart at a time without a DEM checkpoint.
refused() {  # refused <case> <pattern> <what>
    (cd "$1" && demPimpleFoam) > "$1/log.refused" 2>&1 && fail "$3: the run was not refused"
    grep -q "$2" "$1/log.refused" || { tail -n 20 "$1/log.refused" >&2; fail "$3: no '$2' in $1/log.refused"; }
    echo "run_unresolved: refused: $3"
}
g=$run/guard
cp -r "$run/settlingMesh" "$g"
sed -i 's/^active /actve /' "$g/constant/demCouplingProperties"
refused "$g" "Unknown keyword actve (line" "a misspelt top-level keyword"
rm -rf "$g" && cp -r "$run/settlingMesh" "$g"
sed -i 's/^\( *\)coupling \+oneWay;/\1couplng oneWay;/' "$g/constant/demCouplingProperties"
refused "$g" "Unknown keyword couplng (line" "a misspelt keyword in unresolvedCoeffs"
rm -rf "$g" && cp -r "$run/settlingMesh" "$g"
sed -i 's/^unresolvedCoeffs/unresolvdCoeffs/' "$g/constant/demCouplingProperties"
refused "$g" "Unknown keyword unresolvdCoeffs (line" "a misspelt mode dictionary"
rm -rf "$g" && cp -r "$run/settlingMesh" "$g"  # a fresh start: demStart is checked all the same
sed -i 's/^\( *active .*\)$/\1\ndemStart        restrt;/' "$g/constant/demCouplingProperties"
refused "$g" "Unknown demStart restrt" "a misspelt demStart value on a fresh start"
rm -rf "$g" && cp -r "$run/settling_Gidaspow" "$g"
rm -rf "$g/dem"
sed -i 's/^startFrom .*/startFrom latestTime;/' "$g/system/controlDict"
refused "$g" "but there is no DEM checkpoint" "a restart whose DEM checkpoints are gone"
# The load history of the unresolved mode is named for what it holds: the
# fluid force on the particles (particleLoads.dat, its Fz that of
# particles.dat), no clam patch; no bonds.dat without bond types.
pp=$run/settling_Gidaspow/postProcessing/demCoupling/0
[ -f "$pp/particleLoads.dat" ] && [ ! -e "$pp/clamLoads.dat" ] && [ ! -e "$pp/bonds.dat" ] \
    || fail "unresolved load history: $(ls "$pp" | tr '\n' ' ')(expected particleLoads.dat, no clamLoads.dat or bonds.dat)"
paste <(lastRow "$pp/particleLoads.dat") <(lastRow "$pp/particles.dat") \
    | awk '{ d = $4 - $26; if (d < 0) d = -d; exit !(d <= 1e-12 * ($26 < 0 ? -$26 : $26)) }' \
    || fail "particleLoads.dat Fz is not particles.dat's"
echo "run_unresolved: load history particleLoads.dat (Fz = particles.dat's), no clamLoads.dat or bonds.dat"
# The DEM's ParaView series are on the fluid's time axis: every particles.pvd
# and bonds.pvd timestep is the time of its file's name (the fluid's time
# directory), also when the DEM restarts from its initial state at t > 0
# (demStart initial: the DEM's own clock then reads 0.1 s less).
pvdOnFluidTime() {  # pvdOnFluidTime <pvd>: exits non-zero on a mismatch
    awk '/<DataSet/ { n++
            t = $0; sub(/.*timestep="/, "", t); sub(/".*/, "", t)
            f = $0; sub(/.*_/, "", f); sub(/\.vtp".*/, "", f)
            d = t - f; if (d < 0) d = -d
            if (d > 1e-12 * (f < 0 ? -f : f) + 1e-15) { printf "timestep %s for the file of time %s\n", t, f; bad = 1 } }
        END { exit !(n > 0 && !bad) }' "$1"
}
for f in "$run/settling_Gidaspow/dem/particles.pvd" "$run/settling_Gidaspow/dem/bonds.pvd"; do
    pvdOnFluidTime "$f" || fail "$f: timesteps off the fluid's times"
done
rm -rf "$g" && cp -r "$run/settling_Gidaspow" "$g"
rm -rf "$g/dem" "$g/0.2"
sed -i 's/^startFrom .*/startFrom latestTime;/' "$g/system/controlDict"
sed -i 's/^\( *active .*\)$/\1\ndemStart        initial;/' "$g/constant/demCouplingProperties"
grep -q "^demStart  *initial;" "$g/constant/demCouplingProperties" || fail "cannot set demStart initial"
runIn "$g" log.demPimpleFoam demPimpleFoam
for f in "$g/dem/particles.pvd" "$g/dem/bonds.pvd"; do
    pvdOnFluidTime "$f" || fail "$f (demStart initial at 0.1 s): timesteps off the fluid's times"
done
echo "run_unresolved: DEM series on the fluid's times (also after demStart initial at 0.1 s:" \
    "$(grep -c '<DataSet' "$g/dem/particles.pvd") frames from 0.1 s)"
# A run with no time step to run says why: deltaT larger than the run, or
# a restart at endTime.
rm -rf "$g" && cp -r "$run/settlingMesh" "$g"
sed -i 's/^deltaT .*/deltaT          1;/; s/^endTime .*/endTime         0.002;/' "$g/system/controlDict"
runIn "$g" log.demPimpleFoam demPimpleFoam
grep -q "endTime 0.002 s is less than half a time step (deltaT 1 s) after the start time 0 s" "$g/log.demPimpleFoam" \
    || fail "deltaT above the run's length: no warning naming deltaT"
rm -rf "$g" && cp -r "$run/settling_Gidaspow" "$g"
sed -i 's/^startFrom .*/startFrom latestTime;/' "$g/system/controlDict"
runIn "$g" log.demPimpleFoam demPimpleFoam
grep -q "endTime 0.2 s is not after the start time 0.2 s" "$g/log.demPimpleFoam" \
    || fail "a restart at endTime: no warning"
echo "run_unresolved: a run with no step to run says why (deltaT above the run; a restart at endTime)"
# A misspelt keyword in the selected void fraction model's dictionary
# (dividedCoeffs { divison 6; } kept the default of 4 divisions).
rm -rf "$g" && cp -r "$run/settlingMesh" "$g"
sed -i 's/^\( *\)voidFraction \+centre;/\1voidFraction divided;\n\1dividedCoeffs { divison 6; }/' "$g/constant/demCouplingProperties"
grep -q "dividedCoeffs { divison 6; }" "$g/constant/demCouplingProperties" || fail "cannot set dividedCoeffs"
refused "$g" "Unknown keyword divison (line" "a misspelt keyword in dividedCoeffs"
# Two-way coupling solves the Model A equations, which have no mesh motion:
# a dynamic mesh is refused (it was moved while the equations ignored it).
rm -rf "$g" && cp -r "$run/settlingMesh" "$g"
sed -i 's/^\( *\)coupling \+oneWay;/\1coupling twoWay;/' "$g/constant/demCouplingProperties"
grep -q "coupling  *twoWay;" "$g/constant/demCouplingProperties" || fail "cannot set coupling twoWay"
printf '%s\n' 'FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }' \
    'dynamicFvMesh dynamicMotionSolverFvMesh;' 'motionSolver solidBody;' \
    'solidBodyMotionFunction linearMotion;' 'velocity (0 0 0);' > "$g/constant/dynamicMeshDict"
refused "$g" "Model A equations, which have no mesh motion and no MRF, but constant/dynamicMeshDict selects the dynamic mesh dynamicMotionSolverFvMesh" \
    "a dynamic mesh with two-way (Model A) coupling"
# Starting over from t = 0 after an edit of the DEM case: the checkpoint 0.bin
# the first run wrote is its initial state, so the DEM is built again from
# the edited particle file (it resumed from 0.bin, and the edit was lost).
# The edit: the sphere starts at vz = -0.02 m/s, which particles.dat's first
# row shows (its velocity at the start of the first step).
rm -rf "$g" && cp -r "$run/settling_Gidaspow" "$g"
[ -f "$g/dem/checkpoints/0.bin" ] || fail "the settling run wrote no dem/checkpoints/0.bin"
sed -i 's/^endTime .*/endTime         0.002;/' "$g/system/controlDict"
sed -i '1s/$/,vx,vy,vz/; 2,$s/$/,0,0,-0.02/' "$g/constant/dem/sphere.csv"
runIn "$g" log.demPimpleFoam demPimpleFoam
grep -q "0.bin\" is the DEM's initial state (step 0): the DEM starts again from its case files" "$g/log.demPimpleFoam" \
    || { tail -n 30 "$g/log.demPimpleFoam" >&2; fail "a start over from 0: the DEM did not start from its case files"; }
vz0=$(grep -v '^#' "$g/postProcessing/demCoupling/0/particles.dat" | head -n 1 | awk '{ print $5 }')
awk -v v="$vz0" 'BEGIN { exit !(v == -0.02) }' || fail "a start over from 0: the first vz is $vz0 m/s, not the edited -0.02"
echo "run_unresolved: a start over from 0 builds the DEM from its edited files (first vz $vz0 m/s)"
# A mesh that blockMesh makes and checkMesh fails (checkMesh itself exits 0):
# the tutorial's Allrun stops before the solver.
rm -rf "$g" && cp -r "$cases/settlingSphere" "$g"
sed -i 's|(0 0 40) (20 0 40) (20 20 40) (0 20 40)|(0 0 40) (20 0 40) (20 20 -30) (0 20 40)|' "$g/system/blockMeshDict"
grep -q "(20 20 -30)" "$g/system/blockMeshDict" || fail "cannot distort the settlingSphere block"
# (its log outside the case: the tutorial's Allclean removes log.*)
(cd "$g" && ./Allrun) > "$run/log.guardAllrun" 2>&1 && fail "a mesh that fails checkMesh: the run was not stopped"
grep -q "checkMesh: the mesh failed its checks" "$run/log.guardAllrun" && [ ! -f "$g/log.demPimpleFoam" ] \
    || { tail -n 20 "$run/log.guardAllrun" >&2; fail "a mesh that fails checkMesh: no refusal before the solver"; }
echo "run_unresolved: refused: a mesh that fails checkMesh ($(grep -c '\*\*\*' "$g/log.checkMesh") errors marked ***)"

# ---------------------------------------------------------------- packed bed
makeCase "$cases/packedBed" "$run/bedSerial"
"$cases/packedBed/scripts/makeBed" > "$run/bedSerial/constant/dem/bed.csv" || fail "makeBed"
runIn "$run/bedSerial" log.blockMesh blockMesh
cp -r "$run/bedSerial" "$run/bedParallel"
cp -r "$run/bedSerial" "$run/bedExplicit"
sed -i 's/^\( *coupling \+twoWay;\)/\1\n    momentumCoupling explicit;/' "$run/bedExplicit/constant/demCouplingProperties"
grep -q "momentumCoupling explicit;" "$run/bedExplicit/constant/demCouplingProperties" \
    || fail "cannot set momentumCoupling explicit"
runIn "$run/bedSerial" log.demPimpleFoam demPimpleFoam
runIn "$run/bedExplicit" log.demPimpleFoam demPimpleFoam
grep -q "explicit momentum exchange" "$run/bedExplicit/log.demPimpleFoam" || fail "the explicit bed is not explicit"
runIn "$run/bedParallel" log.decomposePar decomposePar
runIn "$run/bedParallel" log.demPimpleFoam mpirun -np 2 --oversubscribe demPimpleFoam -parallel
grep -q "nProcs : 2" "$run/bedParallel/log.demPimpleFoam" || fail "the bed did not run on 2 ranks"
# A restart whose held particles are not those of the checkpoint (the
# particle file's `fixed` column edited since): refused, since the DEM
# would hold the checkpoint's particles and report the reaction of others.
rm -rf "$g" && cp -r "$run/bedSerial" "$g"
sed -i 's/^startFrom .*/startFrom latestTime;/' "$g/system/controlDict"
sed -i '2s/,1$/,0/' "$g/constant/dem/bed.csv"
grep -q ",0$" "$g/constant/dem/bed.csv" || fail "cannot free a bed particle"
refused "$g" "the checkpoint holds 320 particles fixed, the holder in demCouplingProperties selects 319" \
    "a restart with a changed holder"
# voidFraction centre with the bed's centres on the processor boundary
# (z = 20 mm, on cell faces): each point counts on one rank only. Before,
# both ranks counted it: 16 cells clipped, a bed force 73 % too high.
# Two steps suffice: the first void fraction shows it.
for c in bedCentreSerial bedCentreParallel; do
    cp -r "$run/bedSerial" "$run/$c"
    rm -rf "$run/$c"/0.0* "$run/$c/postProcessing" "$run/$c/dem" "$run/$c"/log.*
    sed -i 's/^\( *voidFraction \+\)divided;/\1centre;/' "$run/$c/constant/demCouplingProperties"
    sed -i 's/^endTime .*/endTime         0.002;/' "$run/$c/system/controlDict"
    grep -q "voidFraction *centre;" "$run/$c/constant/demCouplingProperties" || fail "cannot set voidFraction centre"
done
runIn "$run/bedCentreSerial" log.demPimpleFoam demPimpleFoam
runIn "$run/bedCentreParallel" log.decomposePar decomposePar
runIn "$run/bedCentreParallel" log.demPimpleFoam mpirun -np 2 --oversubscribe demPimpleFoam -parallel
grep -q "clipped" "$run/bedCentreParallel/log.demPimpleFoam" && fail "centre void fraction on 2 ranks: cells clipped"
paste <(lastRow "$run/bedCentreSerial/postProcessing/demCoupling/0/particles.dat") \
      <(lastRow "$run/bedCentreParallel/postProcessing/demCoupling/0/particles.dat") \
    | awk -v tol="$parallelTol" 'function rel(a, b) { d = (a - b) / b; return d < 0 ? -d : d }
        { printf "run_unresolved: centre void fraction, serial vs 2 ranks: force on the bed %.6g N vs %.6g N, smallest void fraction %.6g vs %.6g\n", $11, $24, $12, $25
          exit !(rel($24, $11) <= tol && rel($25, $12) <= tol && $2 == $15) }' \
    || fail "centre void fraction: serial and 2 ranks differ"

bedFigures() {  # bedFigures <case>: dpBed[Pa/m] dpChannel[Pa] Fz[N] maxDefect
    local c=$1
    local p h d
    p=$(lastRow "$c/postProcessing/probes/0/p")
    h=$(lastRow "$c/postProcessing/demCoupling/0/holderReaction.dat")
    d=$(grep -v '^#' "$c/postProcessing/demCoupling/0/particles.dat" \
        | awk '{ m = ($13 > m ? $13 : m) } END { printf "%.3e\n", m }')
    echo "$p" "$h" "$d" | awk '{ rho = 1000
        printf "%.12g %.12g %.12g %s\n", rho * ($3 - $4) / 0.011, rho * ($2 - $5), -$9, $NF }'
}
read -r dpS dPS fzS defS < <(bedFigures "$run/bedSerial")
read -r dpP dPP fzP defP < <(bedFigures "$run/bedParallel")
read -r dpE _ _ defE < <(bedFigures "$run/bedExplicit")
awk -v dp="$dpS" -v dP="$dPS" -v fz="$fzS" -v def="$defS" -v defP="$defP" \
    -v dpP="$dpP" -v dPP="$dPP" -v fzP="$fzP" -v ergunTol="$ergunTol" -v forceTol="$forceTol" \
    -v dpE="$dpE" -v defE="$defE" \
    -v defectTol="$defectTol" -v parTol="$parallelTol" 'function abs(x) { return x < 0 ? -x : x }
BEGIN {
    a = 1 - atan2(0, -1) / 6; mu = 1e-3; rho = 1000; U = 0.01; d = 1e-3; A = 16e-6
    ergun = 150 * mu * (1 - a)^2 * U / (a^3 * d^2) + 1.75 * rho * (1 - a) * U^2 / (a^3 * d)
    e = (dp - ergun) / ergun; f = (fz - dP * A) / (dP * A)
    printf "run_unresolved: bed dp/dz %.6g Pa/m, Ergun %.6g Pa/m (%+.3f %%)\n", dp, ergun, 100 * e
    printf "run_unresolved: bed force %.6g N, channel pressure drop x section %.6g N (%+.3f %%)\n", fz, dP * A, 100 * f
    printf "run_unresolved: momentum defect max %s (serial), %s (2 ranks)\n", def, defP
    s1 = abs(dpP - dp) / abs(dp); s2 = abs(fzP - fz) / abs(fz)
    printf "run_unresolved: serial vs 2 ranks: dp/dz %.2e, bed force %.2e (relative)\n", s1, s2
    eE = (dpE - ergun) / ergun
    printf "run_unresolved: explicit exchange: bed dp/dz %.6g Pa/m (%+.3f %%), momentum defect max %s\n", dpE, 100 * eE, defE
    bad = abs(e) > ergunTol || abs(f) > forceTol || def + 0 > defectTol || defP + 0 > defectTol \
        || s1 > parTol || s2 > parTol || abs(eE) > ergunTol || defE + 0 > defectTol
    exit bad }' || fail "packed bed outside the tolerances"
echo "run_unresolved: passed"
