"""Numbers of lesson 9's edits: fold angles between neighbouring triangles, and the arc along
which the bent tube's handle travels.

The live control of lesson 9 is :class:`geolab.viz.widgets.drag3d.HandleDrag`, a three.js view
in which the handle is dragged or turned (it replaced a slider that rendered a PNG per step).
"""

from __future__ import annotations

import numpy as np

from ...meshes.rotations import (
    rotation_about,  # kept importable from here, where lesson 9 first found it
)


def interior_edge_faces(F):
    """The two faces of every interior edge, shape (#interior edges, 2)."""
    from ...meshes.connectivity import edge_topology

    _, _, edge_faces = edge_topology(np.asarray(F))
    return edge_faces[edge_faces[:, 1] >= 0]


def fold_angles(V, F, pairs=None):
    """The angle (degrees) between the normals of the two triangles of every interior edge.

    An angle above 90° means one triangle has turned over its neighbour (an inverted triangle).
    ``pairs`` (from :func:`interior_edge_faces`) saves recomputing the topology.
    """
    from ...meshes.laplacian import face_normals

    pairs = interior_edge_faces(F) if pairs is None else pairs
    normals = face_normals(np.asarray(V, dtype=float), np.asarray(F))
    cos = np.einsum("ij,ij->i", normals[pairs[:, 0]], normals[pairs[:, 1]])
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))


def arc_path(start, length, up=(0.0, 0.0, 1.0), towards=(1.0, 0.0, 0.0)):
    """Where the end of a bent rod goes: the end of a circular arc of fixed ``length``.

    The arc starts at ``start`` heading along ``up`` and, for a bend angle θ, turns by θ towards
    ``towards`` (perpendicular to ``up``) on the radius ρ(θ) = length / θ, so its length is the
    same at every θ. Its end is

        start + ρ(θ) (1 − cos θ) towards + ρ(θ) sin θ up ,

    and at θ = 0 (ρ infinite) the limit, start + length · up: the rest pose. Written with
    ``np.sinc`` so that small θ loses no digits.

    Returns
    -------
    callable θ (radians) -> (3,) array, the handle's centre at each bend angle.
    """
    start = np.asarray(start, dtype=float)
    up = np.asarray(up, dtype=float)
    towards = np.asarray(towards, dtype=float)
    length = float(length)

    def path(angle):
        angle = float(angle)
        half = np.sinc(angle / (2.0 * np.pi))  # sin(θ/2) / (θ/2)
        sideways = length * 0.5 * angle * half**2  # ρ (1 − cos θ) = (2/θ) sin²(θ/2) length
        forward = length * np.sinc(angle / np.pi)  # ρ sin θ
        return start + sideways * towards + forward * up

    return path


__all__ = ["arc_path", "fold_angles", "interior_edge_faces", "rotation_about"]
