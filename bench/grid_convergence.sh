#!/usr/bin/env bash
# Grid convergence of the CFD slosh loads: the SPICEsat x bang-stop-bang (cases/spicesat-x) moved
# to t = 0 and cut to DURATION seconds, coupled, on each cell size given, then the table of
# grid_convergence_table (peak loads after 5 s, successive relative RMS differences below 2 Hz,
# observed order, noise ratios, wall time). A grid already run (its out/summary.json exists) is not
# run again, so an interrupted study resumes. docs/grid_convergence.md holds the measured table.
#
#   bench/grid_convergence.sh [--duration S] [--threads N] STUDY_DIR CELL_SIZE_MM...
#   bench/grid_convergence.sh /tmp/grid 6 4.5 3 2.25
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
slosh="${SLOSH:-$root/build/bin/slosh}"
table="${GRID_TABLE:-$root/build/bench/grid_convergence_table}"
duration=40
threads=2
while [[ $# -gt 0 && "$1" == --* ]]; do
  case "$1" in
  --duration) duration="$2"; shift 2 ;;
  --threads) threads="$2"; shift 2 ;;
  *) echo "grid_convergence.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
if [[ $# -lt 2 ]]; then
  echo "usage: grid_convergence.sh [--duration S] [--threads N] STUDY_DIR CELL_SIZE_MM..." >&2
  exit 2
fi
study="$1"
shift
mkdir -p "$study"
histories=()
for mm in "$@"; do
  case_dir="$study/h$mm"
  histories+=("$mm=$case_dir/out/history.csv")
  if [[ -f "$case_dir/out/summary.json" ]]; then
    echo "h = $mm mm: done before, kept"
    continue
  fi
  mkdir -p "$case_dir"
  cell_size=$(awk -v mm="$mm" 'BEGIN { printf "%.6g", mm / 1000 }')
  # The reference case with the manoeuvre at t = 0, the cell size, the duration; no VTK output.
  sed -e "s/^cell_size = .*/cell_size = $cell_size/" \
    -e "s/^start = .*/start = 0.0/" \
    -e "s/^duration = .*/duration = $duration/" \
    -e "/^vtk_interval = /d" \
    "$root/cases/spicesat-x/case.toml" >"$case_dir/case.toml"
  echo "h = $mm mm: running $duration s ($threads threads)"
  if [[ -f "$case_dir/out/checkpoint.txt" ]]; then
    OMP_NUM_THREADS="$threads" "$slosh" run "$case_dir" --quiet --restart
  else
    OMP_NUM_THREADS="$threads" "$slosh" run "$case_dir" --quiet
  fi
done
"$table" "${histories[@]}"
