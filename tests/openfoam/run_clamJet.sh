#!/bin/bash
# clamfoam integration test: tutorials/demPimpleFoam/clamJet in quick mode
# (level-3 mesh, the builder's coarse dual-layer clam), a short window
# (11 fluid steps of 3.675 us, 49 DEM substeps each), coupled through the
# clam surface.
#
# Usage: tests/openfoam/run_clamJet.sh
#
# The quick mesh is made once (blockMesh + snappyHexMesh), then the case
# runs serially, on 2 MPI ranks, and serially again restarted from an
# intermediate write time, each in its own copy under tests/openfoam/run/.
# Checks, each of which fails the test:
#   - the mapping to particles conserves the patch force and moment:
#     forceDefect, momentDefect <= 1e-12 every step (relative to the load
#     scale sum|F_f|, see src/demCoupling/bridge/surface_load_map.hpp);
#   - every step is the Allrun's number of DEM substeps (49 x 7.5e-8 s at
#     5 MPa on the quick mesh; the log says so), and the DEM output is
#     written at every write time (particles.pvd entries, checkpoints);
#   - the Allrun's plots (clamLoads.svg, bonds.svg) hold their series;
#   - serial vs 2 ranks: the total clam force of every step agrees within
#     1e-6 relative (to the largest |F| of the run), the holder reaction
#     within 1e-6, and the same bonds are broken (bonds.dat, breaks.csv);
#   - restart: the run continued from the DEM checkpoint at the 6th step
#     ends with the same clam load (1e-9) and DEM state (holder reaction,
#     1e-9) as the uninterrupted run;
#   - start-up: a deltaT that is not a whole number of DEM steps, and a
#     clam placed 10 mm off the mesh's clam patch, stop before the first
#     time step, naming the cause;
#   - 3 processors, two of them without clam faces: the clam force of the
#     first 3 steps agrees with the serial run's within 1e-6.
cd "${0%/*}" || exit
here=$(pwd -P)
repo=$(cd ../.. && pwd -P)
case=$repo/tutorials/demPimpleFoam/clamJet
nSteps=11
parallelTol=1e-6
restartTol=1e-9
defectTol=1e-12

fail() { echo "run_clamJet: FAILED: $*" >&2; exit 1; }

# shellcheck source=../../etc/bashrc
. "$repo/etc/bashrc" || fail "cannot source $repo/etc/bashrc"
command -v demPimpleFoam >/dev/null || fail "demPimpleFoam not found (run ./Allwmake)"

run=$here/run/clamJet
rm -rf "$run" && mkdir -p "$run" || fail "cannot make $run"
copyCase() {  # copyCase <dest>: the tutorial's files (not its results)
    mkdir -p "$1"
    cp -r "$case/Allrun" "$case/Allclean" "$case/scripts" "$case/0.orig" \
        "$case/constant" "$case/system" "$1/" || fail "cannot copy the case"
}

copyCase "$run/mesh"
(cd "$run/mesh" && ./Allrun --quick --stage mesh) > "$run/mesh.log" 2>&1 \
    || { tail -n 20 "$run/mesh.log"; fail "meshing (see $run/mesh.log)"; }
grep "Allrun: mesh:" "$run/mesh.log"
# The fluid step and its DEM substeps, from the Allrun's parameters
read -r deltaT nSub demDt < <(awk '$1 == "deltaT" { sub(";", "", $2); print $2, $4, $8 }' \
    "$run/mesh/system/caseParameters")
[ -n "${demDt:-}" ] || fail "no deltaT in $run/mesh/system/caseParameters"
endTime=$(awk -v n="$nSteps" -v dt="$deltaT" 'BEGIN { printf "%.9g", n * dt }')
echo "run_clamJet: $nSteps steps of $deltaT s = $nSub DEM steps of $demDt s"

for mode in serial parallel; do
    cp -r "$run/mesh" "$run/$mode"
    np=1; [ "$mode" = parallel ] && np=2
    (cd "$run/$mode" && ./Allrun --quick --stage solve --np $np --end $endTime) \
        > "$run/$mode.log" 2>&1 \
        || { tail -n 20 "$run/$mode.log"; fail "$mode run (see $run/$mode.log)"; }
    grep -q "nProcs : $np" "$run/$mode/log.demPimpleFoam" || fail "$mode: not on $np ranks"
done

loads=postProcessing/demCoupling/0/clamLoads.dat
holder=postProcessing/demCoupling/0/holderReaction.dat
bonds=postProcessing/demCoupling/0/bonds.dat

# Mapping conservation and substeps, every step
for mode in serial parallel; do
    d=$run/$mode
    result=$(awk -v tol="$defectTol" '!/^#/ { n++
            if ($14 > f) f = $14; if ($15 > m) m = $15 }
        END { printf "%d steps, max force defect %.3g, max moment defect %.3g", n, f, m
              exit !(n > 0 && f <= tol && m <= tol) }' "$d/$loads") \
        || fail "$mode: mapping defect: $result (tolerance $defectTol)"
    echo "run_clamJet: $mode: $result"
    dtLog=$(awk -v t="$demDt" 'BEGIN { printf "%g", t }' | sed 's/e-0*\([0-9]\)/e-0\1/')
    nOk=$(grep -c "DEM $nSub x $dtLog s" "$d/log.demPimpleFoam")
    [ "$nOk" -eq "$nSteps" ] || fail "$mode: $nOk of $nSteps steps report $nSub DEM substeps of $dtLog s"
    # The Allrun's plots: |F| and the pressure and viscous z loads; one line
    # per bond type, and the breaking utilisation 1
    nLoad=$(grep -o 'class="series"' "$d/${loads%.dat}.svg" 2>/dev/null | wc -l)
    nBond=$(grep -o 'class="series"' "$d/${bonds%.dat}.svg" 2>/dev/null | wc -l)
    [ "$nLoad" -eq 3 ] && [ "$nBond" -eq 3 ] && grep -q 'class="refline"' "$d/${bonds%.dat}.svg" \
        || fail "$mode: the plots clamLoads.svg ($nLoad series) and bonds.svg ($nBond series), expected 3 each"
    nPvd=$(grep -c "<DataSet" "$d/dem/particles.pvd")
    nChk=$(ls "$d/dem/checkpoints" | wc -l)
    [ "$nPvd" -eq $(( nSteps + 1 )) ] && [ "$nChk" -eq $(( nSteps + 1 )) ] \
        || fail "$mode: $nPvd particles.pvd entries and $nChk checkpoints, expected $(( nSteps + 1 )) (t = 0 and $nSteps writes)"
done

compare() {  # compare <file> <first col> <last col> <tol> [<run>]: serial against <run> (parallel),
             # over the steps <run> has
    local other=${5:-parallel}
    paste <(grep -v '^#' "$run/serial/$1" | head -n "$(grep -vc '^#' "$run/$other/$1")") \
          <(grep -v '^#' "$run/$other/$1") \
    | awk -v c0="$2" -v c1="$3" -v tol="$4" '
        function abs(x) { return x < 0 ? -x : x }
        { n++; h = NF / 2
          if ($1 != $(h + 1)) { print "times differ on line " n; exit 1 }
          s = 0; for (k = c0; k <= c1; k++) s += $k * $k
          if (sqrt(s) > scale) scale = sqrt(s)
          for (k = c0; k <= c1; k++) { d = abs($k - $(h + k)); if (d > worst) worst = d } }
        END { if (n == 0 || scale == 0) { print "no values"; exit 1 }
              printf "%d steps, max |serial - parallel| / max |value| = %.3g", n, worst / scale
              exit !(worst <= tol * scale) }'
}
result=$(compare "$loads" 2 4 "$parallelTol") || fail "serial vs parallel clam force: $result"
echo "run_clamJet: serial vs parallel clam force: $result"
result=$(compare "$holder" 2 4 "$parallelTol") || fail "serial vs parallel holder reaction: $result"
echo "run_clamJet: serial vs parallel holder reaction: $result"
cmp -s <(cut -f1-2 "$run/serial/$bonds") <(cut -f1-2 "$run/parallel/$bonds") \
    && cmp -s "$run/serial/dem/breaks.csv" "$run/parallel/dem/breaks.csv" \
    || fail "serial and parallel broke different bonds"
echo "run_clamJet: serial vs parallel: same broken bonds ($(tail -n 1 "$run/serial/$bonds" | cut -f2))"

# Restart from the 6th write time
cp -r "$run/serial" "$run/restart"
cd "$run/restart" || exit 1
tRestart=$(grep -v '^#' "$loads" | sed -n 6p | cut -f1)
[ -d "$tRestart" ] || fail "no time directory $tRestart to restart from"
for t in [0-9]*; do
    [ "$t" = 0 ] || [ "$t" = 0.orig ] && continue
    awk -v a="$t" -v b="$tRestart" 'BEGIN { exit !(a + 0 > b + 0) }' && rm -rf "$t"
done
rm -rf postProcessing
demPimpleFoam > log.restart 2>&1 || { tail -n 20 log.restart; fail "restart run"; }
grep -q "DEM continues from .*checkpoints/$tRestart.bin" log.restart \
    || fail "the restart did not continue the DEM from its checkpoint at $tRestart"
last() { grep -v '^#' "$1" | tail -n 1; }
for f in "postProcessing/demCoupling/$tRestart/clamLoads.dat:$run/serial/$loads" \
         "postProcessing/demCoupling/$tRestart/holderReaction.dat:$run/serial/$holder"; do
    result=$(paste <(last "${f%%:*}") <(last "${f#*:}") | awk -v tol="$restartTol" '
        function abs(x) { return x < 0 ? -x : x }
        { h = NF / 2; if ($1 != $(h + 1)) { print "end times differ"; exit 1 }
          for (k = 2; k <= 4; k++) { s += $k * $k; d = abs($k - $(h + k)); if (d > w) w = d } }
        END { printf "relative difference %.3g at t = %s", w / sqrt(s), $1; exit !(w <= tol * sqrt(s)) }') \
        || fail "restart vs uninterrupted (${f%%:*}): $result"
    echo "run_clamJet: restart from $tRestart vs uninterrupted, ${f##*/}: $result"
done

# Start-up checks: a case that cannot run stops before its first time step,
# with the message that names the fix
refused() {  # refused <name> <file> <sed expression> <expected message>
    local d=$run/$1
    cp -r "$run/mesh" "$d"
    sed -i "$3" "$d/$2" || fail "$1: cannot edit $2"
    ! cmp -s "$run/mesh/$2" "$d/$2" || fail "$1: the edit of $2 changed nothing"
    (cd "$d" && demPimpleFoam > log.demPimpleFoam 2>&1) && fail "$1: demPimpleFoam ran"
    grep -q "$4" "$d/log.demPimpleFoam" || { tail -n 20 "$d/log.demPimpleFoam"; fail "$1: no \"$4\""; }
    ! grep -q "^Time = " "$d/log.demPimpleFoam" || fail "$1: stopped only after a time step"
    echo "run_clamJet: $1: refused at start-up: $4"
}
refused badDeltaT system/caseParameters \
    "s/^deltaT .*/deltaT $(awk -v t="$deltaT" -v d="$demDt" 'BEGIN { printf "%.9g", t + 0.5 * d }');/" \
    "is not a whole number of DEM steps"
refused misplaced constant/demCouplingProperties "s/position    (0 0 0);/position    (0.01 0 0);/" \
    "The clam patch clam is not on the DEM clam"

# A processor without clam faces: three slabs along z, the clam in one of
# them, for 3 steps. Each processor runs the patch's reductions the same
# number of times (before session 19 one without faces ran the placement
# check's at every step, the others once).
cp -r "$run/mesh" "$run/noFaces"
sed -i 's/n           (\$nProcs 1 1);/n           (1 1 $nProcs);/' "$run/noFaces/system/decomposeParDict"
end3=$(awk -v dt="$deltaT" 'BEGIN { printf "%.9g", 3 * dt }')
(cd "$run/noFaces" && timeout 300 ./Allrun --quick --stage solve --np 3 --end "$end3") > "$run/noFaces.log" 2>&1 \
    || { tail -n 20 "$run/noFaces.log"; fail "noFaces: the run on 3 processors (see $run/noFaces.log)"; }
faces=$(for p in "$run"/noFaces/processor*; do
    awk '$1 == "clam" { c = 1 } c && $1 == "nFaces" { print $2 + 0; exit }' "$p/constant/polyMesh/boundary"; done | xargs)
grep -qw 0 <<< "$faces" || fail "noFaces: clam faces per processor: $faces (the check needs a processor without)"
result=$(compare "$loads" 2 4 "$parallelTol" noFaces) || fail "noFaces: serial vs 3 processors, clam force: $result"
echo "run_clamJet: noFaces: clam faces per processor $faces; serial vs 3 processors, clam force: $result"

echo "run_clamJet: PASSED"
