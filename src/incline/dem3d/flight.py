"""Flights jumped whole: with no contact the acceleration is gravity and velocity Verlet is exact, so
a flight is advanced along its parabola in one jump of a whole number of steps, as long as no contact
is possible (grid.surface_gap bounds the distance to every partner). The trajectory is the one
stepping would give (up to rounding) and the time stays on the grid t = n dt; samples that fall
inside a jump are read off the parabola, so a trace follows the same trajectory as a batch.
"""
import math

from numba import njit

from incline.dem3d import events as ev
from incline.dem3d.grid import surface_gap
from incline.dem3d.layout import ERR_NONE, NEVER


@njit(cache=True)
def whole_steps(t, dt):
    """Whole steps of dt in a time t, NEVER where t is beyond any run."""
    if t > 1e18 * dt:
        return NEVER
    return int(math.floor(t / dt))


@njit(cache=True)
def flight_steps(speed, gnorm, gap, dt):
    """Whole steps the ball can fly before its surface can have moved by gap."""
    if gap <= 0.0:
        return 0    # touching: no step is free of contact (and 0/0 at rest)
    if gnorm > 0.0:
        t = 2.0 * gap / (speed + math.sqrt(speed * speed + 2.0 * gnorm * gap))
    elif speed > 0.0:
        t = gap / speed
    else:
        return NEVER
    return whole_steps(t, dt)


@njit(cache=True)
def steps_to_plane(pz, vz, gz, level, dt):
    """Whole steps before the centre's height falls to level (exact parabola), or 0 if it is there."""
    h = pz - level
    if h <= 0.0:
        return 0
    # solve h + vz t + gz t^2 / 2 = 0 for the first t > 0
    if gz < 0.0:
        disc = vz * vz - 2.0 * gz * h
        t = (vz + math.sqrt(disc)) / (-gz)
    elif vz < 0.0:
        if gz == 0.0:
            t = h / (-vz)
        else:
            disc = vz * vz - 2.0 * gz * h
            if disc < 0.0:
                return NEVER
            t = 2.0 * h / (-vz + math.sqrt(disc))
    else:
        return NEVER
    return whole_steps(t, dt)


@njit(cache=True)
def jump_length(px, py, pz, vx, vy, vz, bx, by, bz, s, gnorm, nl, lx, ly, lz, lr, steps_left):
    """Steps of the exact parabola that can be jumped with no contact possible (< 2: step instead)."""
    gap = surface_gap(px, py, pz, bx, by, bz, s, nl, lx, ly, lz, lr)
    nj = flight_steps(math.sqrt(vx * vx + vy * vy + vz * vz), gnorm, gap, s.dt)
    # above the highest grain top nothing can be touched until the centre falls to top + R
    to_top = steps_to_plane(pz, vz, s.gz, s.top + s.R, s.dt)
    if to_top > nj:
        nj = to_top
    return min(nj - 1, steps_left)


@njit(cache=True)
def sample_flight(samples, n_s, next_sample, every, step, nj, s, px, py, pz, vx, vy, vz, wx, wy, wz):
    """Samples inside a jump, read off the parabola; returns (n_s, next_sample). The jump itself does
    not depend on them, so a trace follows the same trajectory as a batch."""
    while every > 0 and n_s < samples.shape[0] and next_sample <= step + nj:
        tau = (next_sample - step) * s.dt
        ev.record(samples, n_s, next_sample * s.dt,
                  (px + vx * tau + 0.5 * s.gx * tau * tau, py + vy * tau + 0.5 * s.gy * tau * tau,
                   pz + vz * tau + 0.5 * s.gz * tau * tau),
                  (vx + s.gx * tau, vy + s.gy * tau, vz + s.gz * tau, wx, wy, wz))
        n_s += 1
        next_sample += every
    return n_s, next_sample


@njit(cache=True, inline="always")
def parabola(px, py, pz, vx, vy, vz, gx, gy, gz, tj):
    """The centre and velocity after flying tj under gravity alone."""
    return (px + (vx * tj + 0.5 * gx * tj * tj), py + (vy * tj + 0.5 * gy * tj * tj),
            pz + (vz * tj + 0.5 * gz * tj * tj), vx + gx * tj, vy + gy * tj, vz + gz * tj)


@njit(cache=True)
def fly(s, gnorm, every, step, pos, vel, at, nl, lx, ly, lz, lr, tally, rows, rest, samples):
    """A step without contact: the flight jumped whole along its parabola if no contact is possible for
    two steps or more (samples inside it read off the parabola), else nothing done. Not inlined: it runs
    in free steps only. Returns (jumped, pos, vel, step, tally, rows, rest, status, err)."""
    px, py, pz = pos
    vx, vy, vz, wx, wy, wz = vel
    nj = jump_length(px, py, pz, vx, vy, vz, at[0], at[1], at[2], s, gnorm, nl, lx, ly, lz, lr, s.n_max - step)
    if nj < 2:
        return False, pos, vel, step, tally, rows, rest, -1, ERR_NONE
    n_s, next_sample = sample_flight(samples, rows.samples, rows.next_sample, every, step, nj, s,
                                     px, py, pz, vx, vy, vz, wx, wy, wz)
    px, py, pz, vx, vy, vz = parabola(px, py, pz, vx, vy, vz, s.gx, s.gy, s.gz, nj * s.dt)
    step += nj
    status, err = ev.after_jump(s.stop_rule, px, pz, vx, s.plane_length, step, s.n_max)
    return (True, (px, py, pz), (vx, vy, vz, wx, wy, wz), step, ev.count_jump(tally, nj),
            ev.sampled(rows, n_s, next_sample), 0, status, err)
