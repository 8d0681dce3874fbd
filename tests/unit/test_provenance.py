"""Every output file's provenance names the machine and the libraries that wrote it."""
import numba
import numpy as np

from incline import provenance


def test_provenance_records_the_cpu_model_and_library_versions():
    attrs = provenance.attrs({"a": 1})
    assert attrs["cpu_model"] and attrs["cpu_model"] != "unknown"
    with open("/proc/cpuinfo") as info:
        assert attrs["cpu_model"] in info.read()
    assert attrs["version_numpy"] == np.__version__
    assert attrs["version_numba"] == numba.__version__
    assert attrs["Conventions"] == "CF-1.11"
