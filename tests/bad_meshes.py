"""Meshes that every function taking (V, F) must refuse: (V, F, the argument named, words of
the message). Shared by the tests of the mesh checks and of Loop subdivision."""

import numpy as np

BAD_MESHES = [
    (np.zeros((4, 3)), [[0, 1, 2, 3]], "F", "shape"),
    (np.zeros((4, 3)), [[0, 1, 4]], "F", "missing vertex"),
    (np.zeros((4, 3)), [[0, 1, -1]], "F", "missing vertex"),
    (np.zeros((4, 3)), [[0, 1, 1]], "F", "degenerate"),
    (np.zeros((4, 3)), [[0, 1, 2], [3, 0, 1], [2, 1, 0]], "F", "duplicates"),
    (np.zeros((3, 3)), [[0, 1, 2], [0, 2, 1]], "F", "duplicates"),
    (np.zeros((5, 3)), [[0, 1, 2], [1, 0, 3], [0, 1, 4]], "F", "non-manifold edge"),
    (np.zeros((4, 3)), [[0, 1, 2], [0, 1, 3]], "F", "inconsistently oriented"),
    (np.zeros((5, 3)), [[0, 1, 2], [0, 2, 3]], "V", "belongs to no face"),
    (np.zeros((5, 3)), [[0, 1, 2], [0, 3, 4]], "F", "bowtie"),
    (np.zeros((3, 2)), [[0, 1, 2]], "V", "shape"),
    (np.full((3, 3), np.nan), [[0, 1, 2]], "V", "finite"),
    (np.zeros((3, 3)), [[0.5, 1, 2]], "F", "integer"),
    (np.zeros((3, 3)), np.zeros((0, 3), int), "F", "at least one"),
]
