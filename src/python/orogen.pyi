"""Orogen from Python: documents, evaluation to NumPy arrays, exports, analysis, comparison and rendering.

Build it with the project (CMake option OROGEN_WITH_PYTHON, on when pybind11 and Debian's Python 3 with NumPy
are found); it lands in build/python/ with this file beside it:

    PYTHONPATH=build/python /usr/bin/python3 -c 'import orogen; print(orogen.Document.presets())'

Units: heights in metres, distances in metres, sizes in samples. Arrays are row-major, row 0 the north edge,
column 0 the west edge (as Orogen's exports). Evaluation is deterministic: the same document, size and seed give
the same bits from Python, the CLI (`orogen generate`) and the editor, for any thread count.

Errors: bad values and bad files raise ValueError (the CLI's message, e.g. "node 'ridges': parameter 'octaves':
value 40 is out of range: must be an integer between 1 and 16"); failures at run time (a file that cannot be written,
no Vulkan device) raise RuntimeError; Ctrl+C during evaluate() raises KeyboardInterrupt within 100 ms.
See docs/python.md.
"""

from __future__ import annotations

from typing import Callable, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

HeightArray = npt.NDArray[np.float32]  # H x W float32 metres


class Param:
    """One parameter of a node: its value and its schema (kind, range, unit, choices). A snapshot: change the
    document with Document.set()."""

    key: str
    """Stable identifier used in files and on the command line ("octaves")."""
    label: str
    """Shown in the editor ("Octaves")."""
    kind: str
    """"int", "float", "bool", "enum" or "text"."""
    value: Union[int, float, bool, str]
    """int for int, float for float, bool for bool, the choice's name (str) for enum, str for text."""
    default: Union[int, float, bool, str]
    min: float
    """Inclusive lower bound (enum: 0; bool: 0; text: 0)."""
    max: float
    """Inclusive upper bound (enum: len(choices) - 1; bool: 1)."""
    unit: str
    """"m", "per km", "" ..."""
    choices: list[str]
    """enum only: the names of the values (index == value); empty otherwise."""
    help: str
    """One line, as in the editor's tooltip and docs/nodes.md."""
    per_sample: bool
    """A map may drive it (--link NODE.KEY=OTHER,MIN,MAX)."""
    is_file: bool
    """text only: a file the node reads."""
    allowed: str
    """The allowed range in words: "between 1 and 16", "one of: replace, add, ...", "true or false"."""


class Node:
    """One node of a document (a snapshot: re-read Document.nodes after a change)."""

    id: str
    """Unique within the document; the NODE of "NODE.KEY"."""
    name: str
    """Display name (free text; a unique name also works as NODE)."""
    type: str
    """Node type ("fbm", "stream-power", "image", ...; see docs/nodes.md)."""
    enabled: bool
    params: dict[str, Param]
    """By key, in schema order."""
    inputs: dict[str, str]
    """Input key -> the link "NODE" or "NODE:PORT" it reads ("" when unlinked), in the type's order."""
    ports: list[str]
    """The type's output ports, "height" first (e.g. ["height", "flow"] for erosion)."""


class Link:
    """One edge of the graph: `target`'s input (or driven parameter) `input` reads `source`."""

    source: str
    """"NODE" (its height) or "NODE:PORT"."""
    target: str
    """The reading node's id."""
    input: str
    """The input key ("input", "input2", "mask", ...) or, for a map-driven parameter, the parameter's key."""
    driver: bool
    """True for a map driving a per-sample parameter (then min/max give its range)."""
    min: float
    max: float


class Result:
    """An evaluated terrain. Its arrays share memory with the core's maps (no copy; each array's .base keeps the
    map alive)."""

    heights: HeightArray
    """H x W float32 heights in metres (read-only view of the map; np.array(r.heights) for a writable copy)."""
    metres_per_pixel: float
    """Metres between neighbouring samples (the same along X and Y)."""
    world_size: Tuple[float, float]
    """Extent in metres (x: west to east, y: north to south) of the map (a window's own)."""
    max_height: float
    """The document's maximum height setting in metres (what 1.0 of the core's normalised map stands for)."""
    width: int
    height: int
    outputs: dict[str, npt.NDArray[np.float32]]
    """The `outputs` asked of evaluate(), by the text given ("stream-power:flow"): H x W float32, as the port
    is defined (docs/nodes.md: masks 0..1); a node's height port in metres."""
    colour: Optional[npt.NDArray[np.float32]]
    """H x W x 3 float32 linear RGB of the document's material layers (their albedo, as `orogen render` paints
    them), or None when the document has no layers. Computed on first use (not part of evaluate()'s time),
    then kept."""
    content_key: int
    """The content key (equal keys, equal heights): the history's and `generate --cache`'s key."""
    evaluate_ms: float
    """Wall time of the core's evaluation (as `orogen generate --stats`' evaluate_ms)."""
    window: Optional[Tuple[int, int, int, int]]
    """(x0, y0, width, height) in world samples when evaluated with a window, else None."""
    document: "Document"
    """A copy of the document as evaluated (size and seed applied)."""


class Document:
    """One terrain: terrain settings, nodes and their links, material layers. Plain data: copy with
    copy.copy(doc) or doc.copy()."""

    def __init__(self) -> None:
        """The default preset (as `orogen generate` without a project)."""

    @staticmethod
    def preset(name: str) -> "Document":
        """A built-in preset by name (Document.presets() lists them). ValueError for an unknown name, naming
        the known ones."""

    @staticmethod
    def presets() -> list[str]:
        """The names of the built-in presets, sorted."""

    @staticmethod
    def load(path: str) -> "Document":
        """A project file (.xml). Relative image paths resolve against its folder. ValueError for a file that
        cannot be read or parsed (FILE:LINE: message)."""

    @staticmethod
    def from_xml(text: str, base_dir: str = "") -> "Document":
        """A document from a project file's text (what to_xml() gives). Relative image paths resolve against
        base_dir (empty: the current folder). ValueError for text that cannot be parsed (<xml text>:LINE: message)."""

    def save(self, path: str) -> None:
        """Writes the project file (atomically). RuntimeError when it cannot be written."""

    def to_xml(self) -> str:
        """The project file's text."""

    def copy(self) -> "Document": ...

    @property
    def nodes(self) -> list[Node]:
        """Every node in document (stack) order."""

    @property
    def links(self) -> list[Link]:
        """Every link and parameter driver, in node order then input order."""

    def node(self, id_or_name: str) -> Node:
        """One node by id or unique name. KeyError naming the known ids."""

    @property
    def output(self) -> str:
        """The terrain's port: "NODE" or "NODE:PORT" ("" for a flat terrain)."""

    @property
    def size(self) -> Tuple[int, int]:
        """(width, height) in samples."""

    @property
    def seed(self) -> int: ...
    @property
    def world_size(self) -> float:
        """X extent of the terrain in metres."""

    @property
    def max_height(self) -> float:
        """Metres that the normalised height 1.0 stands for."""

    @property
    def sea_level(self) -> Optional[float]:
        """Sea level in metres, None when the terrain has no sea."""

    @property
    def has_materials(self) -> bool:
        """The document has material layers (Result.colour is then an array)."""

    def get(self, key: str) -> Union[int, float, bool, str]:
        """The value of "NODE.KEY" (NODE an id or unique name), typed as Param.value. Also "terrain.seed",
        "terrain.width", "terrain.height", "terrain.size_m", "terrain.max_height_m", "terrain.sea_level_m"
        (None without a sea). ValueError for an unknown node or key (naming the known ones)."""

    def set(self, key: str, value: Union[int, float, bool, str]) -> None:
        """Sets "NODE.KEY" to value, validated as `orogen generate --set NODE.KEY=VALUE`: numbers, True/False,
        an enum's choice name or index, text. A bad value raises ValueError with the CLI's message (the text
        after "--set NODE.KEY=VALUE: "), naming the node, the key and the allowed range. The terrain keys of
        get() are set the same way (terrain.seed, terrain.width, ...)."""

    def set_image(self, node: str, array: npt.ArrayLike, metres_per_pixel: Optional[float] = ...) -> None:
        """Feeds an H x W array of heights in metres (a DEM read with GDAL or rasterio) to image node `node`
        instead of a file: it is copied once, as float32 (fit set to auto); the node resamples it to the terrain's size as it
        does a file (fit=auto: metres / max_height). metres_per_pixel must be given: a number sets the terrain's
        world size to (W - 1) * metres_per_pixel, so the DEM keeps its scale; None keeps the world size. Each
        call replaces the node's previous array. A document saved afterwards names the
        array as "python-array:..." (it cannot be loaded elsewhere). ValueError for a node that is not an
        image node, an array that is not 2-D, smaller than 2 x 2, larger than 16385 on a side, or holds a
        non-finite value."""

    def evaluate(
        self,
        size: Union[None, int, Tuple[int, int], str] = None,
        seed: Optional[int] = None,
        threads: int = 0,
        outputs: Union[None, str, Sequence[str]] = None,
        window: Optional[Tuple[int, int, int, int]] = None,
        progress: Optional[Callable[[float, str], None]] = None,
    ) -> Result:
        """Evaluates the terrain.

        size: samples on a side (1025), (width, height), "WxH" or an engine preset ("unreal-2017"); None: the
        document's. seed: the global seed (0..4294967295); None: the document's. threads: worker threads
        (0: all cores). outputs: further ports to hand back in Result.outputs ("NODE:PORT", "NODE",
        "outputs.NAME"). window: (x0, y0, width, height) in samples of the world (size), to evaluate a part of
        it placed as the whole world has it (nodes that scale by their input's range, normalise, use the
        window's own range). progress: called on the calling thread with (fraction 0..1, the node being
        worked on) when it changed, at most every 10 ms, and once with 1.0 at the end.

        The GIL is released while the core works (other Python threads run); Ctrl+C (KeyboardInterrupt)
        cancels it within 100 ms (the module polls every 10 ms; a node's own cancel checks bound the rest:
        the stream-power node checks about every 0.5 s at 4097^2). ValueError for a bad argument (the CLI's message), RuntimeError for an
        evaluation error (naming the node)."""


def export(
    heights: Union[Result, npt.ArrayLike],
    path: str,
    bits: Optional[int] = None,
    normalise: str = "minmax",
    flip_y: bool = False,
    big_endian: bool = False,
    mesh_resolution: int = 0,
    mesh_error: float = 0.0,
    png_compression: int = 1,
    sidecar: bool = True,
    metres_per_pixel: Optional[float] = None,
    max_height: Optional[float] = None,
) -> dict:
    """Writes a heightmap file as `orogen generate -o PATH` writes it, with its PATH.json sidecar.

    The format follows the extension: .png .tif .exr .r16/.raw .asc .obj .glb. bits: None (the format's
    default: 16 for PNG/TIFF/RAW, 32 for EXR), 8 or 16 for PNG, 16 or 32 (float metres) for TIFF, 32 for EXR.
    normalise: "minmax" (integer formats span the lowest..highest point) or "range" (0..max height).
    From a Result the file and its sidecar (document included, so `orogen verify` checks it) equal the
    CLI's for the same document, size and seed. From an array (metres) give metres_per_pixel (ValueError without it) and
    optionally max_height (default: the array's highest point). Returns {"path", "sidecar", "warnings"}.
    ValueError for bad options (the CLI's message), RuntimeError when the file cannot be written."""


def analyze(
    heights: Union[Result, npt.ArrayLike],
    metres_per_pixel: Optional[float] = None,
    reference: Union[None, Result, npt.ArrayLike] = None,
    threads: int = 0,
) -> dict:
    """The realism report of `orogen analyze --json` as a dict (hypsometric integral, slopes, depressions,
    drainage density, concavity, Hack's exponent, "realism": slope spread, hilltop curvature, Strahler
    ratio, spectral slope, ...). heights: a Result (its spacing and document) or an H x W array of metres with
    metres_per_pixel. reference: a second terrain for realism.lowpass_correlation (resampled onto this grid)."""


def compare(a: Union[Result, npt.ArrayLike], b: Union[Result, npt.ArrayLike]) -> dict:
    """The statistics of B - A in metres, as `orogen compare A B --stats` prints them: mean_m, mean_abs_m,
    min_m, max_m, max_abs_m, rmse_m, width, height, range_m, b_resampled (B resampled bilinearly onto A's
    grid when their sizes differ). Results of terrains with different world sizes or max heights raise
    ValueError."""


def render(
    doc: Document,
    width: int = 1280,
    height: int = 720,
    camera: Union[None, str, Tuple[float, float, float]] = None,
    size: Optional[int] = 513,
    seed: Optional[int] = None,
    view: Optional[dict[str, Union[str, float, int, bool]]] = None,
    threads: int = 0,
) -> npt.NDArray[np.uint8]:
    """Renders the document headless (Vulkan; lavapipe without a GPU) as `orogen render` does: an
    height x width x 3 uint8 RGB picture. camera: (yaw, pitch, distance) in degrees, degrees, metres
    (distance 0: fit), or "YAW,PITCH,DISTANCE"; None: the project's view. size: the terrain's samples on a
    side (None: the document's). view: {"GROUP.KEY": value} view settings (as `orogen render --view`).
    RuntimeError when this module was built without the renderer or no Vulkan device is found."""


def _map_address(array: npt.NDArray[np.float32]) -> int:
    """Tests: the address of the core map an array from Result shares memory with (0 for other arrays)."""
