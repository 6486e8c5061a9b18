#!/usr/bin/env bash
# The main job end to end on a short case (about a minute on 2 cores after the build): CFD in the
# loop on the SPICEsat x slew (cases/spicesat-x-6mm: 6 mm cells, 40 s), the four-coefficient EMM
# fitted to its slosh torque, the load spectrum, and the HTML report with pictures of the liquid.
set -euo pipefail
cd "$(dirname "$0")/.."
case_dir=cases/spicesat-x-6mm
out="$case_dir/out"
build/bin/slosh run "$case_dir"
build/bin/slosh identify --model four_coefficient --train "$out/history.csv" -o "$out/identify"
build/bin/slosh spectrum "$out/history.csv" --from 3 -o "$out/spectrum.svg"
build/bin/slosh report "$case_dir"
echo "report: $out/report.html"
