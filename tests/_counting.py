"""Counting the calls of geolab's functions by name, for the tests that the work is done once."""

import sys

import geolab


def count_calls(names):
    """Start counting the calls of the geolab functions called ``names``: (counts, stop).

    It uses the profiler hook, so every call is seen, however the calling module imported the
    function (a monkeypatched module attribute would miss names imported with ``from``).
    Call ``stop()`` (in a ``finally``) to end it.
    """
    counts = dict.fromkeys(names, 0)
    root = str(geolab.__path__[0])

    def profile(frame, event, arg):
        code = frame.f_code
        if event == "call" and code.co_name in counts and code.co_filename.startswith(root):
            counts[code.co_name] += 1

    sys.setprofile(profile)
    return counts, lambda: sys.setprofile(None)
