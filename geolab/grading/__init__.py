"""Course tooling: the graded exercises and their grader (the layer above the mathematics).

* :mod:`.exercises` -- generate and check the student copies (``exercises/``) from
  ``solutions/`` with nbgrader (``python -m geolab.grading.exercises generate | check``);
* :mod:`.grade` -- the grader, ``geolab-grade`` (also ``python -m geolab.grading``);
* :mod:`.kernel`, :mod:`.sandbox`, :mod:`.wire`, :mod:`.runner` -- a submission's sandboxed
  kernel, and its tests run in the grader on plain data sent back from it;
* :mod:`.scan` -- the forbidden-names rule on the syntax tree of the answers;
* :mod:`.feedback` -- the hints of an exercise and the feedback file of a submission.

Nothing here is imported by ``import geolab``; it needs the ``grade`` extra (nbformat,
jupyter_client, ipykernel, nbclient, nbgrader).
"""

from .._optional import require as _require

# every tool here reads notebooks and talks to kernels: say which extra brings them
for _module in ("nbformat", "jupyter_client"):
    _require(_module, "grade", "geolab.grading")
del _module
