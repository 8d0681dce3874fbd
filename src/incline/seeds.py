"""Stable seeds: one SeedSequence per simulation batch, independent of job order and Python's hash().

A batch's key is (engine, bed, D, θ, X_i, batch) written canonically; its SHA-256 digest becomes the
spawn_key, so the stream depends only on the global seed and the key itself.
"""
import hashlib

import numpy as np


def canonical(value):
    """A number written the same way in every process: shortest round-trip repr, no trailing '.0'."""
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


def stable_key(*parts):
    """A tuple of four 32-bit words from a SHA-256 of the canonical parts."""
    text = "|".join(canonical(p) if isinstance(p, (int, float, np.number)) else str(p) for p in parts)
    digest = hashlib.sha256(text.encode()).digest()
    return tuple(int.from_bytes(digest[i:i + 4], "little") for i in range(0, 16, 4))


def batch_seed(global_seed, engine, bed, D, theta, Xi, batch):
    """The SeedSequence of one batch; D, θ, X_i in the config's units as they appear in paths."""
    return np.random.SeedSequence(int(global_seed), spawn_key=stable_key(engine, bed, D, theta, Xi, batch))
