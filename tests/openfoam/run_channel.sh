#!/bin/bash
# clamfoam integration test: the channelRKE case with demPimpleFoam.
#
# Usage: tests/openfoam/run_channel.sh
#
# A 2D channel (20 x 10 cells, realizableKE with wall functions, 40 steps)
# runs serially and on 2 MPI ranks, each in a fresh copy under
# tests/openfoam/run/. Checks, each of which fails the test:
#   - every step: inlet flux + outlet flux = 0, relative to the inlet flux
#     (continuity), and the inlet flux equals the imposed U A;
#   - the log selects realizableKE;
#   - the inlet pressure at the end matches the stored reference value;
#   - serial and 2-rank fields (U p k epsilon nut) agree at the end.
# Exits non-zero with a message on the first failure.

cd "${0%/*}" || exit
here=$(pwd -P)
repo=$(cd ../.. && pwd -P)

# Tolerances and reference values
continuityTol=1e-6      # |phi_in + phi_out| / |phi_in|, every step
inletFluxRef=1e-3       # U A = 1 m/s * (0.1 m * 0.01 m) [m3/s]
inletFluxTol=1e-12      # relative
pInletRef=7.759952158038028e-02   # areaAverage(p) on inlet at t = 1 [m2/s2]
pInletTol=1e-5          # relative
parallelTol=1e-7        # max |serial - parallel| / max |serial|, per field
endTime=1
fields="U p k epsilon nut"

fail() {
    echo "run_channel: FAILED: $*" >&2
    exit 1
}

runLogged() {  # runLogged <log> <command...>: run in the case, keep a log
    local log=$1
    shift
    if ! "$@" >"$log" 2>&1
    then
        tail -n 20 "$log" >&2
        fail "'$*' failed in $PWD (see $PWD/$log)"
    fi
}

# shellcheck source=../../etc/bashrc
. "$repo/etc/bashrc" || fail "cannot source $repo/etc/bashrc"
command -v demPimpleFoam >/dev/null \
    || fail "demPimpleFoam not found (build it: applications/Allwmake)"
for app in blockMesh decomposePar reconstructPar mpirun; do
    command -v "$app" >/dev/null || fail "$app not found"
done

# abs(x), and a relative comparison; awk does the floating point
within() {  # within <value> <reference> <relTol>: true when close enough
    awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN {
        d = a - b; if (d < 0) d = -d
        s = b; if (s < 0) s = -s
        exit !(d <= t * s)
    }'
}

checkFluxes() {  # checkFluxes <case>: continuity at every step
    local dir=$1/postProcessing result
    [ -s "$dir/inletFlux/0/surfaceFieldValue.dat" ] \
        && [ -s "$dir/outletFlux/0/surfaceFieldValue.dat" ] \
        || fail "no flux output in $dir"
    result=$(paste \
        <(grep -v '^#' "$dir/inletFlux/0/surfaceFieldValue.dat") \
        <(grep -v '^#' "$dir/outletFlux/0/surfaceFieldValue.dat") \
        | awk -v tol="$continuityTol" -v ref="$inletFluxRef" \
              -v rtol="$inletFluxTol" '
        function abs(x) { return x < 0 ? -x : x }
        NF != 4 || $1 != $3 { print "bad line " NR ": " $0; exit 1 }
        {
            n++
            r = abs($2 + $4) / abs($2)
            if (r > worst) { worst = r; at = $1 }
            if (abs(-$2 - ref) > rtol * ref) {
                print "inlet flux " $2 " at t = " $1 " is not -" ref; exit 1
            }
        }
        END {
            if (n == 0) { print "no steps"; exit 1 }
            printf "%d steps, max |in + out|/|in| = %.3g (t = %s)\n", \
                n, worst, at
            exit !(worst <= tol)
        }') || fail "continuity in $1: $result (tolerance $continuityTol)"
    echo "run_channel: $1: $result"
}

fieldValues() {  # fieldValues <file>: internalField values, one per line
    awk '
        state == 0 && $1 == "internalField" {
            if ($2 == "uniform") {
                line = $0; sub(/^[^u]*uniform/, "", line)
                gsub(/[();]/, " ", line); print "uniform"
                n = split(line, v, " "); for (i = 1; i <= n; i++) print v[i]
                exit
            }
            state = 1; next
        }
        state == 1 { print "count:" $1; state = 2; next }
        state == 2 { if ($1 == "(") state = 3; next }
        state == 3 {
            if ($1 == ")") exit
            gsub(/[()]/, " "); for (i = 1; i <= NF; i++) print $i
        }' "$1"
}

compareField() {  # compareField <serial file> <parallel file>
    paste <(fieldValues "$1") <(fieldValues "$2") \
    | awk -v tol="$parallelTol" '
        function abs(x) { return x < 0 ? -x : x }
        NR == 1 {
            if ($1 != $2 || $1 !~ /^count:/) {
                print "sizes differ, or not a nonuniform field: " $0; exit 1
            }
            next
        }
        NF != 2 { print "value counts differ"; exit 1 }
        {
            m++
            d = abs($1 - $2); if (d > worst) worst = d
            if (abs($1) > scale) scale = abs($1)
        }
        END {
            if (m == 0 || scale == 0) { print "no values"; exit 1 }
            printf "%d values, max diff/max = %.3g", m, worst / scale
            exit !(worst <= tol * scale)
        }'
}

run=$here/run/channelRKE
rm -rf "$run"
mkdir -p "$run" || fail "cannot make $run"

for mode in serial parallel; do
    cp -r "$here/channelRKE" "$run/$mode" || fail "cannot copy the case"
    cp -r "$run/$mode/0.orig" "$run/$mode/0"
done

cd "$run/serial" || fail "no $run/serial"
runLogged log.blockMesh blockMesh
runLogged log.demPimpleFoam demPimpleFoam
grep -q "^End" log.demPimpleFoam || fail "serial run did not reach End"
grep -q "Selecting RAS turbulence model realizableKE" log.demPimpleFoam \
    || fail "serial run did not select realizableKE"

cd "$run/parallel" || fail "no $run/parallel"
runLogged log.blockMesh blockMesh
runLogged log.decomposePar decomposePar
runLogged log.demPimpleFoam \
    mpirun --oversubscribe -np 2 demPimpleFoam -parallel
grep -q "^End" log.demPimpleFoam || fail "parallel run did not reach End"
grep -q "nProcs : 2" log.demPimpleFoam || fail "parallel run not on 2 ranks"
runLogged log.reconstructPar reconstructPar -latestTime

cd "$run" || exit 1
checkFluxes serial
checkFluxes parallel

pInlet=$(grep -v '^#' serial/postProcessing/inletPressure/0/surfaceFieldValue.dat \
    | awk -v t="$endTime" '$1 == t { print $2 }')
[ -n "$pInlet" ] || fail "no inlet pressure at t = $endTime"
within "$pInlet" "$pInletRef" "$pInletTol" \
    || fail "inlet pressure $pInlet, expected $pInletRef (tolerance $pInletTol)"
echo "run_channel: inlet pressure $pInlet (reference $pInletRef)"

for field in $fields; do
    for mode in serial parallel; do
        [ -f "$mode/$endTime/$field" ] || fail "no $mode/$endTime/$field"
    done
    result=$(compareField "serial/$endTime/$field" "parallel/$endTime/$field") \
        || fail "serial and parallel $field differ: $result" \
            "(tolerance $parallelTol)"
    echo "run_channel: serial vs parallel $field: $result"
done

echo "run_channel: PASSED"
