#!/usr/bin/env bash
# The speed of looking mirror reflections up in an environment map against tracing them, as the
# mirrors cover more of the frame: scenes/envmap/mirror-balls.toml (max_depth = 4, a ceiling
# panel of 16 shadow rays) at 800 x 600, its camera zoomed onto the balls step by step.
#
# Usage: tools/envmap_speed.sh [MAPRAY] [OUT_DIR] [REPEATS]
#
# Each point is REPEATS (default 3) runs of `mapray compare scenes/envmap/mirror-balls.toml
# --only envmaps.room` (the env-mapped frame and its traced reference on the same samples, one
# process, one after the other) and keeps the median of each time. Writes OUT_DIR/speed.csv
# with the columns fov_deg, mirror_fraction (mirror pixels over all pixels), envmap_render_s,
# capture_s (the map's capture, before the frame), traced_render_s, speedup (traced over
# env-mapped render), speedup_with_capture (traced over env-mapped render plus capture),
# mirror_rmse.
set -euo pipefail
mapray=${1:-build/mapray}
out=${2:-out/envmap-speed}
repeats=${3:-3}
scene=scenes/envmap/mirror-balls.toml
mkdir -p "$out"
csv="$out/speed.csv"
echo "fov_deg,mirror_fraction,envmap_render_s,capture_s,traced_render_s,speedup,speedup_with_capture,mirror_rmse" \
  > "$csv.partial"

for fov in 45 38 32 26 20; do
  reports=()
  for ((i = 0; i < repeats; ++i)); do
    "$mapray" compare "$scene" --only envmaps.room -o "$out/run$i" \
      --set 'render.resolution=[800, 600]' --set "camera.fov=$fov" > /dev/null
    reports+=("$out/run$i/report.json")
  done
  python3 - "$fov" "${reports[@]}" >> "$csv.partial" <<'PYTHON'
import json, statistics, sys
reports = [json.load(open(path)) for path in sys.argv[2:]]
median = lambda values: statistics.median(values)
first = reports[0]
mirrors = first["mirrors"]["pixels"] / (first["width"] * first["height"])
envmap = median([r["time_s"]["approx"] for r in reports])
capture = median([r["approximations"]["envmaps.room"]["figures"]["build_s"] for r in reports])
traced = median([r["time_s"]["reference"] for r in reports])
print("%s,%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,%.5g" % (sys.argv[1], mirrors, envmap, capture, traced,
      traced / envmap, traced / (envmap + capture), first["mirrors"]["rmse"]))
PYTHON
done
mv "$csv.partial" "$csv"
cat "$csv"
