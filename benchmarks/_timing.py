"""The timing helper the benchmarks share (run them as ``python benchmarks/<name>.py``, which
puts this folder on the path)."""

import time

import numpy as np


def best_times(*fs, repeats):
    """The best wall-clock time (seconds) of each f over ``repeats`` rounds.

    The functions take turns within each round, so that a change in the machine's load (other
    processes) hits all of them alike rather than one.
    """
    best = [np.inf] * len(fs)
    for _ in range(repeats):
        for k, f in enumerate(fs):
            start = time.perf_counter()
            f()
            best[k] = min(best[k], time.perf_counter() - start)
    return best
