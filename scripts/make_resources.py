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
                                    (box(0.004, 0.016, distal * 0.7), (-0.011, 0, distal * 0.55), (0, 0, 0), "pad"),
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


if __name__ == "__main__":
    trident()
    pen()
    table()
