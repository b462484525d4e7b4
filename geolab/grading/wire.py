"""Plain data between the student's kernel and the grader: the only thing that crosses.

A test cell runs in the grader's process; each call of a student function goes to the kernel
as plain data and comes back as plain data (or as the exception raised). :func:`encode` turns
a value into JSON-ready data, :func:`decode` turns it back; nothing else is ever rebuilt, so
an object with a rigged ``==`` or a patched numpy in the kernel cannot reach a test.

Encoded forms: JSON numbers, strings, booleans and null as themselves (floats as
``{"f": repr}`` so that NaN and infinities survive), ``{"i": digits}`` an int beyond 64 bits,
``{"q": [numerator, denominator]}`` a :class:`fractions.Fraction`, ``{"r": [start, stop,
step]}`` a range, ``{"l": [...]}`` a list (also of a list subclass, by its items),
``{"t": [...]}`` a tuple (also a named tuple), ``{"s": [...]}`` a set or frozenset,
``{"d": [[key, value], ...]}`` a dict, ``{"c": [re, im]}`` a complex, ``{"a": base64,
"dtype": str, "shape": [...]}`` a numeric numpy array or scalar, in its own dtype (float32
stays float32; ``"m": 1`` for an ``np.matrix``; an object array goes as nested lists), and
``{"o": type name, "r": repr}`` anything else (decoded as an :class:`Opaque`, which no
conversion to a number accepts).

The kernel runs this very file's source: :mod:`.kernel` sends it (``WIRE_SOURCE``) and runs
it as the module ``geolab_grading_wire``, whose :func:`kernel_call` and
:func:`kernel_describe` serve the grader's requests. So keep it to the standard library and
numpy. :func:`kernel_call` also reports what the run-time guard (:mod:`.guard`) recorded while
the answer ran (``"forbidden"``), and the arguments the answer changed in place
(``"changed"``), which the grader copies back into the test's own objects, so that a test
sees an input changed in place as it would in Jupyter.
"""

import base64
import fractions
import json

MAX_DEPTH = 20
MAX_ITEMS = 10_000_000  # array elements or list items per value
NUMERIC_KINDS = "biufc"


class Opaque:
    """A value the kernel could not send as plain data: only its type name and repr."""

    def __init__(self, type_name, text):
        self.type_name, self.text = type_name, text

    def __repr__(self):
        return f"<{self.type_name} that cannot be graded: {self.text}>"

    def __float__(self):
        raise TypeError(f"an object of type {self.type_name} is not a number")

    def __int__(self):
        raise TypeError(f"an object of type {self.type_name} is not an integer")

    def __index__(self):
        raise TypeError(f"an object of type {self.type_name} is not an integer")


def encode(value, depth=0):
    """Plain JSON-ready data for a value (see the module's docstring)."""
    import numpy as np

    if depth > MAX_DEPTH:
        return {"o": "nested too deep", "r": ""}
    kind = type(value)
    if value is None or kind is bool or kind is str:
        return value
    if kind is int:
        if abs(value) < 2**63:
            return value
        return _big_int(value)
    if kind is float:
        return {"f": repr(value)}
    if kind is complex:
        return {"c": [repr(value.real), repr(value.imag)]}
    if kind is fractions.Fraction:
        num, den = _big_int(value.numerator), _big_int(value.denominator)
        if "i" in num and "i" in den:
            return {"q": [num["i"], den["i"]]}
        return {"o": "Fraction", "r": "too large"}
    if kind is range:
        return {"r": [value.start, value.stop, value.step]}
    if isinstance(value, (list, tuple, set, frozenset)) and not isinstance(value, str):
        try:
            items = list(value)
        except Exception:
            return {"o": kind.__name__, "r": "cannot be listed"}
        if len(items) > MAX_ITEMS:
            return {"o": kind.__name__, "r": f"{len(items)} items"}
        tag = "l" if isinstance(value, list) else "t" if isinstance(value, tuple) else "s"
        return {tag: [encode(v, depth + 1) for v in items]}
    if kind is dict:
        return {"d": [[encode(k, depth + 1), encode(v, depth + 1)] for k, v in value.items()]}
    if isinstance(value, np.ndarray) and kind in (np.ndarray, np.matrix):
        if value.dtype.kind in NUMERIC_KINDS and value.size <= MAX_ITEMS:
            data = np.ascontiguousarray(np.asarray(value))
            out = {
                "a": base64.b64encode(data.tobytes()).decode("ascii"),
                "dtype": data.dtype.str,
                "shape": list(data.shape),
            }
            if kind is np.matrix:
                out["m"] = 1
            return out
        if value.dtype.kind == "O" and value.size <= MAX_ITEMS and kind is np.ndarray:
            return encode(value.tolist(), depth + 1)
    if isinstance(value, np.generic) and value.dtype.kind in NUMERIC_KINDS:
        return {
            "a": base64.b64encode(np.asarray(value).tobytes()).decode("ascii"),
            "dtype": value.dtype.str,
            "shape": None,
        }
    if isinstance(value, np.str_):
        return str.__str__(value)
    try:
        text = repr(value)[:200]
    except BaseException:  # a repr that raises: the type name is enough
        text = "?"
    return {"o": type(value).__name__, "r": text}


def _big_int(value):
    try:
        return {"i": str(int(value))}
    except ValueError:  # more digits than Python converts
        return {"o": "int", "r": "too many digits"}


def decode(data):
    """The value that :func:`encode` described (only plain types are ever built)."""
    import numpy as np

    if data is None or isinstance(data, (bool, int, str)):
        return data
    if not isinstance(data, dict) or len(data) < 1:
        raise ValueError(f"not wire data: {data!r:.80}")
    if "f" in data:
        return float(data["f"])
    if "c" in data:
        return complex(float(data["c"][0]), float(data["c"][1]))
    if "i" in data:
        return int(str(data["i"]))
    if "q" in data:
        return fractions.Fraction(int(str(data["q"][0])), int(str(data["q"][1])))
    if "r" in data and "o" not in data:
        start, stop, step = (int(x) for x in data["r"])
        return range(start, stop, step)
    if "l" in data:
        return [decode(v) for v in data["l"]]
    if "t" in data:
        return tuple(decode(v) for v in data["t"])
    if "s" in data:
        return {_hashable(decode(v)) for v in data["s"]}
    if "d" in data:
        return {_hashable(decode(k)): decode(v) for k, v in data["d"]}
    if "a" in data:
        dtype = np.dtype(data["dtype"])
        if dtype.kind not in NUMERIC_KINDS:
            raise ValueError(f"not a numeric dtype: {dtype}")
        flat = np.frombuffer(base64.b64decode(data["a"]), dtype=dtype).copy()
        if data["shape"] is None:
            return flat[0]
        array = flat.reshape(data["shape"])
        if data.get("m") and array.ndim == 2:
            import warnings

            with warnings.catch_warnings():  # numpy's advice against np.matrix: the student's
                warnings.simplefilter("ignore", PendingDeprecationWarning)
                return np.asmatrix(array)
        return array
    if "o" in data:
        return Opaque(str(data["o"]), str(data.get("r", "")))
    raise ValueError(f"not wire data: {data!r:.80}")


def _hashable(key):
    try:
        hash(key)
    except TypeError:
        return repr(key)
    return key


def dumps(value):
    return json.dumps(encode(value), allow_nan=False)


def loads(text):
    return decode(json.loads(text))


def error_data(error):
    """What the kernel sends for an exception: names, message, and where it was raised.

    ``origin`` is the module (``__name__`` of the globals) of the innermost Python frame of the
    traceback: ``"__main__"`` for the student's own code, ``"numpy..."`` or ``"geolab..."``
    when the error came from inside a library.
    """
    import builtins

    bases = [
        k.__name__
        for k in type(error).__mro__
        if getattr(builtins, k.__name__, None) is k and issubclass(k, BaseException)
    ]
    tb, origin = error.__traceback__, None
    while tb is not None:
        origin = tb.tb_frame.f_globals.get("__name__")
        tb = tb.tb_next
    try:
        message = str(error)[:2000]
    except BaseException:
        message = "?"
    return {
        "type": type(error).__name__,
        "bases": bases,
        "message": message,
        "origin": origin if isinstance(origin, str) else None,
    }


def kernel_call(user_ns, name, payload):
    """In the kernel: call user_ns[name](*args, **kwargs) and encode the outcome as JSON.

    ``_geolab_guard_log`` is where the run-time guard (:mod:`.guard`) writes each forbidden
    function the answer reached (it finds this frame on the stack): the reply carries them as
    ``"forbidden"``. Arguments that the answer changed in place come back as ``"changed"``:
    ``[[position or keyword, encoded new value], ...]``.
    """
    _geolab_guard_log = []
    before, args, kwargs = None, (), {}
    try:
        args, kwargs = loads(payload)
        before = _mutable_state(args, kwargs)
        value = user_ns[name](*args, **kwargs)
        out = {"value": encode(value)}
    except Exception as error:
        out = {"error": error_data(error)}
    if before:
        after = _mutable_state(args, kwargs)
        changed = [
            [key, encode(args[key] if isinstance(key, int) else kwargs[key])]
            for key in before
            if after.get(key) != before[key]
        ]
        if changed:
            out["changed"] = changed
    if _geolab_guard_log:
        out["forbidden"] = sorted({str(x)[:200] for x in _geolab_guard_log})[:20]
    return json.dumps(out, allow_nan=False)


def _mutable_state(args, kwargs):
    """{position or keyword: fingerprint} of the arguments that can change in place (cheap:
    bytes of an array, a pickle of a list or dict; what cannot be pickled is not followed)."""
    import pickle

    import numpy as np

    def fingerprint(value):
        if type(value) is np.ndarray:
            return (value.dtype.str, value.shape, value.tobytes())
        try:
            return pickle.dumps(value, protocol=4)
        except Exception:
            return None

    kinds = (list, dict, np.ndarray)
    state = {i: fingerprint(a) for i, a in enumerate(args) if type(a) in kinds}
    state.update({k: fingerprint(v) for k, v in kwargs.items() if type(v) in kinds})
    return {key: value for key, value in state.items() if value is not None}


def kernel_describe(user_ns, names):
    """In the kernel: for each name, "callable", "missing", {"module": name} or its value."""
    import types

    out = {}
    for name in names:
        if name not in user_ns:
            out[name] = "missing"
        elif isinstance(user_ns[name], types.ModuleType):
            out[name] = {"module": str(getattr(user_ns[name], "__name__", ""))}
        elif callable(user_ns[name]):
            out[name] = "callable"
        else:
            out[name] = {"value": encode(user_ns[name])}
    return json.dumps(out, allow_nan=False)
