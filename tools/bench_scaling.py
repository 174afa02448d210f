#!/usr/bin/env python3
"""How cost grows with the scene: `mapray bench` over a range of triangle counts, for every
shadow method, and a chart of frame time and visibility-query time against triangles.

Usage: bench_scaling.py -o DIR [--mapray BIN] [--scene SCENE] [--object NAME] [--light NAME]
                        [--subdivisions 9,29,91,289,913] [--methods ray,map,...]
                        [--resolution N] [--repeats N] [--threads N]

The object's `subdivisions` (a box: 12 s^2 triangles, so 9..913 is about 10^3..10^7) is set
for each run, and the light's shadow method for each method; every other setting is the
scene's. Per run, bench.json gives the render time, the two Embree replays of the render's
own rays (one by one and in its packets) and the light's visibility queries alone (technique
and exact rays over the same points). Writes DIR/scaling.csv and DIR/scaling.png (matplotlib;
Debian: python3-matplotlib) and prints the table, with the triangle count above which each
method's queries are faster than exact rays (the crossover), where there is one.

Methods: ray, map (the scene's map settings, 5x5 PCF unless the scene says otherwise),
map-none (one tap), hybrid, volume, planar (onto --receiver), projective (--occluders).
Run by hand; a 10^7-triangle frame takes seconds to build and about 2 GB.
"""

import argparse
import csv
import json
import os
import subprocess
import sys

METHOD_SETTINGS = {
    "ray": ['lights.{light}.shadow.method="ray"'],
    "map": ['lights.{light}.shadow.method="map"'],
    "map-none": ['lights.{light}.shadow.method="map"', 'lights.{light}.shadow.filter="none"'],
    "hybrid": ['lights.{light}.shadow.method="hybrid"'],
    "volume": ['lights.{light}.shadow.method="volume"'],
    "planar": ['lights.{light}.shadow.method="planar"',
               'lights.{light}.shadow.receiver="{receiver}"'],
    "projective": ['lights.{light}.shadow.method="projective"',
                   'lights.{light}.shadow.occluders=["{object}"]'],
}

COLUMNS = ["subdivisions", "triangles", "method", "render_s", "embree_single_s",
           "embree_packet_s", "build_s", "technique_query_ns", "ray_query_ns", "speedup",
           "mismatch"]


def bench(args, subdivisions, method, out_dir):
    sets = [f"objects.{args.object}.subdivisions={subdivisions}",
            f"render.resolution=[{args.resolution},{args.resolution}]"]
    for s in METHOD_SETTINGS[method]:
        sets.append(s.format(light=args.light, receiver=args.receiver, object=args.object))
    command = [args.mapray, "bench", args.scene, "-o", out_dir, "--repeats", str(args.repeats),
               "--quiet"]
    if args.threads:
        command += ["--threads", str(args.threads)]
    for s in sets:
        command += ["--set", s]
    subprocess.run(command, check=True)
    with open(os.path.join(out_dir, "bench.json")) as f:
        return json.load(f)


def row_of(result, subdivisions, method, light):
    times = result["time_s"]
    shadow = result["approximations"].get(f"lights.{light}.shadow", {})
    lookups = shadow.get("lookups") or {}
    technique = lookups.get("technique_queries_per_s", 0.0)
    rays = lookups.get("ray_queries_per_s", 0.0)
    return {
        "subdivisions": subdivisions,
        "triangles": 12 * subdivisions * subdivisions,
        "method": method,
        "render_s": times["render"],
        "embree_single_s": times["embree_single"],
        "embree_packet_s": times["embree_packet"],
        "build_s": times["build"],
        "technique_query_ns": 1e9 / technique if technique > 0 else float("nan"),
        "ray_query_ns": 1e9 / rays if rays > 0 else float("nan"),
        "speedup": technique / rays if rays > 0 else float("nan"),
        "mismatch": lookups.get("mismatch_fraction", float("nan")),
    }


def crossover(rows, method):
    """The first triangle count from which the method's queries stay faster than rays."""
    points = sorted((r["triangles"], r["speedup"]) for r in rows if r["method"] == method)
    for i, (triangles, _) in enumerate(points):
        if all(s > 1.0 for _, s in points[i:]):
            return triangles
    return None


def chart(rows, methods, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (frame, query) = plt.subplots(1, 2, figsize=(12, 4.8))
    base = sorted((r for r in rows if r["method"] == methods[0]), key=lambda r: r["triangles"])
    tris = [r["triangles"] for r in base]
    frame.plot(tris, [r["render_s"] for r in base], "o-", label="mapray render")
    frame.plot(tris, [r["embree_single_s"] for r in base], "s--", label="Embree, one ray at a time")
    frame.plot(tris, [r["embree_packet_s"] for r in base], "^--", label="Embree, render's packets")
    frame.set_title(f"frame ({methods[0]} shadows): the render against its own rays")
    query.plot(tris, [r["ray_query_ns"] for r in base], "k.-", label="exact ray")
    for method in methods:
        if method == "ray":
            continue
        mine = sorted((r for r in rows if r["method"] == method), key=lambda r: r["triangles"])
        query.plot([r["triangles"] for r in mine], [r["technique_query_ns"] for r in mine], "o-",
                   label=method)
    query.set_title("visibility query time per point")
    for axis, label in ((frame, "seconds"), (query, "ns per query")):
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("triangles")
        axis.set_ylabel(label)
        axis.grid(True, which="both", alpha=0.3)
        axis.legend(fontsize=8)
    fig.tight_layout()
    temporary = path + ".tmp.png"
    fig.savefig(temporary, dpi=110)
    os.replace(temporary, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    parser.add_argument("-o", "--out", required=True)
    parser.add_argument("--mapray", default=os.path.join(root, "build", "mapray"))
    parser.add_argument("--scene", default=os.path.join(root, "scenes/shadows/spot-bench.toml"))
    parser.add_argument("--object", default="block")
    parser.add_argument("--light", default="spot")
    parser.add_argument("--receiver", default="floor")
    parser.add_argument("--subdivisions", default="9,29,91,289,913")
    parser.add_argument("--methods", default="ray,map,map-none,hybrid,volume,planar,projective")
    parser.add_argument("--resolution", type=int, default=512)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, default=0)
    args = parser.parse_args()
    methods = args.methods.split(",")
    for m in methods:
        if m not in METHOD_SETTINGS:
            sys.exit(f"bench_scaling: unknown method '{m}' (one of {', '.join(METHOD_SETTINGS)})")
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for subdivisions in [int(s) for s in args.subdivisions.split(",")]:
        for method in methods:
            out_dir = os.path.join(args.out, f"s{subdivisions}-{method}")
            result = bench(args, subdivisions, method, out_dir)
            row = row_of(result, subdivisions, method, args.light)
            rows.append(row)
            print(f"{row['triangles']:>10} {method:<11} render {row['render_s']:.4f} s  "
                  f"embree {row['embree_single_s']:.4f} / {row['embree_packet_s']:.4f} s  "
                  f"query {row['technique_query_ns']:.1f} ns (rays {row['ray_query_ns']:.1f} ns, "
                  f"{row['speedup']:.2f}x)", flush=True)
    with open(os.path.join(args.out, "scaling.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    for method in methods:
        if method == "ray":
            continue
        mine = [r["technique_query_ns"] for r in rows if r["method"] == method]
        spread = max(mine) / min(mine) - 1.0 if mine and min(mine) > 0 else float("nan")
        at = crossover(rows, method)
        print(f"{method}: query time varies by {spread * 100:.0f}% over the range; "
              f"faster than rays {'from ' + str(at) + ' triangles' if at else 'nowhere in it'}")
    chart(rows, methods, os.path.join(args.out, "scaling.png"))
    print(f"bench_scaling: {args.out}/scaling.csv, {args.out}/scaling.png")


if __name__ == "__main__":
    main()
