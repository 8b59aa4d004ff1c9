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
# usage: compare_lammps.sh [--steps N] [--threads LIST] [--case a|b|ab] [--quick]
#                          [--repeat R] [--keep] [--no-pin]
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
        -h|--help) sed -n '2,52p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        *) die "unknown option '$1' (see --help)" ;;
    esac
done
[[ "$steps" =~ ^[1-9][0-9]*$ ]] || die "--steps: '$steps' is not a positive integer"
[[ "$threads" =~ ^[1-9][0-9]*(,[1-9][0-9]*)*$ ]] || die "--threads: '$threads' is not a list like 1,2"
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || die "--repeat: '$repeat' is not a positive integer"
case "$cases" in a|b|ab|ba) ;; *) die "--case: '$cases' is not one of a, b, ab" ;; esac

# --- LAMMPS ----------------------------------------------------------------
find_lmp() {
    local c
    for c in lmp lmp_serial lmp_mpi lmp_stable; do
        if command -v "$c" >/dev/null 2>&1; then command -v "$c"; return 0; fi
    done
    return 1
}
if ! LMP=$(find_lmp); then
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
mpi_flags=()
if [[ $lmp_par == mpi ]]; then
    command -v mpirun >/dev/null 2>&1 || { echo "compare_lammps.sh: LAMMPS has no OPENMP package and mpirun is missing" >&2; exit 1; }
    if mpirun --version 2>&1 | grep -q "Open MPI"; then
        [[ $(id -u) -eq 0 ]] && mpi_flags+=(--allow-run-as-root)
        mpi_flags+=(--oversubscribe)
    fi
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
write_input() {  # $1 = a|b, $2 = file
    local bonded=$1 f=$2 atom_style="sphere" box_extra=""
    if [[ $bonded == b ]]; then
        atom_style="hybrid sphere bond"
        box_extra="bond/types 1 extra/bond/per/atom 6 extra/special/per/atom 12"
    fi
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
special_bonds   lj/coul 0.0 1.0 1.0
create_bonds    many all all 1 0.00099 0.00101
special_bonds   lj/coul 1.0 1.0 1.0
EOF
    fi
    cat >>"$f" <<EOF
fix             floor all wall/gran granular hertz/material 3.8e9 0.22 0.28 tangential mindlin NULL 1.0 0.4 damping tsuji zplane 0.0 NULL
fix             grav all gravity 9.81 vector 0 0 -1
fix             integ all nve/sphere
velocity        all set 0 0 -5 units box
compute         zmin all reduce min z
thermo_style    custom step atoms ke c_zmin $([[ $bonded == b ]] && echo bonds)
thermo_modify   lost error
thermo          $(( steps > 10 ? steps / 4 : 1 ))
timestep        1e-7
run             $steps
EOF
}

run_lammps() {  # $1 case, $2 threads, $3 log
    local c=$1 n=$2 log=$3 inp="$work/in.$1"
    [[ -f $inp ]] || write_input "$c" "$inp"
    if [[ $lmp_par == omp ]]; then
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
echo "lammps:  $LMP, $lmp_version, parallel: $([[ $lmp_par == omp ]] && echo "OPENMP package (-sf omp -pk omp N)" || echo "MPI ranks (mpirun -np N; one rank without mpirun), no OPENMP package")"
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
            if ! OMP_NUM_THREADS=$n "${pin[@]}" "$CLAMDEM_EXE" bench --case "$c" --threads "$n" --steps "$steps" >"$log" 2>&1; then
                echo "compare_lammps.sh: clamdem bench failed:" >&2
                cat "$log" >&2
                exit 1
            fi
            l=$(grep "^case=$c threads=$n " "$log" | tail -1)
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
        [[ $c == b ]] && cbps=$(awk -v b="$(kv bonds "$cline")" -v s="$steps" -v t="$cmed" 'BEGIN{printf "%.3e", b*s/t}')
        cwall=$cmed
        [[ $latoms -eq 20000 ]] || { echo "compare_lammps.sh: LAMMPS has $latoms atoms, not 20000" >&2; exit 1; }
        lbonds=0
        [[ $c == b ]] && lbonds=$(sed -n 's/^Added \([0-9]*\) bonds.*/\1/p' "$llog" | head -1)
        echo "  lammps  $loop"
        # Last thermo line (step atoms ke zmin [bonds]) as a sanity check.
        last=$(awk '/^ *Step /{t=1; next} /^Loop time/{t=0} t && $1 ~ /^[0-9]+$/ {l=$0} END{print l}' "$llog")
        echo "  lammps  last thermo (step atoms ke zmin$([[ $c == b ]] && echo " bonds")): $last"
        lps=$(awk -v a="$latoms" -v s="$lsteps" -v t="$lmed" 'BEGIN{printf "%.3e", a*s/t}')
        ratio=$(awk -v x="$lmed" -v y="$cmed" 'BEGIN{printf "%.3f", x/y}')
        ratio_best=$(awk -v x="$lwall" -v y="$cbest" 'BEGIN{printf "%.3f", x/y}')
        line="case=$c threads=$n steps=$steps repeat=$repeat clamdem_wall_s=$cwall clamdem_best_s=$cbest clamdem_particle_steps_per_s=$cps lammps_wall_s=$lmed lammps_best_s=$lwall lammps_procs=$lprocs lammps_parallel=$lmp_par lammps_particle_steps_per_s=$lps"
        if [[ $c == b ]]; then
            lbps=$(awk -v b="$lbonds" -v s="$lsteps" -v t="$lmed" 'BEGIN{printf "%.3e", b*s/t}')
            line+=" clamdem_bond_updates_per_s=$cbps lammps_bonds=$lbonds lammps_bond_updates_per_s=$lbps"
        fi
        line+=" ratio=$ratio ratio_best=$ratio_best"
        summary+=("$line")
    done
done
echo
printf '%s\n' "${summary[@]}"
