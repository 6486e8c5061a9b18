#!/usr/bin/env bash
# Wall time of the SPICEsat reference manoeuvre, the benchmark of the CFD plant as a user runs it:
# cases/spicesat-x with the bang-stop-bang moved to t = 0 and cut to DURATION seconds, coupled,
# and the same motion imposed (excitation.kind = "prescribed_rate" with the body rate of the
# coupled run as its table), on each cell size given, for each build given. A build is a source
# tree with its own build/bin/slosh; its own cases/spicesat-x is used, so each build runs the case
# as it ships it (its coupling_iterations, its tiny-cell threshold). The builds run alternately,
# row by row, so that a change in the machine's load falls on both. A run already done (its
# out/summary.json exists) is kept, so an interrupted benchmark resumes.
#
#   bench/spicesat_manoeuvre_bench.sh [--duration S] [--threads N] STUDY_DIR LABEL=TREE... -- MM...
#   bench/spicesat_manoeuvre_bench.sh /tmp/speed new=. old=/tmp/sloshkit-31c5619 -- 6 3
#
# Prints one markdown row per build, grid and mode: wall time, flow steps, peak |F_s| and
# |Gamma_s| after 5 s (from the history), volume error and angular-momentum drift at the end.
set -euo pipefail
duration=40
threads=2
while [[ $# -gt 0 && "$1" == --* && "$1" != -- ]]; do
  case "$1" in
  --duration) duration="$2"; shift 2 ;;
  --threads) threads="$2"; shift 2 ;;
  *) echo "spicesat_manoeuvre_bench.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
if [[ $# -lt 4 ]]; then
  echo "usage: spicesat_manoeuvre_bench.sh [--duration S] [--threads N] STUDY_DIR LABEL=TREE... -- MM..." >&2
  exit 2
fi
study="$1"
shift
builds=()
while [[ $# -gt 0 && "$1" != -- ]]; do
  [[ "$1" == *=* ]] || { echo "spicesat_manoeuvre_bench.sh: a build is LABEL=TREE, got $1" >&2; exit 2; }
  builds+=("$1")
  shift
done
[[ $# -gt 1 && "$1" == -- ]] || { echo "spicesat_manoeuvre_bench.sh: cell sizes [mm] after --" >&2; exit 2; }
shift
grids=("$@")
for build in "${builds[@]}"; do
  tree="${build#*=}"
  [[ -x "$tree/build/bin/slosh" && -f "$tree/cases/spicesat-x/case.toml" ]] ||
    { echo "spicesat_manoeuvre_bench.sh: $tree has no build/bin/slosh or cases/spicesat-x" >&2; exit 2; }
done
mkdir -p "$study"

# run LABEL TREE MM MODE: one run, skipped if done.
run() {
  local label="$1" tree="$2" mm="$3" mode="$4"
  local dir="$study/$label-$mm-$mode"
  [[ -f "$dir/out/summary.json" ]] && return 0
  mkdir -p "$dir"
  local cell_size
  cell_size=$(awk -v mm="$mm" 'BEGIN { printf "%.6g", mm / 1000 }')
  sed -e "s/^cell_size = .*/cell_size = $cell_size/" -e "s/^start = .*/start = 0.0/" \
    -e "s/^duration = .*/duration = $duration/" -e "/^vtk_interval = /d" \
    "$tree/cases/spicesat-x/case.toml" >"$dir/case.toml"
  if [[ "$mode" == prescribed ]]; then
    # The body rate of the coupled run, imposed: same motion, no rigid-body dynamics.
    python3 - "$study/$label-$mm-coupled/out/history.csv" "$dir/rate.csv" <<'EOF'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
head = [h.split(' [')[0] for h in rows[0]]
cols = [head.index(n) for n in ('time', 'omega_x', 'omega_y', 'omega_z')]
with open(sys.argv[2], 'w') as out:
    out.write('time [s],omega_x [rad/s],omega_y [rad/s],omega_z [rad/s]\n')
    for r in rows[1:]:
        out.write(','.join(r[c] for c in cols) + '\n')
EOF
    python3 - "$dir/case.toml" <<'EOF'
import re, sys
text = open(sys.argv[1]).read()
section = re.search(r'^\[excitation\][^\[]*', text, re.M)
text = text[:section.start()] + '[excitation]\nkind = "prescribed_rate"\ntable_file = "rate.csv"\n\n' + text[section.end():]
open(sys.argv[1], 'w').write(text)
EOF
  fi
  echo "$label, $mm mm, $mode: running $duration s ($threads threads)" >&2
  OMP_NUM_THREADS="$threads" "$tree/build/bin/slosh" run "$dir" --quiet >"$dir/log.txt"
}

for mm in "${grids[@]}"; do
  for mode in coupled prescribed; do
    for build in "${builds[@]}"; do
      run "${build%%=*}" "${build#*=}" "$mm" "$mode"
    done
  done
done

echo "| build | h [mm] | run | wall [s] | flow steps | peak abs F_s after 5 s [N] | peak abs Gamma_s [N m] | volume error | angular-momentum drift |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for mm in "${grids[@]}"; do
  for mode in coupled prescribed; do
    for build in "${builds[@]}"; do
      python3 - "$study/${build%%=*}-$mm-$mode" "${build%%=*}" "$mm" "$mode" <<'EOF'
import csv, json, math, sys
d, label, mm, mode = sys.argv[1:]
s = json.load(open(d + '/out/summary.json'))
rows = list(csv.reader(open(d + '/out/history.csv')))
head = [h.split(' [')[0] for h in rows[0]]
col = {n: head.index(n) for n in head}
def peak(prefix):
    return max(math.sqrt(sum(float(r[col[prefix + a]]) ** 2 for a in 'xyz'))
               for r in rows[1:] if float(r[col['time']]) >= 5.0)
# Builds before the flow-step statistics in summary.json report the coupling steps only.
steps = s.get('flow_solver', {}).get('steps', '-')
volume = float(rows[-1][col['volume_error']])
# With the motion imposed the body's angular momentum is not conserved: no drift to report.
drift = s['angular_momentum_drift_relative'] if mode == 'coupled' else float('nan')
print(f"| {label} | {mm} | {mode} | {s['wall_time_s']:.0f} | {steps} | {peak('force_s_'):.4e} | "
      f"{peak('gamma_s_'):.4e} | {volume:.1e} | {'-' if math.isnan(drift) else f'{drift:.1e}'} |")
EOF
    done
  done
done
