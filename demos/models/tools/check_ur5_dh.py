#!/usr/bin/env python3
"""Check that ur5.urdf reproduces the UR5 standard DH forward kinematics exactly.

For 20 random joint vectors theta (within the joint limits) it composes, from the URDF,
    T_base_link^tool0 = prod_j  T(origin_j) * Rot(axis_j, q_j)
along the chain base_link -> tool0, and compares it with the DH product
    A1(theta1) ... A6(theta6),   A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
The largest absolute entry difference must be < 1e-9.

Uses numpy when it is installed, plain Python lists otherwise.
Usage: python3 check_ur5_dh.py [path/to/ur5.urdf]      (exit code 0 = pass)
"""
import math
import os
import random
import sys
import xml.etree.ElementTree as ET

try:
    import numpy as np
except ImportError:  # plain-list fallback
    np = None

# Published UR5 standard DH parameters (Universal Robots).
DH_D = [0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823]
DH_A = [0.0, -0.425, -0.39225, 0.0, 0.0, 0.0]
DH_ALPHA = [math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0]
TOL = 1e-9


# ---------------------------------------------------------------- 4x4 matrix helpers
def mat(rows):
    return np.array(rows, dtype=float) if np is not None else [list(r) for r in rows]


def mul(a, b):
    if np is not None:
        return a @ b
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def max_abs_diff(a, b):
    if np is not None:
        return float(np.max(np.abs(a - b)))
    return max(abs(a[i][j] - b[i][j]) for i in range(4) for j in range(4))


def identity():
    return mat([[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)])


def trans(x, y, z):
    return mat([[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]])


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return mat([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return mat([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]])


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return mat([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def rot_axis(axis, t):
    """Rodrigues rotation about a (normalised) axis."""
    x, y, z = axis
    n = math.sqrt(x * x + y * y + z * z)
    x, y, z = x / n, y / n, z / n
    c, s, v = math.cos(t), math.sin(t), 1.0 - math.cos(t)
    return mat([
        [x * x * v + c, x * y * v - z * s, x * z * v + y * s, 0],
        [x * y * v + z * s, y * y * v + c, y * z * v - x * s, 0],
        [x * z * v - y * s, y * z * v + x * s, z * z * v + c, 0],
        [0, 0, 0, 1],
    ])


def origin_tf(elem):
    """URDF <origin xyz rpy>: T = Trans(xyz) * Rz(yaw) * Ry(pitch) * Rx(roll)."""
    if elem is None:
        return identity()
    xyz = [float(v) for v in elem.get("xyz", "0 0 0").split()]
    r, p, y = [float(v) for v in elem.get("rpy", "0 0 0").split()]
    return mul(mul(mul(trans(*xyz), rot_z(y)), rot_y(p)), rot_x(r))


# ---------------------------------------------------------------- URDF chain
def load_chain(path, root="base_link", tip="tool0"):
    robot = ET.parse(path).getroot()
    by_child = {}
    for j in robot.findall("joint"):
        by_child[j.find("child").get("link")] = j
    chain = []
    link = tip
    while link != root:
        j = by_child[link]  # KeyError = tip not below root
        chain.append(j)
        link = j.find("parent").get("link")
    chain.reverse()
    return chain


def urdf_fk(chain, q):
    T = identity()
    k = 0
    for j in chain:
        T = mul(T, origin_tf(j.find("origin")))
        jtype = j.get("type")
        if jtype in ("revolute", "continuous"):
            ax = j.find("axis")
            axis = [float(v) for v in (ax.get("xyz") if ax is not None else "1 0 0").split()]
            T = mul(T, rot_axis(axis, q[k]))
            k += 1
        elif jtype != "fixed":
            raise ValueError("unexpected joint type %s in %s" % (jtype, j.get("name")))
    assert k == len(q), "chain has %d actuated joints, expected %d" % (k, len(q))
    return T


def dh_fk(q):
    T = identity()
    for i in range(6):
        A = mul(mul(mul(rot_z(q[i]), trans(0, 0, DH_D[i])), trans(DH_A[i], 0, 0)), rot_x(DH_ALPHA[i]))
        T = mul(T, A)
    return T


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "ur5.urdf")
    chain = load_chain(path)
    actuated = [j for j in chain if j.get("type") != "fixed"]
    expected = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]
    names = [j.get("name") for j in actuated]
    if names != expected:
        print("FAIL: joint names/order %s != %s" % (names, expected))
        return 1
    limits = [(float(j.find("limit").get("lower")), float(j.find("limit").get("upper")))
              for j in actuated]

    rng = random.Random(20240613)
    worst = 0.0
    samples = [[0.0] * 6] + [[rng.uniform(lo, hi) for lo, hi in limits] for _ in range(20)]
    for q in samples:
        err = max_abs_diff(urdf_fk(chain, q), dh_fk(q))
        worst = max(worst, err)
    backend = "numpy" if np is not None else "plain python lists"
    print("ur5 DH check (%s): %d configurations (zero + 20 random), max |T_urdf - T_dh| = %.3e"
          % (backend, len(samples), worst))
    if worst < TOL:
        print("PASS (tolerance %.0e)" % TOL)
        return 0
    print("FAIL (tolerance %.0e)" % TOL)
    return 1


if __name__ == "__main__":
    sys.exit(main())
