"""Stage kernels: an engine's numba kernels compiled once, before its simulation and trace jobs.

inputs: code (the engine's code stamp); outputs: done (one line: the variants compiled or loaded, and the time);
params: engine.
"""
import time

from incline import engines, output
from incline.stages._job import stage


@stage
def run(inputs, outputs, params, log):
    start = time.perf_counter()
    variants = engines.warm_up(params["engine"])
    seconds = time.perf_counter() - start
    log.info("%s kernels ready in %.1f s: %s", params["engine"], seconds, ", ".join(variants))
    output.write_text(outputs["done"], f"{params['engine']}: {', '.join(variants)} ready in {seconds:.1f} s\n")
