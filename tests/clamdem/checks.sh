# shellcheck shell=bash disable=SC2034  # sourced; `fail` is the caller's
# Check helpers shared by the clamdem integration tests (source it after
# fail=0). Each check prints "ok   ..." or "FAIL ..." and sets fail=1 on
# failure; an empty value fails.
#   num FILE KEY            the first number "KEY": value in a JSON file
#   check NAME GOT EXPECTED REL_TOL
#   below NAME GOT LIMIT
num() { sed -n "s/^ *\"$2\": \([-0-9.eE+]*\),*$/\1/p" "$1" | head -1; }
check() {
    if awk -v g="$2" -v e="$3" -v t="$4" 'BEGIN{d=g-e; if(d<0)d=-d; exit !(g!="" && d<=t*(e<0?-e:e))}'; then
        echo "ok   $1 = $2 (expected $3 +- $4 rel)"
    else
        echo "FAIL $1 = $2 (expected $3 +- $4 rel)"; fail=1
    fi
}
below() {
    if awk -v g="$2" -v l="$3" 'BEGIN{exit !(g!="" && g<l)}'; then echo "ok   $1 = $2 < $3"; else echo "FAIL $1 = $2 (must be < $3)"; fail=1; fi
}
