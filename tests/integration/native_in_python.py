#!/usr/bin/env python3
"""An excitation table sinew wrote (simulate --muscle-model native) driving a MuJoCo model in
the Python bindings of another MuJoCo (pip's `mujoco`), or in MyoSuite's own environment, with
no sinew in the loop; prints the worst joint difference from sinew's replay (degrees).

    native_in_python.py MODEL.xml EXCITATIONS.sto COORDINATES.mot [--no-contacts] [--myosuite ENV]

As tests/tools/drive_mjcf.cpp does in MuJoCo 2.2.2: each actuator's ctrl from the table's
column of its name, held over a frame; the joints named by the coordinates' columns, from the
first row at rest. With --myosuite ENV (e.g. myoHandPoseFixed-v0) the model is the one MyoSuite
builds for that environment (its MyoHand), stepped through its own simulator, and only the
columns it has are compared. The figures are numbers for the notes, not a check: MuJoCo 3 and 4
integrate, solve and wrap with changes of their own. Exit status 0, or 77 where the package is
missing (ctest's skip), 2 on bad input.
"""

import argparse
import math
import sys

from sto_table import read_table


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("model")
    parser.add_argument("excitations")
    parser.add_argument("coordinates")
    parser.add_argument("--no-contacts", action="store_true")
    parser.add_argument("--myosuite")
    args = parser.parse_args()
    try:
        import mujoco
    except ImportError:
        print("native_in_python: skipped: no Python package mujoco")
        return 77
    if args.myosuite:
        try:
            from myosuite.utils import gym
        except ImportError:
            print("native_in_python: skipped: no Python package myosuite")
            return 77
        env = gym.make(args.myosuite)
        env.reset()
        m, d = env.unwrapped.mj_model, env.unwrapped.mj_data  # MyoSuite's own model and data
        where = f"MyoSuite {args.myosuite} ({env.unwrapped.model_path.split('/')[-1]}), mujoco {mujoco.__version__}"
    else:
        m = mujoco.MjModel.from_xml_path(args.model)
        d = mujoco.MjData(m)
        where = f"mujoco {mujoco.__version__}"
    if args.no_contacts:
        m.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    muscles, times, excitation_rows = read_table(args.excitations)
    joints, _, coordinate_rows = read_table(args.coordinates)
    mujoco.mj_resetData(m, d)
    actuators = []
    for name in muscles:
        name = name[: -len(".activation")] if name.endswith(".activation") else name
        actuators.append(mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, name))
    if any(a < 0 for a in actuators) and not args.myosuite:
        print(f"native_in_python: an actuator of {args.excitations} is not in the model", file=sys.stderr)
        return 2
    addresses = []
    for name in joints:
        j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        addresses.append(m.jnt_qposadr[j] if j >= 0 else -1)
    for c, a in enumerate(addresses):
        if a >= 0:
            d.qpos[a] = coordinate_rows[0][c]
    d.qvel[:] = 0
    d.act[:] = 0
    substeps = round((times[1] - times[0]) / m.opt.timestep)
    worst = [0.0] * len(joints)
    for f in range(len(times) - 1):
        for c, a in enumerate(actuators):
            if a >= 0:
                d.ctrl[a] = excitation_rows[f][c]
        for _ in range(substeps):
            mujoco.mj_step(m, d)
        for c, a in enumerate(addresses):
            if a >= 0:
                diff = abs(d.qpos[a] - coordinate_rows[f + 1][c]) * 180 / math.pi
                worst[c] = max(worst[c], diff if math.isfinite(diff) else math.inf)
    compared = [(joints[c], worst[c]) for c in range(len(joints)) if addresses[c] >= 0]
    overall = max(w for _, w in compared)
    print(f"native_in_python: {where}: {len(compared)} joints, {len(times) - 1} frames of {substeps} "
          f"steps: worst {overall:.3g} deg; per joint: "
          + ", ".join(f"{name} {w:.2g}" for name, w in compared))
    return 0


if __name__ == "__main__":
    sys.exit(main())
