"""One sparse factorisation for the editor's symmetric positive definite systems.

scipy's SuperLU (``splu``) is the factorisation: it ships with scipy's wheels on every platform.
Told that the matrix is symmetric with a safe diagonal (``SymmetricMode``, no diagonal pivoting)
and ordered by minimum degree on the symmetric pattern (``MMD_AT_PLUS_A``), it keeps the
symmetric ordering and needs about half the fill and time of its default (COLAMD, which is what
``scipy.sparse.linalg.spsolve`` uses). ``benchmarks/bench_editing.py`` compares the candidates.
"""

from __future__ import annotations

import numpy as np


class SPDFactor:
    """A factorised sparse SPD matrix Q (m, m); ``solve(B)`` returns Q⁻¹ B for B (m,) or (m, k).

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.sparse import diags
    >>> Q = diags([[-1.0] * 3, [2.0] * 4, [-1.0] * 3], [-1, 0, 1])
    >>> x = SPDFactor(Q).solve(np.ones(4))
    >>> np.allclose(Q @ x, 1.0)
    True
    """

    __slots__ = ("_lu", "shape")

    def __init__(self, Q):
        from scipy.sparse import csc_matrix
        from scipy.sparse.linalg import splu

        Q = csc_matrix(Q)
        self.shape = Q.shape
        self._lu = splu(Q, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                        options=dict(SymmetricMode=True))

    def solve(self, B):
        B = np.asarray(B, dtype=float)
        return self._lu.solve(np.asfortranarray(B) if B.ndim == 2 else B)
