#!/usr/bin/env python3
"""Writes helix.ac, the Helix helicopter's AC3D model for FlightGear, to standard output.

A plain shape, not a particular type: a cabin lofted from octagonal sections, a tail boom, a fin, skids, a
four-bladed main rotor and a four-bladed tail rotor, each rotor with a translucent disc. The rotors are the
objects MainRotor and TailRotor that helix.xml spins (its spin axes and centres are the hub positions below).

Axes: AC3D's x aft, y up, z left; FlightGear's model axes are x aft, y right, z up (FG = (x, -z, y)).
The origin is the aircraft's reference point, which the FDM's position puts on the flight path.
    python3 make_helix_ac.py > helix.ac
"""
import math

MAIN_HUB = (0.0, 2.1, 0.0)        # AC3D (x aft, y up, z left), m
MAIN_RADIUS = 7.5
TAIL_HUB = (9.6, 1.5, -0.45)      # right side of the fin
TAIL_RADIUS = 1.5

MATERIALS = [
    ("fuselage", (0.85, 0.75, 0.15), 0.0),
    ("glass", (0.2, 0.3, 0.4), 0.3),
    ("dark", (0.15, 0.15, 0.15), 0.0),
    ("blade", (0.1, 0.1, 0.1), 0.0),
    ("disc", (0.6, 0.6, 0.6), 0.75),
]
MAT = {name: i for i, (name, _, _) in enumerate(MATERIALS)}


def octagon(x, y0, half_w, half_h):
    """Section at station x: eight points around (x, y0), half width along z, half height along y."""
    pts = []
    for k in range(8):
        a = 2.0 * math.pi * (k + 0.5) / 8.0
        pts.append((x, y0 + half_h * math.sin(a), half_w * math.cos(a)))
    return pts


def loft(name, sections, material):
    """A closed body through the sections (each a ring of 8 points), capped at both ends."""
    verts = [p for s in sections for p in s]
    surfs = []
    for i in range(len(sections) - 1):
        for k in range(8):
            a, b = i * 8 + k, i * 8 + (k + 1) % 8
            surfs.append([a, a + 8, b + 8, b])
    surfs.append(list(range(7, -1, -1)))
    last = (len(sections) - 1) * 8
    surfs.append([last + k for k in range(8)])
    return obj(name, verts, surfs, material)


def box(name, center, size, material):
    cx, cy, cz = center
    sx, sy, sz = (s / 2.0 for s in size)
    verts = [(cx + dx * sx, cy + dy * sy, cz + dz * sz) for dx in (-1, 1) for dy in (-1, 1) for dz in (-1, 1)]
    faces = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    return obj(name, verts, faces, material)


def disc(name, center, radius, normal_axis, material, n=32):
    """A flat n-gon of `radius` about `center`, normal along AC3D axis 1 (y) or 2 (z)."""
    verts = []
    for k in range(n):
        a = 2.0 * math.pi * k / n
        u, v = radius * math.cos(a), radius * math.sin(a)
        p = list(center)
        if normal_axis == 1:
            p[0] += u; p[2] += v
        else:
            p[0] += u; p[1] += v
        verts.append(tuple(p))
    return obj(name, verts, [list(range(n))], material, twosided=True)


def blades(name, hub, radius, chord, count, normal_axis, material):
    """`count` thin flat blades from 0.1 R to R about the hub, in the rotor plane."""
    kids = []
    for b in range(count):
        a = 2.0 * math.pi * b / count
        c, s = math.cos(a), math.sin(a)
        r0, r1 = 0.1 * radius, radius
        corners = []
        for r, w in ((r0, -chord / 2), (r1, -chord / 2), (r1, chord / 2), (r0, chord / 2)):
            u, v = r * c - w * s, r * s + w * c
            p = list(hub)
            if normal_axis == 1:
                p[0] += u; p[2] += v
            else:
                p[0] += u; p[1] += v
            corners.append(tuple(p))
        kids.append(obj(f"{name}Blade{b + 1}", corners, [[0, 1, 2, 3]], material, twosided=True))
    return kids


def obj(name, verts, surfs, material, twosided=False, kids=()):
    return {"name": name, "verts": verts, "surfs": surfs, "mat": MAT[material], "twosided": twosided, "kids": list(kids)}


def group(name, kids):
    return {"name": name, "group": True, "kids": kids}


def write(o, out):
    if o.get("group"):
        out.append("OBJECT group")
        out.append(f'name "{o["name"]}"')
    else:
        out.append("OBJECT poly")
        out.append(f'name "{o["name"]}"')
        out.append(f"numvert {len(o['verts'])}")
        out.extend(f"{x:.4f} {y:.4f} {z:.4f}" for x, y, z in o["verts"])
        out.append(f"numsurf {len(o['surfs'])}")
        flags = "0x30" if o["twosided"] else "0x10"  # shaded, (two-sided) polygon
        for s in o["surfs"]:
            out.append(f"SURF {flags}")
            out.append(f"mat {o['mat']}")
            out.append(f"refs {len(s)}")
            out.extend(f"{i} 0 0" for i in s)
    out.append(f"kids {len(o['kids'])}")
    for k in o["kids"]:
        write(k, out)


def model():
    cabin = loft("Fuselage", [
        octagon(-3.6, 0.2, 0.25, 0.25),
        octagon(-3.2, 0.1, 0.85, 0.8),
        octagon(-2.2, 0.1, 1.1, 1.05),
        octagon(2.0, 0.2, 1.1, 1.1),
        octagon(3.5, 0.5, 0.6, 0.6),
        octagon(9.6, 1.0, 0.18, 0.2),
    ], "fuselage")
    windscreen = box("Windscreen", (-2.9, 0.55, 0.0), (0.6, 0.55, 1.5), "glass")
    fin = obj("Fin", [(9.0, 0.9, 0.0), (10.0, 0.9, 0.0), (10.3, 2.4, 0.0), (9.7, 2.4, 0.0)], [[0, 1, 2, 3]], "fuselage", twosided=True)
    mast = box("Mast", (0.0, 1.6, 0.0), (0.3, 1.0, 0.3), "dark")
    skids = [box("SkidLeft", (0.0, -1.45, 1.2), (5.0, 0.1, 0.12), "dark"),
             box("SkidRight", (0.0, -1.45, -1.2), (5.0, 0.1, 0.12), "dark")]
    struts = [box(f"Strut{i}", (x, -1.1, z), (0.1, 0.7, 0.1), "dark") for i, (x, z) in
              enumerate([(-1.2, 1.1), (1.2, 1.1), (-1.2, -1.1), (1.2, -1.1)])]
    main = group("MainRotor", blades("Main", MAIN_HUB, MAIN_RADIUS, 0.55, 4, 1, "blade") +
                 [disc("MainRotorDisc", MAIN_HUB, MAIN_RADIUS, 1, "disc")])
    tail = group("TailRotor", blades("Tail", TAIL_HUB, TAIL_RADIUS, 0.25, 4, 2, "blade") +
                 [disc("TailRotorDisc", TAIL_HUB, TAIL_RADIUS, 2, "disc")])
    return group("world", [cabin, windscreen, fin, mast] + skids + struts + [main, tail])


def main():
    out = ["AC3Db"]
    for name, (r, g, b), trans in MATERIALS:
        out.append(f'MATERIAL "{name}" rgb {r} {g} {b}  amb {r} {g} {b}  emis 0 0 0  spec 0.3 0.3 0.3  shi 20  trans {trans}')
    world = model()
    out.append("OBJECT world")
    out.append(f"kids {len(world['kids'])}")
    for k in world["kids"]:
        write(k, out)
    print("\n".join(out))


if __name__ == "__main__":
    main()
