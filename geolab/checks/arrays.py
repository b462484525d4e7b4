"""Coercions of plain arguments: integers, flags, choices, float and index arrays.

Each returns the value in the one type the mathematics works with, or raises a ``ValueError``
whose message starts with the argument's name. Nothing here is silently converted: booleans
are not numbers, text is not a number, 2.7 is not an index.
"""

from __future__ import annotations

import numbers
from collections.abc import Collection
from typing import TYPE_CHECKING, TypeVar, cast

import numpy as np

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

#: The type of a choice, ``str`` or a ``Literal`` of the allowed strings.
_Choice = TypeVar("_Choice", bound=str)


def show(value: object) -> str:
    """repr() of a value for an error message, numpy scalars shown as plain Python numbers."""
    if isinstance(value, np.generic):
        value = value.item()
    return repr(value)


_show = show

def _element_kind(value: object, arr: np.ndarray) -> str:
    """'booleans' or 'complex numbers' if ``value`` holds any (numpy would silently convert
    True to 1.0 and drop an imaginary part), else ''."""
    if arr.dtype.kind == "b":
        return "booleans"
    if arr.dtype.kind == "c":
        return "complex numbers"
    if arr.dtype == object or isinstance(value, (list, tuple)):
        # a list mixing booleans with numbers becomes a float array: look at the elements
        try:
            items = np.asarray(value, dtype=object).ravel()
        except ValueError:  # ragged: the float conversion reports it
            return ""
        for x in items:
            if isinstance(x, (bool, np.bool_)):
                return "booleans"
            if isinstance(x, (complex, np.complexfloating)):
                return "complex numbers"
    return ""


def as_int(value: object, name: str, minimum: int | None = None) -> int:
    """Return ``value`` as a Python int, or raise ``ValueError`` naming ``name``."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be an integer, got the boolean {show(value)}")
    if not isinstance(value, numbers.Integral):
        if isinstance(value, numbers.Real) and float(value).is_integer():
            # numbers.Real declares no __int__, but the reals met here (numpy's, Fraction) have one
            value = int(value)  # type: ignore[call-overload]
        else:
            raise ValueError(f"{name} must be an integer, got {show(value)}")
    value = int(value)
    if minimum is not None and value < minimum:
        raise ValueError(f"{name} must be at least {minimum}, got {value}")
    return value


def as_float_array(value: ArrayLike, name: str, ndim: int | None = None,
                   finite: bool = True) -> NDArray[np.float64]:
    """Convert to a float array, checking dimension and finiteness."""
    try:
        arr = np.asarray(value)
        if arr.dtype.kind in "USV":  # numpy would parse text such as "3.5": refuse it
            raise TypeError("text is not a number")
        if arr.dtype == object and any(x is None for x in arr.ravel()):
            raise TypeError("None is not a number")  # numpy would turn None into NaN
        kind = _element_kind(value, arr)
        if kind:
            raise ValueError(f"{name} must be real numbers, got {kind} {show(value)}")
        arr = np.asarray(arr, dtype=float)
    except (TypeError, ValueError) as exc:
        if str(exc).startswith(f"{name} must be real numbers"):
            raise
        raise ValueError(f"{name} must be numeric, got {show(value)}") from exc
    if ndim is not None and arr.ndim != ndim:
        raise ValueError(f"{name} must be a {ndim}-dimensional array, got shape {arr.shape}")
    if finite and not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must contain only finite numbers (no NaN or infinity)")
    return arr


def as_index(i: object, name: str, n: int) -> int:
    """An index in range(n)."""
    i = as_int(i, name)
    if not 0 <= i < n:
        raise ValueError(f"{name} must lie in 0..{n - 1}, got {i}")
    return i


def as_choice(value: object, name: str, choices: Collection[_Choice]) -> _Choice:
    """One of a fixed set of strings, e.g. a direction ``"u"`` or ``"v"``."""
    if not isinstance(value, str) or value not in choices:
        options = ", ".join(repr(c) for c in choices)
        raise ValueError(f"{name} must be one of {options}, got {show(value)}")
    return cast("_Choice", value)  # it is one of choices


def as_bool(value: object, name: str) -> bool:
    """A flag given as a real boolean (``True``/``False``, numpy's too), nothing else."""
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False, got {show(value)}")
    return bool(value)




def as_integer_array(value: ArrayLike, name: str,
                     what: str = "integer vertex indices") -> NDArray[np.int64]:
    """An int64 array of integers; an integral float array (``2.0``) becomes int64, ``2.7`` is
    refused, as are booleans, text and non-finite numbers. The one place where an index array
    may arrive as floats.

    Examples
    --------
    >>> as_integer_array([[0, 1, 2.0]], "F").tolist()
    [[0, 1, 2]]
    >>> as_integer_array([[0, 1, 2.7]], "F")
    Traceback (most recent call last):
    ...
    ValueError: F must hold integer vertex indices, got the non-integral value 2.7
    """
    arr = np.asarray(value)
    if arr.dtype.kind in "iu":
        return arr.astype(np.int64, copy=False)
    if arr.size == 0:
        return arr.astype(np.int64)
    if arr.dtype.kind != "f":
        raise ValueError(f"{name} must hold {what}, got dtype {arr.dtype}")
    bad = ~np.isfinite(arr) | (arr != np.round(arr))
    if np.any(bad):
        raise ValueError(f"{name} must hold {what}, got the non-integral value "
                         f"{show(arr[bad].ravel()[0])}")
    return arr.astype(np.int64)


def as_positive(value: float, name: str) -> float:
    """A single finite number > 0, as a Python float (a size, a radius, a weight)."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a positive number, got the boolean {show(value)}")
    x = as_float_array(value, name)
    if x.ndim != 0:
        raise ValueError(f"{name} must be a single number, got an array of shape {x.shape}")
    x = float(x)
    if not x > 0:
        raise ValueError(f"{name} must be positive, got {x!r}")
    return x
