#!/usr/bin/env python3
"""Generate the small meshes used by the ompl_manip demo models (standard library only).

Writes, next to the URDFs (default: ../meshes relative to this script):
  table_top.stl  binary STL, closed box 1.2 x 0.8 x 0.04 m centred at the origin, each face
                 subdivided into a grid (6 x 4 cells along X x Y, 1 cell along Z):
                 136 triangles, outward normals, counter-clockwise winding.
  bottle.obj     Wavefront OBJ, closed unit cylinder: radius 1, height 1 (z = -0.5 .. 0.5),
                 32 segments, 66 vertices, 128 triangles with capped ends, outward winding.
                 bottle_mesh.urdf scales it by "0.03 0.03 0.2" (radius 0.03 m, length 0.2 m).

The output is deterministic, so regenerating gives byte-identical files.
Usage: python3 make_meshes.py [output_dir]
"""
import math
import os
import struct
import sys

# ---------------------------------------------------------------- table top (box mesh)
TABLE_TOP_SIZE = (1.2, 0.8, 0.04)  # X, Y, Z [m]
TABLE_TOP_CELLS = (6, 4, 1)        # grid cells along X, Y, Z


def box_grid_triangles(size, cells):
    """Triangles (3 vertices each) of a closed, subdivided axis-aligned box centred at 0.

    Each face uses (u, v) tangent axes with u x v = outward normal, so the quads
    (i,j) (i+1,j) (i+1,j+1) (i,j+1) are counter-clockwise seen from outside.
    Faces share their edge vertices exactly, so the mesh is watertight.
    """
    half = [s / 2.0 for s in size]
    # (normal axis, sign, u axis, v axis) with u x v = sign * e_normal
    faces = [(0, +1, 1, 2), (0, -1, 2, 1),
             (1, +1, 2, 0), (1, -1, 0, 2),
             (2, +1, 0, 1), (2, -1, 1, 0)]
    tris = []
    for n, sign, u, v in faces:
        nu, nv = cells[u], cells[v]

        def point(i, j):
            p = [0.0, 0.0, 0.0]
            p[n] = sign * half[n]
            p[u] = -half[u] + size[u] * i / nu
            p[v] = -half[v] + size[v] * j / nv
            return tuple(p)

        for i in range(nu):
            for j in range(nv):
                a, b, c, d = point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)
                tris.append((a, b, c))
                tris.append((a, c, d))
    return tris


def normal(a, b, c):
    ux, uy, uz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    vx, vy, vz = c[0] - a[0], c[1] - a[1], c[2] - a[2]
    nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
    length = math.sqrt(nx * nx + ny * ny + nz * nz)
    return (nx / length, ny / length, nz / length)


def write_binary_stl(path, tris, header_text):
    # The 80-byte header must not start with "solid" (readers would take it for ASCII STL).
    header = header_text.encode("ascii")[:80].ljust(80, b" ")
    assert not header.lower().startswith(b"solid")
    with open(path, "wb") as f:
        f.write(header)
        f.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            f.write(struct.pack("<3f", *normal(a, b, c)))
            for p in (a, b, c):
                f.write(struct.pack("<3f", *p))
            f.write(struct.pack("<H", 0))


# ---------------------------------------------------------------- bottle (unit cylinder)
BOTTLE_SEGMENTS = 32


def unit_cylinder(segments):
    """Vertices and 1-based triangle faces of a closed cylinder r = 1, z = -0.5 .. 0.5."""
    verts = []
    for z in (-0.5, 0.5):                      # bottom ring 1..n, top ring n+1..2n
        for k in range(segments):
            t = 2.0 * math.pi * k / segments
            verts.append((math.cos(t), math.sin(t), z))
    verts.append((0.0, 0.0, -0.5))            # bottom centre 2n+1
    verts.append((0.0, 0.0, 0.5))             # top centre    2n+2
    bc, tc = 2 * segments + 1, 2 * segments + 2
    faces = []
    for k in range(segments):
        k1 = (k + 1) % segments
        b0, b1 = 1 + k, 1 + k1
        t0, t1 = 1 + segments + k, 1 + segments + k1
        faces.append((b0, b1, t1))             # side, normal radially outwards
        faces.append((b0, t1, t0))
        faces.append((tc, t0, t1))             # top cap, normal +z
        faces.append((bc, b1, b0))             # bottom cap, normal -z
    return verts, faces


def write_obj(path, verts, faces, comment):
    with open(path, "w", newline="\n") as f:
        for line in comment:
            f.write("# %s\n" % line)
        f.write("o bottle\n")
        for x, y, z in verts:
            f.write("v %.9f %.9f %.9f\n" % (x + 0.0, y + 0.0, z + 0.0))
        for a, b, c in faces:
            f.write("f %d %d %d\n" % (a, b, c))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.normpath(os.path.join(here, "..", "meshes"))
    out = sys.argv[1] if len(sys.argv) > 1 else default
    os.makedirs(out, exist_ok=True)

    tris = box_grid_triangles(TABLE_TOP_SIZE, TABLE_TOP_CELLS)
    stl = os.path.join(out, "table_top.stl")
    write_binary_stl(stl, tris, "ompl_manip table_top 1.2x0.8x0.04 m box, make_meshes.py")
    print("wrote %s: %d triangles, %d bytes" % (stl, len(tris), os.path.getsize(stl)))

    verts, faces = unit_cylinder(BOTTLE_SEGMENTS)
    obj = os.path.join(out, "bottle.obj")
    write_obj(obj, verts, faces, [
        "ompl_manip bottle: closed unit cylinder, radius 1, height 1 (z = -0.5 .. 0.5),",
        "%d segments; generated by demos/models/tools/make_meshes.py" % BOTTLE_SEGMENTS,
        "scale \"0.03 0.03 0.2\" in bottle_mesh.urdf gives radius 0.03 m, length 0.2 m",
    ])
    print("wrote %s: %d vertices, %d triangles, %d bytes"
          % (obj, len(verts), len(faces), os.path.getsize(obj)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
