#!/usr/bin/env python3
"""Writes a coffee mug with a handle as a Wavefront OBJ + MTL (python3 stdlib only).

The mug: a cylindrical shell (outer radius, wall thickness), a solid bottom, and a handle
that is a segment of a torus in the x-z plane on the +x side, its ends sunk into the wall.
Frame: z up, metres, the body's axis on the z axis, the bottom at z = 0, the handle
towards +x. Every surface has its own vertices and normals (no smoothing across the rim);
faces are counter-clockwise seen from outside. The body and the handle have texture
coordinates (body: u = angle / 2 pi, v = z / height) so a scene can map a texture on it.

Usage: scripts/make_mug_mesh.py [--out assets/models/household/own/mug] [--height 0.09]
       [--diameter 0.08] [--wall 0.004] [--bottom 0.006] [--segments 64]
Writes OUT/mug.obj and OUT/mug.mtl (the same bytes for the same arguments).
"""
import argparse
import math
import os
import sys
import tempfile


class Obj:
    """Collects positions, texture coordinates, normals and faces (1-based indices)."""

    def __init__(self):
        self.v, self.vt, self.vn, self.faces = [], [], [], []  # faces: (material, [(v, vt, vn)])

    def vertex(self, p, n, uv):
        self.v.append(p)
        self.vn.append(n)
        self.vt.append(uv)
        return len(self.v)

    def tri(self, material, a, b, c):
        self.faces.append((material, [a, b, c]))

    def quad(self, material, a, b, c, d):  # a b c d counter-clockwise seen from outside
        self.tri(material, a, b, c)
        self.tri(material, a, c, d)


def unit(x, y, z):
    n = math.sqrt(x * x + y * y + z * z)
    return (x / n, y / n, z / n)


def ring_grid(obj, material, rows, n, outward):
    """Quads between consecutive rows of n vertex ids (each row closed around)."""
    for r in range(len(rows) - 1):
        lo, hi = rows[r], rows[r + 1]
        for k in range(n):
            a, b, c, d = lo[k], lo[k + 1], hi[k + 1], hi[k]
            if outward:
                obj.quad(material, a, b, c, d)
            else:
                obj.quad(material, a, d, c, b)


def cylinder_wall(obj, radius, z0, z1, height, seg, outward):
    rows = []
    for z in (z0, z1):
        row = []
        for k in range(seg + 1):  # seam vertex repeated for the texture's u = 1
            t = 2.0 * math.pi * k / seg
            c, s = math.cos(t), math.sin(t)
            n = (c, s, 0.0) if outward else (-c, -s, 0.0)
            row.append(obj.vertex((radius * c, radius * s, z), n, (k / seg, z / height)))
        rows.append(row)
    ring_grid(obj, "body", rows, seg, outward)


def annulus(obj, r_in, r_out, z, seg, up):
    """Flat ring at height z facing +z (up) or -z; r_in = 0 gives a disc."""
    n = (0.0, 0.0, 1.0 if up else -1.0)
    centre = obj.vertex((0.0, 0.0, z), n, (0.5, 0.5)) if r_in == 0.0 else None
    inner, outer = [], []
    for k in range(seg + 1):
        t = 2.0 * math.pi * k / seg
        c, s = math.cos(t), math.sin(t)
        outer.append(obj.vertex((r_out * c, r_out * s, z), n, (0.5 + 0.5 * c, 0.5 + 0.5 * s)))
        if centre is None:
            q = r_in / r_out
            inner.append(obj.vertex((r_in * c, r_in * s, z), n, (0.5 + 0.5 * q * c, 0.5 + 0.5 * q * s)))
    for k in range(seg):
        if centre is not None:
            if up:
                obj.tri("body", centre, outer[k], outer[k + 1])
            else:
                obj.tri("body", centre, outer[k + 1], outer[k])
        elif up:
            obj.quad("body", inner[k], outer[k], outer[k + 1], inner[k + 1])
        else:
            obj.quad("body", inner[k], inner[k + 1], outer[k + 1], outer[k])


def handle(obj, centre_x, centre_z, major, minor, phi_end, seg_along, seg_around):
    """Torus segment in the x-z plane: centre line (centre_x + major cos phi, 0,
    centre_z + major sin phi) for phi in [-phi_end, phi_end] (phi = 0 points along +x),
    tube radius `minor`; both ends capped."""
    rows, ends = [], []
    for i in range(seg_along + 1):
        phi = -phi_end + 2.0 * phi_end * i / seg_along
        cx, cz = centre_x + major * math.cos(phi), centre_z + major * math.sin(phi)
        radial = (math.cos(phi), 0.0, math.sin(phi))  # away from the torus centre, in x-z
        row = []
        for j in range(seg_around + 1):
            psi = 2.0 * math.pi * j / seg_around
            # tube section spanned by `radial` and the y axis; this order makes the
            # quads of ring_grid face outwards (phi grows along the rows)
            n = unit(radial[0] * math.cos(psi), math.sin(psi), radial[2] * math.cos(psi))
            p = (cx + minor * n[0], minor * n[1], cz + minor * n[2])
            row.append(obj.vertex(p, n, (i / seg_along, j / seg_around)))
        rows.append(row)
        ends.append((cx, cz, phi))
    ring_grid(obj, "handle", rows, seg_around, True)
    # end caps: discs across the tube, facing back along the centre line
    for (cx, cz, phi), sign in ((ends[0], -1.0), (ends[-1], 1.0)):
        tangent = (-math.sin(phi) * sign, 0.0, math.cos(phi) * sign)  # out of the tube
        radial = (math.cos(phi), 0.0, math.sin(phi))
        centre = obj.vertex((cx, 0.0, cz), tangent, (0.5, 0.5))
        rim = []
        for j in range(seg_around + 1):
            psi = 2.0 * math.pi * j / seg_around
            d = (radial[0] * math.cos(psi), math.sin(psi), radial[2] * math.cos(psi))
            rim.append(obj.vertex((cx + minor * d[0], minor * d[1], cz + minor * d[2]), tangent,
                                  (0.5 + 0.5 * math.cos(psi), 0.5 + 0.5 * math.sin(psi))))
        for j in range(seg_around):
            if sign > 0:
                obj.tri("handle", centre, rim[j], rim[j + 1])
            else:
                obj.tri("handle", centre, rim[j + 1], rim[j])


def build(height, diameter, wall, bottom, seg):
    r_out = 0.5 * diameter
    r_in = r_out - wall
    obj = Obj()
    cylinder_wall(obj, r_out, 0.0, height, height, seg, outward=True)
    cylinder_wall(obj, r_in, bottom, height, height, seg, outward=False)
    annulus(obj, r_in, r_out, height, seg, up=True)   # rim
    annulus(obj, 0.0, r_out, 0.0, seg, up=False)      # underside
    annulus(obj, 0.0, r_in, bottom, seg, up=True)     # inner floor
    # handle: sticks out about 0.41 diameter from the wall, spans 0.69 of the height
    minor = 0.075 * diameter
    major = 0.31 * diameter
    centre_x = r_out + 0.03 * diameter
    centre_z = 0.52 * height
    end_x = r_out - 0.5 * wall  # the ends' centres in the middle of the wall
    phi_end = math.acos(max(-1.0, min(1.0, (end_x - centre_x) / major)))
    handle(obj, centre_x, centre_z, major, minor, phi_end, 24, 16)
    return obj


def obj_text(obj, mtl_name):
    out = ["# Coffee mug with a handle, written by scripts/make_mug_mesh.py (activemap).",
           "# Units: m, z up, bottom at z = 0, handle towards +x.",
           f"mtllib {mtl_name}", "o mug"]
    out += [f"v {p[0]:.6f} {p[1]:.6f} {p[2]:.6f}" for p in obj.v]
    out += [f"vt {t[0]:.6f} {t[1]:.6f}" for t in obj.vt]
    out += [f"vn {n[0]:.6f} {n[1]:.6f} {n[2]:.6f}" for n in obj.vn]
    current = None
    for material, idx in obj.faces:
        if material != current:
            out.append(f"usemtl {material}")
            current = material
        out.append("f " + " ".join(f"{i}/{i}/{i}" for i in idx))
    return "\n".join(out) + "\n"


MTL = """# Materials of mug.obj (scripts/make_mug_mesh.py): white glazed ceramic, no texture map
# (a scene's `texture:` is mapped with the body's u = angle, v = height coordinates).
newmtl body
Ka 0.0 0.0 0.0
Kd 0.92 0.92 0.90
Ks 0.4 0.4 0.4
Ns 60
d 1.0
illum 2

newmtl handle
Ka 0.0 0.0 0.0
Kd 0.92 0.92 0.90
Ks 0.4 0.4 0.4
Ns 60
d 1.0
illum 2
"""


def write_atomic(path, text):
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp_")
    with os.fdopen(fd, "w", newline="\n") as f:
        f.write(text)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


def main(argv):
    ap = argparse.ArgumentParser(description="Write a mug with a handle (OBJ + MTL, m, z up).")
    ap.add_argument("--out", default="assets/models/household/own/mug", help="output folder")
    ap.add_argument("--height", type=float, default=0.09, help="m")
    ap.add_argument("--diameter", type=float, default=0.08, help="outer diameter of the body, m")
    ap.add_argument("--wall", type=float, default=0.004, help="wall thickness, m")
    ap.add_argument("--bottom", type=float, default=0.006, help="bottom thickness, m")
    ap.add_argument("--segments", type=int, default=64, help="corners around the body")
    a = ap.parse_args(argv)
    for name in ("height", "diameter", "wall", "bottom"):
        v = getattr(a, name)
        if not (math.isfinite(v) and v > 0.0):
            ap.error(f"--{name} must be a positive number, got {v}")
    if a.wall >= 0.5 * a.diameter or a.bottom >= a.height:
        ap.error("the wall must be thinner than the radius and the bottom lower than the height")
    if a.segments < 8:
        ap.error("--segments must be at least 8")
    os.makedirs(a.out, exist_ok=True)
    obj = build(a.height, a.diameter, a.wall, a.bottom, a.segments)
    write_atomic(os.path.join(a.out, "mug.obj"), obj_text(obj, "mug.mtl"))
    write_atomic(os.path.join(a.out, "mug.mtl"), MTL)
    print(f"wrote {os.path.join(a.out, 'mug.obj')}: {len(obj.v)} vertices, {len(obj.faces)} triangles")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
