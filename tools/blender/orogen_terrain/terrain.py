"""A terrain object: its document (the project text in `obj.orogen_terrain.project`), its parameters'
panel items, and regeneration of its mesh in place."""
import zlib

import bpy
from bpy.app.handlers import persistent

from . import engine, terrain_mesh

documents = engine.Documents()
_results = {}   # object pointer -> ((text, size, seed), result): the last evaluation, for the export
_quiet = [0]    # > 0 while the add-on itself writes panel values: their update callbacks do nothing
_pending = set()  # pointers of the objects whose regeneration waits for the debounce timer
DELAY_S = 0.2   # a panel change regenerates this long after the last one (a dragged slider: once)
MESH_KEY = "orogen_key"  # custom property on the mesh: key_text() of the evaluation it shows


class Quiet:
    def __enter__(self):
        _quiet[0] += 1

    def __exit__(self, *exc):
        _quiet[0] -= 1


def quiet():
    return _quiet[0] > 0


def addon_paths():
    """The add-on preference's module folder, if any."""
    addon = bpy.context.preferences.addons.get(__package__)
    path = getattr(addon.preferences, "module_path", "") if addon else ""
    return [bpy.path.abspath(path)] if path else []


def require_module():
    m = engine.module(addon_paths())
    if m is None:
        raise RuntimeError(engine.import_error())
    return m


def document(obj):
    s = obj.orogen_terrain
    require_module()
    return documents.get(obj.as_pointer(), s.project, s.base_dir)


def store(obj, doc):
    """Saves the document's text into the object (what a .blend keeps)."""
    text = engine.to_text(doc)
    obj.orogen_terrain.project = text
    documents.put(obj.as_pointer(), text, doc)


def fill_params(obj, doc):
    """The panel's node and parameter items from the document."""
    s = obj.orogen_terrain
    expanded = {n.node_id: n.expanded for n in s.nodes}
    with Quiet():
        s.params.clear()
        s.nodes.clear()
        for n in doc.nodes:
            item = s.nodes.add()
            item.node_id, item.node_name, item.node_type = n.id, n.name or n.id, n.type
            item.expanded = expanded.get(n.id, False)
        for d in engine.describe(doc):
            p = s.params.add()
            p.node_id, p.key, p.label, p.kind = d["node_id"], d["key"], d["label"], d["kind"]
            p.min, p.max, p.unit, p.help, p.allowed = d["min"], d["max"], d["unit"], d["help"], d["allowed"]
            p.choices = "\n".join(d["choices"])
            write_value(p, d["value"])


def write_value(p, value):
    with Quiet():
        if p.kind == "FLOAT":
            p.float_value = float(value)
        elif p.kind == "INT":
            p.int_value = int(value)
        elif p.kind == "BOOL":
            p.bool_value = value if isinstance(value, bool) else str(value).lower() in ("1", "true", "yes", "on")
        elif p.kind == "ENUM":
            p.enum_value = str(value)
        else:
            p.text_value = str(value)


def read_value(p):
    """The item's value for doc.set(): a float property holds float32, so its shortest 7-digit decimal
    (0.13, not 0.12999999523) is what the user typed."""
    return {"FLOAT": lambda: float(f"{p.float_value:.7g}"), "INT": lambda: p.int_value, "BOOL": lambda: p.bool_value,
            "ENUM": lambda: p.enum_value, "TEXT": lambda: p.text_value}[p.kind]()


def key(s):
    """What an evaluation depends on: the project text, the size and the seed."""
    return s.project, (None if s.own_size else s.size), s.seed_ok


def key_text(s):
    """key(s) as a short stable text (CRC-32), kept on the mesh so that undo can tell a stale mesh."""
    project, size, seed = key(s)
    return f"{zlib.crc32(f'{size} {seed} '.encode() + project.encode()):08x}"


def schedule(obj):
    """Regenerates obj DELAY_S after the last call (the panel's update callbacks): a slider's every step
    does not evaluate on the interface thread, only its last."""
    _pending.add(obj.as_pointer())
    if bpy.app.timers.is_registered(_flush_timer):
        bpy.app.timers.unregister(_flush_timer)
    bpy.app.timers.register(_flush_timer, first_interval=DELAY_S)


def flush():
    """Regenerates now every terrain a change has scheduled (what the timer does; scripts that change
    parameters and read the mesh at once call it, as no timer runs while a script does)."""
    if bpy.app.timers.is_registered(_flush_timer):
        bpy.app.timers.unregister(_flush_timer)
    keys = set(_pending)
    _pending.clear()
    for obj in bpy.data.objects if keys else ():
        if obj.as_pointer() in keys and obj.type == "MESH" and obj.orogen_terrain.project:
            regenerate_reporting(obj)
    for window in getattr(bpy.context.window_manager, "windows", ()) if keys else ():
        for area in window.screen.areas:
            if area.type == "VIEW_3D":
                area.tag_redraw()


def _flush_timer():
    flush()
    return None  # once


def cancel_pending():
    """Drops scheduled regenerations (the add-on being disabled)."""
    _pending.clear()
    if bpy.app.timers.is_registered(_flush_timer):
        bpy.app.timers.unregister(_flush_timer)


@persistent
def undo_changed(*_args):
    """After an undo or redo: a terrain whose mesh is not its document's (a step saved between a change and
    its delayed regeneration) is scheduled again."""
    for obj in bpy.data.objects:
        s = obj.orogen_terrain if obj.type == "MESH" else None
        if s is not None and s.project and obj.data.get(MESH_KEY) != key_text(s):
            schedule(obj)


def regenerate(obj):
    """Evaluates the object's document and puts it into its mesh (same object, same mesh datablock)."""
    s = obj.orogen_terrain
    _pending.discard(obj.as_pointer())
    doc = document(obj)
    result, ms = engine.evaluate(doc, None if s.own_size else s.size, engine.parse_seed(s.seed_ok))
    sx, sy = engine.world_size(result)
    terrain_mesh.apply_heights(obj.data, result.heights, sx, sy)
    colour = getattr(result, "colour", None) if s.use_colours else None
    has_colour = terrain_mesh.apply_colours(obj.data, colour)
    terrain_mesh.ensure_material(obj, has_colour)
    _results[obj.as_pointer()] = (key(s), result)
    obj.data[MESH_KEY] = key_text(s)
    h, w = result.heights.shape
    s.status = f"{w} x {h} vertices, {sx:g} x {sy:g} m, evaluated in {ms:.0f} ms"
    s.error = ""
    return result


def result(obj):
    """The evaluation the mesh shows (evaluated again if the cached one is not the current document's)."""
    s = obj.orogen_terrain
    hit = _results.get(obj.as_pointer())
    if hit is not None and hit[0] == key(s):
        return hit[1]
    return regenerate(obj)


def regenerate_reporting(obj):
    """regenerate(), its failure kept in the panel's error line instead of raised."""
    try:
        regenerate(obj)
        return True
    except (RuntimeError, ValueError) as e:
        obj.orogen_terrain.error = str(e)
        return False


def set_param(p):
    """A panel item's new value: set in the document with the core's validation, then regenerated; a
    refused value is put back and the core's message shown."""
    obj = p.id_data
    doc = document(obj)
    try:
        doc.set(f"{p.node_id}.{p.key}", read_value(p))
    except ValueError as e:
        obj.orogen_terrain.error = str(e)
        write_value(p, engine.param_value(doc, p.node_id, p.key))
        return
    store(obj, doc)
    schedule(obj)


def set_seed(s):
    """The panel's seed text: a valid one is kept (as its plain decimal) and regenerates; a refused one is
    put back and the message shown."""
    try:
        value = engine.parse_seed(s.seed)
    except ValueError as e:
        s.error = str(e)
        with Quiet():
            s.seed = s.seed_ok
        return
    with Quiet():
        s.seed = s.seed_ok = str(value)
    if s.project:
        schedule(s.id_data)


def create(context, kind, name_or_path, size, seed, name="Orogen Terrain"):
    """A new terrain object at the 3D cursor from a preset or project file (size None: at the project's own
    width x height). It is evaluated before it is linked into the scene: when that fails the object and its
    mesh are removed and the error raised."""
    require_module()
    doc, base_dir, label = engine.open_source(kind, name_or_path)
    me = bpy.data.meshes.new(name)
    obj = bpy.data.objects.new(name, me)
    try:
        s = obj.orogen_terrain
        with Quiet():
            s.base_dir, s.source, s.seed, s.seed_ok = base_dir, label, str(seed), str(seed)
            s.own_size = size is None
            s.size = max(doc.size) if size is None else size
        store(obj, doc)
        fill_params(obj, doc)
        res = regenerate(obj)
    except BaseException:
        discard(obj)
        raise
    context.collection.objects.link(obj)
    obj.location = context.scene.cursor.location
    for o in context.selected_objects:
        o.select_set(False)
    obj.select_set(True)
    context.view_layer.objects.active = obj
    fit_view_clipping(context, max(engine.world_size(res)))
    return obj


def discard(obj):
    """Removes a terrain object that never made it into the scene, with its mesh and the add-on's material."""
    key, me = obj.as_pointer(), obj.data
    documents.forget(key)
    _results.pop(key, None)
    mats = [m for m in me.materials if m is not None]
    bpy.data.objects.remove(obj)
    bpy.data.meshes.remove(me)
    for m in mats:
        if m.users == 0:
            bpy.data.materials.remove(m)


def fit_view_clipping(context, extent):
    """Kilometres of terrain lie beyond the 3D views' default 1000 m clip distance: push it out."""
    screen = getattr(context, "screen", None)
    for area in screen.areas if screen else ():
        for space in area.spaces:
            if space.type == "VIEW_3D" and space.clip_end < 4.0 * extent:
                space.clip_end = 4.0 * extent
