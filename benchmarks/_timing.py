"""The timing helpers the benchmarks share (run them as ``python benchmarks/<name>.py``, which
puts this folder on the path)."""

import time

import numpy as np


def interleaved(runs, repeats):
    """The best wall-clock time (seconds) of each function of ``runs`` (a dict name -> f) over
    ``repeats`` rounds, and the last result of each: ``(best, results)``, two dicts by name.

    The functions take turns within each round, so that a change in the machine's load (other
    processes) hits all of them alike rather than one.
    """
    best = dict.fromkeys(runs, np.inf)
    results = {}
    for _ in range(repeats):
        for name, f in runs.items():
            start = time.perf_counter()
            results[name] = f()
            best[name] = min(best[name], time.perf_counter() - start)
    return best, results


def best_times(*fs, repeats):
    """The best wall-clock time (seconds) of each f over ``repeats`` rounds, taking turns (see
    :func:`interleaved`), as a list in the order of ``fs``."""
    best, _ = interleaved(dict(enumerate(fs)), repeats)
    return [best[k] for k in range(len(fs))]
