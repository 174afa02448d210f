#!/usr/bin/python3
"""Writes scenes/assets/smoke_ball.vdb with Debian's python3-openvdb (pyopenvdb), a tool other
than mapray, so that `type = "vdb"` is tested on a file it did not write. Run by hand (not part
of the build or the tests, which read the committed file):

    apt-get install python3-openvdb && /usr/bin/python3 tools/make_vdb_asset.py [output]

The file holds two grids over a ball of radius 1 (voxel size 1/16, 40 voxels a side):
  density   float: 0.5 + 0.5 sin(4x) cos(3y) sin(5z) inside the ball, background 0 outside
  velocity  vec3s: (-y, x, 0), the ball turning about its z axis (an RGB texture)
  mask      bool: on inside the ball (a grid of a type no texture reads, for the error test)
"""

import math
import os
import sys

import pyopenvdb as vdb

VOXEL = 1.0 / 16.0
REACH = 20  # voxels from the centre on each axis


def density(x, y, z):
    return 0.5 + 0.5 * math.sin(4.0 * x) * math.cos(3.0 * y) * math.sin(5.0 * z)


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "scenes", "assets", "smoke_ball.vdb")
    scalar = vdb.FloatGrid(background=0.0)
    vector = vdb.Vec3SGrid()
    mask = vdb.BoolGrid()
    for grid, name in ((scalar, "density"), (vector, "velocity"), (mask, "mask")):
        grid.transform = vdb.createLinearTransform(voxelSize=VOXEL)
        grid.name = name
    scalar_access, vector_access = scalar.getAccessor(), vector.getAccessor()
    mask_access = mask.getAccessor()
    for i in range(-REACH, REACH + 1):
        for j in range(-REACH, REACH + 1):
            for k in range(-REACH, REACH + 1):
                x, y, z = i * VOXEL, j * VOXEL, k * VOXEL
                if x * x + y * y + z * z > 1.0:
                    continue
                scalar_access.setValueOn((i, j, k), density(x, y, z))
                vector_access.setValueOn((i, j, k), (-y, x, 0.0))
                mask_access.setValueOn((i, j, k), True)
    scalar["written_by"] = "tools/make_vdb_asset.py (pyopenvdb)"
    vdb.write(path, grids=[scalar, vector, mask])
    print(f"wrote {path}: {scalar.activeVoxelCount()} voxels per grid")


if __name__ == "__main__":
    main()
