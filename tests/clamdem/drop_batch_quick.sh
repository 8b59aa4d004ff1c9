#!/bin/bash
# clamfoam integration test: clamdem drop-batch on the coarse clam
# (tutorials/clamdem/clamModel/clam_quick.yaml): 2 heights x 2 specimens,
# random orientations, 10 % strength scatter, 5 % size scatter, 2 processes.
#   - every output file is written and names all 4 drops;
#   - size scatter: every specimen has its own size scale, and its drop's
#     clam mass is the unscaled mass times scale^3 (density kept), to 1e-9;
#   - the 130 cm row of fracture_rate.csv carries Table 3's rate 1;
#   - peak_force.csv: measured mean below raw mean;
#   - a second call reruns nothing (4 cached);
#   - a base whose physics override the model refuses stops the batch
#     before any drop runs (exit 3, naming the base file's line).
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
scatter: {strength_cv: 0.10, size_cv: 0.05}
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
col() {  # col <csv> <name>: the column number of a header name
    head -n 1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1
}
cStatus=$(col "$r/specimens.csv" status)
cScale=$(col "$r/specimens.csv" size_scale)
cDir=$(col "$r/specimens.csv" run_dir)
[ -n "$cStatus" ] && [ -n "$cScale" ] && [ -n "$cDir" ] || { echo "FAIL specimens.csv lacks status, size_scale or run_dir"; exit 1; }
n=$(awk -F, -v c="$cStatus" 'NR>1 && $c!="failed"' "$r/specimens.csv" | wc -l)
[ "$n" = 4 ] && echo "ok   4 specimens ran" || { echo "FAIL specimens.csv has $n good rows, expected 4"; fail=1; }
# Size scatter: the unscaled mass from a plain drop of the same model
clamdem drop "$run/drop.yaml" --output "$run/unscaled" > "$run/log.unscaled" 2>&1 \
    || { cat "$run/log.unscaled"; echo "FAIL: unscaled drop"; exit 1; }
m0=$(grep '^  "mass_kg"' "$run/unscaled/summary.json" | sed 's/.*: *//; s/,//')
bad=0
while IFS=, read -r scaleCsv dir; do
    # the run's own record of its scale (17 digits; the CSV has 6)
    s=$(grep '^    "size_scale"' "$dir/summary.json" | sed 's/.*: *//; s/,//')
    m=$(grep '^  "mass_kg"' "$dir/summary.json" | sed 's/.*: *//; s/,//')
    awk -v s="$s" -v c="$scaleCsv" -v m="$m" -v m0="$m0" 'BEGIN { e = (m - m0 * s^3) / (m0 * s^3); if (e < 0) e = -e
        printf "     size scale %.9f (CSV %s): mass %.9g kg, m0 s^3 %.9g kg (%.1e)\n", s, c, m, m0 * s^3, e
        exit !(e < 1e-9 && (s > 1 + 1e-6 || s < 1 - 1e-6) && (c - s) < 1e-5 && (s - c) < 1e-5) }' || bad=1
done < <(awk -F, -v a="$cScale" -v b="$cDir" 'NR>1 { print $a "," $b }' "$r/specimens.csv")
[ "$bad" = 0 ] && echo "ok   size scatter: mass = m0 scale^3 for every specimen" || { echo "FAIL size scatter"; fail=1; }
awk -F, '$1==130 && $7==1 {f=1} END{exit !f}' "$r/fracture_rate.csv" && echo "ok   Table 3 rate at 130 cm" || { echo "FAIL no Table 3 rate 1 at 130 cm"; fail=1; }
awk -F, '$1=="model_measured"{m=$4} $1=="model_raw"{w=$4} END{exit !(m>0 && m<w)}' "$r/peak_force.csv" && echo "ok   measured mean < raw mean" || { echo "FAIL peak_force.csv means"; cat "$r/peak_force.csv"; fail=1; }
clamdem drop-batch "$run/batch.yaml" > "$run/log.batch2" 2>&1 || { cat "$run/log.batch2"; echo "FAIL: second drop-batch"; exit 1; }
grep -q "4 drops (4 cached, 0 failed)" "$run/log.batch2" && echo "ok   second call all cached" || { echo "FAIL second call reran drops"; cat "$run/log.batch2"; fail=1; }
{ cat "$run/drop.yaml"; echo "physics:"; echo "  bonds:"; echo "    shell-shell: {normal_strength: -5}"; } > "$run/drop_neg.yaml"
sed 's|^base: .*|base: drop_neg.yaml|; s|^output: .*|output: results_neg|' "$run/batch.yaml" > "$run/batch_neg.yaml"
clamdem drop-batch "$run/batch_neg.yaml" > "$run/log.batch_neg" 2>&1
rc=$?
if [ "$rc" -eq 3 ] && grep -q "drop_neg.yaml:$(grep -n '^physics:' "$run/drop_neg.yaml" | cut -d: -f1): physics: with this override" "$run/log.batch_neg" \
    && grep -q "normal_strength: value -5 is outside" "$run/log.batch_neg" && [ ! -d "$run/results_neg/cache" ]; then
    echo "ok   a base with a refused physics override stops the batch before any drop (exit 3)"
else
    cat "$run/log.batch_neg"; echo "FAIL a base with a refused override: exit $rc"; fail=1
fi
# Heights refused before any drop: one given twice (two rows of half the
# specimens each), and a range whose end is below its start (it said "no
# heights given", at the top of the file).
printf 'base: drop.yaml\nheights: [0.95, 0.95]\n' > "$run/batch_twice.yaml"
printf 'base: drop.yaml\nheights: {from: 1.35, to: 0.95, step: 0.05}\n' > "$run/batch_down.yaml"
clamdem drop-batch "$run/batch_twice.yaml" > "$run/log.batch_twice" 2>&1; rc1=$?
clamdem drop-batch "$run/batch_down.yaml" > "$run/log.batch_down" 2>&1; rc2=$?
if [ "$rc1" -eq 3 ] && grep -q "batch_twice.yaml:2: heights\[1\]: the height 0.95 m is given twice (also heights\[0\])" "$run/log.batch_twice" \
    && [ "$rc2" -eq 3 ] && grep -q "batch_down.yaml:2: heights: the range ends below its start (from 1.35 m, to 0.95 m" "$run/log.batch_down"; then
    echo "ok   a height given twice and a range running down are refused at their line (exit 3)"
else
    cat "$run/log.batch_twice" "$run/log.batch_down"; echo "FAIL heights refused: exit $rc1, $rc2"; fail=1
fi
exit $fail
