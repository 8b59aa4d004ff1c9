#!/bin/bash
# clamfoam integration test: clamdem drop-batch on the coarse clam
# (tutorials/clamdem/clamModel/clam_quick.yaml): 2 heights x 2 specimens,
# random orientations, 10 % strength scatter, 2 processes.
#   - every output file is written and names all 4 drops;
#   - the 130 cm row of fracture_rate.csv carries Table 3's rate 1;
#   - peak_force.csv: measured mean below raw mean;
#   - a second call reruns nothing (4 cached).
cd "${0%/*}" || exit 1
repo=$(cd ../.. && pwd -P)
# shellcheck source=../../etc/bashrc
. "$repo/etc/bashrc" || exit 1
run=$PWD/run/dropbatch
rm -rf "$run" && mkdir -p "$run"
cp "$repo/tutorials/clamdem/clamModel/clam_quick.yaml" "$run/" || exit 1
sed 's|^model: .*|model: model_quick|' "$repo/tutorials/clamdem/clamDrop/drop_quick.yaml" > "$run/drop.yaml" || exit 1
cat > "$run/batch.yaml" <<'YAML'
base: drop.yaml
heights: [1.00, 1.30]
specimens: 2
orientation: random
scatter: {strength_cv: 0.10}
parallel: 2
threads_per_job: 1
output: results
YAML
clamdem build "$run/clam_quick.yaml" > "$run/log.build" 2>&1 || { cat "$run/log.build"; echo "FAIL: clamdem build"; exit 1; }
clamdem drop-batch "$run/batch.yaml" > "$run/log.batch" 2>&1 || { cat "$run/log.batch"; echo "FAIL: clamdem drop-batch"; exit 1; }
fail=0
r=$run/results
for f in specimens.csv fracture_rate.csv fracture_rate.svg peak_force.csv peak_force.svg batch_summary.json; do
    [ -s "$r/$f" ] && echo "ok   file $f" || { echo "FAIL missing $f"; fail=1; }
done
n=$(awk -F, 'NR>1 && $6!="failed"' "$r/specimens.csv" | wc -l)
[ "$n" = 4 ] && echo "ok   4 specimens ran" || { echo "FAIL specimens.csv has $n good rows, expected 4"; fail=1; }
awk -F, '$1==130 && $7==1 {f=1} END{exit !f}' "$r/fracture_rate.csv" && echo "ok   Table 3 rate at 130 cm" || { echo "FAIL no Table 3 rate 1 at 130 cm"; fail=1; }
awk -F, '$1=="model_measured"{m=$4} $1=="model_raw"{w=$4} END{exit !(m>0 && m<w)}' "$r/peak_force.csv" && echo "ok   measured mean < raw mean" || { echo "FAIL peak_force.csv means"; cat "$r/peak_force.csv"; fail=1; }
clamdem drop-batch "$run/batch.yaml" > "$run/log.batch2" 2>&1 || { cat "$run/log.batch2"; echo "FAIL: second drop-batch"; exit 1; }
grep -q "4 drops (4 cached, 0 failed)" "$run/log.batch2" && echo "ok   second call all cached" || { echo "FAIL second call reran drops"; cat "$run/log.batch2"; fail=1; }
exit $fail
