"""What an empty numba cache compiles for each engine's warm-up (the `kernels` job), and for how long.

Run:  python benchmarks/kernel_compile.py [dem3d|bds2d ...]
Each engine is warmed up in a fresh process on an empty temporary cache (NUMBA_CACHE_DIR), with numba's
compile events recorded: the wall time of the warm-up, its top-level compiles, and every project
function compiled more than once with the arguments whose types differ between its compiles (a new
type, a literal included, is a new compile of the function and of everything inlined into it).
"""
import os
import subprocess
import sys
import tempfile

CHILD = """
import collections, sys, time
from numba.core import event

stack, done = [], []

class Compiles(event.Listener):
    def on_start(self, e):
        stack.append((e.data["dispatcher"].py_func, [str(a) for a in e.data["args"]], time.perf_counter()))

    def on_end(self, e):
        func, args, start = stack.pop()
        done.append((func, args, time.perf_counter() - start, len(stack)))

event.register("numba:compile", Compiles())
start = time.perf_counter()
from incline import engines
engines.warm_up(sys.argv[1])
print(f"{sys.argv[1]}: warm-up {time.perf_counter() - start:.1f} s")
print("  top level: " + ", ".join(f"{f.__qualname__} {t:.1f} s" for f, a, t, depth in done if depth == 0))
by_function = collections.defaultdict(list)
for func, args, seconds, depth in done:
    if func.__module__.startswith("incline."):
        by_function[func].append((args, seconds))
for func, compiles in by_function.items():
    if len(compiles) > 1:
        differ = [k for k, types in enumerate(zip(*(a for a, s in compiles))) if len(set(types)) > 1]
        print(f"  compiled {len(compiles)} times: {func.__module__}.{func.__qualname__} "
              f"({', '.join(f'{s:.1f}' for a, s in compiles)} s; argument types differ at {differ})")
"""


def main(engines):
    for engine in engines:
        with tempfile.TemporaryDirectory() as cache:
            env = {**os.environ, "NUMBA_CACHE_DIR": cache}
            subprocess.run([sys.executable, "-c", CHILD, engine], env=env, check=True)


if __name__ == "__main__":
    main(sys.argv[1:] or ["dem3d", "bds2d"])
