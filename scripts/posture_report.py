#!/usr/bin/env python3
"""How natural a plan's postures are, step by step, from its JSON (mcsp-plan --json).

For each free-flying robot: the trunk's tilt from upright (angle between the root's z axis and
the world's), each new contact's stride (how far the surface moved since it last touched),
the largest vertex force as a share of the robot's weight, how far the centre of mass lies
inside the convex hull of its ground contact points (negative: outside; only where all points
lie in one horizontal plane), and the joints within 0.01 rad of a URDF limit.

Usage: posture_report.py PLAN.json
"""
import json
import math
import sys
import xml.etree.ElementTree as ET


def tilt(quaternion):
    x, y, z, w = quaternion
    # z axis of the rotation: third column of R.
    zz = 1 - 2 * (x * x + y * y)
    return math.degrees(math.acos(max(-1.0, min(1.0, zz))))


def hull(points):
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def margin(poly, p):
    """Signed distance of p inside the counter-clockwise polygon (min over edges)."""
    if len(poly) < 3:
        return float("-inf")
    best = float("inf")
    for i in range(len(poly)):
        a, b = poly[i], poly[(i + 1) % len(poly)]
        ex, ey = b[0] - a[0], b[1] - a[1]
        n = math.hypot(ex, ey)
        best = min(best, (ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / n)
    return best


def limits(urdf_text):
    out = {}
    for j in ET.fromstring(urdf_text).iter("joint"):
        lim = j.find("limit")
        if j.get("type") in ("revolute", "prismatic") and lim is not None:
            out[j.get("name")] = (float(lim.get("lower", "-inf")), float(lim.get("upper", "inf")))
    return out


def main():
    args = sys.argv[1:]
    if len(args) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    plan = json.load(open(args[0]))
    robots = {r["name"]: r for r in plan["robots"]}
    free = [n for n, r in robots.items() if r["kind"] == "free_base"]
    lims = {n: limits(robots[n]["urdf_text"]) for n in free if robots[n].get("urdf_text")}
    worst = {"tilt": 0.0, "stride": 0.0, "force": 0.0, "margin": float("inf"), "at_limit": 0}
    for k, step in enumerate(plan["steps"]):
        for name in free:
            base = step["base"].get(name)
            if not base:
                continue
            t = tilt(base["quaternion"])
            weight = 9.81 * robots[name]["mass"]
            fmax = 0.0
            ground = []
            for c in step["forces"]:
                if c["robot1"] != name and c.get("robot2") != name:
                    continue
                for p in c["points"]:
                    fmax = max(fmax, math.sqrt(sum(f * f for f in p["force"])))
                    ground.append(p["point"])
            m = float("nan")
            if ground and max(p[2] for p in ground) - min(p[2] for p in ground) < 1e-3:
                com = step["com"][name]
                m = margin(hull([(p[0], p[1]) for p in ground]), (com[0], com[1]))
            at = []
            q = step["configuration"].get(name, {})
            for j, v in q.items():
                lo, hi = lims.get(name, {}).get(j, (-math.inf, math.inf))
                if v <= lo + 0.01 or v >= hi - 0.01:
                    at.append(j)
            print(f"step {k:2d} {name}: tilt {t:5.1f} deg  max vertex force {fmax:7.1f} N "
                  f"({fmax / weight:4.2f} of weight)  com margin {m:+.3f} m  "
                  f"joints at a limit: {', '.join(at) if at else '-'}   [{step['change']}]")
            worst["tilt"] = max(worst["tilt"], t)
            worst["force"] = max(worst["force"], fmax / weight)
            if not math.isnan(m):
                worst["margin"] = min(worst["margin"], m)
            worst["at_limit"] = max(worst["at_limit"], len(at))
    # Strides: consecutive placements of the same surface on the same partner.
    seen = {}
    strides = []
    for step in plan["steps"]:
        for c in step["contacts"]:
            key = (c["robot1"], c["surface1"])
            pos = (c["x"], c["y"], c["robot2"], c["surface2"])
            if key in seen and seen[key] != pos and seen[key][2:] == pos[2:]:
                strides.append(math.hypot(pos[0] - seen[key][0], pos[1] - seen[key][1]))
            seen[key] = pos
    if strides:
        print("strides (m): " + " ".join(f"{s:.2f}" for s in strides))
        worst["stride"] = max(strides)
    print(f"worst: tilt {worst['tilt']:.1f} deg, stride {worst['stride']:.2f} m, vertex force "
          f"{worst['force']:.2f} of weight, com margin {worst['margin']:+.3f} m, "
          f"{worst['at_limit']} joints at a limit")
    return 0


if __name__ == "__main__":
    sys.exit(main())
