#!/usr/bin/env python3
"""Bad-input corpus for ompl-manip (issue 12): mutated scenario, URDF, documentation and mesh files.

    mutations.py generate SOURCE_DIR OUT_DIR       write the corpus (one folder per case + manifest.json)
    mutations.py run OMPL_MANIP OUT_DIR [--stride N] [--jobs J] [--timeout S]
                                                    run `ompl-manip graph` on every case and judge it
    mutations.py check SOURCE_DIR OMPL_MANIP WORK_DIR [--stride N] [...]
                                                    both (what the CTest test calls)

Every case is a copy of the main scenario (benchmarks/scenarios/ur5_ball_in_box.yaml, written out
below so that a mutation is a plain substitution) with its models (demos/models: table, ur5,
open_box, ball, the table's mesh), one file mutated. Its expectation is one of
  error   `ompl-manip graph` exits with status 2 (bad input; not a signal, not a sanitizer report) and its
          output names the file (its base name), every token of `names` (the element: link,
          joint, handle, key, ...) and, where given, the value (a number may be printed in any
          usual format: 1e308, 1e+308);
  accept  it exits with status 0 (a documented acceptance: valid but unusual input);
  either  status 0 or a named error as above (the project documents which it chose).
No case may crash, hang (timeout), or produce an AddressSanitizer / UndefinedBehaviorSanitizer
report, whatever its expectation. Nothing here is committed but the generator itself: the corpus
is rebuilt in the build tree on every run (a few hundred small folders).
"""
import argparse
import concurrent.futures
import json
import math
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

MODELS = ["table", "ur5", "open_box", "ball"]

SCENARIO = """\
name: fuzz_case
models:
  - name: table
    urdf: models/table.urdf
    documentation: models/table.srdf
    pose: {{xyz: {table_xyz}}}
  - name: ur5
    urdf: models/ur5.urdf
    documentation: models/ur5.srdf
    pose: {{xyz: [-0.25, 0.0, 0.75], rpy: {ur5_rpy}}}
  - name: open_box
    urdf: models/open_box.urdf
    documentation: models/open_box.srdf
    pose: {{xyz: [0.35, 0.0, 0.76]}}
  - name: {ball_name}
    urdf: models/ball.urdf
    documentation: models/ball.srdf
    root_joint: floating
    bounds: {{lower: {ball_lower}, upper: {ball_upper}}}
{extra_models}rules:
  - {{gripper: {rule_gripper}, handle: "ball/handle", allow: true}}
graph:
  crossed_foliation: true
  placement_margin: {placement_margin}
  collision_step: {collision_step}
  max_points_per_unit_length: {max_points}
start:
  joints:
    ur5/shoulder_pan_joint: {pan_start}
    ur5/shoulder_lift_joint: -1.9
    ur5/elbow_joint: 1.9
    ur5/wrist_1_joint: -1.57
    ur5/wrist_2_joint: -1.57
    ur5/wrist_3_joint: 0.0
  objects:
    ball: {{xyz: {ball_start_xyz}}}
goal:
  joints:
    ur5/shoulder_pan_joint: {pan_goal}
    ur5/shoulder_lift_joint: -1.7
    ur5/elbow_joint: 1.7
    ur5/wrist_1_joint: -1.57
    ur5/wrist_2_joint: -1.57
    ur5/wrist_3_joint: 0.0
  objects:
    ball: {goal_ball}
planners:
  - {{name: {planner_name}, type: MRRT, graph: waypoint, parameters: {{local_targets: 1, range: {range}{planner_extra}}}}}
time_limit: {time_limit}
runs: {runs}
seed: {seed}
output: out
{tail}"""

DEFAULTS = {
    "table_xyz": "[0.2, 0.0, 0.75]",
    "ur5_rpy": "[0, 0, 3.141592653589793]",
    "ball_name": "ball",
    "ball_lower": "[-0.6, -0.8, 0.75]",
    "ball_upper": "[0.9, 0.8, 1.6]",
    "extra_models": "",
    "rule_gripper": '"ur5/gripper"',
    "placement_margin": "0.002",
    "collision_step": "0.02",
    "max_points": "100",
    "pan_start": "-0.6",
    "pan_goal": "0.0",
    "goal_ball": '{grasp: "ur5/gripper > ball/handle"}',
    "ball_start_xyz": "[0.35, 0.0, 0.802]",
    "planner_name": "MRRT_waypoint",
    "range": "0.35",
    "planner_extra": "",
    "time_limit": "10",
    "runs": "20",
    "seed": "1",
    "tail": "",
}


class Case:
    def __init__(self, name, expect, file=None, names=(), value=None):
        self.name = name
        self.expect = expect  # "error", "accept" or "either"
        self.file = file  # base name the error must name (None: none required)
        self.names = list(names)
        self.value = value
        self.scenario = dict(DEFAULTS)
        self.files = {}  # relative path -> bytes or str (overrides of the copied models)
        self.xml_edits = []  # (model file, function(ElementTree root))

    def manifest(self):
        return {"name": self.name, "expect": self.expect, "file": self.file, "names": self.names,
                "value": self.value}


# ---------------------------------------------------------------------------------- helpers
def xml_edit(case, model_file, fn):
    case.xml_edits.append((model_file, fn))
    return case


def links_with_collisions(root):
    for link in root.iter("link"):
        cols = link.findall("collision")
        if cols:
            yield link, cols


BAD_SIZES = ["nan", "", "-0.1", "0", "1e308", "abc", "inf"]
BAD_SCALARS = ["nan", "", "inf", "abc", "1e308"]


def urdf_cases(src):
    cases = []
    for model in MODELS:
        fname = model + ".urdf"
        root = ET.parse(os.path.join(src, "demos/models", fname)).getroot()
        # Collision primitives: every collision element of every link (ur5: 14; others: a few).
        for link, cols in links_with_collisions(root):
            lname = link.get("name")
            for ci, col in enumerate(cols):
                geom = col.find("geometry")
                shape = list(geom)[0]
                attrs = {"cylinder": ["radius", "length"], "sphere": ["radius"], "box": ["size"]}.get(shape.tag, [])
                for attr in attrs:
                    values = BAD_SIZES if (ci == 0 or model != "ur5") else ["nan", "-0.1", "1e308"]
                    if attr == "size":
                        values = ["0.1 0.1", "0.1 nan 0.1", "0.1 0 0.1", "0.1 -1 0.1", "1e308 0.1 0.1", "a b c", ""]
                    for v in values:
                        c = Case("urdf_%s_%s_col%d_%s_%s" % (model, lname, ci, attr, slug(v)), "error", fname,
                                 [lname], v if v.strip() and " " not in v else None)

                        def fn(r, lname=lname, ci=ci, tag=shape.tag, attr=attr, v=v):
                            el = find_link(r, lname).findall("collision")[ci].find("geometry").find(tag)
                            el.set(attr, v)
                        cases.append(xml_edit(c, fname, fn))
                if ci == 0:
                    # Unknown geometry, empty geometry.
                    for kind in ["unknown", "empty"]:
                        c = Case("urdf_%s_%s_geometry_%s" % (model, lname, kind), "error", fname, [lname])

                        def fn(r, lname=lname, kind=kind):
                            g = find_link(r, lname).findall("collision")[0].find("geometry")
                            for ch in list(g):
                                g.remove(ch)
                            if kind == "unknown":
                                ET.SubElement(g, "cone", {"radius": "0.1", "length": "0.2"})
                        cases.append(xml_edit(c, fname, fn))
                    # Collision origin not finite.
                    for attr, v in [("xyz", "nan 0 0"), ("rpy", "0 inf 0"), ("xyz", "a b c"), ("xyz", "0 0")]:
                        c = Case("urdf_%s_%s_origin_%s_%s" % (model, lname, attr, slug(v)), "error", fname, [lname])

                        def fn(r, lname=lname, attr=attr, v=v):
                            col = find_link(r, lname).findall("collision")[0]
                            o = col.find("origin")
                            if o is None:
                                o = ET.SubElement(col, "origin")
                            o.set(attr, v)
                        cases.append(xml_edit(c, fname, fn))
        # Visual primitives: urdfdom drops everything after a malformed element, <collision>
        # included, so a bad <visual> must not pass either.
        for link in root.iter("link"):
            lname = link.get("name")
            for vi, vis in enumerate(link.findall("visual")[:2]):
                shape = list(vis.find("geometry"))[0]
                attr = {"cylinder": "radius", "sphere": "radius", "box": "size"}.get(shape.tag)
                if attr is None:
                    continue
                for v in (["nan", "-0.1", "abc", "1e308", ""] if attr != "size" else ["0.1 0.1", "0.1 nan 0.1", ""]):
                    c = Case("urdf_%s_%s_vis%d_%s_%s" % (model, lname, vi, attr, slug(v)), "error", fname,
                             [lname], v if v.strip() and " " not in v else None)

                    def fn(r, lname=lname, vi=vi, tag=shape.tag, attr=attr, v=v):
                        find_link(r, lname).findall("visual")[vi].find("geometry").find(tag).set(attr, v)
                    cases.append(xml_edit(c, fname, fn))
        # Inertial elements.
        for link in root.iter("link"):
            lname = link.get("name")
            inertial = link.find("inertial")
            if inertial is None:
                continue
            for v in ["abc", "nan", "inf", "", "-1", "1e308"]:
                c = Case("urdf_%s_%s_mass_%s" % (model, lname, slug(v)), "error", fname, [lname],
                         v if v else None)

                def fn(r, lname=lname, v=v):
                    find_link(r, lname).find("inertial").find("mass").set("value", v)
                cases.append(xml_edit(c, fname, fn))
            for attr, v in [("ixx", "-1"), ("iyy", "nan"), ("izz", "1e308"), ("ixx", "abc")]:
                c = Case("urdf_%s_%s_inertia_%s_%s" % (model, lname, attr, slug(v)), "error", fname, [lname])

                def fn(r, lname=lname, attr=attr, v=v):
                    find_link(r, lname).find("inertial").find("inertia").set(attr, v)
                cases.append(xml_edit(c, fname, fn))
            c = Case("urdf_%s_%s_inertia_triangle" % (model, lname), "error", fname, [lname])

            def fn(r, lname=lname):
                el = find_link(r, lname).find("inertial").find("inertia")
                for a, v in [("ixx", "0.01"), ("iyy", "0.01"), ("izz", "0.05"), ("ixy", "0"), ("ixz", "0"), ("iyz", "0")]:
                    el.set(a, v)
            cases.append(xml_edit(c, fname, fn))
            c = Case("urdf_%s_%s_inertia_indefinite" % (model, lname), "error", fname, [lname])

            def fn(r, lname=lname):
                el = find_link(r, lname).find("inertial").find("inertia")
                for a, v in [("ixx", "1"), ("iyy", "1"), ("izz", "1"), ("ixy", "2"), ("ixz", "0"), ("iyz", "0")]:
                    el.set(a, v)
            cases.append(xml_edit(c, fname, fn))
            c = Case("urdf_%s_%s_inertial_origin_abc" % (model, lname), "error", fname, [lname])

            def fn(r, lname=lname):
                inert = find_link(r, lname).find("inertial")
                o = inert.find("origin")
                if o is None:
                    o = ET.SubElement(inert, "origin")
                o.set("xyz", "a b c")
            cases.append(xml_edit(c, fname, fn))
            if model != "ur5":
                break  # one link per object model is enough
    # Joints of the arm.
    fname = "ur5.urdf"
    root = ET.parse(os.path.join(src, "demos/models", fname)).getroot()
    for joint in root.iter("joint"):
        jname = joint.get("name")
        if joint.get("type") not in ("revolute", "continuous", "prismatic"):
            continue
        muts = [("limit", "lower", "nan"), ("limit", "upper", "inf"), ("limit", "lower", "abc"),
                ("limit", "velocity", "-1"), ("limit", "effort", "nan"), ("axis", "xyz", "0 0 0"),
                ("axis", "xyz", "nan 0 1"), ("origin", "rpy", "nan 0 0"), ("origin", "xyz", "0 0 1e308"),
                ("limit", "swap", ""), ("limit", "effort", "abc"), ("limit", "velocity", "0"),
                ("limit", "lower", "-1e308"), ("origin", "xyz", "nan 0 0"), ("axis", "xyz", "1 0"),
                ("origin", "rpy", "0 0"), ("limit", "upper", "")]
        for tag, attr, v in muts:
            c = Case("urdf_ur5_%s_%s_%s_%s" % (jname, tag, attr, slug(v)), "error", fname, [jname],
                     v if v and " " not in v else None)

            def fn(r, jname=jname, tag=tag, attr=attr, v=v):
                j = find_joint(r, jname)
                el = j.find(tag)
                if el is None:
                    el = ET.SubElement(j, tag)
                if attr == "swap":
                    lo, hi = el.get("lower", "-1"), el.get("upper", "1")
                    el.set("lower", str(abs(float(hi)) + 0.5))
                    el.set("upper", str(-abs(float(lo)) - 0.5))
                else:
                    el.set(attr, v)
            cases.append(xml_edit(c, fname, fn))
    # Structure: a joint whose parent is its child; a joint to an unknown link; a duplicate link.
    joints = [j for j in root.iter("joint")]
    j = joints[2]
    c = Case("urdf_ur5_joint_parent_is_child", "error", fname, [j.get("name")])

    def fn(r, jname=j.get("name")):
        jj = find_joint(r, jname)
        jj.find("parent").set("link", jj.find("child").get("link"))
    cases.append(xml_edit(c, fname, fn))
    c = Case("urdf_ur5_joint_unknown_child", "error", fname, ["no_such_link"])

    def fn(r, jname=j.get("name")):
        find_joint(r, jname).find("child").set("link", "no_such_link")
    cases.append(xml_edit(c, fname, fn))
    c = Case("urdf_ur5_duplicate_link", "error", fname, ["forearm_link"])

    def fn(r):
        r.append(ET.fromstring('<link name="forearm_link"/>'))
    cases.append(xml_edit(c, fname, fn))
    c = Case("urdf_ur5_second_root", "error", fname, ["orphan_link"])

    def fn(r):
        r.append(ET.fromstring('<link name="orphan_link"><collision><geometry><sphere radius="0.1"/>'
                               '</geometry></collision></link>'))
    cases.append(xml_edit(c, fname, fn))
    c = Case("urdf_ur5_not_xml", "error", fname, [])
    c.files["models/ur5.urdf"] = "<robot name='ur5'><link name='a'>"
    cases.append(c)
    c = Case("urdf_ur5_missing_file", "error", "missing.urdf", [])
    c.scenario_text_replace = ("models/ur5.urdf", "models/missing.urdf")
    cases.append(c)
    # A long chain of fixed links (no recursion may overflow the stack): valid, accepted.
    chain = ['<?xml version="1.0"?>', '<robot name="chain">', '<link name="l0"/>']
    for i in range(1, 3001):
        chain.append('<link name="l%d"/>' % i)
        chain.append('<joint name="j%d" type="fixed"><parent link="l%d"/><child link="l%d"/>'
                     '<origin xyz="0 0 0.0001"/></joint>' % (i, i - 1, i))
    chain.append("</robot>")
    c = Case("urdf_chain_3000_fixed_links", "accept")
    c.files["models/chain.urdf"] = "\n".join(chain) + "\n"
    c.scenario["extra_models"] = ("  - name: chain\n    urdf: models/chain.urdf\n"
                                  "    pose: {xyz: [-1.5, -1.5, 0.0]}\n")
    cases.append(c)
    return cases


def find_link(root, name):
    for l in root.iter("link"):
        if l.get("name") == name:
            return l
    raise KeyError(name)


def find_joint(root, name):
    for j in root.iter("joint"):
        if j.get("name") == name:
            return j
    raise KeyError(name)


def slug(v):
    """A case-name fragment that keeps values apart ('1e-12' and '1e12', 'a>b' and 'a/b')."""
    names = {".": "p", "-": "m", "+": "plus", " ": "_"}
    s = "".join(ch if ch.isalnum() else names.get(ch, "x%02x" % ord(ch)) for ch in v)
    return s or "empty"


# ----------------------------------------------------------------------------- documentation
def documentation_cases(src):
    cases = []
    for bad in ["a>b", "a/b", "a|b", "a,b", "a\nb", " handle", "", "a:b"]:
        c = Case("doc_ball_handle_name_%s" % slug(bad), "error", "ball.srdf", ["handle"])
        c.xml_edits.append(("ball.srdf", lambda r, bad=bad: r.find("handle").set("name", bad)))
        cases.append(c)
    for bad in ["g>x", "g/x", "g|x", "g\nx"]:
        c = Case("doc_ur5_gripper_name_%s" % slug(bad), "error", "ur5.srdf", ["gripper"])
        c.xml_edits.append(("ur5.srdf", lambda r, bad=bad: r.find("gripper").set("name", bad)))
        cases.append(c)
    for model, tag in [("ball", "handle"), ("ur5", "gripper"), ("ball", "contact")]:
        for v in ["nan", "-0.1", "1e300", "abc", "inf"]:
            c = Case("doc_%s_%s_clearance_%s" % (model, tag, slug(v)), "error", model + ".srdf", [tag], v)
            c.xml_edits.append((model + ".srdf", lambda r, tag=tag, v=v: r.find(tag).set("clearance", v)))
            cases.append(c)
    c = Case("doc_ball_robot_name_mismatch", "error", "ball.srdf", ["not_the_ball"])
    c.xml_edits.append(("ball.srdf", lambda r: r.set("name", "not_the_ball")))
    cases.append(c)
    c = Case("doc_ur5_disable_collisions_self", "error", "ur5.srdf", ["gripper_link"])

    def fn(r):
        d = r.find("disable_collisions")
        d.set("link2", d.get("link1"))
    c.xml_edits.append(("ur5.srdf", fn))
    cases.append(c)
    c = Case("doc_ur5_disable_collisions_unknown_link", "error", "ur5.srdf", ["no_such_link"])
    c.xml_edits.append(("ur5.srdf", lambda r: r.find("disable_collisions").set("link2", "no_such_link")))
    cases.append(c)
    c = Case("doc_ball_handle_unknown_link", "error", "ball.srdf", ["no_such_link"])
    c.xml_edits.append(("ball.srdf", lambda r: r.find("handle").find("link").set("name", "no_such_link")))
    cases.append(c)
    c = Case("doc_ball_handle_type_unknown", "error", "ball.srdf", ["handle"], "sideways")
    c.xml_edits.append(("ball.srdf", lambda r: r.find("handle").set("type", "sideways")))
    cases.append(c)
    for attr, v in [("xyz", "nan 0 0"), ("rpy", "0 inf 0"), ("xyz", "1 2"), ("xyz", "a b c")]:
        c = Case("doc_ball_handle_position_%s_%s" % (attr, slug(v)), "error", "ball.srdf", ["handle"])
        c.xml_edits.append(("ball.srdf", lambda r, attr=attr, v=v: r.find("handle").find("position").set(attr, v)))
        cases.append(c)
    # Contact polygons (table top: 4 vertices, normal +Z).
    top = [(-0.55, -0.35, 0), (0.55, -0.35, 0), (0.55, 0.35, 0), (-0.55, 0.35, 0)]
    polys = {
        "seven_numbers": "-0.55 -0.35 0 0.55 -0.35 0 0.55",
        "nan_coordinate": "-0.55 -0.35 0  0.55 nan 0  0.55 0.35 0  -0.55 0.35 0",
        "inf_coordinate": "-0.55 -0.35 0  0.55 -0.35 inf  0.55 0.35 0  -0.55 0.35 0",
        "bow_tie": "-0.55 -0.35 0  0.55 0.35 0  0.55 -0.35 0  -0.55 0.35 0",
        "collinear": "-0.55 0 0  0 0 0  0.55 0 0",
        "two_points": "-0.55 0 0  0.55 0 0",
        "not_planar": "-0.55 -0.35 0  0.55 -0.35 0  0.55 0.35 0.2  -0.55 0.35 0",
        "ten_metres_away": " ".join("%g %g %g" % (x + 10.0, y, z) for x, y, z in top),
        "facing_into_the_link": " ".join("%g %g %g" % p for p in reversed(top)),
        "words": "a b c d e f g h i",
    }
    for key, text in polys.items():
        c = Case("doc_table_contact_%s" % key, "error", "table.srdf", ["top"])
        c.xml_edits.append(("table.srdf", lambda r, text=text: set_text(r.find("contact").find("point"), text)))
        cases.append(c)
    # A convex polygon of 60,000 vertices (a circle of radius 0.3 on the table top): valid.
    n = 60000
    pts = " ".join("%.9f %.9f 0" % (0.3 * math.cos(2 * math.pi * k / n), 0.3 * math.sin(2 * math.pi * k / n))
                   for k in range(n))
    c = Case("doc_table_contact_60000_vertices", "accept")
    c.xml_edits.append(("table.srdf", lambda r, pts=pts: set_text(r.find("contact").find("point"), pts)))
    cases.append(c)
    c = Case("doc_ball_not_xml", "error", "ball.srdf", [])
    c.files["models/ball.srdf"] = "<robot name='ball'><handle"
    cases.append(c)
    return cases


def set_text(el, text):
    el.text = text


# ------------------------------------------------------------------------------------ meshes
STL_HEAD = "solid m\n"


def stl_ascii(tris):
    out = [STL_HEAD]
    for t in tris:
        out.append(" facet normal 0 0 1\n  outer loop\n")
        for v in t:
            out.append("   vertex %s %s %s\n" % v)
        out.append("  endloop\n endfacet\n")
    out.append("endsolid m\n")
    return "".join(out)


BOX_TRIS = [(("-0.6", "-0.4", "0.02"), ("0.6", "-0.4", "0.02"), ("0.6", "0.4", "0.02")),
            (("-0.6", "-0.4", "0.02"), ("0.6", "0.4", "0.02"), ("-0.6", "0.4", "0.02")),
            (("-0.6", "-0.4", "-0.02"), ("0.6", "0.4", "-0.02"), ("0.6", "-0.4", "-0.02"))]

DAE = """<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="{meter}"/></asset>
  <library_geometries>
    <geometry id="g" name="g"><mesh>
      <source id="p"><float_array id="pa" count="12">{coords}</float_array>
        <technique_common><accessor source="#pa" count="4" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
      <triangles count="2"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2 0 2 3</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_nodes>{nodes}</library_nodes>
  <library_visual_scenes>
    <visual_scene id="s"><node id="root">
      <matrix>{matrix}</matrix>
      <instance_geometry url="#g"/>{instance}
    </node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"""

GOOD_COORDS = "-0.6 -0.4 0.02 0.6 -0.4 0.02 0.6 0.4 0.02 -0.6 0.4 0.02"
IDENTITY = "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"


def dae(meter="1", coords=GOOD_COORDS, matrix=IDENTITY, nodes="", instance=""):
    return DAE.format(meter=meter, coords=coords, matrix=matrix, nodes=nodes, instance=instance)


def mesh_case(name, expect, mesh_file, content, value=None, scale="1 1 1"):
    c = Case(name, expect, mesh_file if expect != "accept" else None, [], value)
    c.files["models/meshes/" + mesh_file] = content

    def fn(r, mesh_file=mesh_file, scale=scale):
        for m in r.iter("mesh"):
            m.set("filename", "meshes/" + mesh_file)
            m.set("scale", scale)
    c.xml_edits.append(("table.urdf", fn))
    return c


def mesh_cases(src):
    cases = []
    nan_tris = [list(t) for t in BOX_TRIS]
    nan_tris[1] = (("-0.6", "-0.4", "0.02"), ("nan", "0.4", "0.02"), ("-0.6", "0.4", "0.02"))
    cases.append(mesh_case("mesh_stl_nan_vertex", "error", "top.stl", stl_ascii(nan_tris), "nan"))
    big = [(("-0.6", "-0.4", "0.02"), ("1e300", "-0.4", "0.02"), ("0.6", "0.4", "0.02"))] + BOX_TRIS[1:]
    cases.append(mesh_case("mesh_stl_1e300_vertex", "error", "top.stl", stl_ascii(big)))
    cases.append(mesh_case("mesh_stl_no_facet", "error", "top.stl", "solid m\nendsolid m\n"))
    degenerate = [(("0", "0", "0"), ("0", "0", "0"), ("0", "0", "0"))]
    cases.append(mesh_case("mesh_stl_degenerate_only", "error", "top.stl", stl_ascii(degenerate)))
    cases.append(mesh_case("mesh_stl_garbage", "error", "top.stl", "\x00\x01garbage" * 7))
    cases.append(mesh_case("mesh_obj_nan_vertex", "error", "top.obj",
                           "v -0.6 -0.4 0.02\nv 0.6 nan 0.02\nv 0.6 0.4 0.02\nf 1 2 3\n", "nan"))
    cases.append(mesh_case("mesh_obj_no_face", "error", "top.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"))
    cases.append(mesh_case("mesh_obj_bad_index", "error", "top.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"))
    cases.append(mesh_case("mesh_dae_unit_zero", "error", "top.dae", dae(meter="0")))
    cases.append(mesh_case("mesh_dae_unit_nan", "error", "top.dae", dae(meter="nan")))
    cases.append(mesh_case("mesh_dae_nan_vertex", "error", "top.dae",
                           dae(coords=GOOD_COORDS.replace("0.6 0.4", "nan 0.4", 1))))
    cases.append(mesh_case("mesh_dae_nan_matrix", "error", "top.dae", dae(matrix=IDENTITY.replace("1", "nan", 1))))
    cases.append(mesh_case("mesh_dae_zero_matrix", "error", "top.dae", dae(matrix=" ".join(["0"] * 16))))
    cycle = ('<node id="a"><instance_node url="#b"/></node><node id="b"><instance_node url="#a"/></node>')
    cases.append(mesh_case("mesh_dae_instance_node_cycle", "error", "top.dae",
                           dae(nodes=cycle, instance='<instance_node url="#a"/>')))
    self_cycle = '<node id="a"><instance_node url="#a"/></node>'
    cases.append(mesh_case("mesh_dae_instance_node_self", "error", "top.dae",
                           dae(nodes=self_cycle, instance='<instance_node url="#a"/>')))
    cases.append(mesh_case("mesh_dae_not_xml", "error", "top.dae", "<COLLADA><library"))
    good_stl = stl_ascii(BOX_TRIS)
    # Scales are the URDF's: the error names the URDF, the link and the attribute.
    for scale in ["1e300 1 1", "1e-300 1 1", "1e6 1 1", "0 1 1", "nan 1 1", "1 1", "a b c", "-2000 1 1"]:
        c = mesh_case("mesh_scale_%s" % slug(scale), "error", "top.stl", good_stl, None, scale)
        c.file, c.names = "table.urdf", ["base_link", "scale"]
        cases.append(c)
    # A handedness flip: handled (the mesh loader keeps the triangles facing outwards).
    cases.append(mesh_case("mesh_scale_negative", "accept", "top.stl", good_stl, None, "-1 1 1"))
    # Control: the generated meshes themselves load.
    cases.append(mesh_case("mesh_stl_valid", "accept", "top.stl", good_stl))
    cases.append(mesh_case("mesh_dae_valid", "accept", "top.dae", dae()))
    cases.append(mesh_case("mesh_obj_valid", "accept", "top.obj",
                           "v -0.6 -0.4 0.02\nv 0.6 -0.4 0.02\nv 0.6 0.4 0.02\nf 1 2 3\n"))
    c = Case("mesh_missing_file", "error", "nothing_here.stl", [])

    def fn(r):
        for m in r.iter("mesh"):
            m.set("filename", "meshes/nothing_here.stl")
    c.xml_edits.append(("table.urdf", fn))
    cases.append(c)
    return cases


# ---------------------------------------------------------------------------------- scenario
def scenario_cases():
    cases = []

    def sc(name, key, value, names, expect="error", shown=None):
        c = Case(name, expect, "scenario.yaml" if expect != "accept" else None, names, shown)
        c.scenario[key] = value
        cases.append(c)
        return c

    for v in ["1e-12", "100", "1e300", "-1", "0", ".nan", "abc", "[1]"]:
        sc("scenario_collision_step_%s" % slug(v), "collision_step", v, ["collision_step"],
           shown=v if v not in ("[1]",) else None)
    for v in ["-1", "0", ".nan", "abc", "1e300"]:
        sc("scenario_max_points_%s" % slug(v), "max_points", v, ["max_points_per_unit_length"])
    for v in ["-0.1", ".nan", "abc", "1e300"]:
        sc("scenario_placement_margin_%s" % slug(v), "placement_margin", v, ["placement_margin"])
    for v in ["0x1", "+1", "1.5", "-1", "99999999999", "abc", "''", "4294967296"]:
        sc("scenario_seed_%s" % slug(v), "seed", v, ["seed"])
    # The full range OMPL takes is accepted.
    sc("scenario_seed_4294967295", "seed", "4294967295", [], expect="accept")
    sc("scenario_seed_3000000000", "seed", "3000000000", [], expect="accept")
    for v in ["-1", "0", ".nan", "abc", ".inf"]:
        sc("scenario_time_limit_%s" % slug(v), "time_limit", v, ["time_limit"])
    for v in ["-1", "0", "1.5", "abc", "99999999999999"]:
        sc("scenario_runs_%s" % slug(v), "runs", v, ["runs"])
    for lo, hi, tag in [("[-1e308, -0.8, 0.75]", "[0.9, 0.8, 1.6]", "lower_1e308"),
                        ("[-0.6, -0.8, 0.75]", "[0.9, 0.8, 1e308]", "upper_1e308"),
                        ("[-0.6, -0.8, .nan]", "[0.9, 0.8, 1.6]", "lower_nan"),
                        ("[0.9, -0.8, 0.75]", "[-0.6, 0.8, 1.6]", "swapped"),
                        ("[-0.6, -0.8]", "[0.9, 0.8, 1.6]", "two_values"),
                        ("[-0.6, -0.8, 0.75]", "[0.9, 0.8, .inf]", "upper_inf")]:
        c = sc("scenario_ball_bounds_%s" % tag, "ball_lower", lo, ["bounds"])
        c.scenario["ball_upper"] = hi
    for v in ["[.nan, 0.0, 0.75]", "[0.2, 0.0, 1e308]", "[0.2, 0.0]", "[a, b, c]"]:
        sc("scenario_table_pose_%s" % slug(v), "table_xyz", v, ["table", "xyz"])
    for v in ["[0, 0, .nan]", "[0, 0, .inf]", "[0, 0]"]:
        sc("scenario_ur5_rpy_%s" % slug(v), "ur5_rpy", v, ["ur5", "rpy"])
    for v in [".nan", ".inf", "100", "abc"]:
        sc("scenario_start_joint_%s" % slug(v), "pan_start", v, ["shoulder_pan_joint"])
    for v in [".nan", ".inf", "100", "abc", "[0.1]"]:
        sc("scenario_goal_joint_%s" % slug(v), "pan_goal", v, ["shoulder_pan_joint"])
    for v, names in [('{grasp: "ur5/gripper > ball/nohandle"}', ["nohandle"]),
                     ('{grasp: "ur5/nogripper > ball/handle"}', ["nogripper"]),
                     ('{grasp: "ur5/gripper ball/handle"}', ["grasp"]),
                     ('{grasp: ""}', ["grasp"]), ("{xyz: [.nan, 0, 0.8]}", ["xyz"]),
                     ("{xyz: [0.35, 0.0, 1e308]}", ["xyz"]), ("{xyz: [0.3, 0.0, 0.79], rpy: [0, .inf, 0]}", ["rpy"]),
                     ("{}", ["ball"]), ("{xyz: [5.0, 5.0, 5.0]}", ["ball"])]:
        sc("scenario_goal_ball_%s" % slug(v)[:60], "goal_ball", v, names)
    for v in ["[.nan, 0.0, 0.802]", "[0.35, 0.0, 1e308]", "[0.35, 0.0]"]:
        sc("scenario_start_object_%s" % slug(v), "ball_start_xyz", v, ["ball"])
    for v in ["-1", "abc", ".nan"]:
        sc("scenario_planner_range_%s" % slug(v), "range", v, ["range"])
    for v in [", transition_weights: abc", ", transition_weights: 'x=1'", ", no_such_parameter: 1"]:
        sc("scenario_planner_param_%s" % slug(v), "planner_extra", v, [v.split(":")[0].strip(", ")])
    for v in ['"a/b"', '"a b"', '""', '"a>b"']:
        sc("scenario_planner_name_%s" % slug(v), "planner_name", v, ["name"])
    for v in ['"ba/ll"', '"ball>x"', '""']:
        sc("scenario_model_name_%s" % slug(v), "ball_name", v, ["name"])
    nested = '"' + "(" * 20000 + "ur5/gripper" + ")" * 20000 + '"'
    sc("scenario_rule_pattern_nested_20000", "rule_gripper", nested, ["rules"])
    sc("scenario_rule_pattern_unbalanced", "rule_gripper", '"ur5/(gripper"', ["rules"])
    sc("scenario_second_document", "tail", "---\nname: another\n", [])
    sc("scenario_unknown_key", "tail", "no_such_key: 1\n", ["no_such_key"])
    sc("scenario_duplicate_key", "tail", "seed: 2\n", ["seed"])
    sc("scenario_not_yaml", "tail", "models: [\n", [])
    return cases


# ------------------------------------------------------------------------------------ writing
def generate(src, out):
    cases = urdf_cases(src) + documentation_cases(src) + mesh_cases(src) + scenario_cases()
    names = [c.name for c in cases]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise SystemExit("duplicate case names: %s" % sorted(dup))
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)
    models_src = os.path.join(src, "demos/models")
    for c in cases:
        d = os.path.join(out, c.name)
        os.makedirs(os.path.join(d, "models/meshes"))
        for m in MODELS:
            for ext in (".urdf", ".srdf"):
                shutil.copy(os.path.join(models_src, m + ext), os.path.join(d, "models", m + ext))
        shutil.copy(os.path.join(models_src, "meshes/table_top.stl"), os.path.join(d, "models/meshes/table_top.stl"))
        for model_file, fn in c.xml_edits:
            path = os.path.join(d, "models", model_file)
            tree = ET.parse(path)
            fn(tree.getroot())
            tree.write(path, encoding="unicode" if False else "utf-8", xml_declaration=True)
        for rel, content in c.files.items():
            mode = "wb" if isinstance(content, bytes) else "w"
            with open(os.path.join(d, rel), mode) as f:
                f.write(content)
        text = SCENARIO.format(**c.scenario)
        repl = getattr(c, "scenario_text_replace", None)
        if repl:
            text = text.replace(*repl)
        with open(os.path.join(d, "scenario.yaml"), "w") as f:
            f.write(text)
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump([c.manifest() for c in cases], f, indent=1)
    return len(cases)


# ------------------------------------------------------------------------------------ running
SANITIZER = re.compile(r"AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:")


def value_forms(v):
    forms = {v}
    try:
        x = float(v)
        forms |= {repr(x), "%g" % x, str(x)}
        if math.isnan(x):
            forms |= {"nan", "NaN", "-nan"}
        if math.isinf(x):
            forms |= {"inf", "Inf", "infinity"}
    except ValueError:
        pass
    return forms


def judge(case, status, output):
    """'' if the case behaved as expected, else why not."""
    if status is None:
        return "hang (timeout)"
    if SANITIZER.search(output):
        return "sanitizer report"
    if status < 0:
        return "killed by signal %d" % -status
    if case["expect"] == "accept":
        return "" if status == 0 else "valid input refused (status %d)" % status
    if status == 0:
        return "" if case["expect"] == "either" else "accepted silently"
    if status != 2:
        return "exit status %d (expected 2: ompl-manip's bad-input status)" % status
    missing = []
    if case["file"] and case["file"] not in output:
        missing.append("file '%s'" % case["file"])
    for n in case["names"]:
        if n and n not in output:
            missing.append("element '%s'" % n)
    v = case.get("value")
    if v and not any(f in output for f in value_forms(v)):
        missing.append("value '%s'" % v)
    return "error does not name " + ", ".join(missing) if missing else ""


def run_one(binary, out, case, timeout):
    d = os.path.join(out, case["name"])
    env = dict(os.environ)
    env["PATH"] = "/nonexistent"  # no Graphviz: `graph` then writes the .dot files only
    try:
        p = subprocess.run([binary, "graph", os.path.join(d, "scenario.yaml"), "--guidance", "waypoint",
                            "--output", os.path.join(d, "out")], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, env=env, timeout=timeout, cwd=d)
        output = p.stdout.decode("utf-8", "replace")
        status = p.returncode
    except subprocess.TimeoutExpired:
        output, status = "", None
    return case, status, output, judge(case, status, output)


def run(binary, out, stride, jobs, timeout):
    binary, out = os.path.abspath(binary), os.path.abspath(out)
    with open(os.path.join(out, "manifest.json")) as f:
        cases = json.load(f)
    chosen = cases[::stride]
    failures = []
    counts = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for case, status, output, verdict in pool.map(lambda c: run_one(binary, out, c, timeout), chosen):
            key = "ok" if not verdict else "FAILED"
            counts[(case["expect"], key)] = counts.get((case["expect"], key), 0) + 1
            if verdict:
                last = output.strip().splitlines()[-3:] if output.strip() else ["(no output)"]
                failures.append("%s [%s]: %s\n      %s" % (case["name"], case["expect"], verdict,
                                                           "\n      ".join(l[:300] for l in last)))
    print("bad-input corpus: %d of %d cases run (stride %d)" % (len(chosen), len(cases), stride))
    for (expect, key), n in sorted(counts.items()):
        print("  %-6s %-6s %d" % (expect, key, n))
    for f in failures:
        print("FAILED " + f)
    return 0 if not failures else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("generate")
    g.add_argument("source")
    g.add_argument("out")
    for name in ("run", "check"):
        r = sub.add_parser(name)
        if name == "check":
            r.add_argument("source")
        r.add_argument("binary")
        r.add_argument("out")
        r.add_argument("--stride", type=int, default=1)
        r.add_argument("--jobs", type=int, default=2)
        r.add_argument("--timeout", type=float, default=120.0)
    a = ap.parse_args()
    if a.cmd == "generate":
        print("%d cases written to %s" % (generate(a.source, a.out), a.out))
        return 0
    if a.cmd == "check":
        generate(a.source, a.out)
    return run(a.binary, a.out, a.stride, a.jobs, a.timeout)


if __name__ == "__main__":
    sys.exit(main())
