#!/usr/bin/env python3
"""Write mcsp's own URDF models (robots, objects, environments) and their README.

Usage:  python3 scenarios/generate_models.py [--out DIR]
        (default DIR: the "models" folder next to this script)

Standard library only.  The output is deterministic: the same bytes on every run
(fixed float formatting, fixed element order, no time stamps).

Every number below carries a note on where it comes from.  "robot_facts" means
the project's reference notes (shared/reference/robot_facts.md); section numbers
refer to that file.  Tags as there:
    V  verified public value        V* verified, second-hand copy
    I  inferred / derived            U  unverified estimate (placeholder)
    P  proposal of robot_facts "Suggested scenario dimensions" (not the paper's)
    M  modelling choice made here (collision / inertia primitives and the like)
No model file or code of another project is used: only the numbers carry over.
"""

import argparse
import math
import os

# ---------------------------------------------------------------------------
# Small numeric helpers (3x3 matrices as tuples of rows)
# ---------------------------------------------------------------------------

PI = math.pi
HALF_PI = 0.5 * math.pi


def fmt(x):
    """Fixed float formatting: 10 significant digits, no negative zero."""
    if abs(x) < 1e-12:
        return "0"
    return "%.10g" % x


def vec(v):
    return " ".join(fmt(c) for c in v)


def mat_mul(a, b):
    return tuple(tuple(sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3))
                 for i in range(3))


def mat_vec(a, v):
    return tuple(sum(a[i][k] * v[k] for k in range(3)) for i in range(3))


def vadd(a, b):
    return tuple(a[i] + b[i] for i in range(3))


def vsub(a, b):
    return tuple(a[i] - b[i] for i in range(3))


def vscale(s, a):
    return tuple(s * c for c in a)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def rot_axis(axis, q):
    """Rotation matrix of angle q about the unit vector axis."""
    x, y, z = axis
    c, s = math.cos(q), math.sin(q)
    t = 1.0 - c
    return ((t * x * x + c, t * x * y - s * z, t * x * z + s * y),
            (t * x * y + s * z, t * y * y + c, t * y * z - s * x),
            (t * x * z - s * y, t * y * z + s * x, t * z * z + c))


def rpy_to_mat(rpy):
    """URDF convention: R = Rz(yaw) * Ry(pitch) * Rx(roll)."""
    r, p, y = rpy
    return mat_mul(rot_axis((0, 0, 1), y), mat_mul(rot_axis((0, 1, 0), p), rot_axis((1, 0, 0), r)))


def mat_to_rpy(m):
    """Inverse of rpy_to_mat; at pitch = +-pi/2 the yaw is set to 0; -pi is written as pi."""
    c = math.hypot(m[0][0], m[1][0])
    pitch = math.atan2(-m[2][0], c)
    if c < 1e-9:
        sign = -1.0 if pitch < 0 else 1.0
        rpy = (math.atan2(sign * m[0][1], m[1][1]), pitch, 0.0)
    else:
        rpy = (math.atan2(m[2][1], m[2][2]), pitch, math.atan2(m[1][0], m[0][0]))
    return tuple(PI if abs(a + PI) < 1e-12 else a for a in rpy)


def frame_from_axes(x_axis, z_axis):
    """Rotation whose columns are x, y = z cross x, z (x and z must be orthonormal)."""
    y_axis = cross(z_axis, x_axis)
    return tuple(tuple((x_axis, y_axis, z_axis)[j][i] for j in range(3)) for i in range(3))


# ---------------------------------------------------------------------------
# Inertia of uniform primitives (tensor about the primitive centre, link axes)
# Returned as (ixx, ixy, ixz, iyy, iyz, izz).
# ---------------------------------------------------------------------------

def box_inertia(m, sx, sy, sz):
    return (m * (sy * sy + sz * sz) / 12.0, 0.0, 0.0,
            m * (sx * sx + sz * sz) / 12.0, 0.0,
            m * (sx * sx + sy * sy) / 12.0)


def cylinder_inertia(m, r, h, axis="z"):
    a = m * (3.0 * r * r + h * h) / 12.0
    b = 0.5 * m * r * r
    if axis == "z":
        return (a, 0.0, 0.0, a, 0.0, b)
    if axis == "y":
        return (a, 0.0, 0.0, b, 0.0, a)
    return (b, 0.0, 0.0, a, 0.0, a)


def sphere_inertia(m, r):
    i = 0.4 * m * r * r
    return (i, 0.0, 0.0, i, 0.0, i)


# URDF cylinders lie along their local z; these rpy turn them onto y or x.
CYL_ALONG = {"z": (0.0, 0.0, 0.0), "y": (HALF_PI, 0.0, 0.0), "x": (0.0, HALF_PI, 0.0)}


# ---------------------------------------------------------------------------
# Model description and URDF writer
# ---------------------------------------------------------------------------

class Shape(object):
    """One collision (and visual) primitive.

    kind "box": size = (sx, sy, sz); "cylinder": size = (radius, length);
    "sphere": size = (radius,).  xyz / rpy: placement in the link frame."""

    def __init__(self, name, kind, size, xyz=(0.0, 0.0, 0.0), rpy=(0.0, 0.0, 0.0)):
        self.name, self.kind, self.size, self.xyz, self.rpy = name, kind, size, xyz, rpy

    def geometry_xml(self):
        if self.kind == "box":
            return '<box size="%s"/>' % vec(self.size)
        if self.kind == "cylinder":
            return '<cylinder radius="%s" length="%s"/>' % (fmt(self.size[0]), fmt(self.size[1]))
        return '<sphere radius="%s"/>' % fmt(self.size[0])


class Link(object):
    def __init__(self, name, mass=None, com=(0.0, 0.0, 0.0), inertia=None, shapes=(),
                 comment=None, material="grey"):
        self.name, self.mass, self.com, self.inertia = name, mass, com, inertia
        self.shapes, self.comment, self.material = list(shapes), comment, material


class Joint(object):
    def __init__(self, name, jtype, parent, child, xyz, axis=None, limit=None,
                 rpy=(0.0, 0.0, 0.0), comment=None):
        # limit = (lower, upper, effort, velocity)
        self.name, self.jtype, self.parent, self.child = name, jtype, parent, child
        self.xyz, self.rpy, self.axis, self.limit, self.comment = xyz, rpy, axis, limit, comment


class Model(object):
    def __init__(self, name, header, materials):
        self.name, self.header, self.materials = name, header, materials
        self.items = []  # Link and Joint objects in output order

    def add(self, item):
        self.items.append(item)
        return item

    def links(self):
        return [i for i in self.items if isinstance(i, Link)]

    def joints(self):
        return [i for i in self.items if isinstance(i, Joint)]

    def link(self, name):
        for l in self.links():
            if l.name == name:
                return l
        raise KeyError(name)

    def total_mass(self):
        return sum(l.mass for l in self.links() if l.mass is not None)


def xml_comment(text, indent):
    assert "--" not in text, text
    lines = text.split("\n")
    if len(lines) == 1:
        return ["%s<!-- %s -->" % (indent, text)]
    out = ["%s<!--" % indent]
    out += ["%s     %s" % (indent, l) if l else "" for l in lines]
    out.append("%s-->" % indent)
    return out


def write_urdf(model):
    out = ['<?xml version="1.0" encoding="utf-8"?>']
    out += xml_comment(model.header, "")
    out.append('<robot name="%s">' % model.name)
    for mname, rgba in model.materials:
        out.append('  <material name="%s"><color rgba="%s"/></material>' % (mname, vec(rgba)))
    for item in model.items:
        out.append("")
        if item.comment:
            out += xml_comment(item.comment, "  ")
        if isinstance(item, Link):
            out.append('  <link name="%s">' % item.name)
            if item.mass is not None:
                i = item.inertia
                out.append("    <inertial>")
                out.append('      <origin xyz="%s" rpy="0 0 0"/>' % vec(item.com))
                out.append('      <mass value="%s"/>' % fmt(item.mass))
                out.append('      <inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/>'
                           % tuple(fmt(c) for c in i))
                out.append("    </inertial>")
            for s in item.shapes:
                for tag in ("visual", "collision"):
                    out.append('    <%s name="%s">' % (tag, s.name))
                    out.append('      <origin xyz="%s" rpy="%s"/>' % (vec(s.xyz), vec(s.rpy)))
                    out.append("      <geometry>%s</geometry>" % s.geometry_xml())
                    if tag == "visual":
                        out.append('      <material name="%s"/>' % item.material)
                    out.append("    </%s>" % tag)
            out.append("  </link>")
        else:
            j = item
            out.append('  <joint name="%s" type="%s">' % (j.name, j.jtype))
            out.append('    <parent link="%s"/>' % j.parent)
            out.append('    <child link="%s"/>' % j.child)
            out.append('    <origin xyz="%s" rpy="%s"/>' % (vec(j.xyz), vec(j.rpy)))
            if j.axis is not None:
                out.append('    <axis xyz="%s"/>' % vec(j.axis))
            if j.limit is not None:
                out.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>'
                           % tuple(fmt(c) for c in j.limit))
            out.append("  </joint>")
    out.append("</robot>")
    return "\n".join(out) + "\n"


def forward_kinematics(model, q, root_xyz=(0.0, 0.0, 0.0), root_rot=None):
    """World pose (R, p) of every link; q maps joint name to angle (missing = 0)."""
    if root_rot is None:
        root_rot = rpy_to_mat((0.0, 0.0, 0.0))
    children = set(j.child for j in model.joints())
    root = [l.name for l in model.links() if l.name not in children]
    assert len(root) == 1, root
    poses = {root[0]: (root_rot, root_xyz)}
    pending = list(model.joints())
    while pending:
        rest = []
        for j in pending:
            if j.parent not in poses:
                rest.append(j)
                continue
            rp, pp = poses[j.parent]
            r = mat_mul(rp, rpy_to_mat(j.rpy))
            p = vadd(pp, mat_vec(rp, j.xyz))
            if j.jtype == "revolute":
                r = mat_mul(r, rot_axis(j.axis, q.get(j.name, 0.0)))
            poses[j.child] = (r, p)
        assert len(rest) < len(pending)
        pending = rest
    return poses


def point_in_world(poses, link, p):
    r, o = poses[link]
    return vadd(o, mat_vec(r, p))


def centre_of_mass(model, poses):
    m_tot, acc = 0.0, (0.0, 0.0, 0.0)
    for l in model.links():
        if l.mass is None:
            continue
        m_tot += l.mass
        acc = vadd(acc, vscale(l.mass, point_in_world(poses, l.name, l.com)))
    return vscale(1.0 / m_tot, acc)


# ---------------------------------------------------------------------------
# HRP-2-like humanoid
# ---------------------------------------------------------------------------

# Total mass 58.0 kg: whole-robot mass used by LAAS planners (robot_facts §1.1, V).
HRP2_TOTAL_MASS = 58.0

# Link masses of the hrp2_14 URDF (robot_facts §1.5, V*), kg.
M_BODY_PUBLIC = 15.0295
M_CHEST0 = 0.786369
M_CHEST1 = 11.5246
M_HEAD0 = 0.374766
M_HEAD1 = 0.993355
M_ARM = (0.810076, 1.03448, 1.59929, 0.77725, 0.554669, 0.573818)  # ARM_LINK0..5
# ARM_LINK6 (hand base 0.0804856) + HAND_LINK0..4, merged into ARM_LINK6 (§1.5, I).
M_HAND = 0.0804856 + 0.0632782 + 0.0775929 + 0.205701 + 0.0745618 + 0.0710285
M_LEG = (1.23548, 0.80553, 2.07632, 1.74762, 0.65375, 1.63877)  # LEG_LINK0..5
# BODY gets the difference to 58.0 kg (about +1.13 kg, §1.5 suggestion, I).
M_BODY = HRP2_TOTAL_MASS - (M_CHEST0 + M_CHEST1 + M_HEAD0 + M_HEAD1
                            + 2.0 * (sum(M_ARM) + M_HAND) + 2.0 * sum(M_LEG))

# Trunk offsets (robot_facts §1.3, V*).
BODY_TO_CHEST = (0.032, 0.0, 0.3507)
CHEST_TO_HEAD = (-0.007, 0.0, 0.2973)

# Legs (robot_facts §1.3/§1.4, I): hip axes at BODY z = 0, total lateral offset 0.095
# (feet 0.19 apart, V); split 0.06 at LEG_JOINT0 + 0.035 (U, jrl-dynamics HipLength).
HIP_Y_JOINT0 = 0.06
HIP_Y_JOINT1 = 0.035
THIGH = 0.300     # I: 0.3 cos26 + 0.3 cos24 + 0.105 = 0.648702 (half-sitting waist, V)
SHANK = 0.300
ANKLE_TO_SOLE = 0.105  # V

# Sole extents from the ankle projection (robot_facts §1.8, V): +x 0.130, -x 0.100,
# inner 0.056, outer 0.075.
SOLE_FRONT, SOLE_BACK, SOLE_INNER, SOLE_OUTER = 0.130, 0.100, 0.056, 0.075

# Arms: UNVERIFIED ESTIMATE (robot_facts §1.7, U).  No public source for the HRP-2
# arm offsets; shoulder (0.008, +-0.25, 0.181) from CHEST_LINK1, upper arm 0.25,
# forearm 0.25, hand contact point 0.10 beyond the wrist (the 0.10 is V: RB-PRM).
SHOULDER = (0.008, 0.25, 0.181)
UPPER_ARM = 0.25
FOREARM = 0.25
FOREARM_JOINT4 = 0.125  # M: wrist-yaw joint placed at mid-forearm (U, no source)
WRIST_TO_HAND = 0.10    # V (RB-PRM hand contact (0, 0, -0.1) in the wrist frame)
HAND_PATCH_HALF = 0.024  # V (RB-PRM half-size 0.024 x 0.024)

# Height 1.539 m and head size 0.21 m (robot_facts §1.1, V*): the head box spans
# 0.21 m and its top is at 1.539 m in half-sitting.
ROBOT_HEIGHT = 1.539
HEAD_SIZE = 0.21
HALF_SITTING_WAIST = 0.648702  # V

# Public head inertials (robot_facts §1.5, V*): CoM and (Ixx, Iyy, Izz, Ixy, Ixz, Iyz).
HEAD0_COM = (-0.00087533, 0.00426199, -0.00802747)
HEAD0_I = (0.00039945, 0.00022558, 0.00036246, -0.00000099, 0.00000226, -0.00001181)
HEAD1_COM = (0.01298846, 0.00008605, 0.07876058)
HEAD1_I = (0.00539717, 0.00457493, 0.00590682, -0.00002165, 0.00069330, -0.00006372)

# Joint limits (lower, upper, effort N m, velocity rad/s), robot_facts §1.6 (V).
LEG_LIMITS = {
    "R": ((-0.785398, 0.523599, 86.0, 3.54108),
          (-0.610865, 0.349066, 175.0, 3.80952),
          (-2.18166, 0.733038, 151.0, 4.42233),
          (-0.0349066, 2.61799, 168.0, 3.9801),
          (-1.309, 0.733038, 131.0, 5.07937),
          (-0.349066, 0.610865, 73.0, 9.14286)),
    "L": ((-0.523599, 0.785398, 86.0, 3.54108),
          (-0.349066, 0.610865, 175.0, 3.80952),
          (-2.18166, 0.733038, 151.0, 4.42233),
          (-0.0349066, 2.61799, 168.0, 3.9801),
          (-1.309, 0.733038, 131.0, 5.07937),
          (-0.610865, 0.349066, 73.0, 9.14286)),
}
# Chest and head efforts/velocities as in the public URDF extract (V*).
CHEST_LIMITS = ((-0.785398, 0.785398, 151.1, 4.40217),
                (-0.0872665, 1.0472, 278.9, 2.3963))
HEAD_LIMITS = ((-0.785398, 0.785398, 9.6, 6.87679),
               (-0.523599, 0.785398, 9.6, 6.87679))
# Hand range [0, 0.7854] as in pinocchio_inv_dyn (V); sot-torque-control has [-1, 1].
ARM_LIMITS = {
    "R": ((-3.14159, 1.0472, 160.0, 4.17044),
          (-1.65806, 0.174533, 100.0, 2.4192),
          (-1.6057, 1.6057, 48.0, 4.15699),
          (-2.3911, 0.0349066, 108.0, 2.23776),
          (-1.6057, 1.6057, 13.9, 4.72794),
          (-1.6057, 1.6057, 63.0, 3.16727),
          (0.0, 0.7854, 3.0, 5.68126)),
    "L": ((-3.14159, 1.0472, 160.0, 4.17044),
          (-0.174533, 1.65806, 100.0, 2.4192),
          (-1.6057, 1.6057, 48.0, 4.15699),
          (-2.3911, 0.0349066, 108.0, 2.23776),
          (-1.6057, 1.6057, 13.9, 4.72794),
          (-1.6057, 1.6057, 63.0, 3.16727),
          (0.0, 0.7854, 3.0, 5.68126)),
}

# Joint axes (robot_facts §1.2): legs yaw z, roll x, pitch y, knee y, ankle pitch y,
# ankle roll x (I); chest z, y and head z, y (V*); arms pitch y, roll x, yaw z,
# elbow y, wrist yaw z, wrist pitch y (I).  Same axis directions on both sides (I).
# Hand (JOINT6): y.  Its range [0, 0.7854] is the same on both sides, not mirrored;
# under the left/right mirror only y (pitch) axes keep their limits unchanged (the
# x and z joints have mirrored limits, e.g. hip roll, hip yaw), so y is the axis
# consistent with identical limits, like the elbow and the knee (M, from I).
X_AXIS, Y_AXIS, Z_AXIS = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
LEG_AXES = (Z_AXIS, X_AXIS, Y_AXIS, Y_AXIS, Y_AXIS, X_AXIS)
ARM_AXES = (Y_AXIS, X_AXIS, Z_AXIS, Y_AXIS, Z_AXIS, Y_AXIS, Y_AXIS)

# Half-sitting posture (robot_facts §1.9, V).
HALF_SITTING_LEG = (0.0, 0.0, -0.453786, 0.872665, -0.418879, 0.0)
HALF_SITTING_RARM = (0.261799, -0.17453, 0.0, -0.523599, 0.0, 0.0, 0.1)
HALF_SITTING_LARM = (0.261799, 0.17453, 0.0, -0.523599, 0.0, 0.0, 0.1)

ARM_GEOMETRY_NOTE = (
    "ARM GEOMETRY IS AN UNVERIFIED ESTIMATE (placeholder, robot_facts 1.7, tag U):\n"
    "no public source gives the HRP-2 shoulder position, upper-arm or forearm\n"
    "lengths.  Used here: shoulder (0.008, +-0.25, 0.181) from CHEST_LINK1, upper\n"
    "arm 0.25 m, forearm 0.25 m (wrist-yaw joint at mid-forearm, a choice), hand\n"
    "frame 0.10 m beyond the wrist (the 0.10 m is the RB-PRM value, V).\n"
    "The hand joint axis (y) and the gripper-finger placement are modelling choices.")


def hrp2_header():
    return (
        "hrp2like.urdf: HRP-2-like humanoid of mcsp.  GENERATED by scenarios/generate_models.py;\n"
        "do not edit by hand.  Written from public facts (robot_facts.md); no upstream\n"
        "model file was copied.\n"
        "Root link BODY has no parent joint: the planner adds the free flyer.\n"
        "30 actuated revolute joints; total mass %.1f kg (hrp2_14 link masses, hand links\n"
        "merged into ARM_LINK6, BODY +%s kg to reach 58.0 kg).\n"
        "Trunk offsets (V*), legs hip z = 0, thigh = shank = 0.300, ankle 0.105 above sole (I:\n"
        "reproduces the 0.648702 m half-sitting waist height), limits from robot_facts 1.6 (V).\n"
        "Inertias: uniform boxes/cylinders/spheres fitted to the link sizes (M), CoMs at segment\n"
        "midpoints (M), head links use the public inertials (V*).\n"
        "Collision/visual: one primitive per link (M).  Frame links r_sole, l_sole, r_hand,\n"
        "l_hand are massless (no inertial) and attached by fixed joints.\n\n%s"
        % (HRP2_TOTAL_MASS, fmt(M_BODY - M_BODY_PUBLIC), ARM_GEOMETRY_NOTE))


def build_hrp2like():
    m = Model("hrp2like", hrp2_header(),
              [("grey", (0.6, 0.6, 0.65, 1.0)), ("dark", (0.25, 0.25, 0.3, 1.0)),
               ("blue", (0.2, 0.35, 0.8, 1.0))])

    # BODY (waist).  Inertia: uniform box 0.22 x 0.24 x 0.3507 spanning hips (z=0) to
    # the chest joint, CoM at the midpoint of BODY -> CHEST_JOINT0 (M).  Collision box
    # z in [0.06, 0.30] (clear of the hip-roll spheres below, M).
    body_com = vscale(0.5, BODY_TO_CHEST)
    m.add(Link("BODY", M_BODY, body_com, box_inertia(M_BODY, 0.22, 0.24, 0.3507),
               [Shape("BODY_box", "box", (0.22, 0.24, 0.24), (0.0, 0.0, 0.18))],
               comment="Waist.  Mass = 15.0295 (V*) + %s to reach 58.0 kg in total."
               % fmt(M_BODY - M_BODY_PUBLIC), material="blue"))

    # Legs.  All joints at 0: leg straight down.
    for side, s in (("R", -1.0), ("L", 1.0)):
        lo = side + "LEG"
        lim = LEG_LIMITS[side]
        # JOINT0 hip yaw at (0, +-0.06, 0); JOINT1 hip roll 0.035 further out (U split).
        m.add(Joint(lo + "_JOINT0", "revolute", "BODY", lo + "_LINK0",
                    (0.0, s * HIP_Y_JOINT0, 0.0), LEG_AXES[0], lim[0],
                    comment="hip yaw; hips at BODY z = 0 (I), lateral 0.06 + 0.035 = 0.095 (V total, U split)"))
        # LINK0: housing between the yaw and roll axes; CoM at the segment midpoint.
        c0 = (0.0, s * 0.5 * HIP_Y_JOINT1, 0.0)
        m.add(Link(lo + "_LINK0", M_LEG[0], c0, box_inertia(M_LEG[0], 0.08, 0.06, 0.05),
                   [Shape(lo + "_LINK0_box", "box", (0.08, 0.06, 0.05), c0)]))
        m.add(Joint(lo + "_JOINT1", "revolute", lo + "_LINK0", lo + "_LINK1",
                    (0.0, s * HIP_Y_JOINT1, 0.0), LEG_AXES[1], lim[1], comment="hip roll"))
        # LINK1: hip-roll/pitch housing, sphere r 0.045 centred on the hip (invariant
        # under hip roll, stays 0.015 below the BODY box for any hip angle) (M).
        m.add(Link(lo + "_LINK1", M_LEG[1], (0.0, 0.0, 0.0), sphere_inertia(M_LEG[1], 0.045),
                   [Shape(lo + "_LINK1_sphere", "sphere", (0.045,))]))
        m.add(Joint(lo + "_JOINT2", "revolute", lo + "_LINK1", lo + "_LINK2",
                    (0.0, 0.0, 0.0), LEG_AXES[2], lim[2], comment="hip pitch (same point as the roll axis)"))
        # LINK2 thigh: inertia cylinder r 0.055 over the full 0.300, CoM at mid-thigh;
        # collision cylinder z in [-0.26, -0.08] (gaps at the hip and the knee, M).
        m.add(Link(lo + "_LINK2", M_LEG[2], (0.0, 0.0, -0.5 * THIGH),
                   cylinder_inertia(M_LEG[2], 0.055, THIGH),
                   [Shape(lo + "_LINK2_cyl", "cylinder", (0.055, 0.18), (0.0, 0.0, -0.17))],
                   comment="thigh 0.300 (I, robot_facts 1.4)"))
        m.add(Joint(lo + "_JOINT3", "revolute", lo + "_LINK2", lo + "_LINK3",
                    (0.0, 0.0, -THIGH), LEG_AXES[3], lim[3], comment="knee"))
        # LINK3 shank: inertia cylinder r 0.05 over 0.300; collision z in [-0.24, -0.02].
        m.add(Link(lo + "_LINK3", M_LEG[3], (0.0, 0.0, -0.5 * SHANK),
                   cylinder_inertia(M_LEG[3], 0.05, SHANK),
                   [Shape(lo + "_LINK3_cyl", "cylinder", (0.05, 0.22), (0.0, 0.0, -0.13))],
                   comment="shank 0.300 (I, robot_facts 1.4)"))
        m.add(Joint(lo + "_JOINT4", "revolute", lo + "_LINK3", lo + "_LINK4",
                    (0.0, 0.0, -SHANK), LEG_AXES[4], lim[4], comment="ankle pitch"))
        # LINK4: ankle housing, cylinder along y (the pitch axis), r 0.045, 0.08 long.
        m.add(Link(lo + "_LINK4", M_LEG[4], (0.0, 0.0, 0.0),
                   cylinder_inertia(M_LEG[4], 0.045, 0.08, "y"),
                   [Shape(lo + "_LINK4_cyl", "cylinder", (0.045, 0.08), (0.0, 0.0, 0.0), CYL_ALONG["y"])]))
        m.add(Joint(lo + "_JOINT5", "revolute", lo + "_LINK4", lo + "_LINK5",
                    (0.0, 0.0, 0.0), LEG_AXES[5], lim[5], comment="ankle roll (same point as the ankle pitch axis)"))
        # LINK5 foot.  Sole polygon 0.230 x 0.131 (V): x in [-0.100, 0.130] and, for
        # the right foot, y in [-0.075, 0.056] (left: [-0.056, 0.075]) about the ankle
        # projection.  Collision: sole box 0.03 thick, bottom face ON the sole plane.
        # Inertia: uniform box over the sole area from the sole up to the ankle axis
        # (0.105), CoM at its centre (M).
        fx = 0.5 * (SOLE_FRONT - SOLE_BACK)
        fy = s * 0.5 * (SOLE_OUTER - SOLE_INNER)
        sx, sy = SOLE_FRONT + SOLE_BACK, SOLE_INNER + SOLE_OUTER
        m.add(Link(lo + "_LINK5", M_LEG[5], (fx, fy, -0.5 * ANKLE_TO_SOLE),
                   box_inertia(M_LEG[5], sx, sy, ANKLE_TO_SOLE),
                   [Shape(lo + "_LINK5_sole_box", "box", (sx, sy, 0.03),
                          (fx, fy, -ANKLE_TO_SOLE + 0.015))],
                   comment="foot; sole plane 0.105 below the ankle axis (V)", material="dark"))
        sole = side.lower() + "_sole"
        m.add(Joint(sole + "_joint", "fixed", lo + "_LINK5", sole, (0.0, 0.0, -ANKLE_TO_SOLE),
                    comment="sole frame: ankle projection on the sole plane, x forward, y left, z up"))
        m.add(Link(sole, comment="massless frame link (no inertial)"))

    # Chest and head.
    m.add(Joint("CHEST_JOINT0", "revolute", "BODY", "CHEST_LINK0", BODY_TO_CHEST, Z_AXIS,
                CHEST_LIMITS[0], comment="torso yaw; BODY -> CHEST (0.032, 0, 0.3507) (V*)"))
    # CHEST_LINK0: the two chest axes coincide; cylinder housing centred on them (M).
    m.add(Link("CHEST_LINK0", M_CHEST0, (0.0, 0.0, 0.0), cylinder_inertia(M_CHEST0, 0.05, 0.06),
               [Shape("CHEST_LINK0_cyl", "cylinder", (0.05, 0.06))]))
    m.add(Joint("CHEST_JOINT1", "revolute", "CHEST_LINK0", "CHEST_LINK1", (0.0, 0.0, 0.0), Y_AXIS,
                CHEST_LIMITS[1], comment="torso pitch (same point, V*)"))
    # CHEST_LINK1 torso: inertia box over the chest-joint -> head-joint segment, CoM at
    # its midpoint; collision box x [-0.15, 0.11], y +-0.15, z [0.03, 0.27] (M), which
    # leaves the shoulders (y = +-0.25) and the head box clear.
    chest_com = vscale(0.5, CHEST_TO_HEAD)
    m.add(Link("CHEST_LINK1", M_CHEST1, chest_com, box_inertia(M_CHEST1, 0.26, 0.30, 0.2973),
               [Shape("CHEST_LINK1_box", "box", (0.26, 0.30, 0.24), (-0.02, 0.0, 0.15))],
               comment="torso", material="blue"))
    m.add(Joint("HEAD_JOINT0", "revolute", "CHEST_LINK1", "HEAD_LINK0", CHEST_TO_HEAD, Z_AXIS,
                HEAD_LIMITS[0], comment="head yaw; CHEST_LINK1 -> HEAD (-0.007, 0, 0.2973) (V*)"))
    m.add(Link("HEAD_LINK0", M_HEAD0, HEAD0_COM,
               (HEAD0_I[0], HEAD0_I[3], HEAD0_I[4], HEAD0_I[1], HEAD0_I[5], HEAD0_I[2]),
               [Shape("HEAD_LINK0_cyl", "cylinder", (0.035, 0.05))],
               comment="neck; inertial from the public URDF extract (V*)"))
    m.add(Joint("HEAD_JOINT1", "revolute", "HEAD_LINK0", "HEAD_LINK1", (0.0, 0.0, 0.0), Y_AXIS,
                HEAD_LIMITS[1], comment="head pitch (same point, V*)"))
    # Head box 0.20 x 0.18 x 0.21 (height = head size 0.21, V*); top at 1.539 m (V*) in
    # half-sitting, i.e. 1.539 - (0.648702 + 0.3507 + 0.2973) = 0.242298 above the head
    # joint.  Width and depth: M.
    head_joint_height = HALF_SITTING_WAIST + BODY_TO_CHEST[2] + CHEST_TO_HEAD[2]
    head_top = ROBOT_HEIGHT - head_joint_height
    m.add(Link("HEAD_LINK1", M_HEAD1, HEAD1_COM,
               (HEAD1_I[0], HEAD1_I[3], HEAD1_I[4], HEAD1_I[1], HEAD1_I[5], HEAD1_I[2]),
               [Shape("HEAD_LINK1_box", "box", (0.20, 0.18, HEAD_SIZE),
                      (0.01, 0.0, head_top - 0.5 * HEAD_SIZE))],
               comment="head; inertial from the public URDF extract (V*)", material="dark"))

    # Arms (UNVERIFIED ESTIMATE, see the header).  All joints at 0: arm straight down.
    for side, s in (("R", -1.0), ("L", 1.0)):
        ao = side + "ARM"
        lim = ARM_LIMITS[side]
        m.add(Joint(ao + "_JOINT0", "revolute", "CHEST_LINK1", ao + "_LINK0",
                    (SHOULDER[0], s * SHOULDER[1], SHOULDER[2]), ARM_AXES[0], lim[0],
                    comment="shoulder pitch.  " + ARM_GEOMETRY_NOTE.split("\n")[0]
                    + "\nshoulder (0.008, +-0.25, 0.181) from CHEST_LINK1 (U)"))
        # LINK0: shoulder-pitch housing, cylinder along y on the inner side of the
        # shoulder (0.02 .. 0.07 inward), CoM at its centre (M).
        c0 = (0.0, -s * 0.045, 0.0)
        m.add(Link(ao + "_LINK0", M_ARM[0], c0, cylinder_inertia(M_ARM[0], 0.04, 0.05, "y"),
                   [Shape(ao + "_LINK0_cyl", "cylinder", (0.04, 0.05), c0, CYL_ALONG["y"])]))
        m.add(Joint(ao + "_JOINT1", "revolute", ao + "_LINK0", ao + "_LINK1", (0.0, 0.0, 0.0),
                    ARM_AXES[1], lim[1], comment="shoulder roll (same point)"))
        # LINK1: shoulder sphere r 0.05 centred on the shoulder (M).
        m.add(Link(ao + "_LINK1", M_ARM[1], (0.0, 0.0, 0.0), sphere_inertia(M_ARM[1], 0.05),
                   [Shape(ao + "_LINK1_sphere", "sphere", (0.05,))]))
        m.add(Joint(ao + "_JOINT2", "revolute", ao + "_LINK1", ao + "_LINK2", (0.0, 0.0, 0.0),
                    ARM_AXES[2], lim[2], comment="shoulder yaw (same point)"))
        # LINK2 upper arm 0.25 (U): inertia cylinder r 0.045, CoM at mid upper arm;
        # collision z in [-0.22, -0.07].
        m.add(Link(ao + "_LINK2", M_ARM[2], (0.0, 0.0, -0.5 * UPPER_ARM),
                   cylinder_inertia(M_ARM[2], 0.045, UPPER_ARM),
                   [Shape(ao + "_LINK2_cyl", "cylinder", (0.045, 0.15), (0.0, 0.0, -0.145))],
                   comment="upper arm 0.25 (U estimate)"))
        m.add(Joint(ao + "_JOINT3", "revolute", ao + "_LINK2", ao + "_LINK3", (0.0, 0.0, -UPPER_ARM),
                    ARM_AXES[3], lim[3], comment="elbow"))
        # LINK3 upper half of the forearm (0.125), collision z in [-0.115, 0.02].
        m.add(Link(ao + "_LINK3", M_ARM[3], (0.0, 0.0, -0.5 * FOREARM_JOINT4),
                   cylinder_inertia(M_ARM[3], 0.04, FOREARM_JOINT4),
                   [Shape(ao + "_LINK3_cyl", "cylinder", (0.04, 0.135), (0.0, 0.0, -0.0475))],
                   comment="forearm, elbow half (forearm 0.25, U estimate)"))
        m.add(Joint(ao + "_JOINT4", "revolute", ao + "_LINK3", ao + "_LINK4",
                    (0.0, 0.0, -FOREARM_JOINT4), ARM_AXES[4], lim[4],
                    comment="wrist yaw, placed at mid-forearm (M)"))
        # LINK4 lower half of the forearm, collision z in [-0.115, -0.005].
        rest = FOREARM - FOREARM_JOINT4
        m.add(Link(ao + "_LINK4", M_ARM[4], (0.0, 0.0, -0.5 * rest),
                   cylinder_inertia(M_ARM[4], 0.04, rest),
                   [Shape(ao + "_LINK4_cyl", "cylinder", (0.04, 0.11), (0.0, 0.0, -0.06))],
                   comment="forearm, wrist half"))
        m.add(Joint(ao + "_JOINT5", "revolute", ao + "_LINK4", ao + "_LINK5", (0.0, 0.0, -rest),
                    ARM_AXES[5], lim[5], comment="wrist pitch (the wrist point)"))
        # LINK5 wrist + palm block 0.05 x 0.08 x 0.10 from the wrist to the hand frame:
        # its end face (z = -0.10) carries the 0.048 x 0.048 hand patch (M; the patch
        # size and 0.10 are V, RB-PRM).  CoM at the block centre.
        m.add(Link(ao + "_LINK5", M_ARM[5], (0.0, 0.0, -0.5 * WRIST_TO_HAND),
                   box_inertia(M_ARM[5], 0.05, 0.08, WRIST_TO_HAND),
                   [Shape(ao + "_LINK5_box", "box", (0.05, 0.08, WRIST_TO_HAND),
                          (0.0, 0.0, -0.5 * WRIST_TO_HAND))],
                   comment="wrist and palm; hand contact surface attached here (robot_facts 5)",
                   material="dark"))
        # JOINT6 gripper finger hinge on the +x side of the palm, 0.02 below the wrist;
        # positive angle closes the finger towards the palm (-x) (M).
        m.add(Joint(ao + "_JOINT6", "revolute", ao + "_LINK5", ao + "_LINK6", (0.035, 0.0, -0.02),
                    ARM_AXES[6], lim[6],
                    comment="hand (1-DoF gripper).  Axis y: the hand range [0, 0.7854] is\n"
                    "the same on both sides (not mirrored), which only a y axis keeps\n"
                    "consistent under the left/right mirror (like elbow, knee).  0 = open."))
        # LINK6: gripper finger 0.015 x 0.05 x 0.07; mass = hand base + the 5 hand links
        # (0.5726 kg, I) merged; CoM and inertia of the finger box (M).
        m.add(Link(ao + "_LINK6", M_HAND, (0.0, 0.0, -0.04),
                   box_inertia(M_HAND, 0.015, 0.05, 0.07),
                   [Shape(ao + "_LINK6_box", "box", (0.015, 0.05, 0.07), (0.0, 0.0, -0.04))],
                   comment="hand: ARM_LINK6 + HAND_LINK0..4 masses merged (0.5726 kg, I)"))
        hand = side.lower() + "_hand"
        m.add(Joint(hand + "_joint", "fixed", ao + "_LINK5", hand, (0.0, 0.0, -WRIST_TO_HAND),
                    comment="hand frame 0.10 beyond the wrist along the forearm (V: RB-PRM),\n"
                    "same orientation as ARM_LINK5 (+z points back to the wrist)"))
        m.add(Link(hand, comment="massless frame link (no inertial)"))
    return m


def hrp2_half_sitting():
    q = {}
    for side in ("R", "L"):
        for i, v in enumerate(HALF_SITTING_LEG):
            q["%sLEG_JOINT%d" % (side, i)] = v
    for i, v in enumerate(HALF_SITTING_RARM):
        q["RARM_JOINT%d" % i] = v
    for i, v in enumerate(HALF_SITTING_LARM):
        q["LARM_JOINT%d" % i] = v
    return q


# ---------------------------------------------------------------------------
# Finger (ball scenario, Fig. 6): all numbers are proposals P of robot_facts
# "Suggested scenario dimensions" (ball and four fingers).
# ---------------------------------------------------------------------------

FINGER_SHOULDER_Z = 0.03
FINGER_PROXIMAL = 0.14
FINGER_DISTAL = 0.12
FINGER_WRIST_TO_PAD = 0.03
FINGER_PAD_HALF = 0.01
# The paper has no finger torque limits; urdfdom needs an effort value: 100 N m is a
# placeholder meaning "unbounded".  The velocity 10 rad/s is a placeholder too.
FINGER_EFFORT = 100.0
FINGER_VELOCITY = 10.0


def build_finger():
    header = (
        "finger.urdf: 6-DoF arm-like finger of mcsp (ball scenario).  GENERATED by\n"
        "scenarios/generate_models.py; do not edit by hand.  Fixed base finger_base.\n"
        "Chain: shoulder pitch (y), roll (x), yaw (z) 0.03 above the base; proximal 0.14;\n"
        "elbow pitch (y); distal 0.12; wrist yaw (z), wrist pitch (y); wrist to pad 0.03.\n"
        "All joints 0: the finger points straight up (+z).  Sizes, masses (0.15 / 0.10 /\n"
        "0.05 kg) and limits (+-2.0 rad, elbow [-2.4, 0]) are proposals (robot_facts,\n"
        "Suggested scenario dimensions).  EFFORT 100 N m AND VELOCITY 10 rad/s ARE\n"
        "PLACEHOLDERS: the paper bounds no finger torques, urdfdom requires a value.\n"
        "fingertip: massless frame at the pad centre, z along the last link (outward).")
    m = Model("finger", header, [("grey", (0.6, 0.6, 0.65, 1.0)), ("dark", (0.25, 0.25, 0.3, 1.0))])
    lim = (-2.0, 2.0, FINGER_EFFORT, FINGER_VELOCITY)
    elbow_lim = (-2.4, 0.0, FINGER_EFFORT, FINGER_VELOCITY)
    # Base: disc r 0.02 from the palm plane (z = 0) to z = 0.02; fixed base, so no
    # inertial (its mass plays no role).
    m.add(Link("finger_base", shapes=[Shape("finger_base_cyl", "cylinder", (0.02, 0.02), (0.0, 0.0, 0.01))],
               comment="fixed base; frame origin on the palm plane; no inertial (mass irrelevant)",
               material="dark"))
    # Masses: proximal 0.15 = 0.02 + 0.02 (shoulder links) + 0.11 (proximal segment);
    # distal 0.10; tip 0.05 = 0.01 (wrist-yaw link) + 0.04 (tip segment) (M split).
    m.add(Joint("finger_shoulder_pitch", "revolute", "finger_base", "finger_link1",
                (0.0, 0.0, FINGER_SHOULDER_Z), Y_AXIS, lim, comment="shoulder 0.03 above the base (P)"))
    m.add(Link("finger_link1", 0.02, (0.0, 0.0, 0.0), sphere_inertia(0.02, 0.014),
               [Shape("finger_link1_sphere", "sphere", (0.014,))]))
    m.add(Joint("finger_shoulder_roll", "revolute", "finger_link1", "finger_link2",
                (0.0, 0.0, 0.0), X_AXIS, lim))
    m.add(Link("finger_link2", 0.02, (0.0, 0.0, 0.0), sphere_inertia(0.02, 0.014),
               comment="shoulder roll link (no collision shape: coincides with finger_link1)"))
    m.add(Joint("finger_shoulder_yaw", "revolute", "finger_link2", "finger_link3",
                (0.0, 0.0, 0.0), Z_AXIS, lim))
    m.add(Link("finger_link3", 0.11, (0.0, 0.0, 0.5 * FINGER_PROXIMAL),
               cylinder_inertia(0.11, 0.012, FINGER_PROXIMAL),
               [Shape("finger_link3_cyl", "cylinder", (0.012, 0.105), (0.0, 0.0, 0.0725))],
               comment="proximal segment 0.14 (P)"))
    m.add(Joint("finger_elbow", "revolute", "finger_link3", "finger_link4",
                (0.0, 0.0, FINGER_PROXIMAL), Y_AXIS, elbow_lim, comment="elbow pitch, [-2.4, 0] (P)"))
    m.add(Link("finger_link4", 0.10, (0.0, 0.0, 0.5 * FINGER_DISTAL),
               cylinder_inertia(0.10, 0.01, FINGER_DISTAL),
               [Shape("finger_link4_cyl", "cylinder", (0.01, 0.10), (0.0, 0.0, 0.06))],
               comment="distal segment 0.12 (P)"))
    m.add(Joint("finger_wrist_yaw", "revolute", "finger_link4", "finger_link5",
                (0.0, 0.0, FINGER_DISTAL), Z_AXIS, lim))
    m.add(Link("finger_link5", 0.01, (0.0, 0.0, 0.0), sphere_inertia(0.01, 0.01),
               comment="wrist yaw link (no collision shape: zero length)"))
    m.add(Joint("finger_wrist_pitch", "revolute", "finger_link5", "finger_link6",
                (0.0, 0.0, 0.0), Y_AXIS, lim))
    m.add(Link("finger_link6", 0.04, (0.0, 0.0, 0.5 * FINGER_WRIST_TO_PAD),
               box_inertia(0.04, 0.02, 0.02, FINGER_WRIST_TO_PAD),
               [Shape("finger_link6_box", "box", (0.02, 0.02, FINGER_WRIST_TO_PAD),
                      (0.0, 0.0, 0.5 * FINGER_WRIST_TO_PAD))],
               comment="tip segment 0.03; its end face is the 0.02 x 0.02 pad (P)", material="dark"))
    m.add(Joint("fingertip_joint", "fixed", "finger_link6", "fingertip",
                (0.0, 0.0, FINGER_WRIST_TO_PAD),
                comment="pad centre; fingertip z = last-link direction (outward)"))
    m.add(Link("fingertip", comment="massless frame link (no inertial)"))
    return m


# ---------------------------------------------------------------------------
# Rigid objects (proposals P of robot_facts "Suggested scenario dimensions")
# ---------------------------------------------------------------------------

BALL_RADIUS, BALL_MASS = 0.10, 3.0
BOX_SIDE, BOX_MASS = 0.30, 5.0


def build_ball():
    m = Model("ball", "ball.urdf: rigid ball of mcsp.  GENERATED by scenarios/generate_models.py.\n"
              "Radius 0.10 m, 3 kg, solid sphere inertia 0.4 m r^2 (P, robot_facts ball scenario).\n"
              "Link frame at the centre.", [("orange", (0.95, 0.55, 0.1, 1.0))])
    m.add(Link("ball", BALL_MASS, (0.0, 0.0, 0.0), sphere_inertia(BALL_MASS, BALL_RADIUS),
               [Shape("ball_sphere", "sphere", (BALL_RADIUS,))], material="orange"))
    return m


def build_box():
    m = Model("box", "box.urdf: rigid cube of mcsp.  GENERATED by scenarios/generate_models.py.\n"
              "0.30 m cube, 5 kg, inertia m a^2 / 6 (P, robot_facts box scenario).\n"
              "Link frame at the centre, faces normal to the link axes.",
              [("brown", (0.7, 0.5, 0.3, 1.0))])
    i = BOX_MASS * BOX_SIDE * BOX_SIDE / 6.0
    m.add(Link("box", BOX_MASS, (0.0, 0.0, 0.0), (i, 0.0, 0.0, i, 0.0, i),
               [Shape("box_box", "box", (BOX_SIDE, BOX_SIDE, BOX_SIDE))], material="brown"))
    return m


# Table (P): 10 kg; top 1.20 x 0.60 x 0.03 with upper face at 0.72; legs 0.04 x 0.04
# with feet at (+-0.55, +-0.25, 0); handles 0.05 cubes centred at (+-0.70, +-0.20, 0.80).
# Mass split (M): top 7.0, legs 0.6 each, handles (with their conceptual brackets)
# 0.15 each, which puts the CoM at z = 0.6243 (target ~0.62, P).
TABLE_TOP = (1.20, 0.60, 0.03)
TABLE_TOP_FACE = 0.72
TABLE_LEG_XY, TABLE_LEG_SIDE = (0.55, 0.25), 0.04
TABLE_HANDLE_CENTRE, TABLE_HANDLE_SIDE = (0.70, 0.20, 0.80), 0.05
TABLE_MASS_TOP, TABLE_MASS_LEG, TABLE_MASS_HANDLE = 7.0, 0.6, 0.15


def table_parts():
    """(name, mass, centre, size) of the table's boxes, in the table link frame."""
    parts = [("table_top", TABLE_MASS_TOP, (0.0, 0.0, TABLE_TOP_FACE - 0.5 * TABLE_TOP[2]), TABLE_TOP)]
    leg_h = TABLE_TOP_FACE - TABLE_TOP[2]
    for tag, sx, sy in (("pp", 1, 1), ("pm", 1, -1), ("mp", -1, 1), ("mm", -1, -1)):
        parts.append(("table_leg_" + tag, TABLE_MASS_LEG,
                      (sx * TABLE_LEG_XY[0], sy * TABLE_LEG_XY[1], 0.5 * leg_h),
                      (TABLE_LEG_SIDE, TABLE_LEG_SIDE, leg_h)))
    for tag, sx, sy in (("pp", 1, 1), ("pm", 1, -1), ("mp", -1, 1), ("mm", -1, -1)):
        h = TABLE_HANDLE_SIDE
        parts.append(("table_handle_" + tag, TABLE_MASS_HANDLE,
                      (sx * TABLE_HANDLE_CENTRE[0], sy * TABLE_HANDLE_CENTRE[1], TABLE_HANDLE_CENTRE[2]),
                      (h, h, h)))
    return parts


def build_table():
    parts = table_parts()
    mass = sum(p[1] for p in parts)
    com = vscale(1.0 / mass, tuple(sum(p[1] * p[2][k] for p in parts) for k in range(3)))
    # Composite inertia about the CoM: sum of box inertias + parallel-axis terms.
    acc = [0.0] * 6  # ixx ixy ixz iyy iyz izz
    for _, mp, c, size in parts:
        ib = box_inertia(mp, *size)
        d = vsub(c, com)
        acc[0] += ib[0] + mp * (d[1] * d[1] + d[2] * d[2])
        acc[3] += ib[3] + mp * (d[0] * d[0] + d[2] * d[2])
        acc[5] += ib[5] + mp * (d[0] * d[0] + d[1] * d[1])
        acc[1] -= mp * d[0] * d[1]
        acc[2] -= mp * d[0] * d[2]
        acc[4] -= mp * d[1] * d[2]
    header = (
        "table.urdf: rigid table of mcsp (one body).  GENERATED by scenarios/generate_models.py.\n"
        "Link frame origin on the floor under the table centre (leg feet at z = 0), x along the\n"
        "long side.  10 kg; top 1.20 x 0.60 x 0.03, upper face at 0.72; legs 0.04 x 0.04 with\n"
        "feet at (+-0.55, +-0.25, 0); handles: 0.05 m cubes centred at (+-0.70, +-0.20, 0.80),\n"
        "connected to the top only conceptually (P, robot_facts table scenario).\n"
        "Mass split (M): top 7.0, legs 0.6 each, handles 0.15 each; CoM (%s).\n"
        "Inertia: the boxes' uniform inertias with parallel-axis terms." % vec(com))
    m = Model("table", header, [("wood", (0.6, 0.45, 0.3, 1.0))])
    m.add(Link("table", mass, com, tuple(acc),
               [Shape(p[0], "box", p[3], p[2]) for p in parts], material="wood"))
    return m


# ---------------------------------------------------------------------------
# Environments (no joints, no inertial).  Proposals P of robot_facts.
# ---------------------------------------------------------------------------

FLOOR_SIZE = (10.0, 10.0, 0.1)


def floor_shape(name, cx):
    return Shape(name, "box", FLOOR_SIZE, (cx, 0.0, -0.5 * FLOOR_SIZE[2]))


def build_flat_ground():
    m = Model("flat_ground", "flat_ground.urdf: environment of mcsp.  GENERATED by\n"
              "scenarios/generate_models.py.  One 10 x 10 x 0.1 box, top face at z = 0.",
              [("ground", (0.5, 0.55, 0.5, 1.0))])
    m.add(Link("ground", shapes=[floor_shape("ground_box", 0.0)], material="ground"))
    return m


# Monkey bars (P): 6 bars along y, diameter 0.04, length 0.80, at x = 0.0 .. 2.0 step
# 0.4, top at z = 2.00; platforms 0.60 x 0.80, top at 0.35, x in [-0.70, -0.10] and
# [2.10, 2.70].  Side rails and posts (M): rails r 0.02 along x at y = +-0.42 and the
# bar-centre height, from x = -0.05 to 2.05; posts 0.04 x 0.04 at x = -0.05, 2.05,
# y = +-0.42 from the floor to z = 2.00.
BAR_XS = tuple(0.4 * i for i in range(6))
BAR_RADIUS, BAR_LENGTH, BAR_TOP = 0.02, 0.80, 2.00
PLATFORM_TOP, PLATFORM_SIZE_XY = 0.35, (0.60, 0.80)
PLATFORM_X = ((-0.70, -0.10), (2.10, 2.70))
RAIL_Y, RAIL_X = 0.42, (-0.05, 2.05)


def build_monkey_bars():
    header = (
        "monkey_bars.urdf: environment of mcsp (one link).  GENERATED by\n"
        "scenarios/generate_models.py.  Floor box (top z = 0); 6 bars along y, diameter 0.04,\n"
        "length 0.80, at x = 0.0, 0.4, ..., 2.0 with their top at z = 2.00; start platform\n"
        "x in [-0.70, -0.10], end platform x in [2.10, 2.70], both 0.80 wide and 0.35 high\n"
        "(P, robot_facts monkey-bars scenario); side rails and four posts (M).")
    m = Model("monkey_bars", header, [("metal", (0.7, 0.7, 0.75, 1.0))])
    zc = BAR_TOP - BAR_RADIUS
    shapes = [floor_shape("floor", 1.0)]
    for i, x in enumerate(BAR_XS):
        shapes.append(Shape("bar_%d" % i, "cylinder", (BAR_RADIUS, BAR_LENGTH), (x, 0.0, zc), CYL_ALONG["y"]))
    for name, (x0, x1) in zip(("platform_start", "platform_end"), PLATFORM_X):
        shapes.append(Shape(name, "box", (x1 - x0, PLATFORM_SIZE_XY[1], PLATFORM_TOP),
                            (0.5 * (x0 + x1), 0.0, 0.5 * PLATFORM_TOP)))
    rail_len = RAIL_X[1] - RAIL_X[0]
    for tag, sy in (("left", 1.0), ("right", -1.0)):
        shapes.append(Shape("rail_" + tag, "cylinder", (BAR_RADIUS, rail_len),
                            (0.5 * (RAIL_X[0] + RAIL_X[1]), sy * RAIL_Y, zc), CYL_ALONG["x"]))
        for px in RAIL_X:
            shapes.append(Shape("post_%s_%s" % (tag, "start" if px < 1.0 else "end"), "box",
                                (0.04, 0.04, BAR_TOP), (px, sy * RAIL_Y, 0.5 * BAR_TOP)))
    m.add(Link("monkey_bars", shapes=shapes, material="metal"))
    return m


# Hill (P, robot_facts "Hill (Fig. 5)"): 7 patches, 1.0 m wide (y in [-0.5, 0.5]),
# contiguous along x.  The listed corner heights are used exactly (0, 0.161, 0.450,
# 0.159, 0) so that the patches join without steps; the pitch of each patch follows
# from them and is within 0.03 deg of the listed slope (15, 30, -20, -10 deg).
HILL = (("P1", -0.4, 0.4, 0.0, 0.0, 0.0),
        ("P2", 0.4, 1.0, 0.0, 0.161, 15.0),
        ("P3", 1.0, 1.5, 0.161, 0.450, 30.0),
        ("P4", 1.5, 2.1, 0.450, 0.450, 0.0),
        ("P5", 2.1, 2.9, 0.450, 0.159, -20.0),
        ("P6", 2.9, 3.8, 0.159, 0.0, -10.0),
        ("P7", 3.8, 4.6, 0.0, 0.0, 0.0))
HILL_HALF_WIDTH, HILL_THICKNESS = 0.5, 0.05


def hill_patches():
    """(name, x0, x1, z0, z1, alpha, length, centre of top face, outward normal)."""
    out = []
    for name, x0, x1, z0, z1, listed_deg in HILL:
        alpha = math.atan2(z1 - z0, x1 - x0)
        assert abs(math.degrees(alpha) - listed_deg) < 0.05, name
        length = math.hypot(x1 - x0, z1 - z0)
        centre = (0.5 * (x0 + x1), 0.0, 0.5 * (z0 + z1))
        normal = (-math.sin(alpha), 0.0, math.cos(alpha))
        out.append((name, x0, x1, z0, z1, alpha, length, centre, normal))
    return out


def build_hill_terrain():
    header = (
        "hill_terrain.urdf: environment of mcsp (one link).  GENERATED by\n"
        "scenarios/generate_models.py.  The 7 planar patches of the hill (P, robot_facts\n"
        "Hill (Fig. 5)) as 0.05 m thick boxes whose TOP faces are exactly the patches\n"
        "(y in [-0.5, 0.5]); nothing else (no floor).")
    m = Model("hill_terrain", header, [("ground", (0.5, 0.55, 0.5, 1.0))])
    shapes = []
    for name, x0, x1, z0, z1, alpha, length, centre, normal in hill_patches():
        c = vsub(centre, vscale(0.5 * HILL_THICKNESS, normal))
        # Pitch -alpha about y turns the box x axis onto the uphill direction.
        shapes.append(Shape("patch_" + name, "box", (length, 2.0 * HILL_HALF_WIDTH, HILL_THICKNESS),
                            c, (0.0, -alpha, 0.0)))
    m.add(Link("terrain", shapes=shapes, material="ground"))
    return m


# Counter (our choice; robot_facts proposes two stands 2 m apart): one 0.40 m deep, 0.70 m high
# worktop, 2.80 m long along +y, its near edge 0.20 m in front of the start waist. The box rests
# on it between hand placements wherever the hands set it down, so it can be carried 2 m a few
# tenths at a time while the humanoid side-steps along; with two stands it had to be carried
# the whole 2 m between the palms, which the search did not find in 900 s.
COUNTER_DEPTH, COUNTER_HEIGHT, COUNTER_X = 0.40, 0.70, 0.40
COUNTER_Y = (-0.40, 2.40)


def build_counter():
    header = (
        "counter.urdf: environment of mcsp for the box scenario (one link).  GENERATED by\n"
        "scenarios/generate_models.py.  Floor box (top z = 0) and a counter 0.40 deep, 0.70\n"
        "high, x in [0.20, 0.60], y in [-0.40, 2.40].")
    m = Model("counter", header, [("ground", (0.5, 0.55, 0.5, 1.0))])
    length = COUNTER_Y[1] - COUNTER_Y[0]
    shapes = [floor_shape("floor", 1.0),
              Shape("counter", "box", (COUNTER_DEPTH, length, COUNTER_HEIGHT),
                    (COUNTER_X, 0.5 * (COUNTER_Y[0] + COUNTER_Y[1]), 0.5 * COUNTER_HEIGHT))]
    m.add(Link("counter", shapes=shapes, material="ground"))
    return m


# ---------------------------------------------------------------------------
# README (generated, so that its numbers always match the models)
# ---------------------------------------------------------------------------

DOWN_X = frame_from_axes((1.0, 0.0, 0.0), (0.0, 0.0, -1.0))  # z = -world z, x = world x
UP_X = frame_from_axes((1.0, 0.0, 0.0), (0.0, 0.0, 1.0))


def surface_row(name, body, origin, rot, hx, hy, note=""):
    """One Markdown table row: frame, inward normal, size and corners of a rectangle."""
    back = rpy_to_mat(mat_to_rpy(rot))
    assert max(abs(back[i][j] - rot[i][j]) for i in range(3) for j in range(3)) < 1e-12, name
    corners = []
    for (a, b) in ((hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy)):
        corners.append(vadd(origin, vadd(vscale(a, (rot[0][0], rot[1][0], rot[2][0])),
                                         vscale(b, (rot[0][1], rot[1][1], rot[2][1])))))
    z = (rot[0][2], rot[1][2], rot[2][2])
    return "| %s | %s | (%s) | (%s) | (%s) | %s x %s | %s | %s |" % (
        name, body, ", ".join(fmt(round(c, 6)) for c in origin),
        ", ".join(fmt(round(c, 6)) for c in mat_to_rpy(rot)),
        ", ".join(fmt(round(c, 6)) for c in z), fmt(2 * hx), fmt(2 * hy),
        " ".join("(%s)" % ", ".join(fmt(round(c, 6)) for c in p) for p in corners), note)


SURFACE_HEAD = ("| surface | link | frame origin | frame rpy (rad) | z = inward normal | size | "
                "corners | note |\n"
                "|---|---|---|---|---|---|---|---|")


def readme_text(models):
    hrp = models["hrp2like"]
    q = hrp2_half_sitting()
    poses = forward_kinematics(hrp, q, (0.0, 0.0, HALF_SITTING_WAIST))
    poses0 = forward_kinematics(hrp, {}, (0.0, 0.0, 0.0))
    rs = point_in_world(poses, "r_sole", (0, 0, 0))
    ls = point_in_world(poses, "l_sole", (0, 0, 0))
    rh = point_in_world(poses, "r_hand", (0, 0, 0))
    lh = point_in_world(poses, "l_hand", (0, 0, 0))
    sh = point_in_world(poses, "RARM_LINK0", (0, 0, 0))
    com = centre_of_mass(hrp, poses)
    zero_sole = point_in_world(poses0, "r_sole", (0, 0, 0))
    hip, knee = HALF_SITTING_LEG[2], HALF_SITTING_LEG[3]
    analytic = THIGH * math.cos(hip) + SHANK * math.cos(hip + knee) + ANKLE_TO_SOLE
    n_rev = sum(1 for j in hrp.joints() if j.jtype == "revolute")

    def kg(model):
        return "%.6f" % model.total_mass()

    def p3(v, f="%.6f"):
        return "(" + ", ".join(f % c for c in v) + ")"

    L = []
    w = L.append
    w("# mcsp models (generated)")
    w("")
    w("Written by `scenarios/generate_models.py` (Python 3, standard library only, deterministic); edit "
      "the generator, not these files. Sources: `robot_facts.md` (section numbers below). Tags: V "
      "verified, V\\* second-hand copy, I inferred, U unverified estimate, P scenario proposal "
      "(robot_facts \"Suggested scenario dimensions\"), M modelling choice made here. No model file "
      "of another project was copied.")
    w("")
    w("| file | content | mass (kg) |")
    w("|---|---|---|")
    w("| `hrp2like.urdf` | HRP-2-like humanoid: root `BODY` without parent joint (the planner adds the "
      "free flyer), %d revolute joints, frames `r_sole l_sole r_hand l_hand` | %s |" % (n_rev, kg(hrp)))
    w("| `finger.urdf` | 6-DoF arm-like finger, fixed base `finger_base`, frame `fingertip` | %s |"
      % kg(models["finger"]))
    w("| `ball.urdf` | link `ball`: sphere r 0.10, I = 0.4 m r^2 = %s | %s |"
      % (fmt(sphere_inertia(BALL_MASS, BALL_RADIUS)[0]), kg(models["ball"])))
    w("| `box.urdf` | link `box`: 0.30 m cube, I = m a^2/6 = %s | %s |"
      % (fmt(BOX_MASS * BOX_SIDE ** 2 / 6.0), kg(models["box"])))
    w("| `table.urdf` | link `table` (one body, 9 collision boxes), origin on the floor under the centre, "
      "CoM %s | %s |" % (p3(models["table"].link("table").com, "%.4f"), kg(models["table"])))
    w("| `monkey_bars.urdf` | link `monkey_bars`: floor, 6 bars, 2 platforms, 2 rails, 4 posts | - |")
    w("| `flat_ground.urdf` | link `ground`: 10 x 10 x 0.1 box, top at z = 0 | - |")
    w("| `hill_terrain.urdf` | link `terrain`: the 7 hill patches as 0.05 m thick boxes, nothing else | - |")
    w("| `counter.urdf` | link `counter`: floor and a 0.40 x 2.80 x 0.70 counter along y | - |")
    w("")
    w("Objects have `<inertial>`, environments none. Each `<collision>` (primitives only) has an equal "
      "`<visual>`. Frame links (`r_sole l_sole r_hand l_hand fingertip`) are massless: no `<inertial>`.")
    w("")
    w("## hrp2like.urdf")
    w("")
    w("* Joints and axes (1.2): `R/LLEG_JOINT0..5` yaw z, roll x, pitch y, knee y, ankle pitch y, ankle "
      "roll x; `CHEST_JOINT0..1` z, y; `HEAD_JOINT0..1` z, y; `R/LARM_JOINT0..6` shoulder pitch y, roll x, "
      "yaw z, elbow y, wrist yaw z, wrist pitch y, hand y. Same axis directions on both sides. Hand axis "
      "y (M): its range [0, 0.7854] is the same on both sides, and only y (pitch) joints keep identical "
      "limits under the left/right mirror (x and z joints have mirrored limits). Hand 0 = open, "
      "positive closes the gripper finger towards the palm.")
    w("* Limits, velocities, efforts: 1.6 (V; chest 151.1 / 278.9 N m, head 9.6 N m as in the URDF "
      "extract, V\\*); hand [0, 0.7854] rad, 3 N m.")
    w("* Trunk (1.3, V\\*): BODY -> CHEST_JOINT0 (0.032, 0, 0.3507); CHEST_LINK1 -> HEAD_JOINT0 "
      "(-0.007, 0, 0.2973). Head box 0.21 high with its top at 1.539 m in half-sitting (1.1, V\\*).")
    w("* Legs (1.3, 1.4): LEG_JOINT0 at BODY (0, +-0.06, 0), LEG_JOINT1/2 0.035 further out (0.095 "
      "total V, split U), all at z = 0; thigh = shank = 0.300 (I); LEG_JOINT4/5 at the ankle point; sole "
      "plane 0.105 below it (V). All joints 0: BODY origin %s m above the soles."
      % fmt(round(-zero_sole[2], 9)))
    w("* **Arms: unverified estimate (U, 1.7), placeholder, also stated in the URDF:** shoulder "
      "(ARM_JOINT0/1/2) at (0.008, +-0.25, 0.181) from CHEST_LINK1; upper arm 0.25 to the elbow; "
      "ARM_JOINT4 at mid-forearm (0.125, M); wrist (ARM_JOINT5) 0.25 below the elbow; hand frame 0.10 "
      "beyond the wrist (V); gripper hinge ARM_JOINT6 at (0.035, 0, -0.02) in ARM_LINK5 (M).")
    w("* Masses (1.5, V\\*): hrp2_14 link masses; hand base + 5 hand links = %s kg merged into "
      "ARM_LINK6; BODY = 15.0295 + %s = %s kg, total %s kg."
      % ("%.6f" % M_HAND, "%.6f" % (M_BODY - M_BODY_PUBLIC), "%.6f" % M_BODY, kg(hrp)))
    w("* Inertias (M): uniform boxes/cylinders/spheres fitted to the link sizes, CoMs at segment "
      "midpoints (links with coincident joints: housing centre); HEAD_LINK0/1 use the public inertials "
      "(V\\*, 1.5).")
    w("* Collision (M): one primitive per link. Adjacent links may overlap; non-adjacent ones do not in "
      "the zero and half-sitting postures. The sole box bottom lies ON the sole plane and the palm box "
      "end face ON the hand-patch plane: exclude (or tolerate) the collision pair of surfaces in contact.")
    w("")
    w("Half-sitting (1.9, V): free flyer (0, 0, %s), identity orientation; each leg JOINT0..5 = %s; "
      "chest, head 0; RARM_JOINT0..6 = %s; LARM_JOINT0..6 = %s. Forward kinematics of the generated "
      "model there:"
      % (fmt(HALF_SITTING_WAIST), ", ".join(fmt(v) for v in HALF_SITTING_LEG),
         ", ".join(fmt(v) for v in HALF_SITTING_RARM), ", ".join(fmt(v) for v in HALF_SITTING_LARM)))
    w("")
    w("* r_sole %s, l_sole %s: soles at z = %.2g m (analytic 0.3 cos26 + 0.3 cos24 + 0.105 = %.9f "
      "vs. the published 0.648702; the residual comes from the 6-digit radian values)."
      % (p3(rs), p3(ls), rs[2], analytic))
    w("* r_hand %s, l_hand %s; shoulders at z = %.6f; CoM %s, inside the double-support polygon "
      "x in [%.4f, %.4f], y in [-0.170, 0.170] (1.8)."
      % (p3(rh, "%.4f"), p3(lh, "%.4f"), sh[2], p3(com, "%.4f"), rs[0] - SOLE_BACK, rs[0] + SOLE_FRONT))
    w("")
    w("## finger.urdf")
    w("")
    w("Joints `finger_shoulder_pitch` (y, 0.03 above the base), `finger_shoulder_roll` (x), "
      "`finger_shoulder_yaw` (z), `finger_elbow` (y, 0.14 higher, [-2.4, 0]), `finger_wrist_yaw` (z, 0.12 "
      "higher), `finger_wrist_pitch` (y); pad 0.03 beyond the wrist; others +-2.0 rad (P). Effort 100 N m "
      "and velocity 10 rad/s are placeholders (no finger torque limits in the paper). Masses 0.15 / 0.10 "
      "/ 0.05 kg spread over the 6 moving links. All joints 0: straight up, `fingertip` at (0, 0, 0.32). "
      "Negative shoulder pitch and elbow bend the finger towards -x of `finger_base`: give each base the "
      "yaw of its azimuth so that -x points at the ball.")
    w("")
    w("## Frames and contact surfaces")
    w("")
    w("Convention (DESIGN.md): a surface frame has z = inward normal (into the body carrying it). "
      "Polygons are listed counter-clockwise about the surface frame's +z.")
    w("")
    w("| frame | parent link | pose in parent | orientation |")
    w("|---|---|---|---|")
    w("| `r_sole`, `l_sole` | R/LLEG_LINK5 | (0, 0, -0.105) | identity: x forward, y left, z up (into the foot) |")
    w("| `r_hand`, `l_hand` | R/LARM_LINK5 | (0, 0, -0.10) | identity: +z along the forearm, pointing back to the wrist |")
    w("| `fingertip` | finger_link6 | (0, 0, 0.03) | identity: +z along the last link, pointing out of the tip |")
    w("")
    w("* Right sole, surface frame = `r_sole`: (0.130, 0.056), (-0.100, 0.056), (-0.100, -0.075), "
      "(0.130, -0.075). Left sole, frame `l_sole`: (0.130, 0.075), (-0.100, 0.075), (-0.100, -0.056), "
      "(0.130, -0.056) (V extents, 1.8).")
    w("* Hands, surface frame = `r_hand` / `l_hand` (recommended inward normal +z, towards the wrist: "
      "the hand pushes with the end face of the palm block, as RB-PRM's point (0, 0, -0.1) in the wrist "
      "frame), %s x %s: (+-%s, +-%s). The patch is on ARM_LINK5, so the gripper joint "
      "carries no contact load (robot_facts 5)." % (fmt(2 * HAND_PATCH_HALF), fmt(2 * HAND_PATCH_HALF),
                                                  fmt(HAND_PATCH_HALF), fmt(HAND_PATCH_HALF)))
    w("* Fingertip pad %s x %s: surface frame = `fingertip` rotated by rpy (pi, 0, 0) (z inward), "
      "vertices (+-%s, +-%s)." % (fmt(2 * FINGER_PAD_HALF), fmt(2 * FINGER_PAD_HALF),
                                 fmt(FINGER_PAD_HALF), fmt(FINGER_PAD_HALF)))
    w("* Box (link `box`): 6 faces 0.30 x 0.30 at +-0.15 along the link axes, inward normal towards the centre.")
    w("")
    w("Object and environment surfaces, in the body's link frame (environments: world). Corners are "
      "the surface frame's (+hx,+hy), (-hx,+hy), (-hx,-hy), (+hx,-hy). rpy (pi, 0, 0) = z down, x = +x, "
      "y = -y.")
    w("")
    w(SURFACE_HEAD)
    hc = TABLE_HANDLE_CENTRE
    hh = 0.5 * TABLE_HANDLE_SIDE
    for tag, sx, sy in (("pp", 1, 1), ("pm", 1, -1), ("mp", -1, 1), ("mm", -1, -1)):
        origin = (sx * (hc[0] + hh), sy * hc[1], hc[2])
        rot = frame_from_axes((0.0, 0.0, 1.0), (-sx * 1.0, 0.0, 0.0))
        w(surface_row("handle_%s outer face" % tag, "table", origin, rot, hh, hh,
                      "cube centre (%s); outward normal (%d, 0, 0); frame x = up"
                      % (", ".join(fmt(c) for c in (sx * hc[0], sy * hc[1], hc[2])), sx)))
    w(surface_row("top (upper face)", "table", (0.0, 0.0, TABLE_TOP_FACE), DOWN_X, 0.6, 0.3))
    w(surface_row("leg foot pp", "table", (TABLE_LEG_XY[0], TABLE_LEG_XY[1], 0.0), UP_X, 0.02, 0.02,
                  "and likewise at (+-0.55, +-0.25, 0): legs pm, mp, mm"))
    w(surface_row("worktop", "counter", (COUNTER_X, 0.5 * (COUNTER_Y[0] + COUNTER_Y[1]),
                                         COUNTER_HEIGHT), DOWN_X, 0.5 * COUNTER_DEPTH,
                  0.5 * (COUNTER_Y[1] - COUNTER_Y[0])))
    w(surface_row("floor", "counter, monkey_bars", (1.0, 0.0, 0.0), DOWN_X, 5.0, 5.0, "floor box top"))
    w(surface_row("ground", "ground", (0.0, 0.0, 0.0), DOWN_X, 5.0, 5.0, "flat_ground.urdf"))
    w(surface_row("bar_0 top tangent", "monkey_bars", (0.0, 0.0, BAR_TOP), DOWN_X, BAR_RADIUS,
                  0.5 * BAR_LENGTH, "bar_i (i = 0..5): add x_i = 0.4 i; bar axis z = %s"
                  % fmt(BAR_TOP - BAR_RADIUS)))
    w(surface_row("bar_0 bottom tangent", "monkey_bars", (0.0, 0.0, BAR_TOP - 2 * BAR_RADIUS), UP_X,
                  BAR_RADIUS, 0.5 * BAR_LENGTH, "bar_i: add x_i = 0.4 i; for hanging, see below"))
    for name, (x0, x1) in zip(("platform_start", "platform_end"), PLATFORM_X):
        w(surface_row(name + " top", "monkey_bars", (0.5 * (x0 + x1), 0.0, PLATFORM_TOP), DOWN_X,
                      0.5 * (x1 - x0), 0.5 * PLATFORM_SIZE_XY[1]))
    for name, x0, x1, z0, z1, alpha, length, centre, normal in hill_patches():
        t = (math.cos(alpha), 0.0, math.sin(alpha))
        rot = frame_from_axes(t, vscale(-1.0, normal))
        w(surface_row("hill " + name, "terrain", centre, rot, 0.5 * length, HILL_HALF_WIDTH,
                      "slope %.4f deg" % math.degrees(alpha)))
    w("")
    w("* Table handles: 0.05 m cubes centred at (+-0.70, +-0.20, 0.80); grasp face = outer face at "
      "x = +-0.725. A hand in contact with it (normal +z towards the wrist) has its wrist 0.10 m further "
      "out, the forearm pointing at the table.")
    w("* Monkey bars: with that hand normal, a contact on a bar's TOP tangent plane puts the wrist above "
      "the bar. For hanging use the BOTTOM tangent plane (z = 1.96, inward +z into the bar): hand frame "
      "under the bar, arm up, wrist at z = 1.86. To keep the top plane, flip the hand surface by rpy "
      "(pi, 0, 0) relative to the hand frame (the palm box then encloses the bar: exclude that pair).")
    w("* Hill: the listed corner heights (0, 0.161, 0.450, 0.159, 0) are exact and the patches join "
      "without steps; the slopes follow from them (listed: 15, 30, -20, -10 deg). In a patch frame x "
      "runs along the slope towards +world x.")
    w("")
    w("Suggested placements (P): hill start waist (0, 0, 0.648702) on P1, goal (4.2, 0, 0.648702) on "
      "P7. Table at the origin, HRP-2 A waist (-1.10, 0, 0.648702) facing +x, B (1.10, 0, 0.648702) "
      "facing -x (yaw pi). Box centre (0.40, 0, 0.85) on the counter, goal (0.40, 2.0, 0.85) turned by pi "
      "about y, robot waist (0, 0, 0.648702) then about (0, 2.0, 0.648702). Monkey bars start waist "
      "(-0.30, 0, %s) on the start platform. Ball centre (0, 0, 0.20); finger bases on z = 0 at radius "
      "0.15, azimuths 0, 90, 180, 270 deg." % fmt(PLATFORM_TOP + HALF_SITTING_WAIST))
    w("")
    return "\n".join(L)


# ---------------------------------------------------------------------------

def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(here, "models"), help="output folder")
    args = ap.parse_args()
    models = {
        "hrp2like": build_hrp2like(),
        "finger": build_finger(),
        "ball": build_ball(),
        "box": build_box(),
        "table": build_table(),
        "monkey_bars": build_monkey_bars(),
        "flat_ground": build_flat_ground(),
        "hill_terrain": build_hill_terrain(),
        "counter": build_counter(),
    }
    if not os.path.isdir(args.out):
        os.makedirs(args.out)
    for name in sorted(models):
        path = os.path.join(args.out, name + ".urdf")
        with open(path, "w", encoding="utf-8", newline="\n") as f:
            f.write(write_urdf(models[name]))
    with open(os.path.join(args.out, "README.md"), "w", encoding="utf-8", newline="\n") as f:
        f.write(readme_text(models))
    print("wrote %d URDF files and README.md to %s" % (len(models), args.out))


if __name__ == "__main__":
    main()
