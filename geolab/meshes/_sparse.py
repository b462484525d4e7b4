"""One sparse factorisation for the editor's symmetric positive definite systems.

scipy's SuperLU (``splu``) is the factorisation: it ships with scipy's wheels on every platform.
It is told that the matrix is symmetric with a safe diagonal (``SymmetricMode``, no diagonal
pivoting), so it keeps the symmetric ordering it is given. What decides the cost of the
factorisation and of every later solve is that ordering (the fill: how many entries L and U hold):

* ``"nested_dissection"``: METIS's multilevel nested dissection (George 1973; Karypis & Kumar
  1998), through the ``pymetis`` package (MIT, METIS itself Apache-2.0), which geolab's ``fast``
  extra installs where it has wheels (Linux x86_64, macOS). On the editor's 100,000-vertex
  system (1.9 M nonzeros) it leaves 28 % less fill than minimum degree: the factorisation is
  about 1.3 times faster, a 3-column solve 1.2 to 1.6 times (it is close to memory bound, and
  varies between runs). The matrix is permuted to Q[p][:, p] and factorised in that order.
* ``"minimum_degree"``: SuperLU's multiple minimum degree on the symmetric pattern
  (``MMD_AT_PLUS_A``); about half the fill and time of SuperLU's default (COLAMD, which is what
  ``scipy.sparse.linalg.spsolve`` uses). Needs nothing beyond scipy.
* ``"auto"`` (the default): nested dissection where pymetis is installed and the system is large
  enough for it to pay (:data:`ND_MIN_SIZE` unknowns), minimum degree otherwise.

``benchmarks/bench_editing.py --candidates`` compares them (and qdldl, cholespy where installed).
"""

from __future__ import annotations

import numpy as np

#: Below this many unknowns nested dissection saves little fill (2 % at 6,000, 21 % at 20,000 on
#: a torus's editor system) and its METIS call costs more than it saves: minimum degree is used.
ND_MIN_SIZE = 20_000

ORDERINGS = ("auto", "nested_dissection", "minimum_degree")


def nested_dissection_available():
    """True when ``pymetis`` (METIS's nested dissection) can be imported."""
    try:
        import pymetis  # noqa: F401
    except ImportError:
        return False
    return True


def nested_dissection_order(Q):
    """METIS's nested dissection order of the symmetric pattern of Q (m, m): a permutation p.

    The graph has an edge i–j for every off-diagonal entry of Q (the diagonal is left out: METIS
    expects a graph without self-loops). ``Q[p][:, p]`` is the reordered matrix. METIS's random
    seed is fixed, so the same matrix always gets the same order.
    """
    import pymetis
    from scipy.sparse import csr_matrix

    G = csr_matrix(Q, copy=True)
    G.data[:] = 1.0
    G.setdiag(0.0)
    G.eliminate_zeros()
    G = csr_matrix(G + G.T)  # symmetric pattern even if Q's round-off is not
    if G.nnz == 0:
        return np.arange(Q.shape[0], dtype=np.int64)
    options = pymetis.Options()
    options.seed = 0
    adjacency = pymetis.CSRAdjacency(
        adj_starts=G.indptr.astype(np.int64), adjacent=G.indices.astype(np.int64)
    )
    perm, _ = pymetis.nested_dissection(adjacency, options=options)
    perm = np.asarray(perm, dtype=np.int64)
    if perm.shape != (Q.shape[0],) or not np.array_equal(np.sort(perm), np.arange(Q.shape[0])):
        raise RuntimeError(
            "pymetis returned something that is not a permutation"
        )  # pragma: no cover
    return perm


class SPDFactor:
    """A factorised sparse SPD matrix Q (m, m); ``solve(B)`` returns Q⁻¹ B for B (m,) or (m, k).

    Parameters
    ----------
    Q : (m, m) sparse matrix, symmetric positive definite
    ordering : {"auto", "nested_dissection", "minimum_degree"}
        The fill-reducing order (see the module's docstring).

    Attributes
    ----------
    ordering : str
        The ordering that was used ("nested_dissection" or "minimum_degree").
    fill : int
        Entries of the factors L and U together.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.sparse import diags
    >>> Q = diags([[-1.0] * 3, [2.0] * 4, [-1.0] * 3], [-1, 0, 1])
    >>> x = SPDFactor(Q).solve(np.ones(4))
    >>> np.allclose(Q @ x, 1.0)
    True
    """

    __slots__ = ("_inverse", "_lu", "_perm", "ordering", "shape")

    def __init__(self, Q, ordering="auto"):
        from scipy.sparse import csc_matrix
        from scipy.sparse.linalg import splu

        if ordering not in ORDERINGS:
            raise ValueError(
                f"ordering must be one of {', '.join(map(repr, ORDERINGS))}, got {ordering!r}"
            )
        if ordering == "nested_dissection" and not nested_dissection_available():
            raise ValueError(
                "ordering='nested_dissection' needs pymetis, which is not "
                "installed: pip install 'geolab[fast]'"
            )
        Q = csc_matrix(Q)
        self.shape = Q.shape
        if ordering == "auto":
            ordering = (
                "nested_dissection"
                if Q.shape[0] >= ND_MIN_SIZE and nested_dissection_available()
                else "minimum_degree"
            )
        self.ordering = ordering
        options = dict(SymmetricMode=True)
        if ordering == "nested_dissection":
            perm = nested_dissection_order(Q)
            inverse = np.empty_like(perm)
            inverse[perm] = np.arange(perm.size)
            self._perm, self._inverse = perm, inverse
            self._lu = splu(
                csc_matrix(Q[perm][:, perm]),
                permc_spec="NATURAL",
                diag_pivot_thresh=0.0,
                options=options,
            )
        else:
            self._perm = self._inverse = None
            self._lu = splu(Q, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options=options)

    @property
    def fill(self):
        return int(self._lu.L.nnz + self._lu.U.nnz)

    def solve(self, B):
        B = np.asarray(B, dtype=float)
        if self._perm is None:
            return self._lu.solve(np.asfortranarray(B) if B.ndim == 2 else B)
        Bp = B[self._perm]  # rows in the factor's order (a C-order copy)
        Xp = self._lu.solve(np.asfortranarray(Bp) if B.ndim == 2 else Bp)
        return Xp[self._inverse]
