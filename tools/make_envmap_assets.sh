#!/usr/bin/env bash
# Captures the environment maps that the loaded-map scenes read, with `mapray bake`, into
# scenes/assets/: each room scene's map in each layout, at its own capture point (the centre
# of the bounds of its mirror), 16 samples a texel. Deterministic: the same build writes the
# same files.
#
# Usage: tools/make_envmap_assets.sh [MAPRAY] [OUT_DIR]
#
#   mirror-room.toml   -> room_cube_64.exr, room_latlong_128.exr, room_sphere_128.exr
#   mirror-teapot.toml -> teapot_room_cube_64.exr, teapot_room_latlong_128.exr,
#                         teapot_room_sphere_128.exr
set -euo pipefail
mapray=${1:-build/mapray}
out=${2:-scenes/assets}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

bake() {  # scene prefix layout resolution
  local scene=$1 prefix=$2 layout=$3 resolution=$4
  "$mapray" bake "scenes/envmap/$scene" -o "$work/$prefix-$layout" --quiet \
    --set "envmaps.room.layout=\"$layout\"" --set "envmaps.room.resolution=$resolution" \
    --set 'envmaps.room.samples=16'
  mv "$work/$prefix-$layout/room.exr" "$out/${prefix}_${layout}_$resolution.exr"
  echo "$out/${prefix}_${layout}_$resolution.exr"
}

for prefix_scene in room:mirror-room.toml teapot_room:mirror-teapot.toml; do
  prefix=${prefix_scene%%:*}
  scene=${prefix_scene#*:}
  bake "$scene" "$prefix" cube 64
  bake "$scene" "$prefix" latlong 128
  bake "$scene" "$prefix" sphere 128
done
