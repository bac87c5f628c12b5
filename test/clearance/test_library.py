"""The collision library: coal, else hpp-fcl 2.4 (module hppfcl, coal's name before 3.0,
what Noetic's Python 3.8 has), chosen in one place (clearance/coal_shapes.py); without
either, one line that names both. Each case in a process of its own, as the choice is
made at import."""
import subprocess
import sys

import pytest

#: coal blocked, as when it is not installed; hppfcl the real one where it is installed
#: (the Noetic check's venv), else hpp-fcl 2.4 under its own names made of coal's objects:
#: coal's two renamed types under their 2.4 names, coal's own names (StdVec_Vec3s,
#: Transform3s) left out.
WITHOUT_COAL = """
import sys, types
try:
    import hppfcl
except ImportError:
    import coal
    hppfcl = types.ModuleType("hppfcl")
    for name in ("StdVec_Triangle", "Triangle", "Convex", "Box", "Cylinder", "Halfspace",
                 "DistanceRequest", "DistanceResult", "distance", "BVHModelOBBRSS"):
        setattr(hppfcl, name, getattr(coal, name))
    hppfcl.StdVec_Vec3f = coal.StdVec_Vec3s
    hppfcl.Transform3f = coal.Transform3s
    sys.modules["hppfcl"] = hppfcl
sys.modules["coal"] = None
"""


def importable(name):
    try:
        __import__(name)
    except ImportError:
        return False
    return True


def run(code):
    result = subprocess.run([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, universal_newlines=True, timeout=120)
    return result


def test_without_coal_hppfcl_is_used_under_its_own_names():
    if not (importable("hppfcl") or importable("coal")):
        pytest.skip("neither coal nor hppfcl is installed")
    result = run(WITHOUT_COAL + """
import numpy as np
from raptor_viz.clearance import coal_shapes
print(coal_shapes.LIBRARY, coal_shapes.fcl.__name__)
corners = np.array([[x, y, z] for x in (-.5, .5) for y in (-.5, .5) for z in (-.5, .5)])
from raptor_viz.clearance import hulls
cube = hulls.convex_hull(corners)
convex = coal_shapes.convex(cube.vertices, cube.faces)
moved = np.eye(4)
moved[0, 3] = 1.3
d, p, q = coal_shapes.DistanceQuery()(convex, coal_shapes.IDENTITY, convex,
                                      coal_shapes.pose(moved))
print("%.9f" % d)
""")
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["hppfcl", "hppfcl", "0.300000000"]


def test_without_either_the_error_is_one_line_naming_both():
    result = run("""
import sys
sys.modules["coal"] = None
sys.modules["hppfcl"] = None
try:
    from raptor_viz.clearance import coal_shapes
except ImportError as error:
    print(error)
""")
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert len(lines) == 1, lines
    assert lines[0].startswith("raptor_viz.clearance needs the PyPI package coal (3.0.3), or "
                               "hpp-fcl 2.4 under Python 3.8")
    assert lines[0].endswith("(import of coal halted; None in sys.modules)")


def test_the_engine_imports_the_library_in_one_place():
    """Only coal_shapes.py imports coal or hppfcl: the choice is made once."""
    import ast
    import glob
    import os
    from raptor_viz import clearance
    folder = os.path.dirname(clearance.__file__)
    importers = []
    for path in sorted(glob.glob(os.path.join(folder, "*.py"))):
        tree = ast.parse(open(path, encoding="utf-8").read(), path)
        names = [alias.name for node in ast.walk(tree) if isinstance(node, ast.Import)
                 for alias in node.names]
        names += [node.module for node in ast.walk(tree)
                  if isinstance(node, ast.ImportFrom) and node.module]
        if {"coal", "hppfcl"} & {name.split(".")[0] for name in names}:
            importers.append(os.path.basename(path))
    assert importers == ["coal_shapes.py"]
