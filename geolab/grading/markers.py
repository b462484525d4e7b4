"""nbgrader's region markers, and the one reader of the regions they enclose.

A solution cell keeps its answer between ``### BEGIN SOLUTION`` and ``### END SOLUTION``; a
test cell its hidden part between ``### BEGIN HIDDEN TESTS`` and ``### END HIDDEN TESTS``. The
student copies are checked for leaks (:func:`geolab.grading.exercises.find_leaks`) and the
grader hides what a hidden test does (:func:`geolab.grading.runner.hidden_lines`) through
:func:`regions`. Standard library only: the grader's side imports it too.
"""

from __future__ import annotations

__all__ = ["SOLUTION_BEGIN", "SOLUTION_END", "HIDDEN_BEGIN", "HIDDEN_END", "regions"]

SOLUTION_BEGIN, SOLUTION_END = "### BEGIN SOLUTION", "### END SOLUTION"
HIDDEN_BEGIN, HIDDEN_END = "### BEGIN HIDDEN TESTS", "### END HIDDEN TESTS"


def regions(
    source: str, begin: str, end: str
) -> tuple[list[tuple[int, str]], list[tuple[int, str]]]:
    """(inside, outside): the lines of ``source`` between the markers ``begin`` and ``end``
    and all the other lines, each as (line number from 1, line); the marker lines are in
    neither. A marker counts only as a whole line (surrounding white space aside).

    Examples
    --------
    >>> inside, outside = regions("a\\n### BEGIN HIDDEN TESTS\\nb\\n### END HIDDEN TESTS\\nc",
    ...                           HIDDEN_BEGIN, HIDDEN_END)
    >>> inside, outside
    ([(3, 'b')], [(1, 'a'), (5, 'c')])
    """
    inside: list[tuple[int, str]] = []
    outside: list[tuple[int, str]] = []
    within = False
    for number, line in enumerate(source.splitlines(), start=1):
        marker = line.strip()
        if marker == begin:
            within = True
        elif marker == end:
            within = False
        else:
            (inside if within else outside).append((number, line))
    return inside, outside
