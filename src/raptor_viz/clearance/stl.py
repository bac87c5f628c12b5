"""Reads and writes STL triangle meshes (binary, and ASCII for reading): the visual meshes
we generate, a manufacturer's exports, and the convex hulls we derive from them.

Triangles are (M, 3, 3) float arrays in the file's own frame and unit. Written files are
binary little-endian float32, with a fixed header and no timestamp, so that the same
triangles always give the same bytes.
"""
import re

import numpy as np

RECORD = np.dtype([("normal", "<f4", (3,)), ("vertices", "<f4", (3, 3)), ("attribute", "<u2")])
HEADER_SIZE = 80


class StlError(ValueError):
    """A file that is not a readable STL; its text names the file."""


def _binary_records(data):
    """The records of binary STL bytes, or None when the size does not match the count."""
    if len(data) >= HEADER_SIZE + 4:
        (count,) = np.frombuffer(data, "<u4", count=1, offset=HEADER_SIZE)
        if len(data) == HEADER_SIZE + 4 + RECORD.itemsize * int(count):
            return np.frombuffer(data, RECORD, count=int(count), offset=HEADER_SIZE + 4)
    return None


def read_binary(path):
    """(normals (M, 3), triangles (M, 3, 3)) float64 of a binary STL file, as stored: for
    checking what a generator wrote (test/dev/test_meshes.py). StlError for anything else,
    an ASCII STL included."""
    with open(path, "rb") as stream:
        records = _binary_records(stream.read())
    if records is None:
        raise StlError("%s: not a binary STL (size does not match its triangle count)" % path)
    return records["normal"].astype(float), records["vertices"].astype(float)


def read(path):
    """The triangles of a binary or ASCII STL file, (M, 3, 3) float64."""
    with open(path, "rb") as stream:
        data = stream.read()
    records = _binary_records(data)
    if records is not None:
        return records["vertices"].astype(float)
    # ASCII: "solid ... facet normal ... outer loop vertex x y z (x3) endloop endfacet"
    if data.lstrip()[:5].lower() == b"solid":
        numbers = re.findall(rb"vertex\s+(\S+)\s+(\S+)\s+(\S+)", data)
        try:
            vertices = np.array(numbers, dtype=float)
        except ValueError:
            raise StlError("%s: an ASCII STL vertex is not a number" % path)
        if len(vertices) and len(vertices) % 3 == 0:
            return vertices.reshape(-1, 3, 3)
    raise StlError("%s: not a binary STL (size does not match its triangle count) nor an "
                   "ASCII one" % path)


def to_bytes(triangles, header):
    """The binary STL of (M, 3, 3) triangles; normals from the float32 corners."""
    corners = (np.asarray(triangles, dtype=float) + 0.0).astype("<f4")
    wide = corners.astype(np.float64)
    normals = np.cross(wide[:, 1] - wide[:, 0], wide[:, 2] - wide[:, 0])
    length = np.sqrt(np.sum(normals ** 2, axis=1))
    length[length == 0.0] = 1.0
    records = np.zeros(len(corners), dtype=RECORD)
    records["normal"] = (normals / length[:, None] + 0.0).astype("<f4")
    records["vertices"] = corners
    # A binary header must not start with "solid", or readers take the file for ASCII.
    text = header.encode("ascii")[:HEADER_SIZE].ljust(HEADER_SIZE, b" ")
    if text.lower().startswith(b"solid"):
        raise ValueError("an STL header must not start with 'solid'")
    return text + np.uint32(len(records)).astype("<u4").tobytes() + records.tobytes()
