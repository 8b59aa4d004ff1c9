#!/bin/sh
# dem/cmake/abi_stamp.cmake: the stamp changes with any header's content or
# name, stays the same (and the file untouched) for the same headers, and
# does not depend on where the headers lie.
# Usage: check_abi_stamp.sh CMAKE SCRIPT
set -eu
cmake=$1 script=$2
t=$(mktemp -d)
trap 'rm -rf "$t"' EXIT
mkdir -p "$t/a/dem/x" "$t/b/dem/x"
printf 'struct A { int a; };\n' > "$t/a/dem/x/a.hpp"
printf 'struct B { double b; };\n' > "$t/a/dem/b.hpp"
stamp() { "$cmake" -DHEADER_DIR="$1" -DOUT="$2" -P "$script" && sed -n 's/^#define CLAMDEM_ABI_STAMP "\(.*\)"$/\1/p' "$2"; }
s1=$(stamp "$t/a" "$t/s1.hpp")
[ ${#s1} -eq 16 ] || { echo "FAIL: stamp '$s1' is not 16 hex digits"; exit 1; }
cp -r "$t/a/dem" "$t/b/"
s2=$(stamp "$t/b" "$t/s2.hpp")
[ "$s1" = "$s2" ] || { echo "FAIL: the same headers elsewhere give $s2, not $s1"; exit 1; }
touch -d '2000-01-01' "$t/s1.hpp"
s3=$(stamp "$t/a" "$t/s1.hpp")
[ "$s3" = "$s1" ] || { echo "FAIL: the same headers give $s3, then $s1"; exit 1; }
[ "$(date -r "$t/s1.hpp" +%Y)" = 2000 ] || { echo "FAIL: an unchanged stamp rewrote its file"; exit 1; }
printf 'struct A { long a; };\n' > "$t/a/dem/x/a.hpp"
s4=$(stamp "$t/a" "$t/s1.hpp")
[ "$s4" != "$s1" ] || { echo "FAIL: a changed header kept the stamp $s1"; exit 1; }
mv "$t/b/dem/b.hpp" "$t/b/dem/c.hpp"
s5=$(stamp "$t/b" "$t/s2.hpp")
[ "$s5" != "$s2" ] || { echo "FAIL: a renamed header kept the stamp $s2"; exit 1; }
echo "abi_stamp.cmake: $s1 (same headers elsewhere: same), changed content $s4, renamed header $s5"
