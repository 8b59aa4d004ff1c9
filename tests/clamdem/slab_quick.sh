#!/bin/bash
# clamfoam integration test: tutorials/clamdem/dualLayerSlabDrop in quick
# mode (0.05 ms, through the first impact), checked against stored values.
#   - particle and bond counts of the generated dual-layer slab (exact);
#   - the peak plate force (regression value, 2 %);
#   - energy accounting: dissipated energy >= 0 and below the initial
#     kinetic energy of the fall (0.5 m v^2 of the slab);
#   - ParaView series and checkpoint written;
#   - a run restarted twice from one checkpoint ends with the uninterrupted
#     run's series.csv, checkpoint and peak plate force;
#   - a restart is refused (exit 3) from a checkpoint of another case (the
#     flesh radius changed) and with an end before the checkpoint's time;
#   - a shorter run into a used folder leaves only its own frames there;
#   - `clamdem run --check`: the allowed step (0.5 x the rotational bond
#     limit) and exit 3 for a step above it.
cd "${0%/*}" || exit 1
repo=$(cd ../.. && pwd -P)
# shellcheck source=../../etc/bashrc
. "$repo/etc/bashrc" || exit 1
run=$PWD/run/slab
rm -rf "$run" && mkdir -p "$run"
cp "$repo/tutorials/clamdem/dualLayerSlabDrop/case.yaml" "$run/" || exit 1
clamdem run "$run/case.yaml" --end 5.0e-5 --output "$run/quick" > "$run/log" 2>&1 || { cat "$run/log"; echo "FAIL: clamdem run"; exit 1; }
# --check prints the time-step limits without running: the allowed step is
# 0.5 x the rotational shell-flesh bond limit (exact for the stored slab), and
# a step above it exits 3.
clamdem run "$run/case.yaml" --check > "$run/log.check" 2>&1 || { cat "$run/log.check"; echo "FAIL: clamdem run --check"; exit 1; }
allowed=$(sed -n 's/^ *allowed = .* = \([-0-9.eE+]*\) s$/\1/p' "$run/log.check")
sed 's/step: 5.0e-8/step: 2.0e-7/' "$run/case.yaml" > "$run/case_big_step.yaml"
clamdem run "$run/case_big_step.yaml" --check > "$run/log.check_big" 2>&1
rc_big=$?
s=$run/quick/summary.json
fail=0
# shellcheck source=checks.sh
. "$repo/tests/clamdem/checks.sh" || exit 1
check particles "$(num "$s" particles)" 788 0
check bonds "$(num "$s" bonds)" 2044 0
check allowed_time_step_s "$allowed" 9.26163e-08 1e-5
grep -q "rotational bond limit .*set by bond type 'shell-flesh'" "$run/log.check" && echo "ok   the rotational shell-flesh bond limit sets the step" || { echo "FAIL --check does not name the limit"; fail=1; }
[ "$rc_big" -eq 3 ] && grep -q "REFUSED" "$run/log.check_big" && echo "ok   --check refuses 2e-7 s (exit 3)" || { echo "FAIL --check with 2e-7 s: exit $rc_big"; fail=1; }
check peak_wall_force_N "$(num "$s" peak_wall_force_N)" 483.42 0.02
diss=$(num "$s" dissipated_J)
# 788 particles: 200 shell (r 0.6 mm) + 588 flesh (r 0.4 mm) at 5.05 m/s.
ke0=$(awk 'BEGIN{pi=3.141592653589793; m=200*2600*4/3*pi*0.6e-3^3+588*1050*4/3*pi*0.4e-3^3; print 0.5*m*5.05^2}')
if awk -v d="$diss" -v k="$ke0" 'BEGIN{exit !(d>=0 && d<k)}'; then echo "ok   dissipated $diss J in [0, $ke0)"; else echo "FAIL dissipated $diss J not in [0, $ke0)"; fail=1; fi
# The slab's case leaves the dissipation tally off: its columns and keys are
# left out (not zeros); with it on they are there and fracture_J > 0 once
# bonds break.
if head -n 1 "$run/quick/series.csv" | grep -q "diss_\|fracture_J" || grep -q '"fracture_J"' "$s" \
    || ! grep -q '"dissipation_tally": false' "$s"; then
    echo "FAIL tally off: series.csv or summary.json carries tally values"; fail=1
else
    echo "ok   tally off: no tally columns, \"dissipation_tally\": false"
fi
sed 's|^output: {|output: {dissipation_tally: true, |' "$run/case.yaml" > "$run/case_tally.yaml"
clamdem run "$run/case_tally.yaml" --end 5.0e-5 --output "$run/tally" > "$run/log.tally" 2>&1 || { cat "$run/log.tally"; echo "FAIL: clamdem run (tally)"; fail=1; }
head -n 1 "$run/tally/series.csv" | grep -q "diss_normal_J.*fracture_J" && grep -q '"dissipation_tally": true' "$run/tally/summary.json" \
    && broken=$(tail -n 1 "$run/tally/series.csv" | cut -d, -f9) \
    && awk -v f="$(num "$run/tally/summary.json" fracture_J)" -v b="$broken" 'BEGIN { exit !(f != "" && (b + 0 == 0 || f > 0)) }' \
    && echo "ok   tally on: its columns, fracture_J $(num "$run/tally/summary.json" fracture_J) J for $broken broken bonds" \
    || { echo "FAIL tally on: columns or fracture energy missing"; fail=1; }
for f in particles.pvd bonds.pvd series.csv checkpoint.bin resolved.yaml; do
    [ -s "$run/quick/$f" ] || { echo "FAIL missing $f"; fail=1; }
done
# Restart: a run to 2.5e-5 s, continued from its checkpoint to 5e-5 s, then
# continued again from the same checkpoint (as after a crash past it), ends
# with the uninterrupted run's series.csv, checkpoint and peak, to the byte.
r=$run/restart
clamdem run "$run/case.yaml" --end 2.5e-5 --output "$r" > "$run/log.r0" 2>&1 && cp "$r/checkpoint.bin" "$run/ck25.bin" \
    && clamdem run "$run/case.yaml" --end 5.0e-5 --output "$r" --restart "$run/ck25.bin" > "$run/log.r1" 2>&1 \
    && clamdem run "$run/case.yaml" --end 5.0e-5 --output "$r" --restart "$run/ck25.bin" > "$run/log.r2" 2>&1 \
    || { cat "$run"/log.r*; echo "FAIL: the restarted runs"; fail=1; }
cmp -s "$run/quick/series.csv" "$r/series.csv" && echo "ok   restarted twice: series.csv is the uninterrupted run's" \
    || { echo "FAIL restarted series.csv differs from the uninterrupted run's"; fail=1; }
cmp -s "$run/quick/checkpoint.bin" "$r/checkpoint.bin" && echo "ok   restarted twice: the final checkpoint is the uninterrupted run's" \
    || { echo "FAIL restarted checkpoint differs"; fail=1; }
# A restart belongs to its case: flesh of r 0.5 mm is refused, naming the
# particle and both radii, and so is an end before the checkpoint's time.
sed 's/material: flesh, radius: 0.4e-3/material: flesh, radius: 0.5e-3/' "$run/case.yaml" > "$run/case_flesh5.yaml"
clamdem run "$run/case_flesh5.yaml" --end 5.0e-5 --output "$run/other" --restart "$run/ck25.bin" > "$run/log.other" 2>&1
rc=$?
[ "$rc" -eq 3 ] && grep -q "ck25.bin: written for another case: particle [0-9]* has radius 0.0004 m in the checkpoint and 0.0005 m in the case" "$run/log.other" \
    && echo "ok   a restart with flesh of r 0.5 mm is refused (exit 3, naming both radii)" \
    || { cat "$run/log.other"; echo "FAIL a restart of another case: exit $rc"; fail=1; }
clamdem run "$run/case.yaml" --end 1.0e-5 --output "$run/early" --restart "$run/ck25.bin" > "$run/log.early" 2>&1
rc=$?
[ "$rc" -eq 3 ] && grep -q -- "--end: 1e-05 s is not after the checkpoint's time 2.5e-05 s" "$run/log.early" \
    && echo "ok   a restart that ends before the checkpoint is refused (exit 3)" \
    || { cat "$run/log.early"; echo "FAIL a restart ending before its checkpoint: exit $rc"; fail=1; }
check restarted_peak_wall_force_N "$(num "$r/summary.json" peak_wall_force_N)" "$(num "$s" peak_wall_force_N)" 0
check restarted_peak_time_s "$(num "$r/summary.json" peak_wall_force_time_s)" "$(num "$s" peak_wall_force_time_s)" 0
# A shorter run into the tally run's folder: its frames only (none of the
# earlier run's beside them), each in its .pvd series.
clamdem run "$run/case.yaml" --end 1.0e-5 --output "$run/tally" > "$run/log.again" 2>&1 || { cat "$run/log.again"; echo "FAIL: the second run into tally/"; fail=1; }
frames=$(find "$run/tally/vtk" -name 'particles_*.vtp' | wc -l)
listed=$(grep -c '<DataSet' "$run/tally/particles.pvd")
[ "$frames" -eq "$listed" ] && [ "$frames" -ge 2 ] \
    && echo "ok   a second, shorter run into the same folder: $frames particle frames, all in particles.pvd" \
    || { echo "FAIL a second run into the same folder: $frames particle frames, $listed in particles.pvd"; fail=1; }
exit $fail
