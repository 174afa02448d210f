#!/usr/bin/env python3
"""Peer benchmark: the bench scenes rendered by Mitsuba 3 beside mapray, from one run.

Each scene file is translated into a Mitsuba scene dict (the same triangles, camera, light and
albedos; meshes built here with numpy, as mapray tessellates them) and rendered with the
`direct` integrator at one emitter sample and no BSDF sample, 1 spp, a box filter and the
`independent` sampler: one camera ray and one shadow ray per pixel, as mapray's bench traces.
Variants `scalar_rgb` and `llvm_ad_rgb`; a warm-up render first (JIT compilation, caches), then
the median of --repeats timed renders, the image materialised inside the timing. mapray's time
is `time_s.render_colour` of `mapray bench` (its median of --repeats): a film of R, G and B, as
Mitsuba's RGB film and as `mapray render -o x.png` computes; `render_full_s` beside it is the
film with every AOV (`time_s.render`).

Runs with the virtual environment of tools/peers/setup-mitsuba.sh:
    out/peers-venv/bin/python tools/peers/mitsuba_bench.py --threads 2
Writes out/peers/mitsuba.json; --validate also writes both renderers' images and compares them.
"""

import argparse
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import time
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_SCENES = ["scenes/bench/cornell.toml", "scenes/bench/sphere-floor.toml"]
VARIANTS = ["scalar_rgb", "llvm_ad_rgb"]


def configure_libllvm():
    """Dr.Jit's LLVM backend finds libLLVM through DRJIT_LIBLLVM_PATH; the set-up script
    records the path in the virtual environment."""
    if os.environ.get("DRJIT_LIBLLVM_PATH"):
        return
    recorded = Path(sys.prefix) / "libllvm-path"
    if recorded.is_file():
        os.environ["DRJIT_LIBLLVM_PATH"] = recorded.read_text().strip()


configure_libllvm()

import numpy as np  # noqa: E402
import drjit as dr  # noqa: E402
import mitsuba as mi  # noqa: E402


# ---------------------------------------------------------------------------------------------
# Geometry, as mapray builds it (renderer/shapes/primitives.cpp, renderer/core/mesh.cpp).
# Everything in float32 like mapray, so the triangles are the same to rounding.

def grid(origin, edge_u, edge_v, n, base):
    """The parallelogram origin + s*edge_u + t*edge_v as n x n quads, two triangles each,
    wound so that cross(p1 - p0, p2 - p0) points along cross(edge_v, edge_u)."""
    s = np.arange(n + 1, dtype=np.float32) / np.float32(n)
    t, s = np.meshgrid(s, s, indexing="ij")  # row j (t), column i (s)
    origin, edge_u, edge_v = (np.asarray(a, dtype=np.float32) for a in (origin, edge_u, edge_v))
    points = origin + s[..., None] * edge_u + t[..., None] * edge_v
    j, i = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    index = lambda ii, jj: (base + jj * (n + 1) + ii).ravel()  # noqa: E731
    first = np.stack([index(i, j), index(i, j + 1), index(i + 1, j)], axis=1)
    second = np.stack([index(i + 1, j), index(i, j + 1), index(i + 1, j + 1)], axis=1)
    triangles = np.stack([first, second], axis=1).reshape(-1, 3)
    return points.reshape(-1, 3), triangles


def make_plane(size, n):
    sx, sz = size
    return grid([-0.5 * sx, 0, -0.5 * sz], [sx, 0, 0], [0, 0, sz], n, 0)


def make_box(size, n):
    hx, hy, hz = (0.5 * float(v) for v in size)
    x, y, z = np.array([size[0], 0, 0]), np.array([0, size[1], 0]), np.array([0, 0, size[2]])
    faces = [([-hx, hy, -hz], x, z), ([-hx, -hy, hz], x, -z), ([hx, -hy, -hz], z, y),
             ([-hx, -hy, hz], -z, y), ([hx, -hy, hz], -x, y), ([-hx, -hy, -hz], x, y)]
    points, triangles, base = [], [], 0
    for origin, u, v in faces:
        p, t = grid(origin, u, v, n, base)
        points.append(p)
        triangles.append(t)
        base += len(p)
    return np.concatenate(points), np.concatenate(triangles)


def normalize(v):
    return (v / np.linalg.norm(v, axis=-1, keepdims=True)).astype(np.float32)


def unit_sphere_mesh(level):
    """The icosahedron split in four `level` times (shared midpoints), pushed to the unit
    sphere, wound outwards and scaled by 2 / (1 + inner) to straddle it. Vertices are numbered
    differently from mapray's; the triangles are the same."""
    g = 0.5 * (1.0 + math.sqrt(5.0))
    points = normalize(np.array(
        [[-1, g, 0], [1, g, 0], [-1, -g, 0], [1, -g, 0], [0, -1, g], [0, 1, g],
         [0, -1, -g], [0, 1, -g], [g, 0, -1], [g, 0, 1], [-g, 0, -1], [-g, 0, 1]],
        dtype=np.float32))
    tris = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11],
                     [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
                     [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9],
                     [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]], dtype=np.int64)
    for _ in range(level):
        a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
        edges = np.concatenate([np.stack([a, b], 1), np.stack([b, c], 1), np.stack([c, a], 1)])
        edges.sort(axis=1)
        unique, inverse = np.unique(edges, axis=0, return_inverse=True)
        mid = (len(points) + inverse.reshape(-1)).reshape(3, -1)
        points = np.concatenate([points, normalize(points[unique[:, 0]] + points[unique[:, 1]])])
        ab, bc, ca = mid
        tris = np.stack([np.stack([a, ab, ca], 1), np.stack([b, bc, ab], 1),
                         np.stack([c, ca, bc], 1), np.stack([ab, bc, ca], 1)], 1).reshape(-1, 3)
    pa, pb, pc = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    n = normalize(np.cross(pb - pa, pc - pa))
    inward = np.einsum("ij,ij->i", n, pa + pb + pc) < 0
    tris[inward] = tris[inward][:, [0, 2, 1]]
    n[inward] = -n[inward]
    inner = min(1.0, float(np.einsum("ij,ij->i", n, pa).min()))
    scale = np.float32(2.0 / (1.0 + inner))
    return points * scale, tris


def rotation(axis, degrees):
    """Right-handed, counter-clockwise about the axis (glm::rotate)."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m = np.eye(4)
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m


def world_from_object(transform):
    """translate * rotZ * rotY * rotX * scale (renderer/scene/scene_desc.cpp)."""
    unknown = set(transform) - {"translate", "rotate", "scale"}
    if unknown:
        raise NotImplementedError(f"transform keys {sorted(unknown)}")
    t = np.eye(4)
    t[:3, 3] = transform.get("translate", [0, 0, 0])
    rx, ry, rz = transform.get("rotate", [0, 0, 0])
    s = transform.get("scale", [1, 1, 1])
    s = [s] * 3 if isinstance(s, (int, float)) else s
    return t @ rotation(2, rz) @ rotation(1, ry) @ rotation(0, rx) @ np.diag([*s, 1.0])


def object_mesh(name, obj):
    """World-space float32 positions, triangles and (for the sphere) vertex normals."""
    kind = obj.get("type")
    normals = None
    if kind == "plane":
        points, tris = make_plane(obj.get("size", [1, 1]), obj.get("subdivisions", 1))
    elif kind == "box":
        points, tris = make_box(obj.get("size", [1, 1, 1]), obj.get("subdivisions", 1))
    elif kind == "sphere" and obj.get("tessellation", 0) > 0:
        points, tris = unit_sphere_mesh(obj["tessellation"])
        normals = normalize(points)
        points = points * np.float32(obj.get("radius", 1.0))
    else:
        raise NotImplementedError(f"objects.{name}: type {kind!r} (an analytic sphere or other "
                                  "shape has no translation here)")
    m = world_from_object(obj.get("transform", {}))
    linear = m[:3, :3]
    points = (points.astype(np.float64) @ linear.T + m[:3, 3]).astype(np.float32)
    if normals is not None:
        normals = normalize(normals.astype(np.float64) @ np.linalg.inv(linear))
    if np.linalg.det(linear) < 0:
        tris = tris[:, [0, 2, 1]]
    return points, tris.astype(np.uint32), normals


# ---------------------------------------------------------------------------------------------
# The Mitsuba scene.

def rgb(value):
    v = [float(value)] * 3 if isinstance(value, (int, float)) else [float(x) for x in value]
    return {"type": "rgb", "value": v}


def mitsuba_mesh(name, points, tris, normals, bsdf):
    props = mi.Properties()
    props["bsdf"] = bsdf
    mesh = mi.Mesh(name, len(points), len(tris), props=props,
                   has_vertex_normals=normals is not None)
    params = mi.traverse(mesh)
    params["vertex_positions"] = points.ravel()
    params["faces"] = tris.ravel()
    if normals is not None:
        params["vertex_normals"] = normals.ravel()
    params.update()
    return mesh


def scene_dict(desc, meshes):
    """The scene file as a Mitsuba scene dict; `meshes` from object_mesh, by object name."""
    render = desc.get("render", {})
    width, height = render.get("resolution", [640, 480])
    if any(float(b) != 0 for b in render.get("background", [0, 0, 0])):
        raise NotImplementedError("render.background other than black")
    camera = desc.get("camera", {})
    if camera.get("type", "perspective") != "perspective":
        raise NotImplementedError("camera.type other than perspective")
    scene = {
        "type": "scene",
        "integrator": {"type": "direct", "emitter_samples": 1, "bsdf_samples": 0},
        "sensor": {
            "type": "perspective",
            "fov": float(camera.get("fov", 45.0)),
            "fov_axis": "y",
            "near_clip": 1e-3,
            "far_clip": 1e7,
            "to_world": mi.ScalarTransform4f().look_at(
                origin=camera.get("position", [0, 0, 5]), target=camera.get("look_at", [0, 0, 0]),
                up=camera.get("up", [0, 1, 0])),
            "sampler": {"type": "independent", "sample_count": 1},
            "film": {"type": "hdrfilm", "width": width, "height": height,
                     "pixel_format": "rgb", "rfilter": {"type": "box"}},
        },
    }
    # mapray's faces are two-sided (the normal turns towards the ray); Mitsuba's diffuse is not.
    bsdfs = {}
    for name, mat in desc.get("materials", {}).items():
        if mat.get("type", "diffuse") != "diffuse" or isinstance(mat.get("albedo"), str):
            raise NotImplementedError(f"materials.{name}: only untextured diffuse")
        bsdfs[name] = mi.load_dict({"type": "twosided", "bsdf": {
            "type": "diffuse", "reflectance": rgb(mat.get("albedo", [0.8, 0.8, 0.8]))}})
    for name, light in desc.get("lights", {}).items():
        if light.get("type", "point") != "point":
            raise NotImplementedError(f"lights.{name}: only point lights")
        scene[f"light_{name}"] = {"type": "point", "position": light.get("position", [0, 5, 0]),
                                  "intensity": rgb(light.get("intensity", 10.0))}
    for name, obj in desc.get("objects", {}).items():
        points, tris, normals = meshes[name]
        scene[f"object_{name}"] = mitsuba_mesh(name, points, tris, normals, bsdfs[obj["material"]])
    return scene


def render_variant(desc, meshes, variant, repeats, image_path=None):
    mi.set_variant(variant)
    start = time.perf_counter()
    scene = mi.load_dict(scene_dict(desc, meshes))
    load_s = time.perf_counter() - start

    def render():
        start = time.perf_counter()
        image = np.array(mi.render(scene, spp=1, seed=next_seed[0]))  # waits for the kernels
        next_seed[0] += 1
        return time.perf_counter() - start, image

    next_seed = [0]
    warmup_s, image = render()
    times = [render()[0] for _ in range(repeats)]
    if image_path:
        mi.util.write_bitmap(str(image_path), image, write_async=False)
    return {"load_s": load_s, "warmup_s": warmup_s, "render_s": statistics.median(times),
            "render_min_s": min(times), "render_times_s": times}


# ---------------------------------------------------------------------------------------------
# mapray.

def run_mapray(binary, scene, out_dir, repeats, threads):
    cmd = [str(binary), "bench", str(scene), "-o", str(out_dir), "--repeats", str(repeats),
           "--threads", str(threads), "--quiet"]
    subprocess.run(cmd, check=True, cwd=ROOT)
    bench = json.loads((out_dir / "bench.json").read_text())
    times = bench["time_s"]
    # A mapray from before the colour-only film times the full one alone: said in "film".
    colour = "render_colour" in times
    return {"render_s": times["render_colour" if colour else "render"],
            "film": "colour" if colour else "full", "render_full_s": times["render"],
            "build_s": times.get("build"), "rays": bench.get("rays")}


def mapray_image(binary, scene, path, threads):
    subprocess.run([str(binary), "render", str(scene), "-o", str(path), "--threads",
                    str(threads), "--quiet"], check=True, cwd=ROOT)


def read_rgb(path):
    mi.set_variant("scalar_rgb")
    return np.array(mi.Bitmap(str(path)), dtype=np.float64)[..., :3]


def compare(mitsuba_path, mapray_path):
    a, b = read_rgb(mitsuba_path), read_rgb(mapray_path)
    mean_a, mean_b = a.mean(axis=(0, 1)), b.mean(axis=(0, 1))
    # Blurred over 8x8 blocks, where 1-spp noise averages out but geometry still shows.
    h, w = (a.shape[0] // 8) * 8, (a.shape[1] // 8) * 8
    block = lambda x: x[:h, :w].reshape(h // 8, 8, w // 8, 8, 3).mean(axis=(1, 3))  # noqa: E731
    ba, bb = block(a), block(b)
    return {
        "mean_rgb_mitsuba": mean_a.tolist(),
        "mean_rgb_mapray": mean_b.tolist(),
        "mean_relative_difference": float(abs(mean_a.mean() - mean_b.mean()) / mean_b.mean()),
        "rmse": float(np.sqrt(((a - b) ** 2).mean())),
        "rmse_8x8_blocks": float(np.sqrt(((ba - bb) ** 2).mean())),
        "relative_rmse_8x8_blocks": float(np.sqrt(((ba - bb) ** 2).mean()) / bb.mean()),
    }


# ---------------------------------------------------------------------------------------------

def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scenes", nargs="*", default=DEFAULT_SCENES,
                        help="scene files (default: the two bench scenes)")
    parser.add_argument("--threads", type=int, default=0, help="worker threads (0: all cores)")
    parser.add_argument("--repeats", type=int, default=5, help="timed renders per measurement")
    parser.add_argument("--mapray", default="build/mapray", help="the mapray binary")
    parser.add_argument("--output", default="out/peers/mitsuba.json", help="results (JSON)")
    parser.add_argument("--validate", action="store_true",
                        help="also write both renderers' images next to the JSON and compare")
    args = parser.parse_args()

    output = ROOT / args.output
    out_dir = output.parent
    out_dir.mkdir(parents=True, exist_ok=True)
    binary = ROOT / args.mapray
    threads = args.threads if args.threads > 0 else os.cpu_count()

    mi.set_log_level(mi.LogLevel.Warn)
    dr.set_thread_count(threads)  # the pool both variants render with

    results = []
    for scene_arg in args.scenes:
        scene = Path(scene_arg)
        scene_path = scene if scene.is_absolute() else ROOT / scene
        desc = tomllib.loads(scene_path.read_text())
        stem = scene_path.stem
        print(f"== {scene_arg}", flush=True)
        start = time.perf_counter()
        meshes = {name: object_mesh(name, obj) for name, obj in desc.get("objects", {}).items()}
        mesh_s = time.perf_counter() - start
        triangles = sum(len(m[1]) for m in meshes.values())
        row = {"scene": scene_arg, "triangles": triangles, "mesh_build_s": mesh_s,
               "mitsuba": {}}
        for variant in VARIANTS:
            image = out_dir / f"{stem}.mitsuba.{variant}.exr" if args.validate else None
            r = render_variant(desc, meshes, variant, args.repeats, image)
            row["mitsuba"][variant] = r
            print(f"   mitsuba {variant:12s} load {r['load_s']:.3f} s  warm-up "
                  f"{r['warmup_s']:.3f} s  render median {r['render_s']:.3f} s", flush=True)
        row["mapray"] = run_mapray(binary, scene_path, out_dir / "mapray" / stem, args.repeats,
                                   threads)
        print(f"   mapray               build {row['mapray']['build_s']:.3f} s  "
              f"render median {row['mapray']['render_s']:.3f} s "
              f"({row['mapray']['film']} film; full {row['mapray']['render_full_s']:.3f} s)",
              flush=True)
        row["ratio"] = {v: row["mitsuba"][v]["render_s"] / row["mapray"]["render_s"]
                        for v in VARIANTS}
        if args.validate:
            mapray_exr = out_dir / f"{stem}.mapray.exr"
            mapray_image(binary, scene_path, mapray_exr, threads)
            row["validation"] = {
                v: compare(out_dir / f"{stem}.mitsuba.{v}.exr", mapray_exr) for v in VARIANTS}
        results.append(row)

    header = (f"{'scene':34s} {'triangles':>9s} {'mapray s':>9s} {'scalar_rgb s':>12s} "
              f"{'llvm_ad_rgb s':>13s} {'scalar/mapray':>13s} {'llvm/mapray':>11s}")
    print()
    print(f"threads {threads}, 1 spp; mapray: median of {args.repeats}, "
          f"Mitsuba: median of {args.repeats} after a warm-up")
    print(header)
    for r in results:
        m = r["mitsuba"]
        print(f"{r['scene']:34s} {r['triangles']:9d} {r['mapray']['render_s']:9.3f} "
              f"{m['scalar_rgb']['render_s']:12.3f} {m['llvm_ad_rgb']['render_s']:13.3f} "
              f"{r['ratio']['scalar_rgb']:13.2f} {r['ratio']['llvm_ad_rgb']:11.2f}")
    print()
    print("scene load (s): meshes built in numpy once; Mitsuba load_dict per variant (its BVH);"
          " mapray time_s.build")
    print(f"{'scene':34s} {'numpy':>9s} {'scalar_rgb':>12s} {'llvm_ad_rgb':>13s} {'mapray':>9s}")
    for r in results:
        m = r["mitsuba"]
        print(f"{r['scene']:34s} {r['mesh_build_s']:9.3f} {m['scalar_rgb']['load_s']:12.3f} "
              f"{m['llvm_ad_rgb']['load_s']:13.3f} {r['mapray']['build_s']:9.3f}")
    if args.validate:
        for r in results:
            for v, c in r["validation"].items():
                print(f"validation {r['scene']} {v}: mean relative difference "
                      f"{c['mean_relative_difference']:.4f}, relative RMSE of 8x8 block means "
                      f"{c['relative_rmse_8x8_blocks']:.4f}")

    report = {
        "threads": threads,
        "repeats": args.repeats,
        "spp": 1,
        "mitsuba_version": mi.__version__,
        "drjit_version": dr.__version__,
        "mitsuba_embree": bool(mi.MI_ENABLE_EMBREE),
        "python": platform.python_version(),
        "mitsuba_timing": "median of repeats after one warm-up render, image materialised",
        "mapray_timing": "time_s.render of `mapray bench` (median of repeats)",
        "scenes": results,
    }
    output.write_text(json.dumps(report, indent=2) + "\n")
    print(f"results: {output.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
