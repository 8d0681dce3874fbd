"""numba's on-disk cache (`cache=True`) keys a kernel to its own source file only: edit a kernel that it
calls in another module (dem3d.contact for dem3d.kernel, say) and numba still loads the stale machine
code. So the package drops its cached kernels whenever any module holding a kernel changes: those
modules are hashed at import, and where the digest differs from the one recorded beside the cache,
every cached kernel of the package is deleted; each recompiles once, on its first call.
"""
import hashlib
import os
from pathlib import Path

STAMP = "numba-sources.sha256"


def kernel_sources_digest(package):
    """SHA-256 over the package's modules that define numba kernels (names and bytes, in path order)."""
    digest = hashlib.sha256()
    for path in sorted(Path(package).rglob("*.py")):
        data = path.read_bytes()
        if b"njit" in data:
            digest.update(path.relative_to(package).as_posix().encode() + b"\0" + data + b"\0")
    return digest.hexdigest()


def drop_stale(package):
    """Delete the package's cached kernels if its kernel modules changed since they were cached."""
    package = Path(package)
    stamp = package / "__pycache__" / STAMP
    current = kernel_sources_digest(package)
    try:
        if stamp.read_text() == current:
            return False
    except OSError:
        pass
    try:
        for cached in package.rglob("*.nb[ic]"):
            cached.unlink(missing_ok=True)
        stamp.parent.mkdir(exist_ok=True)
        partial = stamp.with_name(f"{STAMP}.{os.getpid()}")
        partial.write_text(current)
        os.replace(partial, stamp)
    except OSError:     # a read-only install: numba cannot write its cache there either
        pass
    return True
