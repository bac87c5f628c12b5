"""Forward kinematics throughput: configurations/s of base_link -> tool0.

  kinematics.forward        the D-H model, vectorised with numpy over a batch
  forward_loop              the same, one configuration per call (Kinematics.m's way)
  PyKDL                     ChainFkSolverPos_recursive on a KDL chain built here from
                            the URDF, the way kdl_parser (and so robot_state_publisher)
                            builds it: per joint, a Segment whose Joint turns about the
                            joint's axis expressed in the parent frame, through the
                            joint's origin, and whose tip frame is the joint's origin
The inputs are random configurations within the URDF's limits; the slow ones get the
first few thousand of them. All three must agree: the largest position difference to
the vectorised D-H model is reported (it must stay below 1e-9 m), and the largest
rotation difference (rad).
"""
import subprocess
import time

import numpy as np
import PyKDL

from raptor_viz.model import kinematics, transforms, urdf_model

import common

TOLERANCE_M = 1e-9


def urdf_text():
    return subprocess.run(["xacro", "%s/urdf/raptor.urdf.xacro" % common.TOP],
                          check=True, stdout=subprocess.PIPE, text=True).stdout


def rpy_rotation(rpy):
    return PyKDL.Rotation.RPY(*[float(v) for v in rpy])


def kdl_chain(model, tip="tool0"):
    """KDL chain from the URDF's root to tip, as kdl_parser makes it."""
    chain = PyKDL.Chain()
    for joint in model.chain(tip):
        origin = PyKDL.Frame(rpy_rotation(joint.rpy), PyKDL.Vector(*joint.xyz))
        if joint.type in ("revolute", "continuous"):
            axis = origin.M * PyKDL.Vector(*(joint.axis / np.linalg.norm(joint.axis)))
            kdl_joint = PyKDL.Joint(joint.name, origin.p, axis, PyKDL.Joint.RotAxis)
        elif joint.type == "fixed":
            kdl_joint = PyKDL.Joint(joint.name, PyKDL.Joint.Fixed)
        else:
            raise ValueError("joint %s: %s is not on the arm's chain" % (joint.name,
                                                                         joint.type))
        chain.addSegment(PyKDL.Segment(joint.child, kdl_joint, origin))
    return chain


def kdl_forward(solver, rows):
    out = np.empty((len(rows), 4, 4))
    q = PyKDL.JntArray(6)
    frame = PyKDL.Frame()
    for n, row in enumerate(rows):
        for i in range(6):
            q[i] = row[i]
        solver.JntToCart(q, frame)
        for r in range(3):
            for c in range(3):
                out[n, r, c] = frame.M[r, c]
            out[n, r, 3] = frame.p[r]
        out[n, 3] = (0.0, 0.0, 0.0, 1.0)
    return out


def forward_loop(q_rows, table):
    """One configuration at a time, the way Kinematics.m does it: the baseline."""
    return [kinematics.forward(np.asarray(row, dtype=float), table) for row in q_rows]


def run(batch=100000, slow=3000, repeats=3):
    started = time.monotonic()
    model = urdf_model.UrdfModel(urdf_text())
    table = kinematics.load_dh_table()
    lower = [model.joints[n].lower for n in kinematics.ARM_JOINTS]
    upper = [model.joints[n].upper for n in kinematics.ARM_JOINTS]
    q = np.random.default_rng(20140601).uniform(lower, upper, size=(batch, 6))
    chain = kdl_chain(model)
    if chain.getNrOfJoints() != 6:
        raise AssertionError("KDL chain has %d joints" % chain.getNrOfJoints())
    solver = PyKDL.ChainFkSolverPos_recursive(chain)

    vectorised = kinematics.forward(q, table)
    looped = np.array(forward_loop(q[:slow], table))
    kdl = kdl_forward(solver, q[:slow])

    def worst(a, b):
        position = float(np.max(np.linalg.norm(a[:, :3, 3] - b[:, :3, 3], axis=-1)))
        rotation = float(np.max(transforms.rotation_error(a[:, :3, :3], b[:, :3, :3])))
        return position, rotation

    loop_dp, loop_dr = worst(looped, vectorised[:slow])
    kdl_dp, kdl_dr = worst(kdl, vectorised[:slow])
    if max(loop_dp, kdl_dp) >= TOLERANCE_M:
        raise AssertionError("FK disagreement: loop %.3g m, KDL %.3g m" % (loop_dp, kdl_dp))

    rates = {
        "dh_vectorised": common.best_rate(lambda: kinematics.forward(q, table), batch,
                                          repeats),
        "dh_loop": common.best_rate(lambda: forward_loop(q[:slow], table), slow,
                                    repeats),
        "pykdl_recursive": common.best_rate(
            lambda: kdl_forward(solver, q[:slow]), slow, repeats),
    }
    # The KDL solver alone, without filling JntArrays or copying Frames into numpy.
    frame = PyKDL.Frame()
    arrays = []
    for row in q[:slow]:
        a = PyKDL.JntArray(6)
        for i in range(6):
            a[i] = row[i]
        arrays.append(a)

    def solver_only():
        for a in arrays:
            solver.JntToCart(a, frame)
    rates["pykdl_solver_call_only"] = common.best_rate(solver_only, slow, repeats)

    result = {
        "batch": batch, "slow_inputs": slow,
        "configurations_per_s": rates,
        "max_position_difference_m": {"dh_loop_vs_vectorised": loop_dp,
                                      "pykdl_vs_dh": kdl_dp},
        "max_rotation_difference_rad": {"dh_loop_vs_vectorised": loop_dr,
                                        "pykdl_vs_dh": kdl_dr},
        "tolerance_m": TOLERANCE_M,
        "run_s": time.monotonic() - started,
    }
    common.log("fk: vectorised %.0f/s, loop %.0f/s, PyKDL %.0f/s (solver call alone %.0f/s); "
               "PyKDL vs D-H %.2g m, %.2g rad" % (
                   rates["dh_vectorised"], rates["dh_loop"], rates["pykdl_recursive"],
                   rates["pykdl_solver_call_only"], kdl_dp, kdl_dr))
    return result


if __name__ == "__main__":
    import json
    print(json.dumps(run(20000, 1000), indent=1))
