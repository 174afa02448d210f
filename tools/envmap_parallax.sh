#!/usr/bin/env bash
# The parallax chart of an environment map: how wrong a captured cube map gets as its mirror
# moves away from the capture point, and as the mirror grows against the room.
#
# Usage: tools/envmap_parallax.sh [MAPRAY] [OUT_DIR]
#
# Each point is one `mapray compare scenes/envmap/mirror-room.toml --only envmaps.room
# --reference-spp 64` (its own traced reference, since the geometry changes) and reads the
# error on the mirror pixels from its report.json. Writes OUT_DIR/parallax.csv with the
# columns series, value, mirror_pixels, mirror_rmse, mirror_psnr_db:
#   offset  a ball of radius 0.3 moved `value` metres along +x from the capture point, fixed
#           at the room's centre (0, 1.1, 0);
#   radius  the ball at the capture point, of radius `value` (the room is 8 x 4 x 8 metres).
set -euo pipefail
mapray=${1:-build/mapray}
out=${2:-out/envmap-parallax}
scene=scenes/envmap/mirror-room.toml
mkdir -p "$out"
csv="$out/parallax.csv"
echo "series,value,mirror_pixels,mirror_rmse,mirror_psnr_db" > "$csv.partial"

point() {  # series value --set arguments...
  local series=$1 value=$2
  shift 2
  "$mapray" compare "$scene" --only envmaps.room --reference-spp 64 -o "$out/run" "$@" > /dev/null
  python3 -c 'import json, sys
m = json.load(open(sys.argv[1]))["mirrors"]
psnr = "" if m["psnr_db"] is None else "%.4f" % m["psnr_db"]  # none: no mirror pixels
print("%s,%s,%d,%.6g,%s" % (sys.argv[2], sys.argv[3], m["pixels"], m["rmse"], psnr))' \
    "$out/run/report.json" "$series" "$value" >> "$csv.partial"
}

for x in 0 0.1 0.25 0.5 1 2; do
  point offset "$x" --set 'envmaps.room.position=[0.0, 1.1, 0.0]' --set 'objects.ball.radius=0.3' \
    --set "objects.ball.transform={ translate = [$x, 1.1, 0.0] }" \
    --set "camera.look_at=[$x, 1.1, 0.0]" --set "camera.position=[$x, 1.1, 1.2]"
done
for r in 0.05 0.1 0.25 0.5 1; do
  d=$(python3 -c "print(3.0 * $r)")
  point radius "$r" --set "objects.ball.radius=$r" --set 'objects.ball.transform={ translate = [0.0, 1.1, 0.0] }' \
    --set "camera.position=[0.0, 1.1, $d]" --set 'camera.look_at=[0.0, 1.1, 0.0]'
done
mv "$csv.partial" "$csv"
cat "$csv"
