"""Batch seeds depend only on the global seed and the batch's key, never on the process."""
import subprocess
import sys

import numpy as np

from incline.seeds import batch_seed

KEY = (19980501, "dem3d", "sand", "2", "3.5", "0.2", 0)


def first_draws(seed_sequence, n=4):
    return np.random.default_rng(seed_sequence).random(n)


def test_seed_is_stable_across_processes():
    """A fresh interpreter (with a different PYTHONHASHSEED) draws the same numbers."""
    code = ("from incline.seeds import batch_seed; import numpy as np;"
            f"print(repr(np.random.default_rng(batch_seed(*{KEY!r})).random(4).tolist()))")
    for hash_seed in ("0", "12345"):
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                             env={"PYTHONHASHSEED": hash_seed, "PATH": ""}).stdout
        assert eval(out) == first_draws(batch_seed(*KEY)).tolist()


def test_distinct_keys_give_distinct_streams():
    """Changing any one part of the key (or the global seed) changes the stream."""
    variants = [KEY]
    for i, other in enumerate((1, "bds2d", "md", "3", "4", "0.3", 1)):
        key = list(KEY)
        key[i] = other
        variants.append(tuple(key))
    draws = {tuple(first_draws(batch_seed(*key))) for key in variants}
    assert len(draws) == len(variants)


def test_numeric_and_text_forms_of_a_point_agree():
    """A point given as 2 (int), 2.0 (float) or '2' (path text) is one point, one stream."""
    assert (first_draws(batch_seed(1, "dem3d", "sand", 2, 3.5, 0.2, 0))
            == first_draws(batch_seed(1, "dem3d", "sand", "2", "3.5", "0.2", 0))).all()
    assert (first_draws(batch_seed(1, "dem3d", "sand", 2.0, 3.5, 0.2, 0))
            == first_draws(batch_seed(1, "dem3d", "sand", 2, 3.5, 0.2, 0))).all()
