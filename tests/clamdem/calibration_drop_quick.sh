#!/bin/bash
# clamfoam integration test: the calibration chain end to end on the DEM
# drop test (tutorials/clamdem/calibration/drop_chain.yaml, coarse clam):
# PB-12 -> steepest path -> Box-Behnken (4 factors) -> optimum -> verification,
# 2 processes. About 3-4 min on 2 cores.
#   - clamdem calibrate succeeds and writes report.md, report.html and every stage's analysis;
#   - the verification run is within the target uncertainty (4.67 +- 0.8 N);
#   - a second call reruns nothing.
cd "${0%/*}" || exit 1
repo=$(cd ../.. && pwd -P)
# shellcheck source=../../etc/bashrc
. "$repo/etc/bashrc" || exit 1
run=$PWD/run/calibration_drop
rm -rf "$run" && mkdir -p "$run"
cp "$repo/tutorials/clamdem/clamModel/clam_quick.yaml" "$run/" || exit 1
cp "$repo/tutorials/clamdem/calibration/drop_chain.yaml" "$run/" || exit 1
sed "s|^model: .*|model: $run/model_quick|" "$repo/tutorials/clamdem/calibration/drop_base.yaml" > "$run/drop_base.yaml" || exit 1
clamdem build "$run/clam_quick.yaml" > "$run/log.build" 2>&1 || { cat "$run/log.build"; echo "FAIL: clamdem build"; exit 1; }
start=$(date +%s)
clamdem calibrate "$run/drop_chain.yaml" > "$run/log.calibrate" 2>&1 || { tail -40 "$run/log.calibrate"; echo "FAIL: clamdem calibrate"; exit 1; }
echo "chain: $(( $(date +%s) - start )) s"
fail=0
out=$run/results/drop_chain
for f in report.md report.html screening/analysis.json path/analysis.json surface/analysis.json optimum/analysis.json verification/analysis.json; do
    [ -s "$out/$f" ] && echo "ok   $f" || { echo "FAIL missing $f"; fail=1; }
done
y=$(sed -n 's/^ *"simulated": \([-0-9.eE+]*\),*$/\1/p' "$out/verification/analysis.json")
if awk -v y="$y" 'BEGIN{d=y-4.67; if(d<0)d=-d; exit !(y!="" && d<=0.8)}'; then
    echo "ok   verification F = $y N (target 4.67 +- 0.8)"
else
    echo "FAIL verification F = $y N (target 4.67 +- 0.8)"; fail=1
fi
clamdem calibrate "$run/drop_chain.yaml" > "$run/log.calibrate2" 2>&1 || { tail -20 "$run/log.calibrate2"; echo "FAIL: second calibrate"; exit 1; }
if grep -E '^\[[a-z]+\] [0-9]+/[0-9]+ done' "$run/log.calibrate2" | grep -vq 'cached'; then
    echo "FAIL second call reran runs"; grep -E '^\[' "$run/log.calibrate2"; fail=1
else
    echo "ok   second call all cached"
fi
exit $fail
