"""Plain data between the student's kernel and the grader: the only thing that crosses.

A test cell runs in the grader's process; each call of a student function goes to the kernel
as plain data and comes back as plain data (or as the exception raised). :func:`encode` turns
a value into JSON-ready data, :func:`decode` turns it back; nothing else is ever rebuilt, so
an object with a rigged ``==`` or a patched numpy in the kernel cannot reach a test.

Encoded forms: JSON numbers, strings, booleans and null as themselves (floats as
``{"f": repr}`` so that NaN and infinities survive), ``{"l": [...]}`` a list, ``{"t": [...]}``
a tuple, ``{"d": [[key, value], ...]}`` a dict, ``{"c": [re, im]}`` a complex,
``{"a": base64, "dtype": str, "shape": [...]}`` a numeric numpy array, and
``{"o": type name, "r": repr}`` anything else (decoded as an :class:`Opaque`, which no
conversion to a number accepts).

The kernel runs this very file's source (see :data:`KERNEL_SIDE`), so keep it to the standard
library and numpy.
"""

import base64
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
        return value if abs(value) < 2**63 else {"o": "int", "r": str(value)[:200]}
    if kind is float:
        return {"f": repr(value)}
    if kind is complex:
        return {"c": [repr(value.real), repr(value.imag)]}
    if kind in (list, tuple):
        if len(value) > MAX_ITEMS:
            return {"o": kind.__name__, "r": f"{len(value)} items"}
        return {"l" if kind is list else "t": [encode(v, depth + 1) for v in value]}
    if kind is dict:
        return {"d": [[encode(k, depth + 1), encode(v, depth + 1)] for k, v in value.items()]}
    if kind is np.ndarray and value.dtype.kind in NUMERIC_KINDS and value.size <= MAX_ITEMS:
        data = np.ascontiguousarray(value)
        return {"a": base64.b64encode(data.tobytes()).decode("ascii"),
                "dtype": data.dtype.str, "shape": list(data.shape)}
    if isinstance(value, np.generic) and value.dtype.kind in NUMERIC_KINDS:
        return {"a": base64.b64encode(np.asarray(value).tobytes()).decode("ascii"),
                "dtype": value.dtype.str, "shape": None}
    try:
        text = repr(value)[:200]
    except BaseException:  # a repr that raises: the type name is enough
        text = "?"
    return {"o": type(value).__name__, "r": text}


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
    if "l" in data:
        return [decode(v) for v in data["l"]]
    if "t" in data:
        return tuple(decode(v) for v in data["t"])
    if "d" in data:
        return {_hashable(decode(k)): decode(v) for k, v in data["d"]}
    if "a" in data:
        dtype = np.dtype(data["dtype"])
        if dtype.kind not in NUMERIC_KINDS:
            raise ValueError(f"not a numeric dtype: {dtype}")
        flat = np.frombuffer(base64.b64decode(data["a"]), dtype=dtype).copy()
        if data["shape"] is None:
            return flat[0]
        return flat.reshape(data["shape"])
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

    bases = [k.__name__ for k in type(error).__mro__
             if getattr(builtins, k.__name__, None) is k and issubclass(k, BaseException)]
    tb, origin = error.__traceback__, None
    while tb is not None:
        origin = tb.tb_frame.f_globals.get("__name__")
        tb = tb.tb_next
    try:
        message = str(error)[:2000]
    except BaseException:
        message = "?"
    return {"type": type(error).__name__, "bases": bases, "message": message,
            "origin": origin if isinstance(origin, str) else None}


def kernel_call(user_ns, name, payload):
    """In the kernel: call user_ns[name](*args, **kwargs) and encode the outcome as JSON."""
    try:
        args, kwargs = loads(payload)
        value = user_ns[name](*args, **kwargs)
        return json.dumps({"value": encode(value)}, allow_nan=False)
    except Exception as error:
        return json.dumps({"error": error_data(error)})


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
