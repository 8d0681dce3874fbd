"""The package drops numba's cached kernels when a module holding a kernel changes (numba itself only
watches the kernel's own file, not the helpers it calls in other modules), and a cached kernel whose
files are unreadable (numba would raise UnpicklingError on every call)."""
import logging
import pickle
import subprocess
import sys

from incline._kernel_cache import drop_damaged, drop_stale


def test_an_edited_helper_module_drops_every_cached_kernel(tmp_path):
    package = tmp_path / "pkg"
    (package / "__pycache__").mkdir(parents=True)
    (package / "kernel.py").write_text("from numba import njit\n@njit(cache=True)\ndef f(): return g()\n")
    (package / "helper.py").write_text("from numba import njit\n@njit\ndef g(): return 1\n")
    (package / "figure.py").write_text("def plot(): pass\n")
    cached = package / "__pycache__" / "kernel.f-2.py311.nbi"
    index = pickle.dumps("0.68") + pickle.dumps((b"stamp", {}))     # numba's layout: version, overloads
    cached.write_bytes(index)
    assert drop_stale(package)           # no stamp yet: the cache cannot be trusted
    assert not cached.exists()
    cached.write_bytes(index)
    assert not drop_stale(package)       # unchanged sources: the cache stays
    assert cached.exists()
    (package / "figure.py").write_text("def plot(): return 1\n")
    assert not drop_stale(package)       # a module without kernels does not count
    assert cached.exists()
    (package / "helper.py").write_text("from numba import njit\n@njit\ndef g(): return 2\n")
    assert drop_stale(package)
    assert not cached.exists()


KERNEL = "from numba import njit\n@njit(cache=True)\ndef twice(x):\n    return 2.0 * x\n"
CALL = "import sys; sys.path.insert(0, sys.argv[1]); from pkg.kernel import twice; print(twice(1.5))"


def _call_kernel(root):
    return subprocess.run([sys.executable, "-c", CALL, str(root)], capture_output=True, text=True)


def test_a_damaged_cache_is_dropped_and_the_kernel_compiles_afresh(tmp_path, caplog):
    """Garbage in a kernel's cached index or data makes numba raise UnpicklingError on every call;
    drop_stale drops that kernel's cache (one log line) and the next call compiles it afresh."""
    package = tmp_path / "pkg"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "kernel.py").write_text(KERNEL)
    drop_stale(package)
    assert _call_kernel(tmp_path).stdout.strip() == "3.0"     # compiles and writes the cache
    cached = sorted((package / "__pycache__").glob("kernel.twice-*.nb[ic]"))
    assert {path.suffix for path in cached} == {".nbi", ".nbc"}
    for damage in (b"\xa6 not a pickle", None):
        for path in cached:      # garbage over every file, then a data file cut short
            path.write_bytes(damage if damage is not None else path.read_bytes()[:-1])
            if damage is None:
                break
        if damage is not None:
            broken = _call_kernel(tmp_path)
            assert broken.returncode != 0 and "UnpicklingError" in broken.stderr    # what numba does alone
        caplog.clear()
        with caplog.at_level(logging.WARNING, logger="incline._kernel_cache"):
            assert not drop_stale(package)      # the sources have not changed: not stale, damaged
        assert len(caplog.records) == 1 and "kernel.twice" in caplog.records[0].getMessage()
        assert not list((package / "__pycache__").glob("kernel.twice-*.nb[ic]"))
        healed = _call_kernel(tmp_path)
        assert healed.returncode == 0 and healed.stdout.strip() == "3.0"
        cached = sorted((package / "__pycache__").glob("kernel.twice-*.nb[ic]"))
        assert cached                          # cached again, and readable: nothing more is dropped
        assert drop_damaged(package) == []


def test_a_readable_cache_is_left_alone(tmp_path):
    package = tmp_path / "pkg"
    (package / "__pycache__").mkdir(parents=True)
    (package / "kernel.py").write_text(KERNEL)
    drop_stale(package)
    index = package / "__pycache__" / "kernel.twice-2.py311.nbi"
    data = package / "__pycache__" / "kernel.twice-2.py311.1.nbc"
    index.write_bytes(pickle.dumps("0.68") + pickle.dumps((b"stamp", {})))
    data.write_bytes(pickle.dumps((b"library", 1)))
    assert drop_damaged(package) == []
    assert index.exists() and data.exists()
    index.write_bytes(pickle.dumps("0.68"))     # the overloads are missing: damaged
    assert drop_damaged(package) == ["kernel.twice-2.py311"]
    assert not index.exists() and not data.exists()
