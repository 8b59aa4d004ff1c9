#!/usr/bin/env bash
# compare_lammps.sh: runs the standard clamdem benchmark (clamdem bench) and
# the same case in LAMMPS, on the same thread/rank counts, and prints both
# throughputs and their ratio (clamdem / LAMMPS) as key=value lines.
#
# The case (see dem/apps/clamdem/bench.cpp): a 20 x 20 x 50 simple-cubic
# block of 20,000 spheres, d = 1 mm, spacing 0.9999 d, rho = 2600 kg/m^3,
# bottom centres 0.55 mm above the plane z = 0, v = (0, 0, -5) m/s, gravity,
# Hertz-Mindlin E = 3.8e9 Pa, nu = 0.28, mu_s = 0.4, e = 0.22, dt = 1e-7 s.
#   a: contacts only
#   b: the 6 nearest lattice neighbours bonded. clamdem: parallel bonds,
#      S_n = S_t = 1.9e12 N/m^3, R_B = r. LAMMPS: bond_style harmonic with
#      the same axial stiffness k = S_n pi r^2 = 1.492e6 N/m, i.e.
#      K = k/2 = 7.461e5 (E = K (r - r0)^2), r0 = spacing. LAMMPS's harmonic
#      bond has no shear/twist/bending terms, so it does less work per bond.
#   r: clamdem's case b against LAMMPS's bond_style bpm/rotational (BPM
#      package: normal, shear, twist and bending, as a parallel bond), the
#      like-for-like bonded reference: k_r = k_s = S pi r^2 = 1.492e6 N/m,
#      k_t = S_t J = 0.1865 N m/rad, k_b = S_n I = 0.09327 N m/rad (I = pi
#      r^4/4, J = 2 I), no damping, break no, overlay/pair yes (the contact
#      stays on, as in case b), atom_style bpm/sphere, fix nve/bpm/sphere.
#      Debian 12's LAMMPS (29 Sep 2021) has no BPM package (it came in
#      4May2022), so case r needs another lmp: $LMP_BPM, else the one that
#      --build-bpm builds (LAMMPS 4Feb2025 from Debian 13's source package,
#      packages GRANULAR, MOLECULE and BPM, -O3 -march=native (as
#      clamdem's kernels), MPI; about 5 min on 2 cores) under ${XDG_CACHE_HOME:-~/.cache}/clamfoam/lammps-bpm.
#
# LAMMPS mapping: pair_style granular, hertz/material E e nu with damping
# tsuji (the normal coefficient is then the restitution e = 0.22), tangential
# mindlin NULL 1.0 0.4 (k_t = 8 G* a, tangential damping = normal damping);
# fix wall/gran granular with the same coefficients on zplane 0.0; neighbour
# skin 5e-5 m (clamdem's default 0.1 r), checked every step; fix nve/sphere;
# fix gravity.
# Bonded pairs keep their granular contact in both codes. create_bonds needs
# special_bonds 1-2 weights of 0 while it runs, so they are set to
# lj/coul 0 1 1 for create_bonds and then to lj/coul 1 1 1. (In the Debian
# LAMMPS 29Sep2021 the size/history neighbour lists of pair granular do not
# exclude special pairs anyway: the run reports as many neighbour pairs with
# either setting.)
#
# Threads: clamdem uses OpenMP (OMP_NUM_THREADS and --threads); LAMMPS uses
# its OPENMP package (-sf omp -pk omp N) if the executable has it, else MPI
# ranks (mpirun -np N; one rank is run without mpirun, see run_lammps). Only
# the time-step loops are compared: clamdem's timed stepping loop and
# LAMMPS's "Loop time".
#
# usage: compare_lammps.sh [--steps N] [--threads LIST] [--case a|b|r|ab|...] [--quick]
#                          [--repeat R] [--keep] [--no-pin] [--build-bpm]
#   --case C    the cases, in that order: any of a, b and r (default ab)
#   --build-bpm build the LAMMPS of case r if it is missing (see above)
#   --repeat R  run each tool R times per case and thread count, alternating
#               the tools (default 1; use 5 or more on a shared machine). The
#               key=value line gives the median wall time of each tool and
#               ratio= from the medians; *_best_s and ratio_best= use the
#               fastest run of each.
#   --keep      keep the work folder (inputs and logs)
#   --no-pin    do not pin one-thread runs. By default (with taskset and 2 or
#               more CPUs) run r of each tool is pinned to CPU (r-1) mod
#               ncpu, the same CPU for both tools: on the 2-vCPU VM one of
#               the two vCPUs at a time ran 1.1-1.5x slower, and which one
#               changed over minutes, so an unpinned run's time depended on
#               where the scheduler put it.
# LAMMPS for cases a and b: $LMP, else lmp (or lmp_serial, lmp_mpi,
# lmp_stable) on PATH, else Debian's lammps package, installed when run as
# root.
# clamdem is taken from $CLAMDEM, else $CLAMFOAM_DIR/build/dem/bin/clamdem
# (CLAMFOAM_DIR defaults to the checkout this script lies in), else clamdem
# on PATH.
set -euo pipefail

steps=2000
threads="1,2"
cases="ab"
keep=0
repeat=1
pin_run=1
build_bpm=0
die() { echo "compare_lammps.sh: $*" >&2; exit 2; }
while [[ $# -gt 0 ]]; do
    case "$1" in
        --steps) [[ $# -ge 2 ]] || die "--steps needs a value"; steps="$2"; shift 2 ;;
        --threads) [[ $# -ge 2 ]] || die "--threads needs a value"; threads="$2"; shift 2 ;;
        --case) [[ $# -ge 2 ]] || die "--case needs a value"; cases="$2"; shift 2 ;;
        --quick) steps=200; shift ;;
        --repeat) [[ $# -ge 2 ]] || die "--repeat needs a value"; repeat="$2"; shift 2 ;;
        --keep) keep=1; shift ;;
        --no-pin) pin_run=0; shift ;;
        --build-bpm) build_bpm=1; shift ;;
        -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) die "unknown option '$1' (see --help)" ;;
    esac
done
[[ "$steps" =~ ^[1-9][0-9]*$ ]] || die "--steps: '$steps' is not a positive integer"
[[ "$threads" =~ ^[1-9][0-9]*(,[1-9][0-9]*)*$ ]] || die "--threads: '$threads' is not a list like 1,2"
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || die "--repeat: '$repeat' is not a positive integer"
[[ "$cases" =~ ^[abr]+$ ]] || die "--case: '$cases' is not made of the cases a, b and r (e.g. ab, r, abr)"

# --- LAMMPS ----------------------------------------------------------------
LMP_A="" lmp_version="" lmp_par=mpi
if [[ $cases == *[ab]* ]]; then  # cases a and b
    find_lmp() {
        local c
        for c in lmp lmp_serial lmp_mpi lmp_stable; do
            if command -v "$c" >/dev/null 2>&1; then command -v "$c"; return 0; fi
        done
        return 1
    }
    if [[ -n ${LMP:-} ]]; then  # given: cases a and b run it
        command -v "$LMP" >/dev/null 2>&1 || die "LMP=$LMP is not an executable"
    elif ! LMP=$(find_lmp); then
        if [[ $(id -u) -eq 0 ]]; then
            echo "compare_lammps.sh: LAMMPS not found, installing Debian's lammps package" >&2
            DEBIAN_FRONTEND=noninteractive apt-get update -q >&2
            DEBIAN_FRONTEND=noninteractive apt-get install -y -q lammps >&2
            LMP=$(find_lmp) || { echo "compare_lammps.sh: lammps installed but no lmp executable found" >&2; exit 1; }
        else
            echo "compare_lammps.sh: LAMMPS (lmp) not found; install it with:" >&2
            echo "  sudo apt-get install -y lammps" >&2
            exit 1
        fi
    fi
    lmp_help=$("$LMP" -h 2>/dev/null || true)
    lmp_version=$(printf '%s\n' "$lmp_help" | sed -n 's/^Large-scale Atomic[^-]* - //p' | head -1)
    [[ -n $lmp_version ]] || lmp_version="unknown version"
    # Installed packages: the lines between "Installed packages:" and the next blank line.
    lmp_pkgs=$(printf '%s\n' "$lmp_help" | sed -n '/^Installed packages:/,/^List of individual/p')
    for p in GRANULAR MOLECULE; do
        grep -qw "$p" <<<"$lmp_pkgs" || { echo "compare_lammps.sh: $LMP lacks the $p package" >&2; exit 1; }
    done
    if grep -qwE 'OPENMP|USER-OMP' <<<"$lmp_pkgs"; then lmp_par=omp; else lmp_par=mpi; fi
    if [[ $lmp_par == mpi ]]; then
        command -v mpirun >/dev/null 2>&1 || { echo "compare_lammps.sh: LAMMPS has no OPENMP package and mpirun is missing" >&2; exit 1; }
    fi
    LMP_A=$LMP
fi
mpi_flags=()
if command -v mpirun >/dev/null 2>&1 && mpirun --version 2>&1 | grep -q "Open MPI"; then
    [[ $(id -u) -eq 0 ]] && mpi_flags+=(--allow-run-as-root)
    mpi_flags+=(--oversubscribe)
fi

# --- LAMMPS with the BPM package (case r) ----------------------------------
bpm_dir=${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/clamfoam/lammps-bpm
# Debian 13 (trixie)'s source package; the pool keeps it while a suite uses
# it (if it is gone, build any LAMMPS with BPM and set LMP_BPM).
bpm_version=20250204+dfsg.1
bpm_sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
build_lmp_bpm() {
    local src=lammps_$bpm_version.orig.tar.xz url=http://deb.debian.org/debian/pool/main/l/lammps
    mkdir -p "$bpm_dir"
    echo "compare_lammps.sh: building LAMMPS $bpm_version with GRANULAR, MOLECULE and BPM in $bpm_dir (about 5 min on 2 cores)" >&2
    if [[ ! -f $bpm_dir/$src ]]; then
        curl -fsS -o "$bpm_dir/$src.part" "$url/$src" || die "cannot download $url/$src"
        mv "$bpm_dir/$src.part" "$bpm_dir/$src"
    fi
    echo "$bpm_sha256  $bpm_dir/$src" | sha256sum -c --quiet - >&2 \
        || die "$bpm_dir/$src: not the expected file (sha256); remove it to download it again"
    command -v cmake >/dev/null 2>&1 && command -v mpicxx >/dev/null 2>&1 \
        || die "building LAMMPS needs cmake and an MPI compiler (apt-get install cmake libopenmpi-dev)"
    rm -rf "$bpm_dir/src" "$bpm_dir/build"
    mkdir -p "$bpm_dir/src" "$bpm_dir/build"
    tar xJf "$bpm_dir/$src" -C "$bpm_dir/src" --strip-components 1
    (cd "$bpm_dir/build" \
        && cmake "$bpm_dir/src/cmake" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS=-march=native \
                 -DPKG_GRANULAR=on -DPKG_BPM=on -DPKG_MOLECULE=on \
                 -DBUILD_MPI=on -DBUILD_OMP=off -DBUILD_SHARED_LIBS=off \
        && make -j"$(nproc)") >"$bpm_dir/build.log" 2>&1 || die "the LAMMPS build failed: see $bpm_dir/build.log"
    cp "$bpm_dir/build/lmp" "$bpm_dir/lmp"
}
LMP_R=""
if [[ $cases == *r* ]]; then
    if [[ -n ${LMP_BPM:-} ]]; then
        LMP_R=$LMP_BPM
    elif [[ -x $bpm_dir/lmp ]]; then
        LMP_R=$bpm_dir/lmp
    elif [[ $build_bpm -eq 1 ]]; then
        build_lmp_bpm
        LMP_R=$bpm_dir/lmp
    else
        die "case r needs a LAMMPS with the BPM package (Debian 12's has none): set LMP_BPM=/path/to/lmp, or add --build-bpm to build one in $bpm_dir"
    fi
    lmp_r_help=$("$LMP_R" -h 2>/dev/null || true)
    sed -n '/^Installed packages:/,/^List of individual/p' <<<"$lmp_r_help" | grep -qw BPM \
        || die "$LMP_R lacks the BPM package"
    lmp_r_version=$(sed -n 's/^Large-scale Atomic[^-]* - //p' <<<"$lmp_r_help" | head -1)
    [[ -n $lmp_r_version ]] || lmp_r_version="unknown version"
    [[ $threads == 1 ]] || command -v mpirun >/dev/null 2>&1 || die "case r runs its LAMMPS ranks with mpirun, which is missing"
fi

# --- clamdem ---------------------------------------------------------------
CLAMFOAM_DIR=${CLAMFOAM_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
if [[ -n "${CLAMDEM:-}" ]]; then
    CLAMDEM_EXE="$CLAMDEM"
elif [[ -n "${CLAMFOAM_DIR:-}" && -x "$CLAMFOAM_DIR/build/dem/bin/clamdem" ]]; then
    CLAMDEM_EXE="$CLAMFOAM_DIR/build/dem/bin/clamdem"
elif command -v clamdem >/dev/null 2>&1; then
    CLAMDEM_EXE=$(command -v clamdem)
else
    echo "compare_lammps.sh: clamdem not found: set CLAMDEM=/path/to/clamdem, or CLAMFOAM_DIR (uses \$CLAMFOAM_DIR/build/dem/bin/clamdem), or put it on PATH" >&2
    exit 1
fi
[[ -x "$CLAMDEM_EXE" ]] || { echo "compare_lammps.sh: $CLAMDEM_EXE is not executable" >&2; exit 1; }

pin_cpus=0
if [[ $pin_run -eq 1 ]] && command -v taskset >/dev/null 2>&1; then pin_cpus=$(nproc); fi
pin=()

work=$(mktemp -d "${TMPDIR:-/tmp}/compare_lammps.XXXXXX")
if [[ $keep -eq 0 ]]; then trap 'rm -rf "$work"' EXIT; else echo "keeping $work" >&2; fi

# --- the LAMMPS input ------------------------------------------------------
write_input() {  # $1 = a|b|r, $2 = file
    local bonded=$1 f=$2 atom_style="sphere" box_extra=""
    [[ $bonded == b ]] && atom_style="hybrid sphere bond"
    [[ $bonded == r ]] && atom_style="bpm/sphere"
    [[ $bonded != a ]] && box_extra="bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 12"
    cat >"$f" <<EOF
# clamdem standard benchmark, case $bonded (generated by compare_lammps.sh)
units           si
atom_style      $atom_style
dimension       3
boundary        f f f
newton          on
comm_modify     vel yes
atom_modify     map array
lattice         sc 0.0009999 origin 0 0 0
region          box block -0.005 0.025 -0.005 0.025 -0.001 0.052 units box
create_box      1 box $box_extra
region          blk block -0.5 19.5 -0.5 19.5 -0.5 49.5 units lattice
create_atoms    1 region blk
displace_atoms  all move 0 0 0.00055 units box
set             type 1 diameter 0.001
set             type 1 density 2600
pair_style      granular
pair_coeff      * * hertz/material 3.8e9 0.22 0.28 tangential mindlin NULL 1.0 0.4 damping tsuji
neighbor        0.00005 bin
neigh_modify    delay 0 every 1 check yes
EOF
    if [[ $bonded == b ]]; then
        cat >>"$f" <<EOF
bond_style      harmonic
# K = S_n pi r^2 / 2 = 1.9e12 * pi * (5e-4)^2 / 2 (LAMMPS: E = K (r - r0)^2)
bond_coeff      1 7.46128e5 0.0009999
EOF
    elif [[ $bonded == r ]]; then
        cat >>"$f" <<EOF
# create_bonds needs 1-2 special weights of 0, and a BPM bond style with
# overlay/pair all weights 1: the bonds are made under a placeholder style.
bond_style      zero
bond_coeff      1
EOF
    fi
    if [[ $bonded != a ]]; then
        cat >>"$f" <<EOF
special_bonds   lj/coul 0.0 1.0 1.0
create_bonds    many all all 1 0.00099 0.00101
special_bonds   lj/coul 1.0 1.0 1.0
EOF
    fi
    if [[ $bonded == r ]]; then
        cat >>"$f" <<EOF
# k_r = k_s = S pi r^2, k_t = S_t J, k_b = S_n I (J = pi r^4/2, I = J/2),
# failure limits unused (break no), no damping. LAMMPS warns that the
# communication cutoff (1.05 mm) is below its bond-length estimate (1.55 mm):
# the bonds stay near 1 mm, and a bond partner out of reach stops the run.
bond_style      bpm/rotational overlay/pair yes break no smooth no
bond_coeff      1 1.4922565e6 1.4922565e6 0.18653206 0.093266032 1e30 1e30 1e30 1e30 0 0 0 0
EOF
    fi
    cat >>"$f" <<EOF
fix             floor all wall/gran granular hertz/material 3.8e9 0.22 0.28 tangential mindlin NULL 1.0 0.4 damping tsuji zplane 0.0 NULL
fix             grav all gravity 9.81 vector 0 0 -1
fix             integ all $([[ $bonded == r ]] && echo nve/bpm/sphere || echo nve/sphere)
velocity        all set 0 0 -5 units box
compute         zmin all reduce min z
thermo_style    custom step atoms ke c_zmin $([[ $bonded != a ]] && echo bonds)
thermo_modify   lost error
thermo          $(( steps > 10 ? steps / 4 : 1 ))
timestep        1e-7
run             $steps
EOF
}

run_lammps() {  # $1 case, $2 threads, $3 log
    local c=$1 n=$2 log=$3 inp="$work/in.$1"
    [[ -f $inp ]] || write_input "$c" "$inp"
    if [[ $c == r ]]; then  # the BPM build: MPI ranks
        if [[ $n -eq 1 ]]; then
            (cd "$work" && OMP_NUM_THREADS=1 "${pin[@]}" "$LMP_R" -in "$inp" -log none -echo none) >"$log" 2>&1
        else
            (cd "$work" && OMP_NUM_THREADS=1 mpirun "${mpi_flags[@]}" -np "$n" "$LMP_R" -in "$inp" -log none -echo none) >"$log" 2>&1
        fi
    elif [[ $lmp_par == omp ]]; then
        (cd "$work" && OMP_NUM_THREADS=$n "${pin[@]}" "$LMP" -sf omp -pk omp "$n" -in "$inp" -log none -echo none) >"$log" 2>&1
    elif [[ $n -eq 1 ]]; then  # one rank: as a serial user runs it, without mpirun
        (cd "$work" && OMP_NUM_THREADS=1 "${pin[@]}" "$LMP" -in "$inp" -log none -echo none) >"$log" 2>&1
    else
        (cd "$work" && OMP_NUM_THREADS=1 mpirun "${mpi_flags[@]}" -np "$n" "$LMP" -in "$inp" -log none -echo none) >"$log" 2>&1
    fi
}

median() {  # median of the arguments (mean of the middle two for an even count)
    printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END{if (NR % 2) print a[(NR+1)/2]; else printf "%.6g\n", (a[NR/2]+a[NR/2+1])/2}'
}

kv() {  # value of key $1 in the line $2
    sed -n "s/.*\\b$1=\\([^ ]*\\).*/\\1/p" <<<"$2"
}

echo "clamdem: $CLAMDEM_EXE"
[[ -n $LMP_A ]] && echo "lammps:  $LMP_A, $lmp_version, parallel: $([[ $lmp_par == omp ]] && echo "OPENMP package (-sf omp -pk omp N)" || echo "MPI ranks (mpirun -np N; one rank without mpirun), no OPENMP package")"
[[ -n $LMP_R ]] && echo "lammps (case r): $LMP_R, $lmp_r_version, MPI ranks"
echo "machine: $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
echo "steps:   $steps, $repeat run(s) per tool, alternating; medians and best"
echo "pinning: $([[ $pin_cpus -gt 1 ]] && echo "one-thread run r of both tools on CPU (r-1) mod $pin_cpus (taskset)" || echo "none")"
echo "date:    $(date -u '+%Y-%m-%d %H:%M UTC'), load average before: $(cut -d' ' -f1-3 /proc/loadavg)"

summary=()
IFS=',' read -r -a thread_list <<<"$threads"
for c in $(grep -o . <<<"$cases"); do
    for n in "${thread_list[@]}"; do
        echo
        echo "== case $c, $n thread(s)/rank(s)"
        cline="" clog="" loop="" llog="" lwall=""
        cwalls=() lwalls=()
        for ((r = 1; r <= repeat; ++r)); do
            # One thread: both tools of run r on the same CPU, the CPUs taken in
            # turn from run to run (see --no-pin).
            pin=() where=""
            if [[ $n -eq 1 && $pin_cpus -gt 1 ]]; then
                cpu=$(( (r - 1) % pin_cpus ))
                pin=(taskset -c "$cpu") where="  cpu $cpu"
            fi
            log="$work/clamdem.$c.$n.$r.log"
            cc=$c; [[ $c == r ]] && cc=b  # clamdem's bonded case
            if ! OMP_NUM_THREADS=$n "${pin[@]}" "$CLAMDEM_EXE" bench --case "$cc" --threads "$n" --steps "$steps" >"$log" 2>&1; then
                echo "compare_lammps.sh: clamdem bench failed:" >&2
                cat "$log" >&2
                exit 1
            fi
            l=$(grep "^case=$cc threads=$n " "$log" | tail -1)
            [[ -n $l ]] || { echo "compare_lammps.sh: no key=value line in clamdem's output:" >&2; cat "$log" >&2; exit 1; }
            cwalls+=("$(kv wall_s "$l")")
            if [[ -z $cline ]] || awk -v x="$(kv wall_s "$l")" -v y="$(kv wall_s "$cline")" 'BEGIN{exit !(x < y)}'; then
                cline=$l clog=$log
            fi
            log="$work/lammps.$c.$n.$r.log"
            if ! run_lammps "$c" "$n" "$log"; then
                echo "compare_lammps.sh: LAMMPS failed:" >&2
                tail -30 "$log" >&2
                exit 1
            fi
            l=$(grep -m1 "^Loop time of" "$log") || { echo "compare_lammps.sh: no 'Loop time' in LAMMPS output:" >&2; tail -30 "$log" >&2; exit 1; }
            # Loop time of X on N procs for S steps with A atoms
            read -r w p st at < <(sed -E 's/^Loop time of ([^ ]+) on ([0-9]+) procs for ([0-9]+) steps with ([0-9]+) atoms.*/\1 \2 \3 \4/' <<<"$l")
            lwalls+=("$w")
            [[ $repeat -gt 1 ]] && echo "  run $r: clamdem wall_s=${cwalls[-1]}  lammps loop time $w s  (load $(cut -d' ' -f1 /proc/loadavg))$where"
            if [[ -z $lwall ]] || awk -v x="$w" -v y="$lwall" 'BEGIN{exit !(x < y)}'; then
                loop=$l llog=$log lwall=$w lprocs=$p lsteps=$st latoms=$at
            fi
        done
        grep -E "stepping:|bonds:|sanity:" "$clog" | sed 's/^ */  clamdem /'
        cbest=$(kv wall_s "$cline")
        cmed=$(median "${cwalls[@]}")
        lmed=$(median "${lwalls[@]}")
        cps=$(awk -v a="$(kv particles "$cline")" -v s="$steps" -v t="$cmed" 'BEGIN{printf "%.3e", a*s/t}')
        cbps=""
        [[ $c != a ]] && cbps=$(awk -v b="$(kv bonds "$cline")" -v s="$steps" -v t="$cmed" 'BEGIN{printf "%.3e", b*s/t}')
        cwall=$cmed
        [[ $latoms -eq 20000 ]] || { echo "compare_lammps.sh: LAMMPS has $latoms atoms, not 20000" >&2; exit 1; }
        lbonds=0
        [[ $c != a ]] && lbonds=$(sed -n 's/^Added \([0-9]*\) bonds.*/\1/p' "$llog" | head -1)
        echo "  lammps  $loop"
        # Last thermo line (step atoms ke zmin [bonds]) as a sanity check.
        last=$(awk '/^ *Step /{t=1; next} /^Loop time/{t=0} t && $1 ~ /^[0-9]+$/ {l=$0} END{print l}' "$llog")
        echo "  lammps  last thermo (step atoms ke zmin$([[ $c != a ]] && echo " bonds")): $last"
        lps=$(awk -v a="$latoms" -v s="$lsteps" -v t="$lmed" 'BEGIN{printf "%.3e", a*s/t}')
        ratio=$(awk -v x="$lmed" -v y="$cmed" 'BEGIN{printf "%.3f", x/y}')
        ratio_best=$(awk -v x="$lwall" -v y="$cbest" 'BEGIN{printf "%.3f", x/y}')
        line="case=$c threads=$n steps=$steps repeat=$repeat clamdem_wall_s=$cwall clamdem_best_s=$cbest clamdem_particle_steps_per_s=$cps lammps_wall_s=$lmed lammps_best_s=$lwall lammps_procs=$lprocs lammps_parallel=$([[ $c == r ]] && echo mpi || echo $lmp_par) lammps_particle_steps_per_s=$lps"
        if [[ $c != a ]]; then
            lbps=$(awk -v b="$lbonds" -v s="$lsteps" -v t="$lmed" 'BEGIN{printf "%.3e", b*s/t}')
            line+=" clamdem_bond_updates_per_s=$cbps lammps_bonds=$lbonds lammps_bond_updates_per_s=$lbps"
        fi
        line+=" ratio=$ratio ratio_best=$ratio_best"
        summary+=("$line")
    done
done
echo
printf '%s\n' "${summary[@]}"
