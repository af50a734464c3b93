#!/usr/bin/env python3
"""Writes the scenario files of the paper's figures whose surfaces repeat: table_carry.pbtxt,
dexterous_ball.pbtxt, biped_terrain.pbtxt, box_turn.pbtxt and monkey_bars.pbtxt. Standard library only; deterministic.
Run: python3 scenarios/generate_scenarios.py [--out DIR]. Edit this script, not its output.
Dimensions are the proposals of robot_facts.md ("Suggested scenario dimensions") and the
frames of models/README.md."""

import argparse
import math
import os

PI = "3.141592653589793"
HALF_SITTING_LEGS = [("JOINT2", -0.453786), ("JOINT3", 0.872665), ("JOINT4", -0.418879)]


def posture_options(stall=None, max_iterations=None, extended=None):
    """The posture-solve options a scenario sets: (comment lines before its planner block, option
    lines inside it). extended: what was measured with LBFGS_EXTENDED, or None to keep the
    default."""
    comments, lines = "", ""
    if stall is not None:
        comments += ("# posture_stall_iterations: stop a posture solve %d Ipopt iterations after its "
                     "cost stops\n# dropping (by 0.1 %%); measured faster on this scenario (README).\n"
                     % stall)
        lines += "  posture_stall_iterations: %d\n" % stall
    if max_iterations is not None:
        comments += ("# posture_max_iterations: %d (default 300): a posture query with no feasible "
                     "posture\n# fails after %d Ipopt iterations; measured faster on this scenario "
                     "(README).\n" % (max_iterations, max_iterations))
        lines += "  posture_max_iterations: %d\n" % max_iterations
    if extended is not None:
        comments += ("# posture_lbfgs_system: LBFGS_EXTENDED (default LBFGS_LOW_RANK_UPDATE): the "
                     "L-BFGS pairs\n# in the linear system Ipopt factors; %s (README).\n" % extended)
        lines += "  posture_lbfgs_system: LBFGS_EXTENDED\n"
    return comments, lines


def paper_objective(weights=""):
    """The planner lines that keep the paper's objective and constraints (no support margin, no
    reach-scaled pull limit): these scenarios were tuned and measured against Table I with them.
    weights: the scenario's own cost weights, inside the same block."""
    inner = (weights + " " if weights else "") + "surface_pull_reach: 0"
    return ("  # The paper's objective: no support margin, no reach-scaled pull (the defaults\n"
            "  # serve an untuned robot; these were measured without them).\n"
            "  support_margin: 0\n  weights { " + inner + " }\n")


def fmt(v):
    return ("%.6f" % v).rstrip("0").rstrip(".") if v != 0 else "0"


def humanoid_robot(name):
    # The paper bounds every HRP-2 torque but the wrists'.
    wrists = "".join('  torque_free_joints: "%sARM_JOINT%d"\n' % (s, j) for s in "RL" for j in (4, 5))
    return ('robot {\n  name: "%s"\n  urdf: "models/hrp2like.urdf"\n  kind: FREE_BASE\n%s}\n'
            % (name, wrists))


def rect(hx, hy):
    return "".join("  vertex { x: %s y: %s }\n" % (fmt(x), fmt(y))
                   for x, y in [(hx, -hy), (hx, hy), (-hx, hy), (-hx, -hy)])


def humanoid_surfaces(name, hand_mates, sole_mates="ground/*", palms="end"):
    out = []
    soles = {"r_sole": [(0.130, -0.075), (0.130, 0.056), (-0.100, 0.056), (-0.100, -0.075)],
             "l_sole": [(0.130, -0.056), (0.130, 0.075), (-0.100, 0.075), (-0.100, -0.056)]}
    for sole, verts in soles.items():
        out.append('surface {\n  name: "%s"\n  robot: "%s"\n  body: "%s"\n%s  contact_with: "%s"\n}\n'
                   % (sole, name, sole, "".join("  vertex { x: %s y: %s }\n" % (fmt(x), fmt(y))
                                                 for x, y in verts), sole_mates))
    for hand in ("r_hand", "l_hand") if hand_mates else ():
        if palms == "end":
            # Hand frame z points from the palm patch back to the wrist: the inward normal.
            frame, patch = "", rect(0.024, 0.024)
        else:
            # The inner side of the palm block (0.05 x 0.08 x 0.1 on the wrist link, its end on
            # the hand frame): +y for the right hand, -y for the left, which face each other
            # when the arms reach forward, so that two hands can squeeze an object between them.
            # A 1 cm pad (the patch at 0.05, the block face at 0.04): the forearm's radius is
            # the block's half width, so without it a forearm along the face would touch it and
            # the collision margin makes most squeezes infeasible.
            side = 1 if hand == "r_hand" else -1
            frame = "  frame { position { y: %s z: 0.05 } rpy { x: %s } }\n" % (
                fmt(0.05 * side), repr(side * math.pi / 2))
            patch = rect(0.02, 0.04)
        out.append('surface {\n  name: "%s"\n  robot: "%s"\n  body: "%s"\n%s%s%s}\n'
                   % (hand, name, hand, frame, patch,
                      "".join('  contact_with: "%s"\n' % m for m in hand_mates)))
    return "".join(out)


def humanoid_configuration(name, x, y, yaw, arm, block="start_configuration", z=0.648702):
    qz, qw = math.sin(yaw / 2), math.cos(yaw / 2)
    lines = ['%s {\n  robot: "%s"\n' % (block, name),
             '  base { position { x: %s y: %s z: %s } quaternion { x: 0 y: 0 z: %s w: %s } }\n'
             % (fmt(x), fmt(y), fmt(z), fmt(qz), fmt(qw))]
    for side in "RL":
        for j, v in HALF_SITTING_LEGS:
            lines.append('  joint { name: "%sLEG_%s" value: %s }\n' % (side, j, fmt(v)))
        for j, v in arm:
            v = -v if (side == "L" and j in (1, 2, 4)) else v  # mirrored roll and yaw
            lines.append('  joint { name: "%sARM_JOINT%d" value: %s }\n' % (side, j, fmt(v)))
    lines.append("}\n")
    return "".join(lines)


def table_carry():
    # Arms reaching forward and down to the handles 0.53 m from the shoulders.
    arm = [(0, -0.9), (1, -0.1), (3, -0.6)]
    out = ["""# table_carry (the paper's Fig. 7): two HRP-2-like humanoids carry a 10 kg table by its
# handles, walking together to a goal 1 m further along x. The hand-handle grasps are bilateral
# and persistent: they are never broken, so every query that moves a humanoid moves the table
# and the other humanoid with it (one coupled component, solved by joint solver workers).
# Generated by scenarios/generate_scenarios.py.
name: "table_carry"
description: "two humanoids carry a table 1 m forward"

robot {
  name: "ground"
  urdf: "models/flat_ground.urdf"
  kind: ENVIRONMENT
}
robot {
  name: "table"
  urdf: "models/table.urdf"
  kind: RIGID_OBJECT
}
""", humanoid_robot("hrp2a"), humanoid_robot("hrp2b"),
           """surface {
  name: "top"
  robot: "ground"
  body: "ground"
  frame { rpy { x: %s } }
%s}
""" % (PI, rect(5, 5))]
    # The table is carried, never set down: its legs have no contact surface, which keeps
    # each expansion to the humanoids' feet.
    # Handle grasp faces: the outer face of each 0.05 m cube, z pointing into the handle, x up.
    for sx, sy, tag in [(1, 1, "pp"), (1, -1, "pm"), (-1, 1, "mp"), (-1, -1, "mm")]:
        rpy = "rpy { y: -1.5707963267948966 }" if sx > 0 else "rpy { x: %s y: -1.5707963267948966 }" % PI
        out.append('surface {\n  name: "handle_%s"\n  robot: "table"\n  body: "table"\n'
                   '  frame { position { x: %s y: %s z: 0.8 } %s }\n%s  type: BILATERAL\n'
                   '  contact_with: "hrp2?/?_hand"\n}\n'
                   % (tag, fmt(0.725 * sx), fmt(0.2 * sy), rpy, rect(0.025, 0.025)))
    out.append(humanoid_surfaces("hrp2a", ["table/handle_m?"]))
    out.append(humanoid_surfaces("hrp2b", ["table/handle_p?"]))
    # hrp2a at -x faces +x and holds the -x handles; hrp2b at +x faces -x. Its right hand is on
    # the -y side for a, on the +y side for b.
    grasps = [("hrp2a/r_hand", "table/handle_mm"), ("hrp2a/l_hand", "table/handle_mp"),
              ("hrp2b/r_hand", "table/handle_pp"), ("hrp2b/l_hand", "table/handle_pm")]
    out.append("\n# Carrying: both humanoids on both feet, the table held up by the four grasps.\n")
    for robot in ("hrp2a", "hrp2b"):
        for sole in ("r_sole", "l_sole"):
            out.append('start_stance { surface1: "%s/%s" surface2: "ground/top" }\n' % (robot, sole))
    for hand, handle in grasps:
        out.append('start_stance { surface1: "%s" surface2: "%s" x: 0 y: 0 theta: 0 }\n' % (hand, handle))
    for hand, handle in grasps:
        out.append('persistent_contact { surface1: "%s" surface2: "%s" }\n' % (hand, handle))
    out.append("\n# A guess: the table lifted 5 cm, the humanoids 1.1 m from its centre.\n")
    out.append('start_configuration {\n  robot: "table"\n  base { position { z: 0.05 } }\n}\n')
    out.append(humanoid_configuration("hrp2a", -1.1, 0.0, 0.0, arm))
    out.append(humanoid_configuration("hrp2b", 1.1, 0.0, math.pi, arm))
    # A frames goal: the persistent grasps are in every stance, and where each foot ends is
    # left to the search.
    # Measured from the start posture (from_start): where the start's solve holds the table
    # depends on the carriers' arms, not on the guess.
    out.append("\n# Goal: the table 1 m further along x than the start holds it (within 10 cm),\n"
               "# turned by no more than 0.2 rad.\n")
    out.append('goal {\n  frames {\n    target {\n      robot: "table"\n      body: "table"\n'
               '      position { x: 1.0 }\n      quaternion { x: 0 y: 0 z: 0 w: 1 }\n'
               '      position_tolerance: 0.1\n      orientation_tolerance: 0.2\n'
               '      from_start: true\n    }\n')
    # base_orientation keeps the table level (and the carriers upright) in every posture: with
    # no weight on it, the first posture already tips the table by 0.3 rad.
    comments, lines = posture_options(stall=20, max_iterations=120)
    out.append("  }\n}\n\n" + comments + "planner {\n  epsilon: 0.03\n  delta: 0.05\n"
               "  time_limit_s: 600\n" + lines + paper_objective("base_orientation: 1.0") + "}\n")
    return "".join(out)


def ball_patch_directions():
    phi = (1 + math.sqrt(5)) / 2
    dirs = [(a, b, c) for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)]
    for s1 in (-1, 1):
        for s2 in (-1, 1):
            dirs += [(0, s1 / phi, s2 * phi), (s1 / phi, s2 * phi, 0), (s2 * phi, 0, s1 / phi)]
    return [tuple(v / math.sqrt(3) for v in d) for d in sorted(dirs)]


def dexterous_ball():
    radius, half = 0.10, 0.025
    out = ["""# dexterous_ball (the paper's Fig. 6): four 6-DoF arm-like fingers with fixed bases turn a
# 3 kg ball upside down. The ball carries 20 planar patches tangent to its sphere, at the face
# centres of the circumscribed icosahedron (the dodecahedron vertex directions); mu = 1; the
# fingers have no torque limits. Every finger contact links its finger to the ball, so the
# queries are coupled (joint solver workers).
# Generated by scenarios/generate_scenarios.py.
name: "dexterous_ball"
description: "four fingers turn a ball upside down"

robot {
  name: "ball"
  urdf: "models/ball.urdf"
  kind: RIGID_OBJECT
}
"""]
    fingers = []
    for i, azimuth in enumerate((0, 90, 180, 270)):
        a = math.radians(azimuth)
        name = "finger%d" % i
        fingers.append((name, a))
        # The finger bends towards its base's -x: turn each base to face the ball.
        out.append('robot {\n  name: "%s"\n  urdf: "models/finger.urdf"\n  kind: FIXED_BASE\n'
                   '  base_placement { position { x: %s y: %s } rpy { z: %s } }\n'
                   '  torque_limits: UNLIMITED\n}\n'
                   % (name, fmt(0.15 * math.cos(a)), fmt(0.15 * math.sin(a)), fmt(a)))
    for k, n in enumerate(ball_patch_directions()):
        # Tangent patch: centre on the sphere, corners counter-clockwise seen from outside.
        t1 = (-n[1], n[0], 0.0) if abs(n[2]) < 0.9 else (1.0, 0.0, 0.0)
        l1 = math.sqrt(sum(c * c for c in t1))
        t1 = tuple(c / l1 for c in t1)
        t2 = (n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0])
        c = tuple(radius * v for v in n)
        pts = []
        for s1, s2 in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
            pts.append(tuple(c[i] + half * (s1 * t1[i] + s2 * t2[i]) for i in range(3)))
        out.append('surface {\n  name: "patch%02d"\n  robot: "ball"\n  body: "ball"\n%s'
                   '  sphere { radius: %s }\n  contact_with: "finger?/tip"\n}\n'
                   % (k, "".join("  point { x: %s y: %s z: %s }\n" % tuple(fmt(v) for v in p)
                                 for p in pts), fmt(radius)))
    for name, _ in fingers:
        # Fingertip pad: the fingertip frame turned over, so that z points into the finger.
        out.append('surface {\n  name: "tip"\n  robot: "%s"\n  body: "fingertip"\n'
                   '  frame { rpy { x: %s } }\n%s  contact_with: "ball/*"\n}\n'
                   % (name, PI, rect(0.01, 0.01)))
    # Each finger starts on the patch nearest to its side of the ball, a little below the
    # equator, so that the four contacts hold the ball up.
    dirs = ball_patch_directions()
    out.append("\n# The ball held by the four fingertips.\n")
    for name, a in fingers:
        want = (math.cos(a), math.sin(a), -0.5)
        k = max(range(len(dirs)), key=lambda i: sum(dirs[i][j] * want[j] for j in range(3)))
        out.append('start_stance { surface1: "%s/tip" surface2: "ball/patch%02d" x: 0 y: 0 theta: 0 }\n'
                   % (name, k))
    # A guess close to a held posture (found once by a type 1 solve from bent fingers), so
    # that the start query converges within the solver's default iteration limit.
    out.append('start_configuration {\n  robot: "ball"\n'
               '  base { position { x: -0.04669 y: -0.032894 z: 0.162404 }'
               ' quaternion { x: 0.016953 y: 0.019331 z: -0.030025 w: 0.999218 } }\n}\n')
    held = [[-0.203067, 1.220752, -0.909379, -2.206146, -0.425476, 0.845940],
            [0.174075, 0.006056, -0.811042, -1.692839, -1.743911, 1.109144],
            [1.170656, 0.073717, -0.351804, -2.4, -1.772936, 0.222524],
            [0.479316, -0.010446, 1.044931, -1.779533, -1.174945, -1.439376]]
    joints = ["finger_shoulder_pitch", "finger_shoulder_roll", "finger_shoulder_yaw",
              "finger_elbow", "finger_wrist_yaw", "finger_wrist_pitch"]
    for (name, _), values in zip(fingers, held):
        out.append('start_configuration {\n  robot: "%s"\n%s}\n'
                   % (name, "".join('  joint { name: "%s" value: %s }\n' % (j, fmt(v))
                                    for j, v in zip(joints, values))))
    comments, posture_lines = posture_options(stall=30)
    out.append("""
# Goal: the ball turned upside down (half a turn about x) within 0.3 rad, its centre within
# 3 cm of where the start holds it. A frames goal: which patch each finger ends on is left to
# the search.
goal {
  frames {
    target {
      robot: "ball"
      body: "ball"
      position { x: 0 y: 0 z: 0 }
      quaternion { x: 1 y: 0 z: 0 w: 0 }
      position_tolerance: 0.03
      orientation_tolerance: 0.3
      from_start: true
    }
  }
}

""" + comments + """planner {
  epsilon: 0.015
  delta: 0.02
  time_limit_s: 900
""" + posture_lines + paper_objective("joint: 0.01 base_orientation: 1.0 surface_position: 1.0") + """}
""")
    return "".join(out)


def biped_terrain():
    # The hill of robot_facts.md (Fig. 5 proposal), corner heights as in models/README.md.
    patches = [(-0.4, 0.4, 0.0, 0.0), (0.4, 1.0, 0.0, 0.161), (1.0, 1.5, 0.161, 0.45),
               (1.5, 2.1, 0.45, 0.45), (2.1, 2.9, 0.45, 0.159), (2.9, 3.8, 0.159, 0.0),
               (3.8, 4.6, 0.0, 0.0)]
    out = ["""# biped_terrain (the paper's Fig. 5): the HRP-2-like humanoid crosses a hill of seven planar
# patches (slopes up to 30 degrees, mu = 1) from half-sitting on the first patch to
# half-sitting on the last, 4.2 m further. Only the soles touch the hill; the walk (which foot,
# which patch, where) is left to the planner: no gait is given.
# Generated by scenarios/generate_scenarios.py.
name: "biped_terrain"
description: "humanoid walks over a hill of planar patches"

robot {
  name: "hill"
  urdf: "models/hill_terrain.urdf"
  kind: ENVIRONMENT
}
""", humanoid_robot("hrp2")]
    for i, (x0, x1, z0, z1) in enumerate(patches):
        # Corners counter-clockwise seen from above (outside the terrain).
        pts = [(x0, -0.5, z0), (x1, -0.5, z1), (x1, 0.5, z1), (x0, 0.5, z0)]
        out.append('surface {\n  name: "p%d"\n  robot: "hill"\n  body: "terrain"\n%s  friction: 1.0\n}\n'
                   % (i + 1, "".join("  point { x: %s y: %s z: %s }\n" % tuple(fmt(v) for v in p)
                                     for p in pts)))
    out.append(humanoid_surfaces("hrp2", None, sole_mates="hill/*"))
    out.append("\n# Both feet on the first patch, half-sitting.\n")
    out.append('start_stance { surface1: "hrp2/r_sole" surface2: "hill/p1" }\n')
    out.append('start_stance { surface1: "hrp2/l_sole" surface2: "hill/p1" }\n')
    arm = [(0, 0.261799), (1, -0.17453), (3, -0.523599), (6, 0.1)]
    out.append(humanoid_configuration("hrp2", 0.0, 0.0, 0.0, arm))
    out.append("\n# Goal: the same posture on the last patch.\ngoal {\n  configuration {\n")
    block = humanoid_configuration("hrp2", 4.2, 0.0, 0.0, arm, block="robot")
    out.append("".join("    " + l + "\n" for l in block.splitlines()))
    comments, lines = posture_options(stall=30, max_iterations=150,
                                      extended="the same plan, solved twice as fast")
    out.append("  }\n}\n\n" + comments + "planner {\n  epsilon: 0.03\n  delta: 0.05\n"
               "  time_limit_s: 600\n" + lines + paper_objective() + "}\n")
    return "".join(out)


HALF_SITTING_ARM = [(0, 0.261799), (1, -0.17453), (3, -0.523599), (6, 0.1)]
# Shoulders pitched forward, a little roll inwards (mirrored for the left arm), elbows bent a
# little: a guess from which holding a 0.3 m box between the hands' inner sides converges.
REACHING_ARM = [(0, -0.6), (1, 0.1), (3, -0.2), (6, 0.1)]


def env_surface(name, robot, body, x, y, z, hx, hy, down=True, extra=""):
    """A rectangle of an environment body; down=True: z points down into the body below it."""
    rpy = " rpy { x: %s }" % PI if down else ""
    return ('surface {\n  name: "%s"\n  robot: "%s"\n  body: "%s"\n'
            '  frame { position { x: %s y: %s z: %s }%s }\n%s%s}\n'
            % (name, robot, body, fmt(x), fmt(y), fmt(z), rpy, rect(hx, hy), extra))


def box_turn():
    out = ["""# box_turn (the paper's Fig. 8): the HRP-2-like humanoid advances 2 m while turning a 5 kg
# box half a turn about y, so that its marked face, at the bottom at the start, ends on top.
# Hand-box contacts are planar and unilateral (mu = 1), on the inner sides of the palms: the box
# can only be pushed and squeezed between the hands, never grasped. The box rests between hand
# placements on a counter 2.8 m long along y (our choice: robot_facts proposes two stands 2 m
# apart, between which the box had to be carried the whole way squeezed between the palms).
# The humanoid faces the counter and side-steps along it: it lifts the box, sets it down a
# little further (or on another face), moves its feet and hands, and lifts it again.
# Generated by scenarios/generate_scenarios.py.
name: "box_turn"
description: "humanoid side-steps 2 m along a counter while turning a box half a turn"

robot {
  name: "counter"
  urdf: "models/counter.urdf"
  kind: ENVIRONMENT
}
robot {
  name: "box"
  urdf: "models/box.urdf"
  kind: RIGID_OBJECT
}
""", humanoid_robot("hrp2")]
    out.append(env_surface("floor", "counter", "counter", 1, 0, 0, 5, 5,
                           extra='  contact_with: "hrp2/?_sole"\n'))
    out.append(env_surface("worktop", "counter", "counter", 0.4, 1.0, 0.7, 0.2, 1.4,
                           extra='  contact_with: "box/*"\n'))
    # Box faces at +-0.15 along the link axes, z pointing into the box. "marked" is the face
    # at -z at the start, which must end up on top.
    faces = [("marked", "position { z: -0.15 }"),
             ("top", "position { z: 0.15 } rpy { x: %s }" % PI),
             ("px", "position { x: 0.15 } rpy { y: -1.5707963267948966 }"),
             ("mx", "position { x: -0.15 } rpy { y: 1.5707963267948966 }"),
             ("py", "position { y: 0.15 } rpy { x: 1.5707963267948966 }"),
             ("my", "position { y: -0.15 } rpy { x: -1.5707963267948966 }")]
    # Turning the box about y keeps its +-y faces at the sides: the palms squeeze those (the
    # right hand the -y face, the left the +y face), and the four faces around y are the ones
    # that can rest on the worktop. Other pairings cannot help the turn and would only widen the
    # search (each candidate is an NLP).
    mates = {"py": ["hrp2/l_hand"], "my": ["hrp2/r_hand"]}
    for name, frame in faces:
        rules = "".join('  contact_with: "%s"\n' % m for m in mates.get(name, ["counter/worktop"]))
        out.append('surface {\n  name: "%s"\n  robot: "box"\n  body: "box"\n  frame { %s }\n%s'
                   '  friction: 1.0\n%s}\n' % (name, frame, rect(0.15, 0.15), rules))
    out.append(humanoid_surfaces("hrp2", ["box/*"], sole_mates="counter/floor", palms="side"))
    out.append("\n# Facing the counter, the box resting on it on its marked face in front of the robot.\n")
    out.append('start_stance { surface1: "hrp2/r_sole" surface2: "counter/floor" }\n')
    out.append('start_stance { surface1: "hrp2/l_sole" surface2: "counter/floor" }\n')
    out.append('start_stance { surface1: "box/marked" surface2: "counter/worktop" }\n')
    out.append('start_configuration {\n  robot: "box"\n  base { position { x: 0.4 z: 0.85 } }\n}\n')
    # Arms reaching forward and down towards the box, the hands' inner sides facing.
    out.append(humanoid_configuration("hrp2", 0.0, 0.0, 0.0, REACHING_ARM))
    out.append("\n# Goal: the box 2 m further along the counter, turned by pi about y (marked face up),\n"
               "# within 5 cm and 0.2 rad; where the feet end is left to the search.\n")
    out.append('goal {\n  frames {\n    target {\n      robot: "box"\n      body: "box"\n'
               '      position { x: 0.4 y: 2.0 z: 0.85 }\n      quaternion { x: 0 y: 1 z: 0 w: 0 }\n'
               '      position_tolerance: 0.05\n      orientation_tolerance: 0.2\n    }\n')
    # base_orientation pulls the box towards its goal orientation in every posture, so that a
    # lift turns it as far as the hands allow. surface_pull_limit: a foot put down while the
    # palms hold the box is pulled a step ahead, not 2 m (the NLP did not converge so).
    out.append("  }\n}\n\nplanner {\n  epsilon: 0.03\n  delta: 0.05\n  time_limit_s: 1800\n" +
               paper_objective("base_orientation: 1.0 surface_pull_limit: 0.25") + "}\n")
    return "".join(out)


def monkey_bars():
    out = ["""# monkey_bars (the paper's Fig. 9): the HRP-2-like humanoid crosses six monkey bars 0.40 m
# apart, hanging by bilateral hand grasps with its feet off the ground, from the start platform
# to the end platform. Hands grasp a bar's bottom tangent plane (hand under the bar, arm up);
# soles touch only the platforms. Generated by scenarios/generate_scenarios.py.
name: "monkey_bars"
description: "humanoid crosses monkey bars hand over hand"

robot {
  name: "bars"
  urdf: "models/monkey_bars.urdf"
  kind: ENVIRONMENT
}
""", humanoid_robot("hrp2")]
    for name, x in (("platform_start", -0.4), ("platform_end", 2.4)):
        out.append(env_surface(name, "bars", "monkey_bars", x, 0, 0.35, 0.3, 0.4,
                               extra='  contact_with: "hrp2/?_sole"\n'))
    # The grasp patch is 0.06 m wide, wider than the 0.04 m bar: the hand's 0.048 m palm patch
    # must fit inside it (polygon inclusion), and a closed hand wraps around the bar anyway.
    for i in range(6):
        out.append(env_surface("bar_%d" % i, "bars", "monkey_bars", 0.4 * i, 0, 1.96, 0.03, 0.4,
                               down=False,
                               extra='  type: BILATERAL\n  contact_with: "hrp2/?_hand"\n'))
    out.append(humanoid_surfaces("hrp2", ["bars/bar_?"], sole_mates="bars/platform_*"))
    # Arms raised forward towards the first bar: a guess the start posture stays near, from
    # which a hand reaches a bar's underside (from arms down, the local solves do not get there).
    arms_up = [(0, -2.6), (1, -0.17453), (3, -0.3), (6, 0.1)]
    out.append("\n# Standing on the start platform, legs half-sitting, facing +x, arms raised.\n")
    out.append('start_stance { surface1: "hrp2/r_sole" surface2: "bars/platform_start" }\n')
    out.append('start_stance { surface1: "hrp2/l_sole" surface2: "bars/platform_start" }\n')
    out.append(humanoid_configuration("hrp2", -0.3, 0.0, 0.0, arms_up, z=0.998702))
    out.append("\n# Goal: the same posture on the end platform.\ngoal {\n  configuration {\n")
    block = humanoid_configuration("hrp2", 2.4, 0.0, 0.0, arms_up, block="robot", z=0.998702)
    out.append("".join("    " + l + "\n" for l in block.splitlines()))
    comments, lines = posture_options(
        max_iterations=200,
        extended="solves 1.8x as fast,\n# and a plan of 18 steps (tree 68) for 16 (tree 55)")
    out.append("  }\n}\n\n" + comments + "planner {\n  epsilon: 0.03\n  delta: 0.05\n"
               "  time_limit_s: 900\n" + lines + paper_objective() + "}\n")
    return "".join(out)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default=here)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "table_carry.pbtxt"), "w") as f:
        f.write(table_carry())
    with open(os.path.join(args.out, "dexterous_ball.pbtxt"), "w") as f:
        f.write(dexterous_ball())
    with open(os.path.join(args.out, "biped_terrain.pbtxt"), "w") as f:
        f.write(biped_terrain())
    with open(os.path.join(args.out, "box_turn.pbtxt"), "w") as f:
        f.write(box_turn())
    with open(os.path.join(args.out, "monkey_bars.pbtxt"), "w") as f:
        f.write(monkey_bars())


if __name__ == "__main__":
    main()
