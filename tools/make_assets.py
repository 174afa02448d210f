#!/usr/bin/env python3
"""Generates the small assets under scenes/assets/ (standard library only, deterministic).

    python3 tools/make_assets.py [output_dir]      # default: scenes/assets next to this script

Writes
  marble_256.png       256x256 photo-like marble (fBm-warped veins), tiles seamlessly
  bricks_512.png       512x512 fine running-bond bricks (32x16 px), tiles seamlessly; its high
                       frequencies make minification aliasing easy to see
  sky_latlong_512.png  512x256 lat-long sky over a ground of 15-degree squares, with a sun
  direction_checker_1024.png  1024x512 lat-long two-colour pattern over directions (cells
                       cut by 24 small circles): edges near every direction, for comparing
                       environment-map layouts
  spot_falloff_256.png a spot light's falloff (inner 20, outer 30 degrees) as a projector's
                       slide over a 60-degree field of view
  textured_cube.gltf   a cube with normals, UVs and a base-colour texture, buffer and image
                       embedded as base64 data URIs
  textured_cube.glb    the same model as binary glTF (image stored in a buffer view)
  l_block.gltf         a closed L-shaped prism (positions and indices only): a concave
                       object that shadows itself, for the shadow homework scenes
  teapot_like.gltf     a teapot-like mirror model (lathed body and lid, spout, handle; smooth
                       normals), 2.2 wide and 1 high, resting on y = 0
  terrain_like.gltf    an 8 x 8 heightfield of smooth hills (heights 0 to about 1.2) with
                       normals, centred on the origin: contour lines of height
  stripes_256.png      256x4 soft vertical stripes: a 1D texture for texgen
  normal_tile.gltf     a 2 x 2 square facing +y with a tangent-space normal map of domes
                       (NORMAL and TEXCOORD_0, no TANGENT: the renderer generates them)

The cube mesh spans [-0.5, 0.5]^3 and sits under two nodes: "cube" (scale 2) inside "base"
(translation 0, 1, 0), so with the node transforms applied it spans [-1, 0, -1]..[1, 2, 1]:
a two-unit cube resting on y = 0. Every face maps the whole texture with uv (0, 0) at the face's
top-left as seen from outside (glTF convention: v = 0 is the image's top row). The texture has a
red marker in its top-left corner so a flipped v is obvious (and testable).
"""

import base64
import json
import math
import os
import struct
import sys
import zlib

# --------------------------------------------------------------------------------------------
# PNG (8-bit RGB)


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def _filter_row(row, prev, bpp):
    """Returns the filtered row with the smallest sum of absolute (signed) bytes."""
    n = len(row)
    candidates = []
    candidates.append(bytes([0]) + bytes(row))
    candidates.append(bytes([1]) + bytes((row[i] - (row[i - bpp] if i >= bpp else 0)) & 255
                                         for i in range(n)))
    candidates.append(bytes([2]) + bytes((row[i] - prev[i]) & 255 for i in range(n)))
    candidates.append(bytes([3]) + bytes(
        (row[i] - (((row[i - bpp] if i >= bpp else 0) + prev[i]) >> 1)) & 255 for i in range(n)))
    candidates.append(bytes([4]) + bytes(
        (row[i] - _paeth(row[i - bpp] if i >= bpp else 0, prev[i],
                         prev[i - bpp] if i >= bpp else 0)) & 255 for i in range(n)))

    def cost(f):
        return sum(b if b < 128 else 256 - b for b in f[1:])

    return min(candidates, key=cost)


def png_bytes(width, height, rgb):
    """rgb: bytes-like of width*height*3 values, row 0 = top."""
    assert len(rgb) == width * height * 3
    stride = width * 3
    raw = bytearray()
    prev = bytes(stride)
    for y in range(height):
        row = rgb[y * stride:(y + 1) * stride]
        raw += _filter_row(row, prev, 3)
        prev = row

    def chunk(tag, data):
        return (struct.pack(">I", len(data)) + tag + data +
                struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"sRGB", b"\x00") +  # perceptual rendering intent: the data are sRGB
            chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


# --------------------------------------------------------------------------------------------
# Deterministic tileable noise


def _hash(x, y, seed):
    h = (x * 374761393 + y * 668265263 + seed * 2246822519) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    return (h ^ (h >> 16)) / 4294967295.0


def _smooth(t):
    return t * t * (3.0 - 2.0 * t)


def value_noise(x, y, period, seed):
    """Value noise on an integer lattice that repeats every `period` cells."""
    xi, yi = math.floor(x), math.floor(y)
    fx, fy = _smooth(x - xi), _smooth(y - yi)
    x0, x1 = xi % period, (xi + 1) % period
    y0, y1 = yi % period, (yi + 1) % period
    a = _hash(x0, y0, seed)
    b = _hash(x1, y0, seed)
    c = _hash(x0, y1, seed)
    d = _hash(x1, y1, seed)
    return (a + (b - a) * fx) * (1 - fy) + (c + (d - c) * fx) * fy


def fbm(u, v, base_period, octaves, seed):
    """Fractal sum over u, v in [0, 1): tiles with period 1 in both."""
    total, amplitude, norm = 0.0, 1.0, 0.0
    period = base_period
    for o in range(octaves):
        total += amplitude * value_noise(u * period, v * period, period, seed + o)
        norm += amplitude
        amplitude *= 0.5
        period *= 2
    return total / norm


def to_byte(v):
    return max(0, min(255, int(round(v * 255.0))))


def srgb_encode(v):
    """IEC 61966-2-1: linear 0..1 to the sRGB value a PNG stores (mapray decodes it back)."""
    return 12.92 * v if v <= 0.0031308 else 1.055 * v ** (1.0 / 2.4) - 0.055


def mix(a, b, t):
    return tuple(a[i] + (b[i] - a[i]) * t for i in range(3))


# --------------------------------------------------------------------------------------------
# Textures (colours are sRGB-encoded values in 0..1)


def marble(size=256):
    out = bytearray()
    vein = (0.28, 0.25, 0.27)
    stone = (0.88, 0.85, 0.80)
    warm = (0.80, 0.66, 0.52)
    for y in range(size):
        v = y / size
        for x in range(size):
            u = x / size
            n = fbm(u, v, 4, 5, 11)
            # Veins: a periodic function of position warped by noise (period 1 keeps tiling).
            s = math.sin(2.0 * math.pi * (2.0 * u + 1.0 * v) + 9.0 * n)
            vein_weight = (1.0 - abs(s)) ** 6
            tint = fbm(u, v, 2, 3, 29)
            base = mix(stone, warm, max(0.0, min(1.0, (tint - 0.35) * 2.0)))
            c = mix(base, vein, vein_weight * 0.85)
            grain = 0.9 + 0.2 * fbm(u, v, 32, 2, 47)
            out += bytes(to_byte(ch * grain) for ch in c)
    return out


def bricks(size=512, brick_w=32, brick_h=16, mortar=2):
    out = bytearray()
    mortar_colour = (0.74, 0.72, 0.68)
    for y in range(size):
        row = y // brick_h
        shift = (brick_w // 2) if row % 2 else 0
        for x in range(size):
            xs = (x + shift) % size
            column = xs // brick_w
            in_mortar = (y % brick_h) < mortar or (xs % brick_w) < mortar
            u, v = x / size, y / size
            if in_mortar:
                c = mortar_colour
                g = 0.92 + 0.16 * fbm(u, v, 64, 2, 5)
            else:
                r = _hash(column, row, 71)
                c = mix((0.62, 0.24, 0.16), (0.45, 0.20, 0.15), r)
                if _hash(column, row, 83) > 0.85:
                    c = mix(c, (0.30, 0.25, 0.22), 0.5)  # occasional dark brick
                g = 0.85 + 0.3 * fbm(u, v, 32, 3, 97)
            out += bytes(to_byte(ch * g) for ch in c)
    return out


def fine_checker(size=512, square=8):
    """A black-and-white checker with fine detail: the worst case for minification (moire)."""
    out = bytearray()
    light, dark = 0.9, 0.08
    for y in range(size):
        for x in range(size):
            v = light if ((x // square) + (y // square)) % 2 == 0 else dark
            out += bytes((to_byte(v),) * 3)
    return out


def spot_falloff(size=256, inner_deg=20.0, outer_deg=30.0):
    """A spot light's falloff as a projector slide over a 60-degree square field of view:
    pbrt-v4's smoothstep in cos(angle off the axis) from the outer half-angle (0) to the inner
    (1), the angle of each texel centre's ray (sRGB-encoded, so it decodes to that value)."""
    out = bytearray()
    half = math.tan(math.radians(outer_deg))  # the image's half-width at unit distance
    cos_inner, cos_outer = math.cos(math.radians(inner_deg)), math.cos(math.radians(outer_deg))
    for y in range(size):
        for x in range(size):
            u = (2.0 * (x + 0.5) / size - 1.0) * half
            v = (2.0 * (y + 0.5) / size - 1.0) * half
            cos_angle = 1.0 / math.sqrt(1.0 + u * u + v * v)
            t = min(max((cos_angle - cos_outer) / (cos_inner - cos_outer), 0.0), 1.0)
            out += bytes((to_byte(srgb_encode(t * t * (3.0 - 2.0 * t))),) * 3)
    return out


def sky_latlong(width=512):
    """A lat-long sky (environment_layout.h: the centre column faces -z, row 0 straight up):
    blue above, paler at the horizon, a warm sun 30 degrees up towards -z +x, and below the
    horizon a ground of 15-degree squares, so a mirror's reflection has edges to show."""
    sun = (math.cos(math.radians(30)) * math.sin(math.radians(40)), math.sin(math.radians(30)),
           -math.cos(math.radians(30)) * math.cos(math.radians(40)))
    def colour(d, theta, phi):
        if d[1] >= 0.0:
            c = mix((0.75, 0.82, 0.9), (0.2, 0.35, 0.7), d[1] ** 0.6)
            if sum(a * b for a, b in zip(d, sun)) > math.cos(math.radians(4)):
                c = (1.0, 0.95, 0.8)
        else:
            square = (int(math.degrees(phi + math.pi) // 15) +
                      int(math.degrees(theta) // 15)) % 2
            c = (0.45, 0.4, 0.3) if square else (0.2, 0.25, 0.15)
        return c
    return latlong_image(width, colour)


def latlong_image(width, colour):
    """A width x width/2 lat-long image (environment_layout.h: the centre column faces -z, row 0
    straight up), 8-bit sRGB, of colour(direction, theta, phi) at each texel centre."""
    height = width // 2
    out = bytearray()
    for y in range(height):
        theta = (y + 0.5) / height * math.pi
        for x in range(width):
            phi = ((x + 0.5) / width - 0.5) * 2.0 * math.pi
            d = (math.sin(theta) * math.sin(phi), math.cos(theta),
                 -math.sin(theta) * math.cos(phi))
            out += bytes(to_byte(srgb_encode(v)) for v in colour(d, theta, phi))
    return out


def direction_checker_latlong(width=1024, circles=24):
    """A lat-long map of a two-colour pattern over directions themselves: the sphere cut by
    `circles` small circles (planes n . d = c, their normals spread by a golden-angle spiral,
    offsets between -0.6 and 0.6), each cell coloured by how many circles it lies inside, mod 2.
    Every direction, poles, cube corners and the sphere map's rim alike, has edges nearby, and
    no layout's grid lines up with them. Grey levels 0.15 and 0.85."""
    planes = []
    for i in range(circles):
        z = 1.0 - 2.0 * (i + 0.5) / circles
        r, a = math.sqrt(1.0 - z * z), i * math.pi * (3.0 - math.sqrt(5.0))
        planes.append(((r * math.cos(a), z, r * math.sin(a)), 0.6 * math.sin(1.7 * i + 0.3)))
    def colour(d, theta, phi):
        inside = sum(sum(a * b for a, b in zip(n, d)) > c for n, c in planes)
        return (0.85 if inside % 2 else 0.15,) * 3
    return latlong_image(width, colour)


def stripes(width=256, height=4, bands=8):
    """Vertical stripes along u, `bands` dark and light pairs with soft edges: a 1D texture (the
    rows repeat) for texgen, read along s."""
    out = bytearray()
    for y in range(height):
        for x in range(width):
            phase = (x + 0.5) / width * bands
            v = 0.5 + 0.5 * math.tanh(6.0 * math.sin(2.0 * math.pi * phase))
            c = mix((0.1, 0.15, 0.35), (0.95, 0.85, 0.6), v)
            out += bytes(to_byte(srgb_encode(a)) for a in c)
    return out


def crate(size=128):
    """Planks with a frame and a diagonal brace; a red marker in the top-left corner."""
    out = bytearray()
    frame = size // 12
    for y in range(size):
        for x in range(size):
            u, v = x / size, y / size
            grain = fbm(u * 0.25, v, 8, 4, 131)
            wood = mix((0.72, 0.52, 0.30), (0.52, 0.34, 0.18), grain)
            plank_seam = (y % (size // 4)) < 2
            on_frame = x < frame or y < frame or x >= size - frame or y >= size - frame
            on_brace = abs(x - y) < frame // 2 + 1
            if on_frame or on_brace:
                c = mix(wood, (0.30, 0.18, 0.08), 0.6)
            elif plank_seam:
                c = mix(wood, (0.15, 0.09, 0.04), 0.7)
            else:
                c = wood
            if x < size // 8 and y < size // 8:
                c = (0.85, 0.10, 0.08)  # orientation marker: top-left of the image
            out += bytes(to_byte(ch) for ch in c)
    return out


# --------------------------------------------------------------------------------------------
# glTF cube


def cube_geometry():
    # (outward normal, right, up) per face as seen from outside; right x up = normal keeps the
    # triangles counter-clockwise from outside.
    faces = [
        ((1, 0, 0), (0, 0, -1), (0, 1, 0)),
        ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
        ((0, 1, 0), (1, 0, 0), (0, 0, -1)),
        ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
        ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
        ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
    ]
    positions, normals, uvs, indices = [], [], [], []
    for n, r, up in faces:
        base = len(positions)
        # uv (0,0) top-left, (1,0) top-right, (1,1) bottom-right, (0,1) bottom-left.
        for (su, sv), uv in (((-1, 1), (0, 0)), ((1, 1), (1, 0)), ((1, -1), (1, 1)),
                             ((-1, -1), (0, 1))):
            positions.append(tuple(0.5 * n[i] + 0.5 * su * r[i] + 0.5 * sv * up[i]
                                   for i in range(3)))
            normals.append(n)
            uvs.append(uv)
        tl, tr, br, bl = base, base + 1, base + 2, base + 3
        indices += [bl, br, tr, bl, tr, tl]
    return positions, normals, uvs, indices


def pad4(data, fill=b"\x00"):
    return data + fill * ((4 - len(data) % 4) % 4)


def cube_gltf(texture_png, binary):
    positions, normals, uvs, indices = cube_geometry()
    pos_bytes = b"".join(struct.pack("<3f", *p) for p in positions)
    nrm_bytes = b"".join(struct.pack("<3f", *n) for n in normals)
    uv_bytes = b"".join(struct.pack("<2f", *t) for t in uvs)
    idx_bytes = pad4(b"".join(struct.pack("<H", i) for i in indices))
    geometry = pos_bytes + nrm_bytes + uv_bytes + idx_bytes
    offsets = [0, len(pos_bytes), len(pos_bytes) + len(nrm_bytes),
               len(pos_bytes) + len(nrm_bytes) + len(uv_bytes)]
    buffer = geometry + (pad4(texture_png) if binary else b"")

    buffer_views = [
        {"buffer": 0, "byteOffset": offsets[0], "byteLength": len(pos_bytes), "target": 34962},
        {"buffer": 0, "byteOffset": offsets[1], "byteLength": len(nrm_bytes), "target": 34962},
        {"buffer": 0, "byteOffset": offsets[2], "byteLength": len(uv_bytes), "target": 34962},
        {"buffer": 0, "byteOffset": offsets[3], "byteLength": 2 * len(indices), "target": 34963},
    ]
    if binary:
        buffer_views.append({"buffer": 0, "byteOffset": len(geometry),
                             "byteLength": len(texture_png)})
        image = {"bufferView": 4, "mimeType": "image/png", "name": "crate"}
        buffers = [{"byteLength": len(buffer)}]
    else:
        image = {"uri": "data:image/png;base64," + base64.b64encode(texture_png).decode("ascii"),
                 "name": "crate"}
        buffers = [{"byteLength": len(buffer),
                    "uri": "data:application/octet-stream;base64," +
                           base64.b64encode(buffer).decode("ascii")}]

    doc = {
        "asset": {"version": "2.0", "generator": "mapray tools/make_assets.py"},
        "scene": 0,
        "scenes": [{"name": "scene", "nodes": [0]}],
        "nodes": [
            {"name": "base", "translation": [0.0, 1.0, 0.0], "children": [1]},
            {"name": "cube", "scale": [2.0, 2.0, 2.0], "mesh": 0},
        ],
        "meshes": [{"name": "cube", "primitives": [{
            "attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
            "indices": 3, "material": 0, "mode": 4}]}],
        "materials": [{"name": "crate", "pbrMetallicRoughness": {
            "baseColorFactor": [1.0, 1.0, 1.0, 1.0], "baseColorTexture": {"index": 0},
            "metallicFactor": 0.0, "roughnessFactor": 1.0}}],
        "textures": [{"sampler": 0, "source": 0}],
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}],
        "images": [image],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3",
             "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5]},
            {"bufferView": 1, "componentType": 5126, "count": len(normals), "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": len(uvs), "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
        ],
        "bufferViews": buffer_views,
        "buffers": buffers,
    }
    text = json.dumps(doc, indent=1)
    if not binary:
        return (text + "\n").encode("utf-8")
    json_chunk = pad4(text.encode("utf-8"), b" ")
    bin_chunk = pad4(buffer)
    total = 12 + 8 + len(json_chunk) + 8 + len(bin_chunk)
    return (struct.pack("<4sII", b"glTF", 2, total) +
            struct.pack("<I4s", len(json_chunk), b"JSON") + json_chunk +
            struct.pack("<I4s", len(bin_chunk), b"BIN\x00") + bin_chunk)


def dome_normals(size=128, cell=32, slope=1.5):
    """A tangent-space normal map of a grid of round domes, encoded as (n + 1) / 2 in glTF's
    convention: +x to the right (increasing u), +y up the image (decreasing v: the rows go
    down as v grows)."""
    def height(x, y):
        cx, cy = (x % cell) / cell - 0.5, (y % cell) / cell - 0.5
        return math.sqrt(max(0.0, 0.16 - cx * cx - cy * cy))
    out = bytearray()
    for y in range(size):
        for x in range(size):
            fx, fy = x + 0.5, y + 0.5
            du = (height(fx + 0.5, fy) - height(fx - 0.5, fy)) * size / cell
            dv = (height(fx, fy + 0.5) - height(fx, fy - 0.5)) * size / cell
            n = (-slope * du, slope * dv, 1.0)  # dv is down the rows: +y is up
            length = math.sqrt(sum(c * c for c in n))
            out += bytes(to_byte(0.5 * (c / length) + 0.5) for c in n)
    return out


def normal_tile_gltf(normal_png):
    """A 2 x 2 square in the xz plane facing +y, uv (0,0) at (-1, -1), with NORMAL and
    TEXCOORD_0 but no TANGENT (the renderer generates them) and a normal map of domes."""
    positions = [(-1.0, 0.0, -1.0), (1.0, 0.0, -1.0), (1.0, 0.0, 1.0), (-1.0, 0.0, 1.0)]
    normals = [(0.0, 1.0, 0.0)] * 4
    uvs = [(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)]
    indices = [0, 2, 1, 0, 3, 2]  # counter-clockwise seen from +y
    pos_bytes = b"".join(struct.pack("<3f", *p) for p in positions)
    nrm_bytes = b"".join(struct.pack("<3f", *n) for n in normals)
    uv_bytes = b"".join(struct.pack("<2f", *t) for t in uvs)
    idx_bytes = pad4(b"".join(struct.pack("<H", i) for i in indices))
    buffer = pos_bytes + nrm_bytes + uv_bytes + idx_bytes
    offsets = [0, 48, 96, 128]
    doc = {
        "asset": {"version": "2.0", "generator": "mapray tools/make_assets.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "tile", "mesh": 0}],
        "meshes": [{"name": "tile", "primitives": [{
            "attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
            "indices": 3, "material": 0, "mode": 4}]}],
        "materials": [{"name": "domes", "normalTexture": {"index": 0, "scale": 1.0},
                       "pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.7, 0.7, 1.0],
                                                "metallicFactor": 0.0, "roughnessFactor": 1.0}}],
        "textures": [{"sampler": 0, "source": 0}],
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}],
        "images": [{"uri": "data:image/png;base64," +
                           base64.b64encode(normal_png).decode("ascii"), "name": "domes"}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [-1.0, 0.0, -1.0], "max": [1.0, 0.0, 1.0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": offsets[0], "byteLength": 48, "target": 34962},
            {"buffer": 0, "byteOffset": offsets[1], "byteLength": 48, "target": 34962},
            {"buffer": 0, "byteOffset": offsets[2], "byteLength": 32, "target": 34962},
            {"buffer": 0, "byteOffset": offsets[3], "byteLength": 12, "target": 34963},
        ],
        "buffers": [{"byteLength": len(buffer),
                     "uri": "data:application/octet-stream;base64," +
                            base64.b64encode(buffer).decode("ascii")}],
    }
    return (json.dumps(doc, indent=1) + "\n").encode("utf-8")


def l_block_geometry():
    """A closed, welded L-shaped prism: the L (foot along +x, arm along +y, 0.5 thick) in the
    xy plane, extruded over z in [-0.5, 0.5]. Concave, so it shadows itself."""
    outline = [(0.0, 0.0), (2.0, 0.0), (2.0, 0.5), (0.5, 0.5), (0.5, 2.0), (0.0, 2.0)]
    n = len(outline)
    positions = [(x, y, 0.5) for x, y in outline] + [(x, y, -0.5) for x, y in outline]
    indices = []
    # Caps: a fan from (0, 0), which sees the whole L; front counter-clockwise from +z.
    for k in range(1, n - 1):
        indices += [0, k, k + 1]
        indices += [n, n + k + 1, n + k]
    # Sides: the outline runs counter-clockwise, so outward is to the right of each edge.
    for i in range(n):
        j = (i + 1) % n
        indices += [n + i, n + j, j, n + i, j, i]
    return positions, indices


def l_block_gltf():
    positions, indices = l_block_geometry()
    return plain_mesh_gltf("l_block", positions, indices)


def plain_mesh_gltf(name, positions, indices, normals=None, lightmap_uvs=None):
    """A glTF 2.0 file of one untextured triangle mesh named `name` (POSITION, NORMAL and
    TEXCOORD_1 when given, 16-bit indices), its buffer embedded as a base64 data URI."""
    arrays = [b"".join(struct.pack("<3f", *p) for p in positions)]
    if normals is not None:
        arrays.append(b"".join(struct.pack("<3f", *n) for n in normals))
    if lightmap_uvs is not None:
        arrays.append(b"".join(struct.pack("<2f", *uv) for uv in lightmap_uvs))
    arrays.append(pad4(b"".join(struct.pack("<H", i) for i in indices)))
    lower = [min(p[i] for p in positions) for i in range(3)]
    upper = [max(p[i] for p in positions) for i in range(3)]
    attributes = {"POSITION": 0}
    accessors = [{"bufferView": 0, "componentType": 5126, "count": len(positions),
                  "type": "VEC3", "min": lower, "max": upper}]
    if normals is not None:
        attributes["NORMAL"] = len(accessors)
        accessors.append({"bufferView": len(accessors), "componentType": 5126,
                          "count": len(normals), "type": "VEC3"})
    if lightmap_uvs is not None:
        attributes["TEXCOORD_1"] = len(accessors)
        accessors.append({"bufferView": len(accessors), "componentType": 5126,
                          "count": len(lightmap_uvs), "type": "VEC2"})
    accessors.append({"bufferView": len(accessors), "componentType": 5123,
                      "count": len(indices), "type": "SCALAR"})
    views, offset = [], 0
    for k, data in enumerate(arrays):
        index_view = k == len(arrays) - 1
        views.append({"buffer": 0, "byteOffset": offset,
                      "byteLength": 2 * len(indices) if index_view else len(data),
                      "target": 34963 if index_view else 34962})
        offset += len(data)
    buffer = b"".join(arrays)
    doc = {
        "asset": {"version": "2.0", "generator": "mapray tools/make_assets.py"},
        "scene": 0,
        "scenes": [{"name": "scene", "nodes": [0]}],
        "nodes": [{"name": name, "mesh": 0}],
        "meshes": [{"name": name, "primitives": [{
            "attributes": attributes, "indices": len(accessors) - 1, "mode": 4}]}],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(buffer),
                     "uri": "data:application/octet-stream;base64," +
                            base64.b64encode(buffer).decode("ascii")}],
    }
    return (json.dumps(doc, indent=1) + "\n").encode("utf-8")


def grid_surface(rings, around, point_normal, closed):
    """Vertices and triangles of a (rings + 1) x (around + 1) grid of point_normal(i / rings,
    j / around) -> (point, unit normal); the seam column is duplicated when `closed`, so the
    grid stays a plain rectangle of quads."""
    positions, normals, indices = [], [], []
    for i in range(rings + 1):
        for j in range(around + 1):
            p, n = point_normal(i / rings, (j % around if closed else j) / around)
            positions.append(p)
            normals.append(n)
    for i in range(rings):
        for j in range(around):
            a, b = i * (around + 1) + j, i * (around + 1) + j + 1
            c, d = a + around + 1, b + around + 1
            indices += [a, c, b, b, c, d]
    return positions, normals, indices


def normalised(v):
    length = math.sqrt(sum(c * c for c in v))
    return tuple(c / length for c in v) if length > 0 else (0.0, 1.0, 0.0)


def teapot_body(t, u):
    """A lathe of a squat pot with a domed lid and knob: the profile (radius, height) is a
    Catmull-Rom curve through fixed points, t from the bottom's centre to the knob's top."""
    profile = [(0.0, 0.0), (0.5, 0.0), (0.72, 0.2), (0.75, 0.4), (0.62, 0.66), (0.45, 0.74),
               (0.36, 0.8), (0.12, 0.9), (0.1, 0.96), (0.0, 1.0)]
    k = t * (len(profile) - 1)
    i = min(int(k), len(profile) - 2)
    f = k - i
    p0, p1, p2, p3 = (profile[max(i - 1, 0)], profile[i], profile[i + 1],
                      profile[min(i + 2, len(profile) - 1)])
    def curve(c):
        a, b, cc, d = p0[c], p1[c], p2[c], p3[c]
        return 0.5 * (2 * b + (-a + cc) * f + (2 * a - 5 * b + 4 * cc - d) * f * f +
                      (-a + 3 * b - 3 * cc + d) * f * f * f)
    def slope(c):
        a, b, cc, d = p0[c], p1[c], p2[c], p3[c]
        return 0.5 * ((-a + cc) + 2 * (2 * a - 5 * b + 4 * cc - d) * f +
                      3 * (-a + 3 * b - 3 * cc + d) * f * f)
    r, y = curve(0), max(curve(1), 0.0)  # the spline dips below its flat base: rest on y = 0
    dr, dy = slope(0), slope(1)
    phi = 2 * math.pi * u
    c, s = math.cos(phi), math.sin(phi)
    # The outward normal of the profile (dy, -dr) turned about the axis.
    nr, ny = normalised((dy, -dr)) if (dr or dy) else (0.0, -1.0)
    return (r * c, y, r * s), normalised((nr * c, ny, nr * s))


def tube(path, radius):
    """A tube around path(t) -> centre in the xy plane, of radius(t): (t, u) -> point, normal."""
    def point_normal(t, u):
        centre = path(t)
        ahead, behind = path(min(t + 1e-3, 1.0)), path(max(t - 1e-3, 0.0))
        tangent = normalised(tuple(a - b for a, b in zip(ahead, behind)))
        side = (0.0, 0.0, 1.0)  # the path lies in z = 0
        across = (tangent[1], -tangent[0], 0.0)
        phi = 2 * math.pi * u
        n = tuple(math.cos(phi) * a + math.sin(phi) * b for a, b in zip(across, side))
        return tuple(c + radius(t) * d for c, d in zip(centre, n)), n
    return point_normal


def teapot_geometry():
    """A teapot-like model 2.2 wide (x from -0.98 to 1.21) and 1 high, resting on y = 0: a
    lathed body and lid, a spout curving up on +x and a handle arching on -x (open tubes).
    Smooth analytic normals."""
    def spout_path(t):  # a quadratic Bezier from inside the body up and out
        p0, p1, p2 = (0.55, 0.3, 0.0), (1.05, 0.3, 0.0), (1.15, 0.78, 0.0)
        return tuple((1 - t) ** 2 * a + 2 * (1 - t) * t * b + t * t * c
                     for a, b, c in zip(p0, p1, p2))
    def handle_path(t):  # an arc on -x from the shoulder down to the belly
        angle = math.radians(70.0 - 150.0 * t)
        return (-0.62 - 0.3 * math.cos(angle), 0.4 + 0.3 * math.sin(angle), 0.0)
    parts = [grid_surface(48, 64, teapot_body, True),
             grid_surface(24, 16, tube(spout_path, lambda t: 0.14 - 0.08 * t), True),
             grid_surface(24, 12, tube(handle_path, lambda t: 0.055), True)]
    positions, normals, indices = [], [], []
    for p, n, idx in parts:
        base = len(positions)
        positions += p
        normals += n
        indices += [base + i for i in idx]
    return positions, normals, indices


def teapot_gltf():
    positions, normals, indices = teapot_geometry()
    return plain_mesh_gltf("teapot", positions, indices, normals)


def terrain_geometry(cells=64, size=8.0):
    """A heightfield of smooth hills over a size x size square centred on the origin, heights
    0 to about 1.2: a sum of Gaussian bumps, with normals from its exact gradient."""
    hills = [(-1.8, -1.2, 1.1, 1.3), (1.5, 0.8, 0.8, 1.0), (0.4, -2.4, 0.6, 0.8),
             (-0.6, 2.2, 0.9, 1.1), (2.6, -1.9, 0.5, 0.7)]
    def height(x, z):
        h, gx, gz = 0.0, 0.0, 0.0
        for cx, cz, amplitude, radius in hills:
            e = amplitude * math.exp(-((x - cx) ** 2 + (z - cz) ** 2) / (2 * radius * radius))
            h += e
            gx -= e * (x - cx) / (radius * radius)
            gz -= e * (z - cz) / (radius * radius)
        return h, gx, gz
    positions, normals, indices = [], [], []
    for i in range(cells + 1):
        for j in range(cells + 1):
            x, z = size * (j / cells - 0.5), size * (i / cells - 0.5)
            h, gx, gz = height(x, z)
            positions.append((x, h, z))
            normals.append(normalised((-gx, 1.0, -gz)))
    for i in range(cells):
        for j in range(cells):
            a = i * (cells + 1) + j
            b, c, d = a + 1, a + cells + 1, a + cells + 2
            indices += [a, c, b, b, c, d]  # counter-clockwise seen from +y
    return positions, normals, indices


def box_faces(lower, upper, inward=False):
    """The six faces of an axis-aligned box as separate quads (each face its own four vertices,
    as a light map charts it), wound outwards, or inwards for a room's shell."""
    (x0, y0, z0), (x1, y1, z1) = lower, upper
    faces = [  # each counter-clockwise seen from outside
        [(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)],  # +x
        [(x0, y0, z1), (x0, y1, z1), (x0, y1, z0), (x0, y0, z0)],  # -x
        [(x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0)],  # +y
        [(x0, y0, z1), (x0, y0, z0), (x1, y0, z0), (x1, y0, z1)],  # -y
        [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)],  # +z
        [(x1, y0, z0), (x0, y0, z0), (x0, y1, z0), (x1, y1, z0)],  # -z
    ]
    if inward:
        faces = [list(reversed(f)) for f in faces]
    return faces


def quad_lightmap_uvs(positions, texels=512, padding=3):
    """TEXCOORD_1 for a mesh of separate quads (four vertices each, corners 0-1 and 0-3 its
    sides): each quad an island of its own world proportions, shelf-packed tallest first into
    the unit square with `padding` texels of an atlas `texels` wide around every island, the
    scale the largest that fits (a light-map unwrap as a tool would make it)."""
    quads = [positions[i:i + 4] for i in range(0, len(positions), 4)]
    dist = lambda a, b: math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))
    sizes = [(dist(q[0], q[1]), dist(q[0], q[3])) for q in quads]
    pad = padding / texels
    order = sorted(range(len(quads)), key=lambda i: -sizes[i][1])
    scale = math.sqrt(0.8 / sum(w * h for w, h in sizes))
    while True:
        places, x, y, shelf = {}, pad, pad, 0.0
        for i in order:
            w, h = sizes[i][0] * scale, sizes[i][1] * scale
            if x + w + pad > 1.0:
                x, y, shelf = pad, y + shelf + 2 * pad, 0.0
            places[i] = (x, y, w, h)
            x += w + 2 * pad
            shelf = max(shelf, h)
        if y + shelf + pad <= 1.0:
            break
        scale *= 0.97
    uvs = []
    for i in range(len(quads)):
        x, y, w, h = places[i]
        uvs += [(x, y), (x + w, y), (x + w, y + h), (x, y + h)]
    return uvs


def quake_room_geometry():
    """A Quake-like room, 10 x 4 x 10 m, its shell facing inwards, with two crates, a pillar
    from floor to ceiling and a thin partition wall (0.1 m) standing on the floor: the wall
    light maps leak under. One mesh, every face a separate quad."""
    quads = box_faces((-5.0, 0.0, -5.0), (5.0, 4.0, 5.0), inward=True)
    quads += box_faces((-2.5, 0.0, -1.5), (-1.5, 1.0, -0.5))   # crate
    quads += box_faces((1.1, 0.0, 1.1), (1.9, 0.8, 1.9))       # small crate
    quads += box_faces((-0.3, 0.0, -2.8), (0.3, 4.0, -2.2))    # pillar
    quads += box_faces((2.5, 0.0, -1.05), (5.0, 2.5, -0.95))   # thin partition
    positions, indices = [], []
    for quad in quads:
        base = len(positions)
        positions += quad
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return positions, indices


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "scenes", "assets")
    os.makedirs(out_dir, exist_ok=True)

    def write(name, data):
        path = os.path.join(out_dir, name)
        with open(path, "wb") as f:
            f.write(data)
        print(f"{path}: {len(data)} bytes")

    write("marble_256.png", png_bytes(256, 256, marble(256)))
    write("bricks_512.png", png_bytes(512, 512, bricks(512)))
    write("checker_fine_512.png", png_bytes(512, 512, fine_checker(512)))
    write("spot_falloff_256.png", png_bytes(256, 256, spot_falloff(256)))
    write("sky_latlong_512.png", png_bytes(512, 256, sky_latlong(512)))
    write("direction_checker_1024.png", png_bytes(1024, 512, direction_checker_latlong(1024)))
    crate_png = png_bytes(128, 128, crate(128))
    write("textured_cube.gltf", cube_gltf(crate_png, binary=False))
    write("textured_cube.glb", cube_gltf(crate_png, binary=True))
    write("l_block.gltf", l_block_gltf())
    write("teapot_like.gltf", teapot_gltf())
    positions, normals, indices = terrain_geometry()
    write("terrain_like.gltf", plain_mesh_gltf("terrain", positions, indices, normals))
    write("stripes_256.png", png_bytes(256, 4, stripes()))
    write("normal_tile.gltf", normal_tile_gltf(png_bytes(128, 128, dome_normals(128))))
    positions, indices = quake_room_geometry()
    write("quake_room.gltf", plain_mesh_gltf("quake_room", positions, indices))
    write("quake_room_uv1.gltf", plain_mesh_gltf("quake_room", positions, indices,
                                                 lightmap_uvs=quad_lightmap_uvs(positions)))
    cube = [p for face in box_faces((-0.5, -0.5, -0.5), (0.5, 0.5, 0.5)) for p in face]
    cube_indices = [k + 4 * (i // 6) for i, k in enumerate([0, 1, 2, 0, 2, 3] * 6)]
    write("crate_uv1.gltf", plain_mesh_gltf("crate", cube, cube_indices,
                                            lightmap_uvs=quad_lightmap_uvs(cube, 64, 3)))


if __name__ == "__main__":
    main()
