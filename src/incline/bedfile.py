"""The bed stage: a config entry (paper units) to a bed file (SI).

Public: arguments, build_to_file.
"""
import logging
import time

from incline import beds, provenance


def arguments(settings):
    """beds.generate's keyword arguments, in SI, from a config `beds.<name>` entry."""
    return dict(length=settings["length_cm"] / 100, width=settings["width_cm"] / 100,
                r_min=settings["r_min_mm"] / 1000, r_max=settings["r_max_mm"] / 1000,
                fraction=settings["fraction"], seed=settings["seed"],
                height_jitter=settings.get("height_jitter_mm", 0.0) / 1000,
                second_layer_fraction=settings.get("second_layer_fraction", 0.0))


def build_to_file(settings, name, out_path, log_path):
    """Generate the bed `name` and write it atomically, with provenance."""
    logging.basicConfig(filename=log_path, filemode="w", level=logging.INFO, format="%(asctime)s %(message)s")
    start = time.monotonic()
    bed = beds.generate(**arguments(settings))
    bed.attrs.update(provenance.attrs(settings, name=name))
    beds.save(bed, out_path)
    logging.info("bed %s: %d grains, fraction %.4f, %.1f s", name, bed.sizes["grain"],
                 bed.attrs["fraction"], time.monotonic() - start)
