"""Fixtures for every test module of tests/: the optional peer libraries, each skipping only
the tests that ask for it (see _libs.py)."""

from _libs import igl, pv, trimesh  # noqa: F401 (fixtures: pytest finds them here)
