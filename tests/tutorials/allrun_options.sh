#!/bin/bash
# clamfoam test: the command lines of the Allrun scripts (top level and every
# tutorial) and Alltest's --help. Each must refuse an unknown option (exit 2, naming it) and print
# its usage for --help (exit 0), before it runs or installs anything; the
# options that take a value must refuse to go without one (exit 2). No case
# is run: every call here stops at the command line.
cd "${0%/*}" || exit 1
repo=$(cd ../.. && pwd -P)
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }
# expect <rc> <pattern> <script> <args...>: exit status rc, and the output
# (stdout and stderr) matches the extended regular expression pattern.
expect() {
    local rc=$1 pattern=$2 script=$3; shift 3
    local out got
    out=$(timeout 60 "$repo/$script" "$@" 2>&1 < /dev/null)
    got=$?
    if [ "$got" -eq "$rc" ] && grep -Eq -- "$pattern" <<<"$out"; then
        ok "$script $*: exit $rc"
    else
        bad "$script $*: exit $got (expected $rc, output matching '$pattern'); output:"
        sed 's/^/       /' <<<"$out" | head -n 5
    fi
}
scripts=(Allrun)
for f in "$repo"/tutorials/*/*/Allrun; do scripts+=("${f#"$repo"/}"); done
[ "${#scripts[@]}" -ge 9 ] && ok "${#scripts[@]} Allrun scripts" || bad "only ${#scripts[@]} Allrun scripts found"
for s in "${scripts[@]}"; do
    expect 2 "unknown option '--no-such-option'" "$s" --no-such-option
    expect 0 "[Uu]sage" "$s" --help
done
# Alltest passes its options to ctest, but --help is its own: the usage, and
# nothing installed or built (it started the whole build).
expect 0 "Every option is passed to ctest" Alltest --help
# Options that take a value, given last without it, or followed by another option.
expect 2 "--pressure needs a value" tutorials/demPimpleFoam/clamJet/Allrun --quick --pressure
expect 2 "--np needs a value" tutorials/demPimpleFoam/clamJet/Allrun --np --quick
expect 2 "--drag needs a value" tutorials/demPimpleFoam/settlingSphere/Allrun --drag
# A value out of range (the check that follows the parsing).
expect 2 "--np '0' must be a whole number" tutorials/demPimpleFoam/clamJet/Allrun --np 0 --stage mesh
exit $fail
