"""The add-on's side of the `orogen` module, without bpy: finding the module, a document kept as project
text, its parameters as plain records, and evaluation.

The project text (the XML of a project file) is what the object keeps: `to_text()` and `from_text()` turn a
live `orogen.Document` into it and back, and `Documents` caches the live document of each object for as
long as its text is unchanged (an undo or a reopened .blend brings back older text: it is parsed again).
"""
import os
import sys
import time

# The compiled module ships inside the add-on, in lib/ (orogen.cpython-*.so and orogen.pyi): lib/ rather
# than the package's own folder, so that putting it on sys.path does not expose the add-on's modules.
LIB_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib")

_module = None
_import_error = ""


def search_paths(extra=()):
    """Where `orogen` is looked for, in order: the add-on's lib/, $OROGEN_PYTHONPATH, the preference."""
    paths = [LIB_DIR]
    paths += [p for p in os.environ.get("OROGEN_PYTHONPATH", "").split(os.pathsep) if p]
    paths += [p for p in extra if p]
    return paths


def module(extra_paths=()):
    """The `orogen` module, imported on first use; None when it cannot be (see import_error())."""
    global _module, _import_error
    if _module is not None:
        return _module
    for path in reversed(search_paths(extra_paths)):
        if os.path.isdir(path) and path not in sys.path:
            sys.path.insert(0, path)
    try:
        import orogen  # noqa: PLC0415 (imported late: its folder is only known now)
    except ImportError as e:
        _import_error = (f"cannot import the orogen module ({e}); looked in "
                         + ", ".join(search_paths(extra_paths)) + " and sys.path")
        return None
    _module = orogen
    _import_error = ""
    return _module


def import_error():
    return _import_error


def presets():
    m = module()
    return list(m.Document.presets()) if m else []


# ---- documents as text ----------------------------------------------------------------------------------

def to_text(doc):
    """The document's project XML."""
    return doc.to_xml()


def from_text(text, base_dir=""):
    """A document from project XML; relative file paths in it resolve against base_dir."""
    return module().Document.from_xml(text, base_dir=base_dir)


def open_source(kind, name_or_path):
    """(document, base_dir, label) for a preset name (kind "PRESET") or a project file (kind "FILE")."""
    m = module()
    if kind == "PRESET":
        return m.Document.preset(name_or_path), "", f"preset {name_or_path}"
    path = os.path.abspath(os.path.expanduser(name_or_path))
    return m.Document.load(path), os.path.dirname(path), path


class Documents:
    """Live documents by key (an object's pointer), each valid while the object's text is the one cached."""

    def __init__(self):
        self._docs = {}

    def get(self, key, text, base_dir):
        hit = self._docs.get(key)
        if hit is not None and hit[0] == text:
            return hit[1]
        doc = from_text(text, base_dir)
        self._docs[key] = (text, doc)
        return doc

    def put(self, key, text, doc):
        self._docs[key] = (text, doc)

    def forget(self, key):
        self._docs.pop(key, None)


# ---- parameters -----------------------------------------------------------------------------------------

KINDS = ("FLOAT", "INT", "BOOL", "ENUM", "TEXT")


def _kind(p):
    choices = list(getattr(p, "choices", None) or [])
    kind = str(getattr(p, "kind", getattr(p, "type", "float"))).lower()
    if choices or kind in ("enum", "choice"):
        return "ENUM"
    for name, k in (("int", "INT"), ("bool", "BOOL"), ("text", "TEXT"), ("str", "TEXT")):
        if kind.startswith(name):
            return k
    return "FLOAT"


def _items(params):
    if hasattr(params, "items"):
        return list(params.items())
    return [(p.key, p) for p in params]


def describe(doc):
    """Every node's parameters as dicts: node_id, node_name, node_type, key, label, kind (KINDS), value,
    min, max, unit, help, allowed (the range in words), choices (list of names; an enum's value is its name)."""
    out = []
    for n in doc.nodes:
        for key, p in _items(n.params):
            kind = _kind(p)
            choices = [str(c) for c in (getattr(p, "choices", None) or [])]
            value = p.value
            if kind == "ENUM" and not isinstance(value, str) and choices:
                value = choices[int(value)]
            if kind == "INT" and not -2**31 <= int(value) < 2**31:  # beyond a Blender int: edited as text
                kind, value = "TEXT", str(value)
            out.append(dict(node_id=n.id, node_name=n.name or n.id, node_type=n.type, key=key,
                            label=str(getattr(p, "label", "") or key), kind=kind, value=value,
                            min=float(getattr(p, "min", 0.0) or 0.0), max=float(getattr(p, "max", 0.0) or 0.0),
                            unit=str(getattr(p, "unit", "") or ""), help=str(getattr(p, "help", "") or ""),
                            allowed=str(getattr(p, "allowed", "") or ""), choices=choices))
    return out


def param_value(doc, node_id, key):
    for d in describe(doc):
        if d["node_id"] == node_id and d["key"] == key:
            return d["value"]
    return None


# ---- evaluation -----------------------------------------------------------------------------------------

def samples(project_size, size):
    """(width, height) to evaluate a project of project_size (W, H) at: size None keeps it; else the longer
    side gets `size` samples and the other its share of the intervals, rounded (257 x 129 at 129: 129 x 65),
    so the world keeps its aspect (the module then keeps the world's width in metres)."""
    pw, ph = (int(v) for v in project_size)
    if size is None:
        return pw, ph
    size = int(size)
    if pw == ph:
        return size, size
    long_side, short_side = max(pw, ph), min(pw, ph)
    other = max(2, 1 + int((size - 1) * (short_side - 1) / (long_side - 1) + 0.5))
    return (size, other) if pw > ph else (other, size)


SEED_MAX = 4294967295  # seeds are unsigned 32-bit integers; -1 stands for the project's own


def parse_seed(text):
    """The seed typed as text (a Blender int stops at 2^31 - 1): -1 or 0..4294967295, else ValueError."""
    try:
        value = int(str(text).strip())
    except ValueError:
        value = None
    if value is None or not -1 <= value <= SEED_MAX:
        raise ValueError(f"Seed '{text}' is not allowed: -1 (the project's own) or an integer "
                         f"from 0 to {SEED_MAX}")
    return value


def evaluate(doc, size, seed):
    """(result, milliseconds): the document at samples(doc.size, size) (size None: the project's own
    width x height); seed < 0 keeps the project's seed."""
    t0 = time.perf_counter()
    result = doc.evaluate(size=samples(doc.size, size), seed=None if seed < 0 else int(seed), threads=0)
    return result, (time.perf_counter() - t0) * 1000.0


def world_size(result):
    """(x, y) metres between the west and east, and the north and south edges' samples."""
    h, w = result.heights.shape[:2]
    mpp = float(result.metres_per_pixel)
    return mpp * (w - 1), mpp * (h - 1)
