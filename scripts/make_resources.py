#!/usr/bin/env python3
"""Writes the bundled hand and object models under resources/ (authored by this project).

Run from anywhere: python3 scripts/make_resources.py. The output is deterministic, so a change to
this script shows as a reviewable diff of the generated files.
"""
import math
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent / "resources"
PI = math.pi


def f(x):
    """Shortest text that reads back as x; values within 1e-13 of a 10-digit decimal are written as that."""
    x = float(x)
    short = round(x, 10)
    text = repr(short if abs(short - x) < 1e-13 else x)
    return text[:-2] if text.endswith(".0") else text


def vec(*xs):
    return " ".join(f(x) for x in xs)


class Urdf:
    def __init__(self, name, materials):
        self.lines = [f'<?xml version="1.0"?>', f'<robot name="{name}">']
        for mname, rgba in materials.items():
            self.lines.append(f'  <material name="{mname}"><color rgba="{vec(*rgba)}"/></material>')

    def link(self, name, shapes=(), mass=None, inertia=None):
        """shapes: list of (geometry xml, xyz, rpy, material)."""
        if not shapes and mass is None:
            self.lines.append(f'  <link name="{name}"/>')
            return
        self.lines.append(f'  <link name="{name}">')
        if mass is not None:
            ixx, iyy, izz = inertia
            self.lines.append(f'    <inertial><origin xyz="0 0 0"/><mass value="{f(mass)}"/>'
                              f'<inertia ixx="{f(ixx)}" ixy="0" ixz="0" iyy="{f(iyy)}" iyz="0" izz="{f(izz)}"/></inertial>')
        for geom, xyz, rpy, material in shapes:
            body = f'<origin xyz="{vec(*xyz)}" rpy="{vec(*rpy)}"/><geometry>{geom}</geometry>'
            self.lines.append(f'    <visual>{body}<material name="{material}"/></visual>')
            self.lines.append(f'    <collision>{body}</collision>')
        self.lines.append('  </link>')

    def joint(self, name, kind, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None, limits=None, mimic=None):
        self.lines.append(f'  <joint name="{name}" type="{kind}">')
        self.lines.append(f'    <parent link="{parent}"/><child link="{child}"/>')
        self.lines.append(f'    <origin xyz="{vec(*xyz)}" rpy="{vec(*rpy)}"/>')
        if axis:
            self.lines.append(f'    <axis xyz="{vec(*axis)}"/>')
        if limits:
            lo, hi = limits
            self.lines.append(f'    <limit lower="{f(lo)}" upper="{f(hi)}" effort="10" velocity="2"/>')
        if mimic:
            self.lines.append(f'    <mimic joint="{mimic[0]}" multiplier="{f(mimic[1])}" offset="0"/>')
        self.lines.append('  </joint>')

    def write(self, path):
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("\n".join(self.lines + ["</robot>", ""]))


def box(x, y, z):
    return f'<box size="{vec(x, y, z)}"/>'


def cylinder(r, length):
    return f'<cylinder radius="{f(r)}" length="{f(length)}"/>'


def sphere(r):
    return f'<sphere radius="{f(r)}"/>'


def trident():
    """A 3-finger, 7-DOF hand shaped like the Schunk SDH: two fingers turn together about the palm
    axis (one actuated knuckle joint and its mimic), each finger and the thumb have a proximal and a
    distal joint. The palm's z axis points along the extended fingers; positive angles close the hand."""
    u = Urdf("trident", {"palm": (0.25, 0.27, 0.3, 1), "link": (0.78, 0.79, 0.8, 1), "pad": (0.2, 0.2, 0.22, 1)})
    u.link("palm", [(cylinder(0.048, 0.07), (0, 0, 0.035), (0, 0, 0), "palm"),
                    (cylinder(0.04, 0.008), (0, 0, 0.074), (0, 0, 0), "link")],
           mass=0.9, inertia=(1.2e-3, 1.2e-3, 1.0e-3))
    half = 2 * PI / 3 / 2
    proximal, distal, tip = 0.0865, 0.06, 0.0115
    bases = [("finger_1", (0.01905, 0.033, 0.0745), (0, 0, PI), ("knuckle", (0, 0, 1), None)),
             ("finger_2", (0.01905, -0.033, 0.0745), (0, 0, PI), ("knuckle_mimic", (0, 0, -1), "knuckle")),
             ("thumb", (-0.03811, 0, 0.0745), (0, 0, 0), None)]
    for finger, xyz, rpy, rotation in bases:
        base = f"{finger}_base"
        if rotation:
            jname, axis, mimic = rotation
            u.joint(jname, "revolute", "palm", base, xyz, rpy, axis, (0, half), (mimic, 1) if mimic else None)
        else:
            u.joint(f"{finger}_base_joint", "fixed", "palm", base, xyz, rpy)
        u.link(base, [(cylinder(0.014, 0.0165), (0, 0, 0.00825), (0, 0, 0), "palm")],
               mass=0.05, inertia=(5e-6, 5e-6, 5e-6))
        u.joint(f"{finger}_proximal_joint", "revolute", base, f"{finger}_proximal", (0, 0, 0.0165), (0, 0, 0),
                (0, 1, 0), (-PI / 2, PI / 2))
        u.link(f"{finger}_proximal", [(cylinder(0.011, 0.022), (0, 0, 0), (PI / 2, 0, 0), "link"),
                                      (box(0.022, 0.02, proximal), (0, 0, proximal / 2), (0, 0, 0), "link")],
               mass=0.12, inertia=(8e-5, 8e-5, 1e-5))
        u.joint(f"{finger}_distal_joint", "revolute", f"{finger}_proximal", f"{finger}_distal", (0, 0, proximal),
                (0, 0, 0), (0, 1, 0), (-PI / 2, PI / 2))
        u.link(f"{finger}_distal", [(cylinder(0.0105, 0.02), (0, 0, 0), (PI / 2, 0, 0), "link"),
                                    (box(0.02, 0.018, distal), (0, 0, distal / 2), (0, 0, 0), "link"),
                                    (box(0.004, 0.016, distal * 0.7), (0.011, 0, distal * 0.55), (0, 0, 0), "pad"),
                                    (sphere(tip), (0, 0, distal), (0, 0, 0), "pad")],
               mass=0.08, inertia=(3e-5, 3e-5, 5e-6))
        u.joint(f"{finger}_tip_joint", "fixed", f"{finger}_distal", f"{finger}_tip", (0, 0, distal + tip))
        u.link(f"{finger}_tip")
    u.write(ROOT / "hands" / "trident" / "trident.urdf")


def pen():
    """The paper's pen: a 140 mm x 10 mm cylinder with a conical-looking tip, along its z axis."""
    u = Urdf("pen", {"barrel": (0.12, 0.3, 0.75, 1), "cap": (0.9, 0.9, 0.92, 1)})
    length, radius, mass = 0.14, 0.005, 0.015
    ixx = mass * (3 * radius ** 2 + length ** 2) / 12
    u.link("pen", [(cylinder(radius, length), (0, 0, 0), (0, 0, 0), "barrel"),
                   (cylinder(radius * 1.05, 0.03), (0, 0, length / 2 - 0.015), (0, 0, 0), "cap")],
           mass=mass, inertia=(ixx, ixx, mass * radius ** 2 / 2))
    u.write(ROOT / "objects" / "pen" / "pen.urdf")


def table():
    """A 0.8 m x 0.6 m table whose top surface is at z = 0."""
    u = Urdf("table", {"wood": (0.66, 0.55, 0.42, 1)})
    shapes = [(box(0.8, 0.6, 0.03), (0, 0, -0.015), (0, 0, 0), "wood")]
    for sx in (-1, 1):
        for sy in (-1, 1):
            shapes.append((box(0.04, 0.04, 0.7), (sx * 0.36, sy * 0.26, -0.38), (0, 0, 0), "wood"))
    u.link("table", shapes)
    u.write(ROOT / "environments" / "table" / "table.urdf")


def humanoid():
    """A 5-finger humanoid hand like Robonaut's: 12 actuated joints. The thumb has a rotation and three
    flexion joints; index and middle fingers an abduction and two flexion joints with the distal joint
    coupled to the middle one (mimic); ring and little fingers one flexion joint driving all three
    phalanges. The palm's z axis points along the fingers, its -y side is the palmar side."""
    u = Urdf("dexter", {"palm": (0.32, 0.34, 0.38, 1), "link": (0.82, 0.8, 0.76, 1), "pad": (0.25, 0.25, 0.27, 1)})
    u.link("palm", [(box(0.085, 0.03, 0.095), (0, 0, 0.0475), (0, 0, 0), "palm")],
           mass=0.5, inertia=(4e-4, 6e-4, 3e-4))
    fingers = [  # name, x of the knuckle, lengths of the three phalanges, style
        ("index", 0.030, (0.045, 0.025, 0.020), "abduct"),
        ("middle", 0.010, (0.050, 0.028, 0.021), "abduct"),
        ("ring", -0.010, (0.046, 0.026, 0.020), "coupled"),
        ("little", -0.030, (0.038, 0.021, 0.018), "coupled"),
    ]
    flex = (0, PI / 2)
    for name, x, lengths, style in fingers:
        base = f"{name}_base"
        if style == "abduct":
            u.joint(f"{name}_abduction", "revolute", "palm", base, (x, 0, 0.095), (0, 0, 0), (0, 1, 0), (-0.3, 0.3))
        else:
            u.joint(f"{name}_base_joint", "fixed", "palm", base, (x, 0, 0.095))
        u.link(base, [(sphere(0.009), (0, 0, 0), (0, 0, 0), "palm")], mass=0.01, inertia=(1e-6, 1e-6, 1e-6))
        parent = base
        for k, length in enumerate(lengths):
            link = f"{name}_{('proximal', 'middle', 'distal')[k]}"
            jname = f"{link}_joint"
            mimic = None
            if style == "abduct" and k == 2:
                mimic = (f"{name}_middle_joint", 1.0)
            if style == "coupled" and k > 0:
                mimic = (f"{name}_proximal_joint", 1.0)
            u.joint(jname, "revolute", parent, link, (0, 0, 0 if k == 0 else lengths[k - 1]), (0, 0, 0),
                    (-1, 0, 0), flex, mimic)
            shapes = [(cylinder(0.0085, length), (0, 0, length / 2), (0, 0, 0), "link")]
            if k == 2:
                shapes.append((sphere(0.0085), (0, 0, length), (0, 0, 0), "pad"))
            u.link(link, shapes, mass=0.015, inertia=(2e-6, 2e-6, 5e-7))
            parent = link
        u.joint(f"{name}_tip_joint", "fixed", parent, f"{name}_tip", (0, 0, lengths[2] + 0.0085))
        u.link(f"{name}_tip")
    # thumb: rotation about the palm's z, then three flexion joints
    u.joint("thumb_rotation", "revolute", "palm", "thumb_base", (0.04, -0.02, 0.03), (0, 0.7, 0), (0, 0, 1), (0, 1.6))
    u.link("thumb_base", [(sphere(0.011), (0, 0, 0), (0, 0, 0), "palm")], mass=0.02, inertia=(2e-6, 2e-6, 2e-6))
    parent, offsets = "thumb_base", (0.0, 0.04, 0.032)
    for k, (link, length) in enumerate((("thumb_proximal", 0.04), ("thumb_middle", 0.032), ("thumb_distal", 0.025))):
        u.joint(f"{link}_joint", "revolute", parent, link, (0, 0, offsets[k]), (0, 0, 0), (-1, 0, 0), (-0.2, PI / 2))
        shapes = [(cylinder(0.0095, length), (0, 0, length / 2), (0, 0, 0), "link")]
        if k == 2:
            shapes.append((sphere(0.0095), (0, 0, length), (0, 0, 0), "pad"))
        u.link(link, shapes, mass=0.02, inertia=(3e-6, 3e-6, 8e-7))
        parent = link
    u.joint("thumb_tip_joint", "fixed", parent, "thumb_tip", (0, 0, 0.025 + 0.0095))
    u.link("thumb_tip")
    u.write(ROOT / "hands" / "dexter" / "dexter.urdf")


def parallel_gripper():
    """A parallel-jaw gripper: two fingers on prismatic joints, the right one mimicking the left."""
    u = Urdf("parallel_gripper", {"body": (0.3, 0.3, 0.33, 1), "jaw": (0.75, 0.76, 0.78, 1)})
    u.link("base", [(box(0.04, 0.12, 0.05), (0, 0, 0.025), (0, 0, 0), "body")], mass=0.6, inertia=(8e-4, 2e-4, 8e-4))
    for side, sign in (("left", 1), ("right", -1)):
        u.joint(f"{side}_jaw_joint", "prismatic", "base", f"{side}_jaw", (0, 0, 0.05), (0, 0, 0), (0, -sign, 0),
                (0, 0.04), None if side == "left" else ("left_jaw_joint", 1))
        u.link(f"{side}_jaw", [(box(0.02, 0.01, 0.06), (0, sign * 0.045, 0.03), (0, 0, 0), "jaw")],
               mass=0.05, inertia=(2e-5, 2e-5, 2e-6))
        u.joint(f"{side}_tip_joint", "fixed", f"{side}_jaw", f"{side}_tip", (0, sign * 0.04, 0.055))
        u.link(f"{side}_tip")
    u.write(ROOT / "hands" / "parallel_gripper" / "parallel_gripper.urdf")


def arm():
    """A 7-DOF arm with the PA-10's proportions: shoulder yaw and pitch, upper-arm roll, elbow,
    forearm roll, wrist pitch and flange roll. The hand mounts on link "flange", z out of the flange."""
    u = Urdf("sevenarm", {"base": (0.9, 0.6, 0.15, 1), "link": (0.92, 0.92, 0.9, 1)})
    u.link("base", [(cylinder(0.08, 0.1), (0, 0, 0.05), (0, 0, 0), "base")], mass=5, inertia=(0.02, 0.02, 0.02))
    segments = [  # joint, axis, offset from the previous joint, link geometry length
        ("shoulder_yaw", (0, 0, 1), 0.1, 0.217),
        ("shoulder_pitch", (0, 1, 0), 0.217, 0.0),
        ("upper_arm_roll", (0, 0, 1), 0.0, 0.45),
        ("elbow", (0, 1, 0), 0.45, 0.0),
        ("forearm_roll", (0, 0, 1), 0.0, 0.48),
        ("wrist_pitch", (0, 1, 0), 0.48, 0.0),
        ("flange_roll", (0, 0, 1), 0.0, 0.07),
    ]
    limits = [(-3.0, 3.0), (-1.7, 1.7), (-3.0, 3.0), (-2.5, 2.5), (-3.0, 3.0), (-2.0, 2.0), (-3.0, 3.0)]
    parent = "base"
    for (name, axis, offset, length), lim in zip(segments, limits):
        link = f"{name}_link"
        u.joint(name, "revolute", parent, link, (0, 0, offset), (0, 0, 0), axis, lim)
        shapes = [(sphere(0.06), (0, 0, 0), (0, 0, 0), "link")]
        if length > 0:
            shapes.append((cylinder(0.045, length), (0, 0, length / 2), (0, 0, 0), "link"))
        u.link(link, shapes, mass=2.0, inertia=(0.01, 0.01, 0.004))
        parent = link
    u.joint("flange_joint", "fixed", parent, "flange", (0, 0, 0.07))
    u.link("flange")
    u.write(ROOT / "arms" / "sevenarm" / "sevenarm.urdf")


def icosphere(radius, subdivisions):
    """Triangles of a sphere: an icosahedron subdivided, vertices pushed onto the sphere."""
    t = (1 + 5 ** 0.5) / 2
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
             (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
             (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    def unit(v):
        n = sum(c * c for c in v) ** 0.5
        return tuple(c / n for c in v)
    tris = [tuple(unit(verts[i]) for i in f) for f in faces]
    for _ in range(subdivisions):
        out = []
        for a, b, c in tris:
            ab, bc, ca = (unit(tuple((p + q) / 2 for p, q in zip(x, y))) for x, y in ((a, b), (b, c), (c, a)))
            out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        tris = out
    return [tuple(tuple(radius * c for c in v) for v in tri) for tri in tris]


def write_binary_stl(path, triangles, name):
    import struct
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as out:
        out.write(name.encode().ljust(80, b"\0")[:80])
        out.write(struct.pack("<I", len(triangles)))
        for a, b, c in triangles:
            u = [b[i] - a[i] for i in range(3)]
            v = [c[i] - a[i] for i in range(3)]
            n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
            length = sum(x * x for x in n) ** 0.5 or 1.0
            out.write(struct.pack("<3f", *(x / length for x in n)))
            for p in (a, b, c):
                out.write(struct.pack("<3f", *p))
            out.write(b"\0\0")


def revolve(profile, around):
    """Triangles of the surface of revolution of a profile [(r, z)] that starts and ends on the z axis,
    facing out (the profile runs up the outside and back down any inside)."""
    tris = []
    def ring(r, z, i):
        u = 2 * PI * i / around
        return (r * math.cos(u), r * math.sin(u), z)
    for (r0, z0), (r1, z1) in zip(profile, profile[1:]):
        for i in range(around):
            a, b = ring(r0, z0, i), ring(r0, z0, i + 1)
            c, d = ring(r1, z1, i + 1), ring(r1, z1, i)
            if r0 > 0:
                tris.append((a, c, b))
            if r1 > 0:
                tris.append((a, d, c))
    return tris


def tube(centre, major, minor, around, along):
    """A tube of radius `minor` along a half circle of radius `major` in the xz plane about `centre`,
    from -90 to 90 degrees, facing out: a mug's handle, its open ends inside the wall."""
    def point(i, j):
        u = -PI / 2 + PI * i / along
        v = 2 * PI * j / around
        radial = (math.cos(u), 0.0, math.sin(u))
        c = tuple(centre[k] + major * radial[k] for k in range(3))
        return tuple(c[k] + minor * (math.cos(v) * radial[k] + math.sin(v) * (0, 1, 0)[k]) for k in range(3))
    tris = []
    for i in range(along):
        for j in range(around):
            a, b, c, d = point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)
            tris += [(a, c, b), (a, d, c)]
    return tris


def mug_mesh():
    """A 80 mm mug, 95 mm tall, 4 mm walls, with a handle: a revolved shell and a half-torus tube."""
    r, h, t, steps = 0.04, 0.095, 0.004, 12
    profile = [(0.0, 0.0)]
    profile += [(r * i / steps, 0.0) for i in range(1, steps + 1)]
    profile += [(r, h * i / (2 * steps)) for i in range(1, 2 * steps + 1)]
    profile += [(r - t, h)]
    profile += [(r - t, h - (h - t) * i / (2 * steps)) for i in range(1, 2 * steps + 1)]
    profile += [((r - t) * (1 - i / steps), t) for i in range(1, steps + 1)]
    return revolve(profile, 48) + tube((r, 0.0, h / 2), 0.028, 0.006, 16, 24)


def objects():
    """The paper's objects and two articulated ones. The golf ball is a mesh (to exercise the mesh path)."""
    # capsule: 100 mm cylinder between two hemispherical ends, 40 mm across
    u = Urdf("capsule", {"shell": (0.85, 0.35, 0.2, 1)})
    r, length, mass = 0.02, 0.1, 0.12
    u.link("capsule", [(cylinder(r, length), (0, 0, 0), (0, 0, 0), "shell"),
                       (sphere(r), (0, 0, length / 2), (0, 0, 0), "shell"),
                       (sphere(r), (0, 0, -length / 2), (0, 0, 0), "shell")],
           mass=mass, inertia=(1.2e-4, 1.2e-4, 2.4e-5))
    u.write(ROOT / "objects" / "capsule" / "capsule.urdf")

    # barbell: a 200 mm bar with two 60 mm balls
    u = Urdf("barbell", {"steel": (0.55, 0.57, 0.6, 1), "weight": (0.15, 0.15, 0.17, 1)})
    u.link("barbell", [(cylinder(0.008, 0.2), (0, 0, 0), (0, 0, 0), "steel"),
                       (sphere(0.03), (0, 0, 0.1), (0, 0, 0), "weight"),
                       (sphere(0.03), (0, 0, -0.1), (0, 0, 0), "weight")],
           mass=0.5, inertia=(2.2e-3, 2.2e-3, 1.0e-4))
    u.write(ROOT / "objects" / "barbell" / "barbell.urdf")

    # golf ball: 42.7 mm, 45.9 g, as a binary STL icosphere
    write_binary_stl(ROOT / "objects" / "golf_ball" / "golf_ball.stl", icosphere(0.02135, 3), "golf ball")
    u = Urdf("golf_ball", {"white": (0.95, 0.95, 0.93, 1)})
    u.link("golf_ball", [('<mesh filename="golf_ball.stl"/>', (0, 0, 0), (0, 0, 0), "white")],
           mass=0.0459, inertia=(8.4e-6, 8.4e-6, 8.4e-6))
    u.write(ROOT / "objects" / "golf_ball" / "golf_ball.urdf")

    # tennis ball: 67 mm, 58 g
    u = Urdf("tennis_ball", {"felt": (0.8, 0.9, 0.2, 1)})
    u.link("tennis_ball", [(sphere(0.0335), (0, 0, 0), (0, 0, 0), "felt")], mass=0.058, inertia=(4.3e-5, 4.3e-5, 4.3e-5))
    u.write(ROOT / "objects" / "tennis_ball" / "tennis_ball.urdf")

    # scissors: two blades turning about a pivot along z
    u = Urdf("scissors", {"blade": (0.75, 0.77, 0.8, 1), "grip": (0.8, 0.15, 0.15, 1)})
    u.link("blade_a", [(box(0.11, 0.012, 0.003), (0.03, 0, 0), (0, 0, 0), "blade"),
                       (cylinder(0.015, 0.004), (-0.045, 0.008, 0), (0, 0, 0), "grip")],
           mass=0.03, inertia=(1e-6, 3e-5, 3e-5))
    u.joint("pivot", "revolute", "blade_a", "blade_b", (0, 0, 0.0035), (0, 0, 0), (0, 0, 1), (-0.6, 0))
    u.link("blade_b", [(box(0.11, 0.012, 0.003), (0.03, 0, 0), (0, 0, 0), "blade"),
                       (cylinder(0.015, 0.004), (-0.045, -0.008, 0), (0, 0, 0), "grip")],
           mass=0.03, inertia=(1e-6, 3e-5, 3e-5))
    u.write(ROOT / "objects" / "scissors" / "scissors.urdf")

    # hinged box: a 120 x 80 x 60 mm box with a lid on a hinge along its back edge
    u = Urdf("hinged_box", {"card": (0.7, 0.55, 0.35, 1)})
    u.link("box", [(box(0.12, 0.08, 0.055), (0, 0, 0.0275), (0, 0, 0), "card")], mass=0.2, inertia=(1.6e-4, 2.9e-4, 3.5e-4))
    u.joint("hinge", "revolute", "box", "lid", (0, 0.04, 0.055), (0, 0, 0), (1, 0, 0), (0, 2.0))
    u.link("lid", [(box(0.12, 0.08, 0.005), (0, -0.04, 0.0025), (0, 0, 0), "card")], mass=0.03, inertia=(1.6e-5, 3.6e-5, 5.2e-5))
    u.write(ROOT / "objects" / "hinged_box" / "hinged_box.urdf")

    # mug: the mesh of mug_mesh(), 320 g
    write_binary_stl(ROOT / "objects" / "mug" / "mug.stl", mug_mesh(), "mug")
    u = Urdf("mug", {"glaze": (0.85, 0.82, 0.74, 1)})
    u.link("mug", [('<mesh filename="mug.stl"/>', (0, 0, 0), (0, 0, 0), "glaze")])
    u.write(ROOT / "objects" / "mug" / "mug.urdf")
    description("mug", "mug.urdf", friction=0.6, mass=0.32)

    # can: a 66 x 101 mm food can, 350 g
    u = Urdf("can", {"tin": (0.75, 0.2, 0.15, 1)})
    u.link("can", [(cylinder(0.033, 0.101), (0, 0, 0), (0, 0, 0), "tin")], mass=0.35, inertia=(3.9e-4, 3.9e-4, 1.9e-4))
    u.write(ROOT / "objects" / "can" / "can.urdf")
    description("can", "can.urdf", friction=0.4, mass=0.35)

    # box: a 110 x 70 x 45 mm carton, 150 g
    u = Urdf("box", {"carton": (0.3, 0.55, 0.75, 1)})
    u.link("box", [(box(0.045, 0.07, 0.11), (0, 0, 0), (0, 0, 0), "carton")], mass=0.15, inertia=(2.1e-4, 1.8e-4, 8.6e-5))
    u.write(ROOT / "objects" / "box" / "box.urdf")
    description("box", "box.urdf", friction=0.5, mass=0.15)


def description(name, href, friction, mass):
    """An object description (.gwobject.xml): the model file with its surface and mass."""
    path = ROOT / "objects" / name / f"{name}.gwobject.xml"
    path.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f'<objectDescription xmlns="http://graspwright.org/xml/1" version="1" name="{name}" href="{href}">\n'
        f'  <surface friction="{f(friction)}"/>\n'
        f'  <mass value="{f(mass)}"/>\n'
        '</objectDescription>\n')


if __name__ == "__main__":
    trident()
    humanoid()
    parallel_gripper()
    arm()
    pen()
    objects()
    table()
