#!/usr/bin/env bash
# The cost of going through Slurm: one sweep run twice on this machine's cores, once in one
# process (`mapray sweep`, every core per render) and once through a local one-node Slurm
# (tools/slurm-local.sh; `--slurm`, a task per unit on one core each, then the merge job), timed
# wall clock from start to sweep.csv. Prints both times, their ratio, and whether the two CSVs
# agree less their time columns.
#
# Usage: tools/slurm_sweep_speed.sh [MAPRAY [OUT [SWEEP OPTIONS...]]]
#   defaults: build/mapray, out/slurm-speed; SWEEP OPTIONS are added to both sweeps, e.g.
#   --set 'render.resolution=[1280,960]' --set render.spp=4 for configurations 16x as costly.
#   UNITS_PER_TASK=P packs P units into each task (sweep --units-per-task).
# Needs root (slurmd) and the Debian packages slurm-wlm and munge.
set -euo pipefail

source_dir=$(cd "$(dirname "$0")/.." && pwd)
mapray=$(realpath "${1:-$source_dir/build/mapray}")
out=$(realpath -m "${2:-out/slurm-speed}")
shift $(($# < 2 ? $# : 2))
state=$out/cluster
# OUT is emptied: refuse a folder this script did not make.
if [ -e "$out" ] && [ ! -e "$out/.slurm-sweep-speed" ]; then
  echo "slurm_sweep_speed: $out exists and is not this script's; give another OUT" >&2
  exit 2
fi
rm -rf "$out"
mkdir -p "$out"
touch "$out/.slurm-sweep-speed"
trap '"$source_dir/tools/slurm-local.sh" stop "$state" > /dev/null 2>&1 || true' EXIT
eval "$("$source_dir/tools/slurm-local.sh" start "$state")"

# 16 configurations of the shadow-bias scene at its own 640x480.
args=(sweep "$source_dir/scenes/shadows/bias.toml" --reference-spp 1
      --vary lights.key.shadow.constant_bias=0,0.001,0.003,0.01,0.03,0.1,0.3,1
      --vary lights.key.shadow.resolution=512,2048 "$@")

start=$(date +%s.%N)
"$mapray" "${args[@]}" -o "$out/one" -q
one=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')

start=$(date +%s.%N)
"$mapray" "${args[@]}" -o "$out/slurm" --slurm --cpus-per-task 1 \
  --units-per-task "${UNITS_PER_TASK:-1}" > "$out/submit.txt"
merge=$(sed -n 's/.*merge job \([0-9]*\) -> .*/\1/p' "$out/submit.txt")
while :; do
  state_now=$(scontrol show job "$merge" -o | grep -o 'JobState=[A-Z_]*' | cut -d= -f2)
  case $state_now in
    COMPLETED) break ;;
    FAILED | CANCELLED | TIMEOUT | NODE_FAIL) echo "merge job $merge ended $state_now" >&2; exit 1 ;;
  esac
  sleep 0.2
done
slurm=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')

untimed() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) timed[i] = ($i ~ /(_s|_ns_per_query|speedup)$/) }
           { out = ""; for (i = 1; i <= NF; ++i) if (!timed[i]) out = out $i ","; print out }' "$1"
}
same=no
diff -q <(untimed "$out/one/sweep.csv") <(untimed "$out/slurm/sweep.csv") > /dev/null && same=yes
units=$(($(wc -l < "$out/slurm/sweep.csv")))
tasks=$(((units + ${UNITS_PER_TASK:-1} - 1) / ${UNITS_PER_TASK:-1}))
printf 'one process: %.2f s\nslurm:       %.2f s (%d units in %d tasks, then the merge)\nratio:       %.3f\n' \
  "$one" "$slurm" "$units" "$tasks" "$(awk -v a="$one" -v b="$slurm" 'BEGIN { print b / a }')"
echo "csv equal less time columns: $same"
