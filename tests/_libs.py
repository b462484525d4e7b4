"""The optional cross-check libraries as fixtures: a test that needs one skips alone when it
is missing (a module-level ``importorskip`` would skip the whole file)."""

import pytest


@pytest.fixture(scope="module")
def igl():
    return pytest.importorskip("igl")


@pytest.fixture(scope="module")
def pv():
    return pytest.importorskip("pyvista")


@pytest.fixture(scope="module")
def trimesh():
    return pytest.importorskip("trimesh")
