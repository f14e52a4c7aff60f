#!/usr/bin/env python3
"""Writes the nasty-file corpus of data/nasty/ (see README.md there). Deterministic; run from
anywhere: `python3 data/nasty/generate.py`. Reads only data/meshes/ of this repository."""
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
MESHES = os.path.join(HERE, "..", "meshes")


def read_obj(name):
    v, f = [], []
    with open(os.path.join(MESHES, name)) as fh:
        for line in fh:
            t = line.split()
            if t and t[0] == "v":
                v.append(tuple(float(x) for x in t[1:4]))
            elif t and t[0] == "f":
                f.append(tuple(int(x) - 1 for x in t[1:]))
    return v, f


def obj_text(v, f, comment):
    out = [f"# {comment}"]
    out += [f"v {x!r} {y!r} {z!r}" for x, y, z in v]
    out += ["f " + " ".join(str(i + 1) for i in face) for face in f]
    return "\n".join(out) + "\n"


def write(name, text, newline="\n"):
    data = text.replace("\n", newline) if isinstance(text, str) else text
    mode = "wb"
    with open(os.path.join(HERE, name), mode) as fh:
        fh.write(data.encode("utf-8") if isinstance(data, str) else data)


TET_V = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
TET_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def main():
    ico_v, ico_f = read_obj("icosphere_L2.obj")
    # Every face with its own three vertices (as many exporters write).
    soup_v = [ico_v[i] for face in ico_f for i in face]
    soup_f = [(3 * k, 3 * k + 1, 3 * k + 2) for k in range(len(ico_f))]
    write("sphere_soup.obj", obj_text(soup_v, soup_f, "icosphere_L2, every face with its own vertices"))

    # A UV seam: the torus with the vertices of the meridian u = 0 duplicated for the faces of
    # the last column (as a texture seam is exported).
    tv, tf = read_obj("torus_reg_20x8.obj")
    nu, nv = 20, 8
    seam_v = list(tv) + [tv[j] for j in range(nv)]
    seam_f = []
    for face in tf:
        us = {i // nv for i in face}
        if us == {0, nu - 1}:
            face = tuple(len(tv) + i if i < nv else i for i in face)
        seam_f.append(face)
    write("uv_seam.obj", obj_text(seam_v, seam_f, "torus_reg_20x8 with an unwelded seam at u = 0"))

    v1, f1 = read_obj("icosphere_L1.obj")
    flipped = list(f1)
    flipped[5] = (f1[5][0], f1[5][2], f1[5][1])
    write("flipped_face.obj", obj_text(v1, flipped, "icosphere_L1, face 5 reversed"))
    write("duplicate_face.obj", obj_text(v1, list(f1) + [f1[7]], "icosphere_L1, face 7 repeated at the end"))
    write("repeated_index.obj", obj_text(TET_V, TET_F + [(1, 2, 2)], "tetrahedron and a face `f 2 3 3`"))
    write("unreferenced.obj", obj_text(TET_V + [(5.0, 5.0, 5.0)], TET_F, "tetrahedron and an unused vertex"))
    # A fin: a fifth triangle on the tetrahedron's edge 1-2.
    write("fin.obj", obj_text(TET_V + [(1.0, 1.0, -1.0)], TET_F + [(1, 2, 4)], "tetrahedron with a fin on edge 1-2"))
    write("bowtie.obj", obj_text(
        [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (-1.0, 0.0, 0.0), (-1.0, -1.0, 0.0)],
        [(0, 1, 2), (0, 3, 4)], "two triangles sharing only vertex 0"))
    # Non-convex 8-gon of area 7: a 3x3 square with a 1x2 notch; counter-clockwise seen from +z.
    octagon = [(0, 0), (3, 0), (3, 3), (2, 3), (2, 1), (1, 1), (1, 3), (0, 3)]
    write("octagon.obj", obj_text([(float(x), float(y), 0.0) for x, y in octagon], [tuple(range(8))],
                                  "non-convex 8-gon of area 7, normal +z"))
    # A Moebius strip: 8 quads (16 triangles) with a half twist.
    n = 8
    mv = []
    for k in range(n):
        t = 2 * math.pi * k / n
        for s in (-0.3, 0.3):
            r = 1 + s * math.cos(t / 2)
            mv.append((r * math.cos(t), r * math.sin(t), s * math.sin(t / 2)))
    mf = []
    for k in range(n):
        a, b = 2 * k, 2 * k + 1
        if k + 1 < n:
            c, d = 2 * k + 2, 2 * k + 3
        else:
            c, d = 1, 0  # the half twist
        mf += [(a, c, b), (b, c, d)]
    write("mobius.obj", obj_text(mv, mf, "Moebius strip, 16 triangles"))
    # Huge and tiny spheres (icosphere_L2 scaled by 1e100 and 1e-100).
    for name, s in (("sphere_1e100.obj", 1e100), ("sphere_1e-100.obj", 1e-100)):
        write(name, obj_text([(x * s, y * s, z * s) for x, y, z in ico_v], ico_f, f"icosphere_L2 scaled by {s!r}"))
    # A fan of valence 4000: the unit disk, centre vertex 0.
    m = 4000
    fv = [(0.0, 0.0, 0.0)] + [(round(math.cos(2 * math.pi * k / m), 9), round(math.sin(2 * math.pi * k / m), 9), 0.0) for k in range(m)]
    ff = [(0, 1 + k, 1 + (k + 1) % m) for k in range(m)]
    write("fan_4000.obj", obj_text(fv, ff, "unit disk, centre of valence 4000"))
    tet = obj_text(TET_V, TET_F, "tetrahedron")
    write("utf16.obj", "\ufeff".encode("utf-16-le") + tet.encode("utf-16-le"))
    write("cr_only.obj", tet, newline="\r")
    rng = random.Random(11)
    write("random.obj", bytes(rng.randrange(256) for _ in range(600)))
    stl = ["SOLID TET"]
    for a, b, c in TET_F:
        stl += ["  FACET NORMAL 0 0 0", "    OUTER LOOP"]
        stl += [f"      VERTEX {TET_V[i][0]} {TET_V[i][1]} {TET_V[i][2]}" for i in (a, b, c)]
        stl += ["    ENDLOOP", "  ENDFACET"]
    stl.append("ENDSOLID TET")
    write("upper_solid.stl", "\n".join(stl) + "\n")


if __name__ == "__main__":
    main()
