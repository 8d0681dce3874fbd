"""The package drops numba's cached kernels when a module holding a kernel changes (numba itself only
watches the kernel's own file, not the helpers it calls in other modules)."""
from incline._kernel_cache import drop_stale


def test_an_edited_helper_module_drops_every_cached_kernel(tmp_path):
    package = tmp_path / "pkg"
    (package / "__pycache__").mkdir(parents=True)
    (package / "kernel.py").write_text("from numba import njit\n@njit(cache=True)\ndef f(): return g()\n")
    (package / "helper.py").write_text("from numba import njit\n@njit\ndef g(): return 1\n")
    (package / "figure.py").write_text("def plot(): pass\n")
    cached = package / "__pycache__" / "kernel.f-2.py311.nbi"
    cached.write_text("index")
    assert drop_stale(package)           # no stamp yet: the cache cannot be trusted
    assert not cached.exists()
    cached.write_text("index")
    assert not drop_stale(package)       # unchanged sources: the cache stays
    assert cached.exists()
    (package / "figure.py").write_text("def plot(): return 1\n")
    assert not drop_stale(package)       # a module without kernels does not count
    assert cached.exists()
    (package / "helper.py").write_text("from numba import njit\n@njit\ndef g(): return 2\n")
    assert drop_stale(package)
    assert not cached.exists()
