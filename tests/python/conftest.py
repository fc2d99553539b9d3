# Where the Python tests find the sources, the build and the shared data
# (set by ctest: tests/CMakeLists.txt), and the shared-data rule of the C++
# tests: skip visibly without ../shared, fail instead when it is required.
import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("SILIMP_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
BINARY = pathlib.Path(os.environ.get("SILIMP_BINARY_DIR", SOURCE / "build"))
SHARED = pathlib.Path(os.environ.get("SILIMP_SHARED_DIR", SOURCE.parent / "shared"))


def shared_file(relative):
    path = SHARED / "data" / relative
    if not path.exists():
        if os.environ.get("SILIMP_REQUIRE_SHARED") == "1":
            pytest.fail(f"{path}: shared data required (SILIMP_REQUIRE_SHARED=1) but absent")
        pytest.skip(f"{path}: no shared data here")
    return path


@pytest.fixture
def dinner_step():
    return SOURCE / "scenes" / "dinner" / "dinner.step"
