#!/usr/bin/env bash
# Light maps against per-point direct lighting (scenes/lightmap/): what each luxel size costs
# and errs, how much faster a light-mapped frame renders, and what a partial re-bake costs
# along the torch's swing against a full one, with the error of a stale map.
#
# Usage: tools/lightmap_measure.sh [MAPRAY] [OUT_DIR] [REPEATS]
#
# 1. `mapray sweep --only objects.room.lightmap --reference-row` over luxel sizes, for
#    quake-room.toml (a point and a spot light) and quake-room-area.toml (the lamp a rect light
#    of 16 rays): OUT_DIR/{point,area}-sweep/sweep.csv, time_s being build + render.
# 2. Render-only speed: REPEATS (default 5) runs of `mapray compare --only
#    objects.room.lightmap` per scene at the coarsest luxel size of the sweep whose PSNR is at
#    least 35 dB; the medians of the light-mapped render, its bake and the reference render.
# 3. The torch's swing (torch-swing.frames) with --rebake partial, full and none, each with
#    --frame-reference: OUT_DIR/swing-{partial,full,none}/frames.json; per frame the partial
#    bake's time over the full one's, and each mode's error.
set -euo pipefail
mapray=${1:-build/mapray}
out=${2:-out/lightmap}
repeats=${3:-5}
sizes=0.025,0.05,0.1,0.2,0.4,0.8,1.6
mkdir -p "$out"

for kind in point area; do
  scene=scenes/lightmap/quake-room.toml
  [[ $kind == area ]] && scene=scenes/lightmap/quake-room-area.toml
  "$mapray" sweep "$scene" --only objects.room.lightmap --reference-row --repeats "$repeats" \
    -o "$out/$kind-sweep" --vary "objects.room.lightmap.luxel_size=$sizes" -q
  coarsest=$(python3 - "$out/$kind-sweep/sweep.csv" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["objects.room.lightmap.luxel_size"] != "reference"]
ok = [r for r in rows if float(r["psnr_db"]) >= 35.0]
print(max(ok, key=lambda r: float(r["objects.room.lightmap.luxel_size"]))["objects.room.lightmap.luxel_size"] if ok else "")
PY
)
  echo "$kind: luxel size, time_s (build + render), memory bytes, rmse, psnr_db"
  python3 - "$out/$kind-sweep/sweep.csv" <<'PY'
import csv, sys
for r in csv.DictReader(open(sys.argv[1])):
    print(f'  {r["objects.room.lightmap.luxel_size"]:>9}  {float(r["time_s"]):.4f}  {r["memory_bytes"]:>9}  '
          f'{float(r["rmse"]):.5f}  {r["psnr_db"]}')
PY
  if [[ -z $coarsest ]]; then echo "$kind: no luxel size reaches 35 dB"; continue; fi
  for ((i = 0; i < repeats; ++i)); do
    "$mapray" compare "$scene" --only objects.room.lightmap -o "$out/$kind-speed/run$i" \
      --set "objects.room.lightmap.luxel_size=$coarsest" -q
  done
  python3 - "$out/$kind-speed" "$repeats" "$coarsest" "$kind" <<'PY'
import json, statistics, sys
runs = [json.load(open(f"{sys.argv[1]}/run{i}/report.json")) for i in range(int(sys.argv[2]))]
med = lambda key: statistics.median(r["time_s"][key] for r in runs)
a, bake, ref = med("approx"), med("approx_build"), med("reference")
print(f"{sys.argv[4]}: luxel size {sys.argv[3]}: light-mapped render {a:.4f} s (+ build {bake:.4f} s), "
      f"reference render {ref:.4f} s: {ref / a:.2f}x render only, {ref / (a + bake):.2f}x with the bake; "
      f"psnr {runs[0]['metrics']['psnr_db']:.2f} dB")
PY
done

for mode in partial full none; do
  "$mapray" render scenes/lightmap/quake-room.toml --frames scenes/lightmap/torch-swing.frames \
    --rebake "$mode" --frame-reference -o "$out/swing-$mode" -q
done
python3 - "$out" <<'PY'
import json, sys
load = lambda m: json.load(open(f"{sys.argv[1]}/swing-{m}/frames.json"))["frames"]
partial, full, none = load("partial"), load("full"), load("none")
key = "objects.room.lightmap"
print("frame  baked luxels (partial/all)  bake s partial  full  ratio  rmse partial  stale")
ratios = []
for p, f, n in zip(partial, full, none):
    lp, lf = p["lightmaps"][key], f["lightmaps"][key]
    ratio = lp["bake_s"] / lf["bake_s"]
    if p["frame"] > 0: ratios.append(ratio)
    print(f'{p["frame"]:5}  {lp["baked_luxels"]:>8}/{lp["luxels"]:<8}  {lp["bake_s"]:.4f}  {lf["bake_s"]:.4f}  '
          f'{ratio:.3f}  {p["rmse"]:.5f}  {n["rmse"]:.5f}')
print(f"partial re-bake over full re-bake, frames 1..: mean {sum(ratios) / len(ratios):.3f}, max {max(ratios):.3f}")
PY
