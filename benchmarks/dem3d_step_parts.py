"""What the dem3d step's bookkeeping costs, piece by piece: run_ball recompiled with one piece made a no-op.

Run:  python benchmarks/dem3d_step_parts.py [--balls 10] [--rounds 3]

The step's remainder over the reference step (benchmarks/dem3d_speed.py) is bookkeeping spread over a
dozen pieces (docs/kernel.md). This script measures each piece's share on the real motion instead of
guessing it: it builds variants of kernel.run_ball in which one bookkeeping piece is replaced by a piece
that does nothing (the stop rules keep only the timeout; no failure test; no step count or flight log;
no contact event; no static-hold test), compiled afresh from the same source with the module globals
swapped (no cache, nothing on disk changes), and times every variant on the same balls, the variants
interleaved in each round (CPU time, best of --rounds, one thread).

None of those pieces feeds the motion: each ball runs, in every variant, to one step before the step at
which the real kernel stops it (its n_max set per ball), so that every variant integrates the same
trajectory to the bit (the script checks the end states) and the stop rules run their full test on every
step. "as compiled" is the variant with nothing replaced: it checks that recompiling costs nothing.

Cases: persistent contact (benchmarks/dem3d_wave1_ab.py's: 2 mm, 1°, t_c 2e-5 s, no rolling resistance,
a sand-like bed), the default config's physics on sand (rolling resistance, the static hold, t_c 1e-4 s)
at its reference point 2 mm, 3.5°, X_i 0.2 cm, and benchmarks/dem3d_speed.py's one-contact step (rolling on
the base, no stop rule). Then, in the same process, the reference step's floors for persistent contact:
one contact on the base, one on a grain (a square root and a division more on the step's dependency
chain), and one on a grain with three more grains listed.
"""
import argparse
import math
import os
import sys
import time
import types
from dataclasses import replace
from pathlib import Path

import numba
import numpy as np
import yaml
from numba import njit

from incline import beds, dem3d, engines, launch, provenance
from incline import config as grid
from incline.dem3d import api, events, kernel, layout, phases, step

sys.path.insert(0, str(Path(__file__).parent))
import dem3d_speed  # noqa: E402  (the reference step and the pocket, from the benchmark beside this one)


@njit(inline="always")
def _timeout_only(stop_rule, vx, vy, vz, vstop2, rest, held, mobilised, rest_need, hold_need, px, lplane, step,
                  nmax):
    if step >= nmax:
        return layout.ST_TIMEOUT, rest, held
    return -1, rest, held


@njit(inline="always")
def _no_failure(pos, vel, worst, omax):
    return layout.ERR_NONE


@njit(inline="always")
def _no_count(t, nc):
    return t


@njit(inline="always")
def _no_flight_log(r, f, capacity, had, nc, t, px, flight_min):
    return -1, r, f


@njit(inline="always")
def _no_event(t, r, capacity, pid):
    return -1, t, r


@njit(inline="always")
def _never_held(s, ncx, ncy, ncz, lever, is_new, forces):
    return True


NO_OPS = {   # variant: (events' pieces replaced, step's pieces replaced)
    "as compiled": ({}, {}),
    "no stop rules (timeout only)": ({"stop_rules": _timeout_only}, {}),
    "no failure test": ({"failure": _no_failure}, {}),
    "no step count, no flight log": ({"count_step": _no_count, "flight_log": _no_flight_log}, {}),
    "no contact event": ({"contact_begins": _no_event}, {}),
    "no static-hold test": ({}, {"mobilised": _never_held}),
}
NO_OPS["all of these"] = ({k: v for e, _ in NO_OPS.values() for k, v in e.items()},
                          {k: v for _, s in NO_OPS.values() for k, v in s.items()})


def _module(module, pieces):
    clone = types.ModuleType(module.__name__)
    clone.__dict__.update(module.__dict__)
    clone.__dict__.update(pieces)
    return clone


def _recompiled(dispatcher, **modules):
    """dispatcher's function compiled afresh (no cache) with some of the modules it names swapped."""
    f = dispatcher.py_func
    g = dict(f.__globals__)
    g.update(modules)
    return njit(**{k: v for k, v in dispatcher.targetoptions.items() if k in ("inline", "error_model")})(
        types.FunctionType(f.__code__, g, f.__name__, f.__defaults__, f.__closure__))


def variant(event_pieces, step_pieces):
    ev, st = _module(events, event_pieces), _module(step, step_pieces)
    ph = _module(phases, {"contact_forces": _recompiled(phases.contact_forces, ev=ev, st=st)})
    return _recompiled(kernel.run_ball, ev=ev, st=st, ph=ph)


def run_balls(run_ball, s, g, launches, n_max):
    """Every ball to its own n_max; (CPU s, steps, end states)."""
    res = np.zeros(1, dtype=layout.RESULT)
    empty = np.empty((0, 10)), np.empty((0, 3)), np.empty((0, 3))
    steps, ends, t = 0, [], 0.0
    for (p0, v0, w0), n in zip(launches, n_max, strict=True):
        sb = s._replace(n_max=int(n))
        t0 = time.process_time()
        run_ball(p0, v0, w0, sb, g["x"], g["y"], g["z"], g["r"], g["id"], g["start"], *empty, res, 0, None)
        t += time.process_time() - t0
        steps += int(res[0]["steps"])
        ends.append((res[0]["x"], res[0]["y"], res[0]["z"]))
    return t, steps, ends


def case(bed, D, theta, V_i, params, balls):
    """The Setup, grid and launches of a batch, and each ball's n_max: one step before the real kernel
    stops it (trapped or escaped), so that no variant's missing stop rule changes a trajectory."""
    g, s = api.setup(bed, D, theta, params, params.t_max, 0, True)
    ys = np.random.default_rng(1).uniform(0.0, float(bed.attrs["width"]), balls)
    p0, v0, w0 = api._launch_arrays(bed, D, theta, V_i, ys, params)
    launches = list(zip(p0, v0, w0, strict=True))
    res = np.zeros(1, dtype=layout.RESULT)
    n_max = []
    for p, v, w in launches:
        kernel.run_ball(p, v, w, s, g["x"], g["y"], g["z"], g["r"], g["id"], g["start"], np.empty((0, 10)),
                        np.empty((0, 3)), np.empty((0, 3)), res, 0, None)
        n_max.append(int(res[0]["steps"]) - 1)
    return s, g, launches, n_max


def speed_case(bed, theta, start, params, R, t_max=2.0):
    """One of benchmarks/dem3d_speed.py's steps: a ball from start (at rest) for t_max, no stop rule."""
    g, s = api.setup(bed, 2 * R, theta, params, t_max, 0, False)
    return s, g, [(np.array(start), np.zeros(3), np.zeros(3))], [s.n_max]


def floors(params, R, repeat):
    """The reference step (benchmarks/dem3d_speed.py: velocity Verlet and a minimal contact, nothing else)
    with one contact, on the base or on a grain (the ball at rest on top of it, θ 0), and with one grain
    contact and three more grains listed out of reach: the floor of the persistent contact's motion."""
    r, c = 0.225e-3, 0.005
    m = params.density * 4 / 3 * math.pi * R**3
    on_top = (c, c, R + r - m * params.g / dem3d.contact_constants(params, m)[0], 0.0)   # at equilibrium
    one = ([c], [c], [0.0], [r])
    listed = ([c, c + 1.5e-3, c - 1.5e-3, c], [c, c, c, c + 1.5e-3], [0.0] * 4, [r] * 4)

    def floor(theta, grains, start):
        return dem3d_speed.step_floor(params, R, theta, grains, start, repeat)
    return {"one contact, the base (rolling at 0.1 m/s, 2°)": floor(2.0, ([], [], [], []), (0.01, 0.01, R - 1e-9, 0.1)),
            "one contact, a grain (at rest on top of it, 0°)": floor(0.0, one, on_top),
            "one grain contact and three more grains listed": floor(0.0, listed, on_top)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--balls", type=int, default=10)
    ap.add_argument("--rounds", type=int, default=3)
    args = ap.parse_args()
    numba.set_num_threads(1)
    print(f"# dem3d step parts on {provenance.cpu_model()}, numba {numba.__version__}; one thread, CPU time, "
          f"best of {args.rounds}, variants interleaved; load average {os.getloadavg()[0]:.2f} at the start")
    config = yaml.safe_load((Path(__file__).parents[1] / "config" / "config.yaml").read_text())
    configured = replace(engines.params("dem3d", grid.engine_settings(config, "dem3d", "sand")), t_max=20.0)
    cases = {
        "persistent contact (2 mm, 1°, t_c 2e-5 s, no rolling resistance)":
            (beds.generate(0.1, 0.02, 0.20e-3, 0.25e-3, 0.8, 7, height_jitter=0.05e-3), 2e-3, 1.0,
             math.sqrt(10.0 / 7.0 * 9.81 * 0.002 * math.sin(math.radians(1.0))), dem3d.Params(t_c=2e-5)),
        "configured sand physics (2 mm, 3.5°, X_i 0.2 cm)":
            (beds.generate(0.3, 0.02, 0.20e-3, 0.25e-3, 0.8, 1), 2e-3, 3.5, launch.speed_from_runup(0.002, 3.5),
             configured),
    }
    R, pocket = 1e-3, dem3d_speed.pocket_bed()
    speed_steps = {"rolling on the base (dem3d_speed.py's one-contact step)":
                       (beds.make_bed([], [], [], length=10.0, width=0.02), 2.0, [0.01, 0.01, R - 1e-9]),
                   "resting in a pocket (dem3d_speed.py's three-contact step)":
                       (pocket, 1.0, [0.005, 0.005, 0.5e-3 + math.sqrt((R + 0.5e-3) ** 2 - 4 * 0.5e-3**2 / 3)])}
    t0 = time.process_time()
    kernels = {"the cached kernel": kernel.run_ball} | {name: variant(*pieces) for name, pieces in NO_OPS.items()}
    runs = {name: lambda spec=spec: case(*spec, args.balls) for name, spec in cases.items()}
    runs |= {name: lambda spec=spec: speed_case(*spec, dem3d.Params(), R) for name, spec in speed_steps.items()}
    for name, build in runs.items():
        s, g, launches, n_max = build()
        for k in kernels.values():     # compile
            run_balls(k, s, g, launches[:1], [10])
        best, ends = {}, {}
        for _ in range(args.rounds):
            for vname, k in kernels.items():
                t, steps, end = run_balls(k, s, g, launches, n_max)
                best[vname] = min(best.get(vname, math.inf), t / steps * 1e9)
                ends.setdefault(vname, end)
        same = all(ends[v] == ends["as compiled"] for v in ends)
        base = best["as compiled"]
        print(f"\n## {name}: {len(launches)} balls, {steps} steps; end states bit for bit the same in every "
              f"variant: {same}")
        print("| variant | ns/step | saves |\n|---|---|---|")
        for vname, ns in best.items():
            print(f"| {vname} | {ns:.1f} | {base - ns:+.1f} ns ({(base - ns) / base:+.0%}) |")
        if not same:
            raise SystemExit("a variant changed a trajectory: the no-op pieces are not bookkeeping only")
    print("\n## the reference step's floors, persistent contact's numerics (t_c 2e-5 s), same process\n"
          "| reference step | ns/step | contacts per step |\n|---|---|---|")
    for name, (ns, contacts) in floors(dem3d.Params(t_c=2e-5), 1e-3, args.rounds).items():
        print(f"| {name} | {ns:.1f} | {contacts:.2f} |")
    print(f"\n# {time.process_time() - t0:.0f} CPU-s in all (compiles included); load average "
          f"{os.getloadavg()[0]:.2f} at the end")


if __name__ == "__main__":
    main()
