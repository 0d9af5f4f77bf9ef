"""Vertices of a binary little-endian PLY (as common/mapio writes it, or `merge` with `views`), for the tests'
and benchmarks' checks: an independent reader, not our C++ one."""

import struct


def read_ply(path, fields=("x", "y", "z")):
    """The named vertex properties of every vertex, as tuples in file order."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    assert header[1] == "format binary_little_endian 1.0", f"{path}: {header[1]}"
    sizes = {"float": "f", "double": "d", "uint": "I", "int": "i", "uchar": "B", "ushort": "H"}
    fmt, names, count = "<", [], 0
    for line in header:
        w = line.split()
        if w[:2] == ["element", "vertex"]:
            count = int(w[2])
        elif w and w[0] == "property":
            fmt += sizes[w[1]]
            names.append(w[2])
    rec = struct.calcsize(fmt)
    assert len(data) - end == count * rec, f"{path}: {len(data) - end} bytes for {count} vertices of {rec}"
    idx = [names.index(n) for n in fields]
    return [tuple(r[i] for i in idx) for r in struct.iter_unpack(fmt, data[end:])]
