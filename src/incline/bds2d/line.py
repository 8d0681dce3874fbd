"""The random line of fixed disks the moving disk runs on, and the per-ball seeds that draw it.

Public: Line, RegularLine, ball_seeds. The numba generator (_grow_line, _realise) is shared with the
kernel, which grows each ball's line lazily ahead of the ball.

Radii are uniform in [r_min, r_max]. The line is drawn in blocks of BLOCK grains; in each block the gaps
(one before each grain) are exponential variates rescaled so that the block's coverage (sum of
diameters / length) is exactly `fraction`: uniform random spacings, the least structured choice.
The generator is splitmix64, so a ball's line depends on its seed words only.
"""
import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from .params import is_real, need

BLOCK = 32          # grains per block; each block's coverage is exactly the line's fraction


@dataclass(frozen=True)
class Line:
    """A random line of fixed disks: radii uniform in [r_min, r_max] (m), coverage `fraction`,
    escape at x = length (m)."""
    r_min: float = 0.20e-3
    r_max: float = 0.25e-3
    fraction: float = 0.80
    length: float = 0.5

    def __post_init__(self):
        for f in ("r_min", "r_max", "fraction", "length"):
            need(is_real(getattr(self, f)), "Line", f, getattr(self, f), "must be a finite number")
        need(self.r_min > 0.0, "Line", "r_min", self.r_min, "must be > 0")
        need(self.r_max >= self.r_min, "Line", "r_max", self.r_max, "must be >= r_min")
        need(0.0 < self.fraction < 1.0, "Line", "fraction", self.fraction, "must lie in (0, 1)")
        need(self.length > 0.0, "Line", "length", self.length, "must be > 0")

    def realise(self, seed, length=None, ball=0):
        """Grain centres x and radii r (m) of a line, up to `length` (default: the line's).

        seed: int, SeedSequence or Generator; with ball=i it is the line of run_batch's ball i
        (line_per_ball mode) for that seed."""
        if isinstance(seed, np.random.Generator):
            s = np.uint64(seed.integers(0, 2**63))
        else:
            s = ball_seeds(seed, int(ball) + 1, self.length, shared=False)[0][int(ball)]
        x, r, _ = _realise(s, float(self.r_min), float(self.r_max),
                           float(self.fraction), float(self.length if length is None else length))
        return x, r


@dataclass(frozen=True)
class RegularLine:
    """Equal disks of radius r (m) with equal gaps `gap` (m) between them; escape at x = length."""
    r: float = 0.25e-3
    gap: float = 0.1e-3
    length: float = 0.05

    def __post_init__(self):
        for f in ("r", "gap", "length"):
            need(is_real(getattr(self, f)), "RegularLine", f, getattr(self, f), "must be a finite number")
        need(self.r > 0.0, "RegularLine", "r", self.r, "must be > 0")
        need(self.gap >= 0.0, "RegularLine", "gap", self.gap, "must be >= 0")
        need(self.length > 0.0, "RegularLine", "length", self.length, "must be > 0")

    @property
    def r_min(self):
        return self.r

    @property
    def r_max(self):
        return self.r

    @property
    def fraction(self):
        return 2.0 * self.r / (2.0 * self.r + self.gap)

    def realise(self, seed=None, length=None):
        pitch = 2.0 * self.r + self.gap
        end = (self.length if length is None else length) + 0.1
        k = np.arange(int(math.ceil(end / pitch)) + 1)
        return self.gap + self.r + k * pitch, np.full(k.size, self.r)


def _seed_sequence(seed):
    if isinstance(seed, np.random.SeedSequence):
        return seed
    if isinstance(seed, (int, np.integer)) and not isinstance(seed, bool) and seed >= 0:
        return np.random.SeedSequence(int(seed))
    raise ValueError(f"bds2d: seed={seed!r} must be an int >= 0 or a numpy.random.SeedSequence")


def ball_seeds(seed, n_balls, length, shared):
    """Per ball: the line generator's seed and the start offset along the line (m).

    Ball i's words are a splitmix64 hash of (the batch's SeedSequence state, i): they depend on the
    ball's index only, never on chunking or threads. shared: one line for the batch (its seed is the
    batch's second word), each ball starting at a random offset in [0, length); otherwise offsets are 0.
    """
    words = _seed_sequence(seed).generate_state(2, np.uint64)
    return _ball_seeds(np.uint64(words[0]), np.uint64(words[1]), int(n_balls), bool(shared), float(length))


@njit(cache=True)
def _splitmix(state):
    state = (state + np.uint64(0x9E3779B97F4A7C15))
    z = state
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    z = z ^ (z >> np.uint64(31))
    return state, z


@njit(cache=True)
def _uniform(state):
    state, z = _splitmix(state)
    # 53 random bits in (0, 1): never 0, so log() is safe
    return state, (np.float64(z >> np.uint64(11)) + 0.5) * (1.0 / 9007199254740992.0)


@njit(cache=True)
def _grow_line(gx, gr, n, state, x_end, r_min, r_max, fraction, x_until):
    """Append blocks of BLOCK grains until the line's end passes x_until.

    Returns the (possibly reallocated) arrays, the count, the generator state and the line's end.
    """
    rr = np.empty(BLOCK)
    ee = np.empty(BLOCK)
    while x_end < x_until:
        if n + BLOCK > gx.size:
            cap = 2 * gx.size + BLOCK
            nx = np.empty(cap)
            nr = np.empty(cap)
            for k in range(n):    # not nx[:n] = gx[:n]: a slice assignment compiles numba's shape check, 3 s
                nx[k] = gx[k]
                nr[k] = gr[k]
            gx, gr = nx, nr
        s = 0.0
        se = 0.0
        for i in range(BLOCK):
            state, u = _uniform(state)
            rr[i] = r_min + (r_max - r_min) * u
            s += 2.0 * rr[i]
            state, u = _uniform(state)
            ee[i] = -math.log(u)
            se += ee[i]
        free = s * (1.0 - fraction) / fraction
        x = x_end
        for i in range(BLOCK):
            x += free * ee[i] / se + rr[i]
            gx[n] = x
            gr[n] = rr[i]
            n += 1
            x += rr[i]
        x_end = x
    return gx, gr, n, state, x_end


@njit(cache=True)
def _ball_seeds(base, line_word, n, shared, length):
    """Per-ball line seeds and start offsets from the batch's two state words (a hash of the index)."""
    seeds = np.empty(n, dtype=np.uint64)
    offsets = np.zeros(n)
    for i in range(n):
        _, h = _splitmix(base ^ (np.uint64(i) * np.uint64(0xD1B54A32D192ED03)))
        _, w = _splitmix(h)
        if shared:
            seeds[i] = line_word
            _, u = _uniform(w)
            offsets[i] = u * length
        else:
            seeds[i] = w
    return seeds, offsets


@njit(cache=True)
def _realise(seed, r_min, r_max, fraction, length):
    gx = np.empty(256)
    gr = np.empty(256)
    gx, gr, n, state, x_end = _grow_line(gx, gr, np.int64(0), np.uint64(seed), 0.0, r_min, r_max, fraction, length)
    return gx[:n].copy(), gr[:n].copy(), x_end
