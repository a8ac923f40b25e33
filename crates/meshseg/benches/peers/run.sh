#!/usr/bin/env bash
# One-thread timing of meshseg against CGAL's SDF segmentation (issue 19).
#
# Usage (from the workspace root):
#   crates/meshseg/benches/peers/run.sh [-n RUNS] [--data DIR] [--meshes "ID ID ..."] [--cpu N]
#
#   -n RUNS        timed pairs per mesh (default 3), after one untimed warm-up run of each
#   --data DIR     Princeton Segmentation Benchmark data with off/ID.off and seg/ID/
#                  (default: ../shared/psb beside the workspace)
#   --meshes LIST  model ids, separated by spaces or commas (default: one model of every
#                  other category, see DEFAULT_MESHES)
#   --cpu N        the processor both commands are pinned to (default 0)
#
# What it does:
#   1. installs Debian's libcgal-dev and g++ when missing (apt-get; sudo only if not root);
#   2. builds cgal_sdf.cpp with g++ -O2 -DNDEBUG into TARGET/peers/cgal_sdf when missing or
#      older than the source (TARGET is $CARGO_TARGET_DIR, or target/ in the workspace);
#   3. cargo build --release -p meshseg-cli (TARGET/release/meshseg);
#   4. for every mesh times the whole commands
#        RAYON_NUM_THREADS=1 meshseg segment MESH -o OUT.seg      (A)
#        cgal_sdf MESH OUT.seg                                     (B)
#      both pinned to one processor (taskset), in pairs whose order alternates (A B, B A, ...);
#      the ratio B/A is taken pair by pair and the median of the ratios is reported;
#   5. scores both .seg files with meshseg eval against the human segmentations (mean Rand
#      Index error, lower is better);
#   6. prints a Markdown table and writes it to TARGET/peers/cgal.md.
#
# Times are wall-clock seconds of the whole process (start-up, reading and writing included),
# read with bash's EPOCHREALTIME; user + system CPU seconds are kept too and summarised under
# the table, since on a loaded machine they move less than wall time does.
set -euo pipefail

# Every other category of the benchmark's 19 (Human, Glasses, Ant, Octopus, Teddy, Plier,
# Bird, Bust, Bearing, Fourleg), its first model: a rule, not a choice of favourable meshes.
DEFAULT_MESHES="1 41 81 121 161 201 241 301 341 381"

script_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$script_dir/../../../.." && pwd)
target=${CARGO_TARGET_DIR:-$root/target}

runs=3
data="$root/../shared/psb"
meshes=$DEFAULT_MESHES
cpu=0

die() {
    echo "run.sh: $*" >&2
    exit 1
}

while [[ $# -gt 0 ]]; do
    case $1 in
        -n)
            [[ $# -ge 2 ]] || die "-n needs a number"
            runs=$2
            shift 2
            ;;
        --data)
            [[ $# -ge 2 ]] || die "--data needs a folder"
            data=$2
            shift 2
            ;;
        --meshes)
            [[ $# -ge 2 ]] || die "--meshes needs a list of ids"
            meshes=${2//,/ }
            shift 2
            ;;
        --cpu)
            [[ $# -ge 2 ]] || die "--cpu needs a processor number"
            cpu=$2
            shift 2
            ;;
        -h | --help)
            sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d' | sed 's/^# \{0,1\}//'
            exit 0
            ;;
        *)
            die "unknown argument: $1 (see --help)"
            ;;
    esac
done

[[ $runs =~ ^[1-9][0-9]*$ ]] || die "-n must be a positive whole number, not '$runs'"
[[ $cpu =~ ^[0-9]+$ ]] || die "--cpu must be a processor number, not '$cpu'"
[[ -d $data/off && -d $data/seg ]] || die "no off/ and seg/ under $data (give --data DIR)"
data=$(cd "$data" && pwd)
read -r -a mesh_ids <<<"$meshes"
[[ ${#mesh_ids[@]} -gt 0 ]] || die "no meshes given"
for id in "${mesh_ids[@]}"; do
    [[ $id =~ ^[0-9]+$ ]] || die "mesh ids are numbers, not '$id'"
    [[ -f $data/off/$id.off ]] || die "no mesh $data/off/$id.off"
    [[ -d $data/seg/$id ]] || die "no reference segmentations $data/seg/$id/"
done

# --- 1. system packages ------------------------------------------------------------------
missing=()
dpkg -s libcgal-dev >/dev/null 2>&1 || missing+=(libcgal-dev)
command -v g++ >/dev/null 2>&1 || missing+=(g++)
if [[ ${#missing[@]} -gt 0 ]]; then
    sudo_cmd=()
    if [[ $(id -u) -ne 0 ]]; then
        command -v sudo >/dev/null 2>&1 || die "not root and no sudo: install ${missing[*]} by hand"
        sudo_cmd=(sudo)
    fi
    echo "run.sh: installing ${missing[*]}" >&2
    if ! "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}"; then
        "${sudo_cmd[@]}" apt-get update
        "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}" ||
            die "apt-get install ${missing[*]} failed"
    fi
fi

# --- 2. the CGAL program -----------------------------------------------------------------
source_cpp="$script_dir/cgal_sdf.cpp"
cgal="$target/peers/cgal_sdf"
mkdir -p "$target/peers"
if [[ ! -x $cgal || $source_cpp -nt $cgal ]]; then
    echo "run.sh: building $cgal (about a minute)" >&2
    g++ -O2 -DNDEBUG -std=c++17 -o "$cgal" "$source_cpp" -lgmp -lmpfr
fi

# --- 3. meshseg --------------------------------------------------------------------------
(cd "$root" && cargo build --release --quiet -p meshseg-cli)
meshseg="$target/release/meshseg"
[[ -x $meshseg ]] || die "cargo build did not leave $meshseg"

# --- helpers -----------------------------------------------------------------------------
category() {
    local id=$1
    local names=(Human Cup Glasses Airplane Ant Chair Octopus Table Teddy Hand Plier Fish Bird
        Spring Armadillo Bust Mech Bearing Vase Fourleg)
    local k=$(((id - 1) / 20))
    if [[ $id -ge 1 && $k -lt ${#names[@]} ]]; then
        echo "${names[$k]}"
    else
        echo "?"
    fi
}

# Face count from an OFF header ("OFF" then "nv nf ne", or all on one line; # comments).
faces_of() {
    awk '
        { sub(/#.*/, "") }
        NF == 0 { next }
        !seen_off { seen_off = 1; if ($1 ~ /OFF$/) { $1 = ""; $0 = $0; if (NF == 0) next } }
        { print $2; exit }
    ' "$1"
}

# Median of numbers given as arguments.
median() {
    printf '%s\n' "$@" | sort -g | awk '
        { v[NR] = $1 }
        END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

# Geometric mean of positive numbers given as arguments.
geomean() {
    printf '%s\n' "$@" | awk '{ s += log($1) } END { printf "%.1f", exp(s / NR) }'
}

pin=()
if command -v taskset >/dev/null 2>&1; then
    pin=(taskset -c "$cpu")
else
    echo "run.sh: no taskset: the commands run unpinned" >&2
fi

# Runs a command pinned and single-threaded, its output to LOG; sets T_WALL and T_CPU (user
# + system) in seconds. A failing command stops the script with its log.
T_WALL=0
T_CPU=0
timed() {
    local log=$1
    shift
    local t0 t1 rc=0 user sys
    local TIMEFORMAT='%3U %3S'
    t0=$EPOCHREALTIME
    { time RAYON_NUM_THREADS=1 timeout 900 "${pin[@]}" "$@" >"$log" 2>&1; } 2>"$log.time" || rc=$?
    t1=$EPOCHREALTIME
    if [[ $rc -ne 0 ]]; then
        cat "$log" >&2
        die "exit $rc from: $*"
    fi
    read -r user sys <"$log.time"
    T_WALL=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.4f", b - a }')
    T_CPU=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.3f", u + s }')
}

# Mean Rand Index error of SEG against the human segmentations of ID.
rand_index() {
    local mesh=$1 seg=$2 id=$3 json
    json=$("$meshseg" eval "$mesh" "$seg" "$data/seg/$id/" --json) || die "meshseg eval failed on $seg"
    printf '%s' "$json" | tr -d '\n' | grep -oE '"mean": *\{[^}]*\}' |
        grep -oE '"ri": *[-0-9.eE+]+' | sed -E 's/"ri": *//' | awk '{ printf "%.4f", $1 }'
}

# --- 4.-5. measure -----------------------------------------------------------------------
out="$target/peers/out"
mkdir -p "$out"
revision=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
if [[ -n $(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null) ]]; then
    revision="$revision (with uncommitted changes)"
fi
load_before=$(uptime | sed 's/.*load average: //')
started=$(date -u '+%Y-%m-%d %H:%M UTC')

rows=()
ratios=()
cpu_ratios=()
for id in "${mesh_ids[@]}"; do
    mesh="$data/off/$id.off"
    seg_m="$out/$id.meshseg.seg"
    seg_c="$out/$id.cgal.seg"
    a=("$meshseg" segment "$mesh" -o "$seg_m")
    b=("$cgal" "$mesh" "$seg_c")
    echo "run.sh: mesh $id ($(category "$id"), $(faces_of "$mesh") faces): warm-up" >&2
    timed "$out/$id.meshseg.log" "${a[@]}"
    timed "$out/$id.cgal.log" "${b[@]}"
    wall_a=() wall_b=() pair=() pair_cpu=()
    for ((i = 1; i <= runs; i++)); do
        if ((i % 2)); then
            timed "$out/$id.meshseg.log" "${a[@]}"
            wa=$T_WALL ca=$T_CPU
            timed "$out/$id.cgal.log" "${b[@]}"
            wb=$T_WALL cb=$T_CPU
        else
            timed "$out/$id.cgal.log" "${b[@]}"
            wb=$T_WALL cb=$T_CPU
            timed "$out/$id.meshseg.log" "${a[@]}"
            wa=$T_WALL ca=$T_CPU
        fi
        echo "run.sh:   pair $i: meshseg $wa s ($ca s cpu), CGAL $wb s ($cb s cpu)" >&2
        wall_a+=("$wa")
        wall_b+=("$wb")
        pair+=("$(awk -v a="$wa" -v b="$wb" 'BEGIN { print b / a }')")
        pair_cpu+=("$(awk -v a="$ca" -v b="$cb" 'BEGIN { print b / (a > 0.001 ? a : 0.001) }')")
    done
    ma=$(median "${wall_a[@]}")
    mb=$(median "${wall_b[@]}")
    r=$(median "${pair[@]}")
    rc=$(median "${pair_cpu[@]}")
    ratios+=("$r")
    cpu_ratios+=("$rc")
    ri_m=$(rand_index "$mesh" "$seg_m" "$id")
    ri_c=$(rand_index "$mesh" "$seg_c" "$id")
    rows+=("$(printf '| %s | %s | %s | %.3f | %.2f | %.1f | %s | %s |' \
        "$id" "$(category "$id")" "$(faces_of "$mesh")" "$ma" "$mb" "$r" "$ri_m" "$ri_c")")
done
load_after=$(uptime | sed 's/.*load average: //')

# --- 6. report ---------------------------------------------------------------------------
report="$target/peers/cgal.md"
{
    echo "Revision $revision, $started, $(nproc) processors, pinned to processor $cpu;"
    echo "$runs timed pairs per mesh after one warm-up run of each; load average before:"
    echo "$load_before, after: $load_after."
    echo
    echo "| mesh | category | faces | meshseg s | CGAL s | CGAL/meshseg | RI meshseg | RI CGAL |"
    echo "|---:|---|---:|---:|---:|---:|---:|---:|"
    printf '%s\n' "${rows[@]}"
    echo
    echo "Seconds are medians of whole-process wall time; the ratio is the median of the pairs'"
    echo "ratios. Geometric mean of the ratios: **$(geomean "${ratios[@]}")×** (wall time);"
    echo "$(geomean "${cpu_ratios[@]}")× on user + system CPU seconds. RI is the mean Rand Index"
    echo "error against the human segmentations (lower is better)."
} | tee "$report"
echo "run.sh: wrote $report" >&2
