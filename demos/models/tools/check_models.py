#!/usr/bin/env python3
"""Sanity checks for the ompl_manip demo models (python3 standard library only).

For every *.urdf in demos/models (or the files given on the command line):
  * well-formed XML, <robot name>, unique link/joint names, one root, a tree;
  * joints: known type, parent/child exist, revolute/prismatic have lower < upper,
    effort and velocity; axis non-zero;
  * inertials: mass > 0, inertia positive definite and obeying the triangle inequality;
  * meshes: file exists relative to the URDF, parses (binary/ASCII STL, OBJ), is closed
    (every edge used by exactly two triangles, in opposite directions) with outward normals
    (positive signed volume); prints the scaled bounding box;
  * robots (models with moving joints): approximate clearance between every pair of
    links that are not directly joined by a revolute joint (a prismatic joint's two links are
    checked: a sliding link stays clear of its parent) (primitive shapes, surface sampling
    against signed distance functions) at a few named configurations; a negative value = self-collision.
Usage: python3 check_models.py [--random N] [file.urdf ...]   (exit code 0 = all passed)
"""
import glob
import math
import os
import struct
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = os.path.normpath(os.path.join(HERE, ".."))
PI = math.pi

# Named configurations checked for self-clearance (joint name -> value, others 0).
NAMED_CONFIGS = {
    "ur5": {
        "zero": {},
        "ready": {"shoulder_lift_joint": -PI / 2, "elbow_joint": PI / 2,
                  "wrist_1_joint": -PI / 2, "wrist_2_joint": -PI / 2},
        "upright": {"shoulder_lift_joint": -PI / 2, "wrist_1_joint": -PI / 2},
    },
    "arm7": {
        "zero": {},
        "bent": {"joint_2": PI / 4, "joint_4": -PI / 2, "joint_6": PI / 4},
    },
    "dual_arm": {
        "zero": {},
        # both grasp frames 5 cm above a 0.75 m table top at (0.6, +-0.25, 0.80), fingers down
        # (see tests/test_dual_arm_model.cpp for the closed form)
        "reach": {"left_s1": 0.8672, "left_e1": -1.2409, "left_w1": 1.0335,
                  "right_s1": 0.8672, "right_e1": -1.2409, "right_w1": 1.0335},
        "forward": {"left_s1": PI / 2, "right_s1": PI / 2},
    },
    "humanoid": {
        "zero": {},
        # the stand of demos/models/README.md (knees bent, soles flat, arms slightly away)
        "stand": {"left_hip_pitch": -0.35, "left_knee": 0.7, "left_ankle_pitch": -0.35,
                  "right_hip_pitch": -0.35, "right_knee": 0.7, "right_ankle_pitch": -0.35,
                  "left_shoulder_roll": 0.15, "right_shoulder_roll": -0.15,
                  "left_elbow": -0.3, "right_elbow": -0.3},
    },
    "planar3": {
        "zero": {},
        "folded": {"j2": PI / 2, "j3": PI / 2},
    },
    "cabinet": {
        "closed": {},
        "open": {"drawer_joint": 0.3},
    },
}


# ---------------------------------------------------------------- small linear algebra
def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def identity():
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def rpy_matrix(r, p, y):
    """R = Rz(y) Ry(p) Rx(r) (URDF convention)."""
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return [[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr]]


def tf(R, t):
    return [[R[0][0], R[0][1], R[0][2], t[0]],
            [R[1][0], R[1][1], R[1][2], t[1]],
            [R[2][0], R[2][1], R[2][2], t[2]],
            [0.0, 0.0, 0.0, 1.0]]


def axis_angle(axis, angle):
    x, y, z = axis
    c, s, v = math.cos(angle), math.sin(angle), 1.0 - math.cos(angle)
    return [[x * x * v + c, x * y * v - z * s, x * z * v + y * s],
            [x * y * v + z * s, y * y * v + c, y * z * v - x * s],
            [x * z * v - y * s, y * z * v + x * s, z * z * v + c]]


def apply(T, p):
    return tuple(T[i][0] * p[0] + T[i][1] * p[1] + T[i][2] * p[2] + T[i][3] for i in range(3))


def inverse(T):
    R = [[T[j][i] for j in range(3)] for i in range(3)]
    t = [-sum(R[i][k] * T[k][3] for k in range(3)) for i in range(3)]
    return tf(R, t)


def floats(text, n, default):
    if text is None:
        return list(default)
    vals = [float(v) for v in text.split()]
    if len(vals) != n:
        raise ValueError("expected %d numbers, got %r" % (n, text))
    return vals


def origin_tf(elem):
    if elem is None:
        return identity()
    xyz = floats(elem.get("xyz"), 3, (0, 0, 0))
    rpy = floats(elem.get("rpy"), 3, (0, 0, 0))
    return tf(rpy_matrix(*rpy), xyz)


# ---------------------------------------------------------------- model parsing
class Model:
    def __init__(self, path):
        self.path = path
        self.root_elem = ET.parse(path).getroot()  # raises on malformed XML
        self.name = self.root_elem.get("name")
        self.links = {}    # name -> element
        self.joints = {}   # name -> element
        self.link_order = []
        self.joint_order = []
        for l in self.root_elem.findall("link"):
            self.link_order.append(l.get("name"))
            self.links.setdefault(l.get("name"), []).append(l)
        for j in self.root_elem.findall("joint"):
            self.joint_order.append(j.get("name"))
            self.joints.setdefault(j.get("name"), []).append(j)

    def link(self, name):
        return self.links[name][0]

    def joint(self, name):
        return self.joints[name][0]


def structure_errors(m):
    errs = []
    if m.root_elem.tag != "robot" or not m.name:
        errs.append("root element must be <robot name=...>")
    for kind, table in (("link", m.links), ("joint", m.joints)):
        for n, elems in table.items():
            if not n:
                errs.append("%s without name" % kind)
            if len(elems) > 1:
                errs.append("duplicate %s name %r" % (kind, n))
    children = {}
    for jn in m.joint_order:
        j = m.joint(jn)
        jtype = j.get("type")
        parent = j.find("parent").get("link") if j.find("parent") is not None else None
        child = j.find("child").get("link") if j.find("child") is not None else None
        if jtype not in ("revolute", "continuous", "prismatic", "fixed", "floating", "planar"):
            errs.append("joint %s: bad type %r" % (jn, jtype))
        for end, ln in (("parent", parent), ("child", child)):
            if ln not in m.links:
                errs.append("joint %s: %s link %r does not exist" % (jn, end, ln))
        if child in children:
            errs.append("link %s has two parent joints" % child)
        children[child] = jn
        if jtype in ("revolute", "continuous", "prismatic"):
            ax = floats(j.find("axis").get("xyz") if j.find("axis") is not None else None, 3, (1, 0, 0))
            if math.sqrt(sum(a * a for a in ax)) < 1e-12:
                errs.append("joint %s: zero axis" % jn)
            lim = j.find("limit")
            if jtype in ("revolute", "prismatic"):
                if lim is None:
                    errs.append("joint %s: missing <limit>" % jn)
                else:
                    lo, hi = float(lim.get("lower", 0)), float(lim.get("upper", 0))
                    if not lo < hi:
                        errs.append("joint %s: lower %g >= upper %g" % (jn, lo, hi))
            if lim is None or lim.get("effort") is None or lim.get("velocity") is None:
                errs.append("joint %s: effort/velocity not set" % jn)
    roots = [l for l in m.link_order if l not in children]
    if len(roots) != 1:
        errs.append("expected exactly one root link, found %s" % roots)
    # every link reachable from the root (no cycles)
    if len(roots) == 1:
        seen, stack = set(), [roots[0]]
        while stack:
            l = stack.pop()
            if l in seen:
                errs.append("cycle at link %s" % l)
                break
            seen.add(l)
            stack.extend(m.joint(jn).find("child").get("link") for jn in m.joint_order
                         if m.joint(jn).find("parent").get("link") == l)
        if seen != set(m.link_order):
            errs.append("links not connected to the root: %s" % sorted(set(m.link_order) - seen))
    m.root = roots[0] if roots else None
    m.parent_joint = children
    return errs


def inertial_errors(m):
    errs = []
    for ln in m.link_order:
        inertial = m.link(ln).find("inertial")
        if inertial is None:
            continue
        mass = float(inertial.find("mass").get("value"))
        if not mass > 0:
            errs.append("link %s: mass %g <= 0" % (ln, mass))
        I = inertial.find("inertia")
        g = lambda k: float(I.get(k, 0))
        ixx, iyy, izz, ixy, ixz, iyz = g("ixx"), g("iyy"), g("izz"), g("ixy"), g("ixz"), g("iyz")
        d1 = ixx
        d2 = ixx * iyy - ixy * ixy
        d3 = (ixx * (iyy * izz - iyz * iyz) - ixy * (ixy * izz - iyz * ixz)
              + ixz * (ixy * iyz - iyy * ixz))
        if not (d1 > 0 and d2 > 0 and d3 > 0):
            errs.append("link %s: inertia not positive definite" % ln)
        eps = 1e-12
        if ixx + iyy < izz - eps or ixx + izz < iyy - eps or iyy + izz < ixx - eps:
            errs.append("link %s: inertia violates the triangle inequality" % ln)
    return errs


# ---------------------------------------------------------------- meshes
def read_stl(path):
    data = open(path, "rb").read()
    tris = []
    if len(data) >= 84:
        n = struct.unpack("<I", data[80:84])[0]
        if len(data) == 84 + 50 * n:
            for k in range(n):
                vals = struct.unpack("<12f", data[84 + 50 * k: 84 + 50 * k + 48])
                tris.append((vals[3:6], vals[6:9], vals[9:12]))
            return tris
    verts = [tuple(float(v) for v in line.split()[1:4])
             for line in data.decode("ascii").splitlines() if line.strip().startswith("vertex")]
    return [tuple(verts[i:i + 3]) for i in range(0, len(verts), 3)]


def read_obj(path):
    verts, tris = [], []
    for line in open(path):
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v":
            verts.append(tuple(float(v) for v in parts[1:4]))
        elif parts[0] == "f":
            idx = [int(p.split("/")[0]) for p in parts[1:]]
            idx = [i - 1 if i > 0 else len(verts) + i for i in idx]
            for k in range(1, len(idx) - 1):  # fan-triangulate polygons
                tris.append((verts[idx[0]], verts[idx[k]], verts[idx[k + 1]]))
    return tris


def mesh_report(path, scale):
    ext = os.path.splitext(path)[1].lower()
    tris = read_stl(path) if ext == ".stl" else read_obj(path) if ext == ".obj" else None
    if tris is None:
        return None, ["unsupported mesh type %s" % ext]
    errs = []
    key = lambda p: tuple(round(c, 7) for c in p)
    directed = {}
    volume = 0.0
    for a, b, c in tris:
        ka, kb, kc = key(a), key(b), key(c)
        for e in ((ka, kb), (kb, kc), (kc, ka)):
            directed[e] = directed.get(e, 0) + 1
        volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                   + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
    bad = [e for e, n in directed.items() if n != 1 or directed.get((e[1], e[0]), 0) != 1]
    if bad:
        errs.append("%s: not closed/consistently oriented (%d bad edges)" % (path, len(bad)))
    if volume <= 0:
        errs.append("%s: signed volume %g <= 0 (inward normals?)" % (path, volume))
    pts = [p for t in tris for p in t]
    lo = [min(p[i] for p in pts) * scale[i] for i in range(3)]
    hi = [max(p[i] for p in pts) * scale[i] for i in range(3)]
    info = "%d triangles, closed, scaled bbox [%s] .. [%s], scaled volume %.6g m^3" % (
        len(tris), " ".join("%.4g" % v for v in lo), " ".join("%.4g" % v for v in hi),
        volume * scale[0] * scale[1] * scale[2])
    return info, errs


def mesh_errors(m, verbose):
    errs = []
    base = os.path.dirname(os.path.abspath(m.path))
    for ln in m.link_order:
        for kind in ("visual", "collision"):
            for g in m.link(ln).findall(kind):
                mesh = g.find("geometry/mesh")
                if mesh is None:
                    continue
                fn = mesh.get("filename")
                if "://" in fn:
                    errs.append("link %s: mesh path %s is not relative" % (ln, fn))
                    continue
                full = os.path.join(base, fn)
                if not os.path.exists(full):
                    errs.append("link %s: mesh %s not found" % (ln, full))
                    continue
                scale = floats(mesh.get("scale"), 3, (1, 1, 1))
                info, e = mesh_report(full, scale)
                errs += e
                if verbose and info:
                    print("    mesh %s (%s of %s, scale %s): %s" % (fn, kind, ln, mesh.get("scale"), info))
    return errs


# ---------------------------------------------------------------- kinematics and shapes
def forward_kinematics(m, q):
    """World (root) transform of every link for joint values q (dict, default 0)."""
    T = {m.root: identity()}
    order = [m.root]
    while order:
        l = order.pop()
        for jn in m.joint_order:
            j = m.joint(jn)
            if j.find("parent").get("link") != l:
                continue
            child = j.find("child").get("link")
            Tj = mat_mul(T[l], origin_tf(j.find("origin")))
            jtype = j.get("type")
            v = q.get(jn, 0.0)
            if jtype in ("revolute", "continuous"):
                ax = floats(j.find("axis").get("xyz"), 3, (1, 0, 0))
                n = math.sqrt(sum(a * a for a in ax))
                Tj = mat_mul(Tj, tf(axis_angle([a / n for a in ax], v), (0, 0, 0)))
            elif jtype == "prismatic":
                ax = floats(j.find("axis").get("xyz"), 3, (1, 0, 0))
                Tj = mat_mul(Tj, tf([[1, 0, 0], [0, 1, 0], [0, 0, 1]], [a * v for a in ax]))
            T[child] = Tj
            order.append(child)
    return T


def link_shapes(m, ln):
    shapes = []
    for c in m.link(ln).findall("collision"):
        g = c.find("geometry")[0]
        T = origin_tf(c.find("origin"))
        if g.tag == "box":
            shapes.append(("box", T, [v / 2 for v in floats(g.get("size"), 3, None)]))
        elif g.tag == "cylinder":
            shapes.append(("cylinder", T, (float(g.get("radius")), float(g.get("length")) / 2)))
        elif g.tag == "sphere":
            shapes.append(("sphere", T, (float(g.get("radius")),)))
        # meshes are not used for the self-clearance estimate
    return shapes


def sdf(kind, dims, p):
    x, y, z = p
    if kind == "box":
        qx, qy, qz = abs(x) - dims[0], abs(y) - dims[1], abs(z) - dims[2]
        out = math.sqrt(max(qx, 0) ** 2 + max(qy, 0) ** 2 + max(qz, 0) ** 2)
        return out + min(max(qx, qy, qz), 0.0)
    if kind == "cylinder":
        r, hl = dims
        dr, dz = math.hypot(x, y) - r, abs(z) - hl
        return min(max(dr, dz), 0.0) + math.hypot(max(dr, 0), max(dz, 0))
    return math.sqrt(x * x + y * y + z * z) - dims[0]


def surface_samples(kind, dims, spacing=0.005, cap=6000):
    pts = []
    if kind == "box":
        h = dims
        for n in range(3):
            u, v = (n + 1) % 3, (n + 2) % 3
            nu = max(2, int(2 * h[u] / spacing) + 1)
            nv = max(2, int(2 * h[v] / spacing) + 1)
            for s in (-1, 1):
                for i in range(nu):
                    for j in range(nv):
                        p = [0.0, 0.0, 0.0]
                        p[n] = s * h[n]
                        p[u] = -h[u] + 2 * h[u] * i / (nu - 1)
                        p[v] = -h[v] + 2 * h[v] * j / (nv - 1)
                        pts.append(tuple(p))
    elif kind == "cylinder":
        r, hl = dims
        na = max(12, int(2 * PI * r / spacing))
        nz = max(2, int(2 * hl / spacing) + 1)
        nr = max(2, int(r / spacing) + 1)
        for a in range(na):
            t = 2 * PI * a / na
            c, s = math.cos(t), math.sin(t)
            for k in range(nz):
                pts.append((r * c, r * s, -hl + 2 * hl * k / (nz - 1)))
            for k in range(nr):
                rr = r * k / (nr - 1)
                pts.append((rr * c, rr * s, hl))
                pts.append((rr * c, rr * s, -hl))
    else:
        r = dims[0]
        n = max(50, int(4 * PI * r * r / spacing ** 2))
        golden = PI * (3 - math.sqrt(5))
        for k in range(n):
            z = 1 - 2 * (k + 0.5) / n
            rho = math.sqrt(1 - z * z)
            pts.append((r * rho * math.cos(golden * k), r * rho * math.sin(golden * k), r * z))
    if len(pts) > cap:
        pts = pts[:: int(math.ceil(len(pts) / float(cap)))]
    return pts


def shape_clearance(a, Ta, b, Tb, cache):
    """Approximate distance between two posed shapes (negative = overlap)."""
    best = float("inf")
    for (s1, T1), (s2, T2) in (((a, Ta), (b, Tb)), ((b, Tb), (a, Ta))):
        k1, d1 = s1[0], s1[2]
        k2, d2 = s2[0], s2[2]
        key = (k1, tuple(d1))
        if key not in cache:
            cache[key] = surface_samples(k1, d1)
        M = mat_mul(inverse(T2), T1)  # shape-1 local -> shape-2 local
        for p in cache[key]:
            best = min(best, sdf(k2, d2, apply(M, p)))
    return best


def self_clearance(m, q):
    T = forward_kinematics(m, q)
    posed = {}
    for ln in m.link_order:
        posed[ln] = [(s, mat_mul(T[ln], s[1])) for s in link_shapes(m, ln)]
    # Links joined by a joint touch at it, except along a prismatic joint: a sliding link (a
    # drawer) must stay clear of its parent over the whole stroke, so that pair is checked too.
    adjacent = set()
    for jn in m.joint_order:
        j = m.joint(jn)
        if j.get("type") == "prismatic":
            continue
        adjacent.add(frozenset((j.find("parent").get("link"), j.find("child").get("link"))))
    cache, results = {}, []
    names = [l for l in m.link_order if posed[l]]
    for i, la in enumerate(names):
        for lb in names[i + 1:]:
            if frozenset((la, lb)) in adjacent:
                continue
            d = min(shape_clearance(sa, Ta, sb, Tb, cache)
                    for sa, Ta in posed[la] for sb, Tb in posed[lb])
            results.append((d, la, lb))
    results.sort()
    return results


# ---------------------------------------------------------------- driver
def check_file(path, n_random):
    print("== %s" % os.path.relpath(path, MODELS))
    try:
        m = Model(path)
    except ET.ParseError as e:
        print("   FAIL: malformed XML: %s" % e)
        return False
    errs = structure_errors(m)
    if not errs:
        errs += inertial_errors(m)
        errs += mesh_errors(m, verbose=True)
    print("   robot %r, root link %r" % (m.name, m.root))
    print("   links : %s" % ", ".join(m.link_order))
    if m.joint_order:
        print("   joints: %s" % ", ".join("%s(%s)" % (jn, m.joint(jn).get("type")) for jn in m.joint_order))
    moving = [jn for jn in m.joint_order if m.joint(jn).get("type") != "fixed"]
    if not errs and moving:
        configs = dict(NAMED_CONFIGS.get(m.name, {"zero": {}}))
        import random
        rng = random.Random(7)
        n_coll = 0
        for k in range(n_random):
            q = {}
            for jn in moving:
                lim = m.joint(jn).find("limit")
                lo = float(lim.get("lower", -PI)) if m.joint(jn).get("type") != "continuous" else -PI
                hi = float(lim.get("upper", PI)) if m.joint(jn).get("type") != "continuous" else PI
                q[jn] = rng.uniform(lo, hi)
            if self_clearance(m, q)[0][0] < 0:
                n_coll += 1
        for cname, q in configs.items():
            res = self_clearance(m, q)
            if not res:
                print("   self-clearance at %-8s: no pair of links to check" % cname)
                continue
            d, la, lb = res[0]
            print("   self-clearance at %-8s: min %+.4f m (%s / %s) over %d non-adjacent pairs"
                  % (cname, d, la, lb, len(res)))
            if d < 0:
                errs.append("self-collision at named configuration %s: %s / %s" % (cname, la, lb))
        if n_random:
            print("   random configurations in self-collision: %d / %d (informational)" % (n_coll, n_random))
        if m.name == "ur5":
            T = forward_kinematics(m, configs["ready"])
            z = [T["tool0"][i][2] for i in range(3)]
            print("   ready pose: tool0 at (%.4f %.4f %.4f), tool0 z axis (%.3f %.3f %.3f)"
                  % (T["tool0"][0][3], T["tool0"][1][3], T["tool0"][2][3], z[0], z[1], z[2]))
    for e in errs:
        print("   FAIL: %s" % e)
    if not errs:
        print("   OK")
    return not errs


def main(argv):
    n_random = 0
    if len(argv) >= 2 and argv[0] == "--random":
        n_random, argv = int(argv[1]), argv[2:]
    files = argv or sorted(glob.glob(os.path.join(MODELS, "*.urdf")))
    ok = [check_file(f, n_random) for f in files]
    print("%d passed, %d failed" % (sum(ok), len(ok) - sum(ok)))
    return 0 if all(ok) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
