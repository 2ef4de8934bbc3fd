#!/usr/bin/env python3
"""Writes the binary STL files of tests/data/malformed and tests/data/valid (run from anywhere).

Binary STL: 80-byte header, little-endian uint32 triangle count, then per triangle 12 float32
(normal, three vertices) and a uint16 attribute. Each malformed file has one defect, listed in
EXPECTED.txt beside this script.
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
VALID = os.path.join(HERE, "..", "valid")

TETRA = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
CUBE = [(i & 1, (i >> 1) & 1, (i >> 2) & 1) for i in range(8)]
CUBE_QUADS = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
CUBE_TRIANGLES = [t for q in CUBE_QUADS for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]


def records(points, faces, normal=(0.0, 0.0, 0.0)):
    out = []
    for f in faces:
        values = list(normal) + [c for i in f for c in points[i]]
        out.append(struct.pack("<12fH", *values, 0))
    return out


def stl(recs, header=b"binary STL written by make_binary_stl.py", count=None):
    count = len(recs) if count is None else count
    return header.ljust(80, b" ") + struct.pack("<I", count) + b"".join(recs)


def write(directory, name, data):
    with open(os.path.join(directory, name), "wb") as f:
        f.write(data)


tetra = records(TETRA, TETRA_FACES)
write(HERE, "stl_binary_truncated.stl", stl(tetra[:3], count=4))
write(HERE, "stl_binary_solid_header_truncated.stl", stl(tetra, header=b"solid tetra")[:-7])
write(HERE, "stl_binary_short.stl", b"binary STL without its triangle count".ljust(40, b"\0"))
write(HERE, "stl_binary_extra_bytes.stl", stl(tetra) + b"\0" * 10)
nan_vertex = list(tetra)
nan_vertex[2] = records([(0, 1, 0), (float("nan"), 0, 1), (1, 0, 0)], [(0, 1, 2)])[0]
write(HERE, "stl_binary_nan.stl", stl(nan_vertex))
inf_normal = list(tetra)
inf_normal[0] = records(TETRA, [TETRA_FACES[0]], normal=(float("inf"), 0, 0))[0]
write(HERE, "stl_binary_inf_normal.stl", stl(inf_normal))
write(HERE, "stl_binary_inconsistent.stl", stl(records(TETRA, TETRA_FACES[:3] + [TETRA_FACES[3][::-1]])))
write(HERE, "stl_binary_empty.stl", stl([]))
write(HERE, "stl_binary_open.stl", stl(tetra[:3]))

# Valid: a header beginning with "solid" (a binary file all the same), float coordinates 0.1f.
small = [tuple(0.1 * c for c in p) for p in TETRA]
write(VALID, "tetra_binary.stl", stl(records(small, TETRA_FACES), header=b"solid tetra, binary despite its name"))
write(VALID, "cube_binary.stl", stl(records(CUBE, CUBE_TRIANGLES)))
