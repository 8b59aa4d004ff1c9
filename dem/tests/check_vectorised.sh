#!/bin/sh
# check_vectorised.sh CXX FLAGS SOURCE... [--flags FLAGS SOURCE...]...
#
# Every loop of SOURCE whose `#pragma omp simd` line carries the marker
# "[vectorised]" must be vectorised by CXX (GCC) with FLAGS (the last
# `--flags FLAGS` before it, or the first FLAGS), in every
# instantiation: GCC must report "loop vectorized" for the loop's line and
# never "couldn't vectorize loop". Those loops are the force kernels' vector
# passes (dem/CMakeLists.txt explains the flags that keep them branch free);
# run as the CTest entry dem.kernelsVectorise. Exit 1 names each loop that
# stayed scalar, with GCC's reason.
set -u
[ $# -ge 3 ] || { echo "usage: ${0##*/} CXX FLAGS SOURCE..." >&2; exit 2; }
cxx=$1; flags=$2; shift 2
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
status=0
checked=0
files=0
for src in "$@"; do
    if [ "$src" = --flags ]; then
        take_flags=1
        continue
    elif [ "${take_flags:-0}" = 1 ]; then
        flags=$src
        take_flags=0
        continue
    fi
    files=$((files + 1))
    # shellcheck disable=SC2086  # FLAGS is a list
    if ! "$cxx" $flags -fopt-info-vec-all -c "$src" -o "$tmp/x.o" > "$tmp/report" 2>&1; then
        echo "${0##*/}: $src does not compile with: $cxx $flags" >&2
        cat "$tmp/report" >&2
        exit 2
    fi
    for pragma in $(grep -n 'pragma omp simd.*\[vectorised\]' "$src" | cut -d: -f1); do
        # GCC names a loop by the line of its `for` or of the first
        # statement of its body: the three lines after the pragma.
        line=$((pragma + 1))
        at="^$src:($((pragma + 1))|$((pragma + 2))|$((pragma + 3))):[0-9]*:"
        checked=$((checked + 1))
        if grep -Eq "$at missed: couldn't vectorize loop" "$tmp/report" \
           || ! grep -Eq "$at optimized: loop vectorized" "$tmp/report"; then
            echo "NOT VECTORISED: $src:$line" >&2
            grep -E "$at missed: not vectorized" "$tmp/report" | sort -u | head -3 >&2
            status=1
        else
            echo "vectorised: $src:$line"
        fi
    done
done
if [ "$checked" -eq 0 ] || [ "$files" -eq 0 ]; then
    echo "${0##*/}: no [vectorised] loop found in the $files files" >&2
    exit 1
fi
exit $status
