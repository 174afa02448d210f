#!/usr/bin/env bash
# Renders every scene under scenes/ with two builds of mapray and checks that the images match.
#
# Usage: tools/compare_renders.sh [options] BASE [HEAD]
#
#   BASE   a commit (anything `git rev-parse` takes: HEAD~1, main, a hash).
#   HEAD   a commit too; when left out, the work tree as it is (uncommitted edits included).
#
# Each commit is built (Release, Ninja) from a temporary `git worktree`, and only its `mapray`
# binary (with the modules it opens, libmapray_image_io.so and libmapray_vdb.so) is kept, in
# ${TMPDIR:-/tmp}/mapray-compare-renders/COMMIT-HASH/, so a second run with the same commit does
# not build again. The work tree is built into a build folder of the
# same cache (keyed by the work tree's path), incrementally.
#
# The scene files are HEAD's (the work tree's, or the HEAD commit's), rendered by both
# binaries, so only the code differs: a scene that uses keys BASE does not know fails on BASE.
# Every scene is rendered at a reduced resolution with `mapray render SCENE -o OUT.exr
# --threads N --quiet --set render.resolution=[W,H]`; spp and every other setting (shadow map
# resolutions included) stay as written, because they decide the pixels being compared.
#
# Two EXR files match when every header attribute but `capDate` (the time of writing: what
# OpenImageIO calls `DateTime`) and every byte of the pixel data are equal. When they differ,
# the pixels are decoded (for the uncompressed, ZIPS and ZIP compressions mapray writes) to
# report how many pixels differ and the largest absolute difference, with its channel; files
# whose channel lists differ (an AOV added or removed) are compared on the channels both have,
# and still count as different.
#
# Options (each also set by an environment variable):
#   --size WxH       render resolution, default 96x72                      (COMPARE_SIZE)
#   --spp N          also override render.spp                               (COMPARE_SPP)
#   --threads N      render threads, default 2                              (COMPARE_THREADS)
#   --jobs N         build jobs, default the number of cores                (COMPARE_JOBS)
#   --keep DIR       keep the rendered images in DIR/base and DIR/head      (COMPARE_KEEP)
#
# Prints one line per scene (IDENTICAL, DIFFERENT with the figures, or FAILED with the side
# that failed) and a summary 'N identical, M different'. Exit status: 0 when every scene
# rendered identically, 1 when one differs or failed, 2 on a usage or build error.
set -euo pipefail

usage() {
  sed -n '2,/^set -euo/p' "$0" | sed -e '/^set -euo/d' -e 's/^# \{0,1\}//'
  exit "${1:-2}"
}

size="${COMPARE_SIZE:-96x72}"
spp="${COMPARE_SPP:-}"
threads="${COMPARE_THREADS:-2}"
jobs="${COMPARE_JOBS:-$(nproc)}"
keep="${COMPARE_KEEP:-}"
positional=()
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size="$2"; shift 2 ;;
    --spp) spp="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    -h | --help) usage 0 ;;
    -*) echo "compare_renders: unknown option $1" >&2; usage 2 ;;
    *) positional+=("$1"); shift ;;
  esac
done
[ ${#positional[@]} -ge 1 ] && [ ${#positional[@]} -le 2 ] || usage 2
[[ "$size" =~ ^([0-9]+)x([0-9]+)$ ]] || { echo "compare_renders: --size wants WxH" >&2; exit 2; }
resolution="[${BASH_REMATCH[1]},${BASH_REMATCH[2]}]"
[ -z "$spp" ] || [[ "$spp" =~ ^[0-9]+$ ]] || { echo "compare_renders: --spp wants N" >&2; exit 2; }

repo="$(git rev-parse --show-toplevel)"
cache="${TMPDIR:-/tmp}/mapray-compare-renders"
mkdir -p "$cache"
work="$(mktemp -d "${TMPDIR:-/tmp}/mapray-compare-renders.XXXXXX")"
# Build worktrees live in $work: removing it and pruning also undoes a build that failed.
cleanup() {
  rm -rf "$work"
  git -C "$repo" worktree prune >/dev/null 2>&1 || true
}
trap cleanup EXIT

resolve_commit() {
  git -C "$repo" rev-parse --verify --quiet "$1^{commit}" ||
    { echo "compare_renders: '$1' is not a commit" >&2; exit 2; }
}

configure_and_build() {  # SOURCE BUILD-DIR LOG
  { cmake -S "$1" -B "$2" -G Ninja -DCMAKE_BUILD_TYPE=Release &&
      cmake --build "$2" -j "$jobs" --target mapray; } >"$3" 2>&1 ||
    { echo "compare_renders: the build failed, see the end of its log:" >&2; tail -20 "$3" >&2;
      exit 2; }
}

# Prints the path of a mapray binary built from commit $1, building it when not cached.
binary_of_commit() {
  local hash="$1" dir="$cache/$1"
  # Commits that open OpenImageIO or OpenVDB as a module need it beside the binary.
  local modules=() module missing=""
  if git -C "$repo" cat-file -e "$hash:renderer/image_io/oiio_image_io.cpp" 2>/dev/null; then
    modules+=(libmapray_image_io.so)
  fi
  if git -C "$repo" cat-file -e "$hash:textures/solid/vdb_grid_impl.h" 2>/dev/null; then
    modules+=(libmapray_vdb.so)
  fi
  for module in "${modules[@]}"; do [ -f "$dir/$module" ] || missing=1; done
  if [ ! -x "$dir/mapray" ] || [ -n "$missing" ]; then
    echo "compare_renders: building ${hash:0:12} (once; cached in $dir)" >&2
    local src="$work/src-$hash" build="$work/build-$hash"
    git -C "$repo" worktree add --detach --quiet "$src" "$hash" >&2
    configure_and_build "$src" "$build" "$work/build-$hash.log"
    mkdir -p "$dir"
    for module in "${modules[@]}"; do cp "$build/$module" "$dir/$module"; done
    cp "$build/mapray" "$dir/mapray.partial" && mv "$dir/mapray.partial" "$dir/mapray"
    git -C "$repo" worktree remove --force "$src" >/dev/null 2>&1 || true
    rm -rf "$build"
  fi
  echo "$dir/mapray"
}

# Prints the path of a mapray binary built from the work tree as it is.
binary_of_work_tree() {
  local key build
  key="$(printf '%s' "$repo" | sha1sum | cut -c1-12)"
  build="$cache/worktree-$key"
  echo "compare_renders: building the work tree (incremental, in $build)" >&2
  configure_and_build "$repo" "$build" "$work/build-worktree.log"
  echo "$build/mapray"
}

base_hash="$(resolve_commit "${positional[0]}")"
base_bin="$(binary_of_commit "$base_hash")"
if [ ${#positional[@]} -eq 2 ]; then
  head_hash="$(resolve_commit "${positional[1]}")"
  head_bin="$(binary_of_commit "$head_hash")"
  scene_root="$work/head-tree"
  mkdir -p "$scene_root"
  git -C "$repo" archive "$head_hash" scenes | tar -x -C "$scene_root"
  head_label="${head_hash:0:12}"
else
  head_bin="$(binary_of_work_tree)"
  scene_root="$repo"
  head_label="work tree"
fi
echo "compare_renders: base ${base_hash:0:12} against $head_label, at $resolution," \
  "${spp:+spp $spp, }$threads threads" >&2

# Compares two EXR files: prints IDENTICAL, or DIFFERENT and why. Exit status 0 or 1.
compare_exr() {
  python3 - "$1" "$2" <<'PYTHON'
import struct, sys, zlib

MASKED = {"capDate"}  # OIIO writes its DateTime attribute as the EXR attribute capDate

def parse(path):
    data = open(path, "rb").read()
    if data[:4] != b"\x76\x2f\x31\x01":
        raise SystemExit(f"DIFFERENT ({path} is not an EXR file)")
    if struct.unpack_from("<I", data, 4)[0] & 0x1000:
        raise SystemExit(f"DIFFERENT ({path} is multi-part; not handled)")
    pos, attrs = 8, {}
    while data[pos] != 0:
        end = data.index(b"\0", pos); name = data[pos:end].decode(); pos = end + 1
        end = data.index(b"\0", pos); kind = data[pos:end].decode(); pos = end + 1
        (size,) = struct.unpack_from("<i", data, pos); pos += 4
        attrs[name] = (kind, data[pos:pos + size]); pos += size
    header_end = pos + 1
    # The offset table comes first, so the first offset says how many chunks there are.
    (first,) = struct.unpack_from("<Q", data, header_end)
    count = (first - header_end) // 8
    offsets = struct.unpack_from(f"<{count}Q", data, header_end)
    relative = [o - header_end for o in offsets]  # independent of the header's length
    return attrs, relative, data[header_end + 8 * count:], data, offsets

def channels(attrs):
    raw, pos, out = attrs["channels"][1], 0, []
    while raw[pos] != 0:
        end = raw.index(b"\0", pos); name = raw[pos:end].decode(); pos = end + 1
        (ptype,) = struct.unpack_from("<i", raw, pos); pos += 16
        out.append((name, ptype))
    return out

def decode(attrs, data, offsets):
    """Per channel, the list of values (floats), for compressions 0 (none), 2 (zips), 3 (zip)."""
    compression = attrs["compression"][1][0]
    if compression not in (0, 2, 3):
        return None
    xmin, ymin, xmax, ymax = struct.unpack("<4i", attrs["dataWindow"][1])
    width, height = xmax - xmin + 1, ymax - ymin + 1
    lines = {0: 1, 2: 1, 3: 16}[compression]
    chans = channels(attrs)
    size_of = {0: 4, 1: 2, 2: 4}
    fmt_of = {0: "I", 1: "e", 2: "f"}
    values = {name: [] for name, _ in chans}
    for offset in offsets:
        y, length = struct.unpack_from("<ii", data, offset)
        block = data[offset + 8:offset + 8 + length]
        rows = min(lines, ymax + 1 - y)
        expected = rows * width * sum(size_of[t] for _, t in chans)
        if compression != 0 and length < expected:
            raw = bytearray(zlib.decompress(block))
            for i in range(1, len(raw)):  # undo the predictor
                raw[i] = (raw[i - 1] + raw[i] - 128) & 0xFF
            half = (len(raw) + 1) // 2  # undo the interleaving
            out = bytearray(len(raw)); out[0::2] = raw[:half]; out[1::2] = raw[half:]
            block = bytes(out)
        pos = 0
        for _ in range(rows):
            for name, ptype in chans:
                n = width * size_of[ptype]
                values[name].extend(struct.unpack_from(f"<{width}{fmt_of[ptype]}", block, pos))
                pos += n
    return values

a_path, b_path = sys.argv[1], sys.argv[2]
a_attrs, a_rel, a_rest, a_data, a_off = parse(a_path)
b_attrs, b_rel, b_rest, b_data, b_off = parse(b_path)
problems = []
names = sorted((set(a_attrs) | set(b_attrs)) - MASKED)
header = [n for n in names if a_attrs.get(n) != b_attrs.get(n)]
if header:
    problems.append("header: " + ", ".join(header))
if a_rel != b_rel or a_rest != b_rest:
    differing = sum(x != y for x, y in zip(a_rest, b_rest)) + abs(len(a_rest) - len(b_rest))
    detail = f"{differing} of {max(len(a_rest), len(b_rest))} pixel-data bytes differ"
    try:
        # Files that differ only in their channel lists (an AOV added) are compared on the
        # channels both have.
        decodable = not header or header == ["channels"]
        a_values = decode(a_attrs, a_data, a_off) if decodable else None
        b_values = decode(b_attrs, b_data, b_off) if a_values is not None else None
    except Exception as error:  # a damaged file: the byte count still says enough
        a_values = b_values = None
        detail += f" (not decoded: {error})"
    if a_values is not None and b_values is not None:
        worst, worst_channel, pixels = 0.0, "", 0
        shared = [name for name in a_values if name in b_values]
        different = [False] * len(next(iter(a_values.values())))
        for name in shared:
            for i, (x, y) in enumerate(zip(a_values[name], b_values[name])):
                if x != y and not (x != x and y != y):
                    different[i] = True
                    d = abs(x - y)
                    if not d <= worst:  # NaN against a number counts as the worst
                        worst, worst_channel = d, name
        pixels = sum(different)
        detail = f"{pixels} of {len(different)} pixels, max |diff| {worst:.6g} in {worst_channel}"
        added = sorted(set(b_values) - set(a_values))
        removed = sorted(set(a_values) - set(b_values))
        if added or removed:
            detail = (f"channels added {added or '[]'}, removed {removed or '[]'}; on the shared "
                      "channels " + ("identical" if pixels == 0 else detail))
    problems.append(detail)
if problems:
    print("DIFFERENT (" + "; ".join(problems) + ")")
    sys.exit(1)
print("IDENTICAL")
PYTHON
}

sets=(--set "render.resolution=$resolution")
[ -z "$spp" ] || sets+=(--set "render.spp=$spp")
out="${keep:-$work/images}"
identical=0 different=0 failed=0
while IFS= read -r scene; do
  stem="${scene%.toml}"
  result=""
  for side in base head; do
    bin="$base_bin"; [ "$side" = head ] && bin="$head_bin"
    mkdir -p "$out/$side/$(dirname "$stem")"
    if ! "$bin" render "$scene_root/$scene" -o "$out/$side/$stem.exr" --threads "$threads" \
        --quiet "${sets[@]}" >"$work/render.log" 2>&1; then
      result="FAILED on $side: $(tail -1 "$work/render.log")"
      break
    fi
  done
  if [ -z "$result" ]; then
    if result="$(compare_exr "$out/base/$stem.exr" "$out/head/$stem.exr")"; then
      identical=$((identical + 1))
    else
      different=$((different + 1))
    fi
  else
    failed=$((failed + 1))
  fi
  printf '%-45s %s\n' "$scene" "$result"
done < <(cd "$scene_root" && find scenes -name '*.toml' | sort)

summary="$identical identical, $different different"
[ "$failed" -eq 0 ] || summary+=", $failed failed"
echo "$summary"
[ "$different" -eq 0 ] && [ "$failed" -eq 0 ]
