#!/usr/bin/env python3
"""A grasp's controls from sinew fed open-loop into MyoSuite's own MyoDM environment for the
clip (issue 27's cross-check): the arm's position actuators (A_ARTx..A_ARRz) given the
environment's own reference root at the end of each step, every muscle the excitation sinew's
table has for it that frame (simulate --muscle-model native --activations-out; a muscle the
table lacks at 0), no sinew in the loop. Prints a line for sinew's table ("sinew: ...") and
one for zero excitations beside it ("zero: ..."): the steps the episode survived (MyoDM ends
it when the object is 25 cm from its reference, or the wrist 25 cm from the object), the
object's position error (mm, RMS and max over the steps run), the share of the steps within
2 cm, and whether it was held as simulate's report says it (never dropped, within 2 cm on 80%
of the frames).

    grasp_in_myosuite.py CLIP EXCITATIONS.sto      e.g. phone_lift phone_lift.native.sto
    grasp_in_myosuite.py --clips CLIP...           those of the clips that have an environment

The environment is the one MyoSuite registers for the clip's motion (MyoHand_CLIP.npz: 90 of
the 95 clips have one).

The figures are for the notes: MyoSuite's model (its masses, damping, soft limits, skin
contacts, MuJoCo 3.6) is not the rig sinew replayed, so they measure how far sinew's controls
carry over. Exit status 0; 77 where the package myosuite is missing (ctest's skip); 2 on bad
input (a clip without an environment, a table whose muscle MyoSuite lacks or whose frames are
not the environment's, 0.02 s apart).
"""

import contextlib
import math
import sys

from sto_table import read_table


def episode(env, mujoco, excitations):
    """Runs one episode from the reference's first frame; excitations[k] is the ctrl of every
    actuator (the arm's overwritten) for step k, or None for all muscles at 0. Returns the
    steps run, the reference's step count, and the object's error per step (m)."""
    import numpy as np

    env.reset()
    u = env.unwrapped
    m = u.mj_model
    arm = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "A_" + name)
           for name in ("ARTx", "ARTy", "ARTz", "ARRx", "ARRy", "ARRz")]
    steps = u.ref.horizon - 1
    errors = []
    for k in range(steps):
        ctrl = np.zeros(m.nu) if excitations is None else np.array(excitations[k])
        root = u.ref.get_reference((k + 1) * u.dt).robot
        for i, a in enumerate(arm):
            ctrl[a] = root[i]
        _, _, terminated, _, _ = env.step(ctrl)
        errors.append(float(np.linalg.norm(u.obs_dict["obj_com_err"])))
        if terminated:
            break
    return len(errors), steps, errors


def summary(name, run):
    ran, steps, errors = run
    rms = math.sqrt(sum(e * e for e in errors) / len(errors))
    within = sum(e <= 0.02 for e in errors) / steps
    held = ran == steps and max(errors) < 0.25 and within >= 0.8
    return (f"{name}: {ran}/{steps} steps, object {1000 * rms:.1f} mm RMS, "
            f"{1000 * max(errors):.1f} mm max, within 2 cm {within:.2f}, held {int(held)}")


def main():
    listing = len(sys.argv) > 1 and sys.argv[1] == "--clips"
    if len(sys.argv) != 3 and not listing:
        print("usage: grasp_in_myosuite.py CLIP EXCITATIONS.sto | --clips CLIP...", file=sys.stderr)
        return 2
    try:
        with contextlib.redirect_stdout(sys.stderr):  # MyoSuite's banner
            import mujoco
            from myosuite.envs.myo import myodm
            from myosuite.utils import gym
    except ImportError:
        print("grasp_in_myosuite: skipped: no Python package myosuite (pip install myosuite==2.12.2)",
              file=sys.stderr)
        return 77
    environments = {spec.motion: spec.name for spec in myodm.MyoHand_task_spec}
    if listing:
        print(" ".join(c for c in sys.argv[2:] if f"MyoHand_{c}.npz" in environments))
        return 0
    clip, table = sys.argv[1], sys.argv[2]
    names = [environments[f"MyoHand_{clip}.npz"]] if f"MyoHand_{clip}.npz" in environments else []
    if not names:
        print(f"grasp_in_myosuite: {clip}: MyoSuite has no MyoDM environment for this clip",
              file=sys.stderr)
        return 2
    env_name = names[0]
    with contextlib.redirect_stdout(sys.stderr):
        env = gym.make(env_name, normalize_act=False)  # the actions are the actuators' ctrl
    m = env.unwrapped.mj_model
    try:
        muscles, times, rows = read_table(table)
    except (OSError, ValueError) as error:  # no such file, no endheader, a word for a number
        print(f"grasp_in_myosuite: {table}: not a readable .sto table ({error})", file=sys.stderr)
        return 2
    actuators = []
    for name in muscles:
        name = name[: -len(".activation")] if name.endswith(".activation") else name
        a = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, name)
        if a < 0:
            print(f"grasp_in_myosuite: {table}: muscle {name} is not an actuator of {env_name}",
                  file=sys.stderr)
            return 2
        actuators.append(a)
    steps = env.unwrapped.ref.horizon - 1
    dt = env.unwrapped.dt
    if len(times) < steps or any(abs(t - k * dt) > 1e-9 for k, t in enumerate(times)):
        print(f"grasp_in_myosuite: {table}: its frames are not {env_name}'s ({steps + 1} at {dt} s)",
              file=sys.stderr)
        return 2
    controls = []
    for k in range(steps):
        ctrl = [0.0] * m.nu
        for c, a in enumerate(actuators):
            ctrl[a] = rows[k][c]
        controls.append(ctrl)
    missing = m.na - len(actuators)
    print(f"grasp_in_myosuite: MyoSuite {env_name}, mujoco {mujoco.__version__}, "
          f"{len(actuators)} muscles from {table.split('/')[-1]}"
          + (f", {missing} others at 0" if missing else ""))
    print(summary("sinew", episode(env, mujoco, controls)))
    print(summary("zero", episode(env, mujoco, None)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
