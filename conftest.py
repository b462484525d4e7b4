"""Shared test set-up for the whole suite (tests, notebooks and solutions alike).

* Headless 3D and a non-interactive matplotlib, whoever runs pytest: the notebook kernels that
  nbval starts inherit this environment, so VTK renders through EGL and never looks for an X
  display (whose warning on stderr would break strict nbval). The settings are written once,
  in ``geolab/_headless.py``, which is loaded here by its path (standard library only; the
  package's ``__init__`` is not run, so nothing is imported before pytest's own set-up).
* Hypothesis profiles. ``geolab`` (the default) is deterministic, so that CI and a student's
  machine draw the same examples; ``thorough`` draws many more, fresh ones on every run, for
  developers hunting for counterexamples: ``pytest --hypothesis-profile=thorough``.
"""

import importlib.util
from pathlib import Path

_spec = importlib.util.spec_from_file_location(
    "_geolab_headless", Path(__file__).resolve().parent / "geolab" / "_headless.py"
)
_headless = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_headless)
_headless.apply_headless()

try:
    from hypothesis import HealthCheck, settings
except ImportError:  # hypothesis is a test extra; notebooks alone do not need it
    pass
else:
    _common = dict(deadline=None, suppress_health_check=[HealthCheck.too_slow])
    settings.register_profile("geolab", derandomize=True, max_examples=60, **_common)
    settings.register_profile("thorough", derandomize=False, max_examples=2000, **_common)
    # `--hypothesis-profile=NAME` (hypothesis' own pytest option) loads its profile after this
    # file, so this default applies only when none is asked for.
    settings.load_profile("geolab")


#: Test files whose every test gets a marker, so that the quick tier (`python3 course.py test
#: --quick`: ``-m "not browser and not kernel and not slow and not hub"``, no nbval) leaves
#: them out.
FILE_MARKERS = (
    ("tests/test_browser", "browser"),
    ("tests/test_site", "browser"),
    ("tests/test_grader", "kernel"),
    ("tests/test_grading_sandbox", "kernel"),
    ("tests/test_grading_fairness", "kernel"),
    ("tests/test_exercises", "kernel"),
    ("tests/test_hub", "hub"),
    # the lessons' widgets driven through their cells (tens of seconds): full suite only
    ("tests/test_lesson_widgets", "slow"),
)


def pytest_collection_modifyitems(config, items):
    """Mark tests by file (see FILE_MARKERS), and put the browser modules first.

    The two browser modules (one JupyterLab and Chromium each) take longest: first, so that
    xdist's scope scheduling starts one on each worker and fills in around them.
    """
    import pytest

    for item in items:
        for prefix, marker in FILE_MARKERS:
            if item.nodeid.startswith(prefix):
                item.add_marker(getattr(pytest.mark, marker))
    items.sort(key=lambda item: 0 if item.nodeid.startswith("tests/test_browser") else 1)
