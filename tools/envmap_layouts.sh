#!/usr/bin/env bash
# Where each environment-map layout fails, without parallax: scenes/envmap/sky-ball.toml's
# ball under the lat-long pattern direction_checker_1024.png (edges near every direction, from
# tools/make_assets.py) instead of its sky, reflecting a map captured at its centre (the
# pattern resampled into the layout: the scene holds nothing else), against its reflection
# traced into the same pattern, on the same samples. The camera is turned so that the ball's centre reflects each layout's weak
# direction: from +z (front) the centre reflects +z, where the sphere map is finest; from -z
# (back) it reflects -z, the sphere map's singular rim; from +y (top) the lat-long map's pole;
# from a cube corner (corner) the point where three cube faces and their seams meet.
#
# Usage: tools/envmap_layouts.sh [MAPRAY] [OUT_DIR]
#
# Maps of about 25 000 texels each: cube 64 (6 x 64 x 64), lat-long 112 (224 x 112), sphere
# 176 (its disc). Each point is one `mapray compare --only envmaps.probe`, measured on the
# mirror pixels of the whole ball and of the 40 x 40 pixels at its centre (--region).
# Writes OUT_DIR/layouts.csv: layout, view, mirror_rmse, centre_rmse.
set -euo pipefail
mapray=${1:-build/mapray}
out=${2:-out/envmap-layouts}
scene=scenes/envmap/sky-ball.toml
mkdir -p "$out"
csv="$out/layouts.csv"
echo "layout,view,mirror_rmse,centre_rmse" > "$csv.partial"

rmse() {  # report.json -> the mirror RMSE
  python3 -c 'import json, sys; print("%.6g" % json.load(open(sys.argv[1]))["mirrors"]["rmse"])' "$1"
}

point() {  # layout resolution view camera-position
  local layout=$1 resolution=$2 view=$3 position=$4 whole centre
  local args=(--only envmaps.probe --set 'envmaps.sky.file="../assets/direction_checker_1024.png"'
    --set "envmaps.probe={ layout = \"$layout\", resolution = $resolution }"
    --set 'materials.chrome.reflection={ method = "envmap", map = "probe" }'
    --set "camera.position=$position" --set 'camera.look_at=[0, 0, 0]')
  [ "$view" = top ] && args+=(--set 'camera.up=[0, 0, -1]')
  "$mapray" compare "$scene" "${args[@]}" -o "$out/run" > /dev/null
  whole=$(rmse "$out/run/report.json")
  "$mapray" compare "$scene" "${args[@]}" --region 180,130,220,170 -o "$out/run" > /dev/null
  centre=$(rmse "$out/run/report.json")
  echo "$layout,$view,$whole,$centre" >> "$csv.partial"
}

for map in cube:64 latlong:112 sphere:176; do
  layout=${map%%:*}
  resolution=${map#*:}
  point "$layout" "$resolution" front '[0, 0, 3]'
  point "$layout" "$resolution" back '[0, 0, -3]'
  point "$layout" "$resolution" top '[0, 3, 0]'
  point "$layout" "$resolution" corner '[1.732, 1.732, 1.732]'
done
mv "$csv.partial" "$csv"
cat "$csv"
