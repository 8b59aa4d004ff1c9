#!/bin/bash
# clamfoam integration test: the clam builder and the drop test through the
# command line, on the coarse clam of tutorials/clamdem/clamModel
# (clam_quick.yaml) dropped from 130 cm (clamDrop/drop_quick.yaml).
#   build: converged, flesh bulk density 580 kg/m^3 +- 2 %, overlap ratio
#          < 0.5 %, all three bond types present, the closure report (this
#          one-layer shell is not closed, and the build warns), files written;
#   drop:  impulse = momentum change + gravity impulse (1e-3), impulse =
#          m v0 (1 + e_eff) (2 %), v0 = sqrt(2 g h), a measured peak below
#          the raw peak, result files written, .pvd times strictly
#          increasing (also when the last step is a frame); a too-large time
#          step is refused with the file, line and key; a physics override
#          the case refuses names the override's line and the line of the
#          generated case, which is kept (refused_case.yaml).
cd "${0%/*}" || exit 1
repo=$(cd ../.. && pwd -P)
# shellcheck source=../../etc/bashrc
. "$repo/etc/bashrc" || exit 1
run=$PWD/run/clamdrop
rm -rf "$run" && mkdir -p "$run"
cp "$repo/tutorials/clamdem/clamModel/clam_quick.yaml" "$run/" || exit 1
sed 's|^model: .*|model: model_quick|' "$repo/tutorials/clamdem/clamDrop/drop_quick.yaml" > "$run/drop.yaml" || exit 1
clamdem build "$run/clam_quick.yaml" > "$run/log.build" 2>&1 || { cat "$run/log.build"; echo "FAIL: clamdem build"; exit 1; }
clamdem drop "$run/drop.yaml" > "$run/log.drop" 2>&1 || { cat "$run/log.drop"; echo "FAIL: clamdem drop"; exit 1; }
fail=0
# shellcheck source=checks.sh
. "$repo/tests/clamdem/checks.sh" || exit 1
b=$run/model_quick/summary.json
grep -q '"converged": true' "$b" && echo "ok   build converged" || { echo "FAIL build not converged"; fail=1; }
check bulk_density "$(num "$b" bulk_density_kg_m3)" 580 0.02
# The quick clam's shell (3 shell radii, one layer) is not closed: the build
# says so in summary.json and warns (dem/README.md, "Closure of the shell").
grep -q '"closed": false' "$b" && grep -q "warning: the shell is not closed" "$run/log.build" \
    && echo "ok   closure reported: not closed, with a warning" || { echo "FAIL closure report or warning missing"; fail=1; }
below overlap_ratio "$(num "$b" ratio)" 0.005
for t in shell-shell shell-flesh flesh-flesh; do
    below "no $t bonds is wrong: -count" "-$(num "$b" "$t")" 0
done
for f in model.yaml particles.csv outer_surface.stl vtk/particles.vtp density.svg; do
    [ -s "$run/model_quick/$f" ] && echo "ok   model file $f" || { echo "FAIL missing model file $f"; fail=1; }
done
# The model's ParaView file names what its integers index, as the run frames
# do: material 0 = shell ("shell" in character codes, then 0), 1 = flesh.
vtp=$run/model_quick/vtk/particles.vtp
grep -q 'Name="material_names" NumberOfTuples="2"' "$vtp" && grep -q '^ *115 104 101 108 108 0 102 108 101 115 104 0 *$' "$vtp" \
    && grep -q 'Name="region_names" NumberOfTuples="4"' "$vtp" \
    && echo "ok   model particles.vtp: material_names (shell, flesh) and region_names" \
    || { echo "FAIL model particles.vtp has no material_names/region_names field data"; fail=1; }
d=$run/quick/summary.json
J=$(num "$d" impulse_N_s)
check impulse_vs_momentum "$J" "$(num "$d" momentum_check_N_s)" 1e-3
m=$(num "$d" mass_kg); v=$(num "$d" velocity_before_m_s); e=$(num "$d" restitution_effective)
check impulse_vs_mv1e "$J" "$(awk -v m="$m" -v v="$v" -v e="$e" 'BEGIN{print -m*v*(1+e)}')" 0.02
check v0 "$v" "$(awk 'BEGIN{print -sqrt(2*9.81*1.30)}')" 1e-6
below measured_over_raw "$(awk -v a="$(num "$d" measured_N)" -v b="$(num "$d" raw_N)" 'BEGIN{print a/b}')" 1
for f in force.csv measured.csv gauge.csv breaks.csv force.svg measured.svg particles.pvd bonds.pvd case.yaml drop.yaml; do
    [ -s "$run/quick/$f" ] && echo "ok   drop file $f" || { echo "FAIL missing drop file $f"; fail=1; }
done
# The .pvd series: strictly increasing times; also when the last step falls
# on the VTK interval (2000 steps of 5e-8 s, a frame every 1000: the last
# frame was written twice).
pvd_times_increase() {  # pvd_times_increase <file>
    awk -F'timestep="' 'NF > 1 { split($2, a, "\""); t = a[1] + 0; n++
        if (n > 1 && t <= last) bad = 1; last = t }
        END { exit !(n > 1 && !bad) }' "$1"
}
{ grep -v '^max_time\|^output' "$run/drop.yaml"; echo "max_time: 1.0e-4"; echo "time: {step: 5.0e-8}"
  echo "output: {directory: ends_on_frame, vtk_interval: 5.0e-5}"; } > "$run/drop_frames.yaml"
clamdem drop "$run/drop_frames.yaml" > "$run/log.drop_frames" 2>&1 || { cat "$run/log.drop_frames"; echo "FAIL clamdem drop (frames)"; fail=1; }
for f in "$run/quick/particles.pvd" "$run/quick/bonds.pvd" "$run/ends_on_frame/particles.pvd"; do
    pvd_times_increase "$f" && echo "ok   ${f#$run/}: times strictly increase ($(grep -c '<DataSet' "$f") frames)" \
        || { echo "FAIL ${f#$run/}: times do not strictly increase"; grep '<DataSet' "$f"; fail=1; }
done
# A drop cut off before the rebound (max_time 1e-4 s) warns that its
# e_eff, impulse and contact duration are of an unfinished impact; the
# whole drop does not.
grep -q "warning: the clam had not rebounded by max_time = 0.0001 s" "$run/log.drop_frames" \
    && grep -q '"separated": false' "$run/ends_on_frame/summary.json" && ! grep -q "had not rebounded" "$run/log.drop" \
    && echo "ok   a drop cut off before the rebound warns, the whole drop does not" \
    || { echo "FAIL the warning of an unfinished impact"; fail=1; }
# A rerun into ends_on_frame/ that writes no frames (vtk_interval 0): the
# earlier frames and the .pvd series that listed them are gone.
sed 's|^output: .*|output: {directory: ends_on_frame, vtk_interval: 0}|' "$run/drop_frames.yaml" > "$run/drop_noframes.yaml"
clamdem drop "$run/drop_noframes.yaml" > "$run/log.drop_noframes" 2>&1 || { cat "$run/log.drop_noframes"; echo "FAIL clamdem drop (no frames)"; fail=1; }
left=$(find "$run/ends_on_frame" -name '*.vtp' -o -name '*.pvd' | wc -l)
[ "$left" -eq 0 ] && echo "ok   a rerun without frames leaves no earlier frame or .pvd series" \
    || { echo "FAIL a rerun without frames left $left earlier .vtp/.pvd files"; fail=1; }
# A time step above the guard's limit is refused, naming drop.yaml's line
# and key; with time.allow_unsafe it runs and warns.
{ cat "$run/drop.yaml"; echo "time: {step: 1.0e-5}"; } > "$run/drop_dt.yaml"
line=$(grep -n '^time:' "$run/drop_dt.yaml" | cut -d: -f1)
if clamdem drop "$run/drop_dt.yaml" --output "$run/dt_refused" > "$run/log.drop_dt" 2>&1; then
    echo "FAIL a time step of 1e-5 s was not refused"; fail=1
elif grep -q "drop_dt.yaml:$line: time.step = 1e-05 s exceeds the allowed" "$run/log.drop_dt"; then
    echo "ok   a too-large time step is refused at drop_dt.yaml:$line: time.step"
else
    cat "$run/log.drop_dt"; echo "FAIL the refusal does not name drop_dt.yaml:$line: time.step"; fail=1
fi
# A physics override out of range: refused at the drop file's `physics:` line
# and at the line of the generated case, kept as refused_case.yaml.
{ grep -v '^physics' "$run/drop.yaml"; echo "physics:"; echo "  bonds:"; echo "    shell-shell: {normal_strength: -5}"; } > "$run/drop_neg.yaml"
clamdem drop "$run/drop_neg.yaml" --output "$run/neg" > "$run/log.drop_neg" 2>&1
rc=$?
kept=$(sed -n 's/.*is refused: \([^ ]*refused_case.yaml\):\([0-9]*\): .*/\1:\2/p' "$run/log.drop_neg")
if [ "$rc" -eq 3 ] && grep -q "drop_neg.yaml:$(grep -n '^physics:' "$run/drop_neg.yaml" | cut -d: -f1): physics: with this override" "$run/log.drop_neg" && [ -n "$kept" ] \
    && sed -n "${kept##*:}p" "${kept%:*}" | grep -q "normal_strength: -5"; then
    echo "ok   an override out of range is refused at drop_neg.yaml's physics and at ${kept#"$run"/}"
else
    cat "$run/log.drop_neg"; echo "FAIL the refused override (exit $rc, kept '$kept')"; fail=1
fi
exit $fail
