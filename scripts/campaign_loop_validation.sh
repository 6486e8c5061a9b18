#!/usr/bin/env bash
# In-the-loop validation of the campaign's fitted models: each replaces the CFD plant in
# `slosh run` on held-out manoeuvres, open loop (the campaign's own bang-stop-bang) and under the
# PID with slosh compensation (a 0.5 rad slew about the manoeuvre's axis), and its attitude, body
# rate and wheel torque are compared with the CFD-in-the-loop run of the same case.
#
#   bash scripts/campaign_loop_validation.sh [campaign directory] [manoeuvre...]
#   (defaults: cases/spicesat-campaign, held-x held-z)
#
# Needs a finished campaign (its cases/<manoeuvre>/out and report/ with report.md and the model
# files). The plants are the four-coefficient EMM (four_coefficient_model.toml, also the PID's
# slosh compensation) and the model report.md recommends: narx (narx_model.csv), nonlinear_emm
# (nonlinear_emm_model.toml) or spring_mass (spring_mass_model.toml, the pendulum plant); a model
# whose file is missing, or that no plant implements, is skipped with a note. Generates, under
# <campaign>/loop/:
#   cases/<m>-pid-cfd                 the closed-loop CFD reference (one CFD run per manoeuvre)
#   cases/<m>-{open,pid}-<plant>      the models as plants, open and closed loop
# runs them as one resumable batch (a rebuilt slosh reruns them, the CFD references too), and
# writes <campaign>/report/models-in-the-loop.md: per case the largest attitude difference (angle
# of q_model^-1 q_cfd), rate difference |w_model - w_cfd| and wheel-torque difference
# |Gamma_rw,model - Gamma_rw,cfd| over the run, and the peak |Gamma_s| of both.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
slosh=${SLOSH:-$here/build/bin/slosh}
campaign=${1:-$here/cases/spicesat-campaign}
shift || true
manoeuvres=("$@")
[ ${#manoeuvres[@]} -gt 0 ] || manoeuvres=(held-x held-z)
loop=$campaign/loop
report=$campaign/report
mkdir -p "$loop/sweeps"

# The plant of a campaign model and its model file: "<plant.kind> <file>", empty if none.
plant_of_model() {
  case "$1" in
  four_coefficient) echo "emm four_coefficient_model.toml" ;;
  narx) echo "narx narx_model.csv" ;;
  nonlinear_emm) echo "nonlinear_emm nonlinear_emm_model.toml" ;;
  spring_mass) echo "pendulum spring_mass_model.toml" ;;
  esac
}
recommended=$(sed -n 's/^\*\*Recommended model:\*\* `\([a-z_]*\)`.*/\1/p' "$report/report.md" 2>/dev/null || true)
[ -n "$recommended" ] || echo "campaign_loop_validation: note: $report/report.md names no recommended model" >&2
[ -f "$report/four_coefficient_model.toml" ] || {
  echo "campaign_loop_validation: $report/four_coefficient_model.toml is missing (the PID's slosh compensation needs it)" >&2
  exit 2
}
plants=()
declare -A model_file
for model in four_coefficient $recommended; do
  read -r kind file <<<"$(plant_of_model "$model")" || true
  if [ -z "${kind:-}" ]; then
    echo "campaign_loop_validation: note: no plant implements the model '$model'; skipped" >&2
  elif [ -n "${model_file[$kind]:-}" ]; then
    continue # the recommended model is the four-coefficient EMM
  elif [ ! -f "$report/$file" ]; then
    echo "campaign_loop_validation: note: $report/$file is missing; the $model plant is skipped" >&2
  else
    plants+=("$kind")
    model_file[$kind]=$file
  fi
done
echo "campaign_loop_validation: plants ${plants[*]} (recommended model: ${recommended:-none})"

# The PID slew: 0.5 rad about the manoeuvre's first axis (x, y or z; xyz: all three), pole pair at
# 0.4 rad/s (k_p x 0.5 rad = 4.6e-3 N m for I = 0.058 kg m^2, below the wheels' 6e-3 N m).
target() {
  case "${1#*-}" in
  x) echo "[0.5, 0.0, 0.0]" ;;
  y) echo "[0.0, 0.5, 0.0]" ;;
  z) echo "[0.0, 0.0, 0.5]" ;;
  *) echo "[0.5, 0.5, 0.5]" ;;
  esac
}

cases=()
for m in "${manoeuvres[@]}"; do
  [ -f "$campaign/cases/$m/out/history.csv" ] || {
    echo "campaign_loop_validation: $campaign/cases/$m has no CFD run; run the campaign first" >&2
    exit 2
  }
  for controller in open pid; do
    for plant in cfd "${plants[@]}"; do
      [ "$controller/$plant" != open/cfd ] || continue # the campaign's own run
      name=$m-$controller-$plant
      sweep=$loop/sweeps/$name.toml
      {
        echo "base = \"../../cases/$m\""
        echo "output = \"../cases\""
        echo "name = \"$name\""
        echo "[parameters]"
        if [ "$plant" != cfd ]; then
          echo "\"plant.kind\" = [\"$plant\"]"
          echo "\"plant.model_file\" = [\"../../../report/${model_file[$plant]}\"]"
          echo "\"run.coupling_iterations\" = [1]"
        fi
        if [ "$controller" = pid ]; then
          echo "\"excitation.kind\" = [\"closed_loop\"]"
          echo "\"controller.kind\" = [\"pid_slosh_comp\"]"
          echo "\"controller.natural_frequency\" = [0.4]"
          echo "\"controller.emm_model_file\" = [\"../../../report/four_coefficient_model.toml\"]"
          echo "\"controller.target_attitude\" = [$(target "$m")]"
          echo "\"run.duration\" = [40.0]"
        fi
      } >"$sweep"
      "$slosh" sweep "$sweep" >/dev/null
      cases+=("$loop/cases/$name")
    done
  done
done
# A case that fails (a model that diverges in the loop) leaves no history; the table says so.
(cd "$loop" && "$slosh" batch "${cases[@]}" -j 1 --threads 1) || echo "campaign_loop_validation: note: some runs failed (batch-summary.md in $loop/cases)" >&2

# Largest differences between two histories on the same clock (columns: docs/coupling.md).
compare() {
  awk -F, 'FNR == 1 { next }
    NR == FNR { for (i = 2; i <= 5; ++i) q[FNR, i] = $i; for (i = 6; i <= 8; ++i) w[FNR, i] = $i
                for (i = 15; i <= 17; ++i) t[FNR, i] = $i
                g = sqrt($30 * $30 + $31 * $31 + $32 * $32); if (g > gr) gr = g; n = FNR; next }
    FNR <= n {
      d = 0; for (i = 2; i <= 5; ++i) d += q[FNR, i] * $i; if (d < 0) d = -d; if (d > 1) d = 1
      a = 2 * atan2(sqrt(1 - d * d), d); if (a > da) da = a
      s = 0; for (i = 6; i <= 8; ++i) s += (w[FNR, i] - $i) ^ 2; if (sqrt(s) > dw) dw = sqrt(s)
      s = 0; for (i = 15; i <= 17; ++i) s += (t[FNR, i] - $i) ^ 2; if (sqrt(s) > dt) dt = sqrt(s)
      g = sqrt($30 * $30 + $31 * $31 + $32 * $32); if (g > gm) gm = g }
    END { printf "| %.4g | %.3g | %.3g | %.3g | %.3g |", da * 180 / 3.141592653589793, dw, dt, gm, gr }' \
    "$1" "$2"
}

out=$report/models-in-the-loop.md.tmp
{
  echo "# In-the-loop validation: the fitted models as plants against the CFD"
  echo
  echo "Each model replaces the CFD plant in \`slosh run\` on the held-out manoeuvre (open: the"
  echo "campaign's bang-stop-bang; pid: a 0.5 rad slew by the PID with slosh compensation from the"
  echo "four-coefficient EMM) and is compared with the CFD-in-the-loop run of the same case"
  echo "(open: the campaign's run; pid: \`<manoeuvre>-pid-cfd\`). Differences are the largest over"
  echo "the run: attitude, the angle of q_model^-1 q_CFD; rate, |Omega_model - Omega_CFD|; wheel"
  echo "torque, |Gamma_rw,model - Gamma_rw,CFD|. Written by scripts/campaign_loop_validation.sh."
  echo
  echo "| manoeuvre | controller | plant | max attitude difference [deg] | max rate difference [rad/s] | max wheel-torque difference [N m] | peak \\|Gamma_s\\| model [N m] | peak \\|Gamma_s\\| CFD [N m] |"
  echo "|---|---|---|---|---|---|---|---|"
  for m in "${manoeuvres[@]}"; do
    for controller in open pid; do
      reference=$campaign/cases/$m/out/history.csv
      [ "$controller" = open ] || reference=$loop/cases/$m-pid-cfd/out/history.csv
      for plant in "${plants[@]}"; do
        run=$loop/cases/$m-$controller-$plant/out/history.csv
        if [ ! -f "$reference" ]; then
          echo "| $m | $controller | $plant | CFD reference failed: see its status in loop/cases | | | | |"
        elif [ ! -f "$run" ]; then
          echo "| $m | $controller | $plant | run failed: $(tr '\r' '\n' <"$loop/cases/$m-$controller-$plant/out/batch.log" 2>/dev/null | sed -n 's/^.*slosh: failed: //p' | tail -n 1 | tr '|' '/') | | | | |"
        else
          echo "| $m | $controller | $plant $(compare "$reference" "$run")"
        fi
      done
    done
  done
} >"$out"
mv "$out" "$report/models-in-the-loop.md"
echo "wrote $report/models-in-the-loop.md"
