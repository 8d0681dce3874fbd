"""numba's on-disk cache of the package's kernels (`cache=True`), kept trustworthy at import.

Stale: numba keys a kernel to its own source file only: edit a kernel that it calls in another module
(dem3d.contact for dem3d.kernel, say) and numba still loads the stale machine code. So the package
drops its cached kernels whenever any module holding a kernel changes: those modules are hashed at
import, and where the digest differs from the one recorded beside the cache, every cached kernel of
the package is deleted; each recompiles once, on its first call.

Damaged: numba unpickles its index (.nbi) and data (.nbc) files without a check, so one unreadable
file (a full disk, a killed copy, garbage) fails every later call of that kernel with an
UnpicklingError until a person deletes it. So each cache file's pickle stream is walked at import
(pickletools: opcodes only, nothing is built and numba is not imported; ~15 ms for the whole
package) and a kernel whose index or data does not parse to its end is dropped, index and data,
with one log line; it recompiles on its first call. numba writes each file whole (a temporary file,
then a rename), so a file it is writing cannot be mistaken for a damaged one.
"""
import hashlib
import io
import logging
import os
import pickletools
from pathlib import Path

STAMP = "numba-sources.sha256"
log = logging.getLogger(__name__)


def kernel_sources_digest(package):
    """SHA-256 over the package's modules that define numba kernels (names and bytes, in path order)."""
    digest = hashlib.sha256()
    for path in sorted(Path(package).rglob("*.py")):
        data = path.read_bytes()
        if b"njit" in data:
            digest.update(path.relative_to(package).as_posix().encode() + b"\0" + data + b"\0")
    return digest.hexdigest()


def drop_stale(package):
    """Delete the package's cached kernels if its kernel modules changed since they were cached, and
    any cached kernel whose files are unreadable. True if the whole cache was dropped as stale."""
    package = Path(package)
    stamp = package / "__pycache__" / STAMP
    current = kernel_sources_digest(package)
    try:
        if stamp.read_text() == current:
            drop_damaged(package)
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


def _pickles(data):
    """How many whole pickles data holds, back to back, or None if it is anything else."""
    stream = io.BytesIO(data)
    count = 0
    try:
        while stream.tell() < len(data):
            for _ in pickletools.genops(stream):
                pass
            count += 1
    except Exception:   # genops raises ValueError on a bad opcode or a truncated stream, others on junk arguments
        return None
    return count


def _readable(path):
    """An index holds two pickles (numba's version, then the overloads); a data file one."""
    try:
        data = path.read_bytes()
    except OSError:
        return True     # gone or unreadable to us: numba treats a missing file as no cache
    return _pickles(data) == (2 if path.suffix == ".nbi" else 1)


def _kernel_of(path):
    """The stem numba gives every file of one kernel: module.function-line.pyXY (index: .nbi, data: .N.nbc)."""
    name = path.name
    if name.endswith(".nbi"):
        return name[:-4]
    return name[:-4].rsplit(".", 1)[0]


def drop_damaged(package):
    """Delete every cached kernel (index and data) of the package with a file that does not parse;
    log one line naming them. Returns the names of the kernels dropped."""
    damaged = set()
    for path in Path(package).rglob("*.nb[ic]"):
        if not _readable(path):
            damaged.add((path.parent, _kernel_of(path)))
    for folder, kernel in damaged:
        for path in folder.glob(f"{kernel}.*"):
            if path.suffix in (".nbi", ".nbc") and _kernel_of(path) == kernel:
                try:
                    path.unlink(missing_ok=True)
                except OSError:
                    pass
    names = sorted(kernel for _, kernel in damaged)
    if names:
        log.warning("dropped the unreadable numba cache of %s under %s: recompiling on first use",
                    ", ".join(names), package)
    return names
