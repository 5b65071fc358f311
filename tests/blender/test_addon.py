"""The Blender add-on, headless: run by run_blender_test.sh as
  blender -b --factory-startup --python-exit-code 1 --python test_addon.py -- ZIP REFDIR OUTDIR
REFDIR holds what `orogen generate --preset alpine --size 129 --seed 3` wrote: ref.asc (+ .json), ref.png
(+ .json) and ref-octaves6.asc (the same with --set ridges.octaves=6). Any failure exits 1."""
import json
import os
import sys

import bpy
import numpy as np

ZIP, REF, OUT = sys.argv[sys.argv.index("--") + 1:][:3]
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)
    return ok


def read_asc(path):
    """An ESRI ASCII grid's samples (float32, row 0 = north): its text is each float's shortest decimal."""
    return np.loadtxt(path, skiprows=6, dtype=np.float64).astype(np.float32)


def heights(obj):
    co = np.empty(len(obj.data.vertices) * 3, dtype=np.float32)
    obj.data.vertices.foreach_get("co", co)
    return co.reshape(-1, 3)


def param(obj, node_id, key):
    return next(p for p in obj.orogen_terrain.params if p.node_id == node_id and p.key == key)


class Layout:
    """Stands in for a panel's layout (panels are not drawn in background mode): records what draw() puts in
    and checks that every prop() names a property its data has."""

    def __init__(self, log):
        self.log = log

    def prop(self, data, name, **_kw):
        ok = name in data.bl_rna.properties
        self.log.append(("prop", name, ok))

    def label(self, text="", **_kw):
        self.log.append(("label", text, True))

    def operator(self, idname, **_kw):
        mod, op = idname.split(".")
        self.log.append(("operator", idname, hasattr(getattr(bpy.ops, mod), op)))

    def __getattr__(self, _name):  # row(), column(), box(), split(): more of the same
        return lambda *a, **k: self


def check_panel(mod, obj):
    log = []
    cls = mod.ui.VIEW3D_PT_orogen_terrain
    panel = type("P", (), {"layout": Layout(log), "draw_node": staticmethod(cls.draw_node)})()
    cls.draw(panel, bpy.context)
    bad = [e for e in log if not e[2]]
    props = sum(1 for e in log if e[0] == "prop")
    check(not bad and props > len(obj.orogen_terrain.nodes) + 3,
          f"the panel draws {props} properties, every one known: {bad or 'ok'}")


def install():
    user_scripts = os.environ["BLENDER_USER_SCRIPTS"]
    bpy.ops.preferences.addon_install(filepath=ZIP, overwrite=True)
    bpy.ops.preferences.addon_enable(module="orogen_terrain")
    import orogen_terrain  # noqa: PLC0415
    orogen = orogen_terrain.engine.module()
    check(orogen is not None, f"the add-on imports orogen {orogen_terrain.engine.import_error()}")
    check("orogen_terrain" in bpy.context.preferences.addons, "the add-on is enabled")
    check(orogen_terrain.__file__.startswith(user_scripts), f"the add-on runs from the zip's install: "
          f"{orogen_terrain.__file__}")
    print("orogen module:", orogen.__file__, flush=True)
    if not os.environ.get("OROGEN_PYTHONPATH"):  # then the zip's own copy, not one elsewhere on sys.path
        lib = os.path.join(os.path.dirname(orogen_terrain.__file__), "lib")
        check(orogen.__file__.startswith(lib + os.sep), f"orogen is imported from the add-on's lib/")
    return orogen_terrain


def check_grid(obj, side, ref, what):
    """Vertex count, extents, the north-west vertex and every height against the CLI's export."""
    co = heights(obj)
    w, h = side["width"], side["height"]
    sx, sy = side["size_m"]["x"], side["size_m"]["z"]
    check(len(co) == w * h, f"{what}: {len(co)} vertices == {w} x {h}")
    check(np.isclose(co[:, 0].min(), -sx / 2) and np.isclose(co[:, 0].max(), sx / 2), f"{what}: X spans "
          f"{co[:, 0].min():g}..{co[:, 0].max():g} == -+{sx / 2:g} m")
    check(np.isclose(co[:, 1].min(), -sy / 2) and np.isclose(co[:, 1].max(), sy / 2), f"{what}: Y spans "
          f"{co[:, 1].min():g}..{co[:, 1].max():g} == -+{sy / 2:g} m")
    check(abs(co[:, 2].min() - side["min_height_m"]) < 1e-3 and abs(co[:, 2].max() - side["max_height_m"]) < 1e-3,
          f"{what}: Z spans {co[:, 2].min():.4f}..{co[:, 2].max():.4f} == the sidecar's "
          f"{side['min_height_m']:.4f}..{side['max_height_m']:.4f} m")
    nw = co[0]
    check(nw[0] == np.float32(-sx / 2) and nw[1] == np.float32(sy / 2) and nw[2] == ref[0, 0],
          f"{what}: the north-west vertex {tuple(nw)} == (-X/2, +Y/2, {ref[0, 0]})")
    check(np.array_equal(co[:, 2].reshape(h, w), ref), f"{what}: every height equals the CLI's .asc")


MISSING_IMAGE = """<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="65" height="65" size-m="1000" max-height-m="500" seed="1"/>
  <node id="dem" type="image" name="DEM" enabled="true" x="0" y="0"><param key="path" value="missing.png"/></node>
</orogen-project>
"""


def check_failed_add():
    """A project whose evaluation fails (an image node's file is missing): the Add is cancelled with the
    error, and leaves no object, mesh or material behind."""
    path = os.path.join(OUT, "missing-image.xml")
    with open(path, "w") as f:
        f.write(MISSING_IMAGE)
    counts = lambda: (len(bpy.data.objects), len(bpy.data.meshes), len(bpy.data.materials))  # noqa: E731
    before = counts()
    try:
        r = bpy.ops.mesh.orogen_terrain_add(source="FILE", filepath=path, size=65)
    except RuntimeError as e:  # bpy.ops raises the operator's ERROR report as RuntimeError
        r = str(e)
    check("no such file" in str(r), f"a failed Add is cancelled with the error: {r}")
    check(counts() == before, f"a failed Add leaves nothing behind: {before} -> {counts()} objects, meshes, "
          "materials")


def check_aspect(orogen):
    """A 257 x 129, 20 km project keeps its aspect: at Size 129 it is 129 x 65 vertices over 20000 x 10000 m
    (the module's evaluate at size=(129, 65)); with the project's own size, 257 x 129."""
    doc = orogen.Document.preset("alpine")
    for k, v in (("terrain.width", 257), ("terrain.height", 129), ("terrain.size_m", 20000)):
        doc.set(k, v)
    path = os.path.join(OUT, "wide.xml")
    doc.save(path)
    for own, (w, h) in ((False, (129, 65)), (True, (257, 129))):
        r = bpy.ops.mesh.orogen_terrain_add(source="FILE", filepath=path, size=129, own_size=own, seed="3")
        obj = bpy.context.active_object
        co = heights(obj)
        what = f"a 257 x 129 project at size 129{' (its own size)' if own else ''}"
        check(r == {"FINISHED"} and len(co) == w * h, f"{what}: {len(co)} vertices == {w} x {h}")
        span = (float(co[:, 0].max() - co[:, 0].min()), float(co[:, 1].max() - co[:, 1].min()))
        check(np.allclose(span, (20000, 10000)), f"{what}: spans {span[0]:g} x {span[1]:g} m == 20000 x 10000")
        ref = orogen.Document.load(path).evaluate(size=(w, h), seed=3).heights
        check(np.array_equal(co[:, 2].reshape(h, w), ref), f"{what}: heights equal evaluate(size=({w}, {h}))")
        me = obj.data
        bpy.data.objects.remove(obj)
        bpy.data.meshes.remove(me)


def check_user_material(obj):
    """The add-on edits only the material it made (tagged); a user's material in its slot is left alone."""
    ours = obj.data.materials[0]
    check(bool(ours.get("orogen_terrain")), "the add-on's material carries its tag")
    user = bpy.data.materials.new("User rock")
    user.use_nodes = True
    bsdf = next(n for n in user.node_tree.nodes if n.type == "BSDF_PRINCIPLED")
    bsdf.inputs["Roughness"].default_value = 0.25
    bsdf.inputs["Base Color"].default_value = (0.8, 0.1, 0.1, 1.0)
    obj.data.materials[0] = user
    r = bpy.ops.object.orogen_regenerate()
    kept = (round(bsdf.inputs["Roughness"].default_value, 4),
            tuple(round(v, 4) for v in bsdf.inputs["Base Color"].default_value),
            sorted(n.type for n in user.node_tree.nodes))
    check(r == {"FINISHED"} and obj.data.materials[0] == user and kept == (0.25, (0.8, 0.1, 0.1, 1.0),
          ["BSDF_PRINCIPLED", "OUTPUT_MATERIAL"]), f"regenerate leaves a user's material alone: {kept}")
    obj.data.materials[0] = ours
    bpy.data.materials.remove(user)


def check_undo_stale(mod, obj):
    """After an undo, a mesh that is not its document's (its key differs) is scheduled again."""
    obj.data["orogen_key"] = "stale"
    mod.terrain.undo_changed(bpy.context.scene)
    check(obj.as_pointer() in mod.terrain._pending, "undo: a stale mesh is scheduled for regeneration")
    mod.terrain.flush()
    check(obj.data["orogen_key"] == mod.terrain.key_text(obj.orogen_terrain), "and regenerated by the timer")


def check_seeds(mod):
    """Seeds run to 4294967295 (beyond a Blender int): accepted by Add and the panel; out of range refused
    with the allowed range and put back; -1 is the project's own."""
    orogen = mod.engine.module()

    def ref(seed):
        return orogen.Document.preset("alpine").evaluate(size=65, seed=seed).heights.ravel()
    r = bpy.ops.mesh.orogen_terrain_add(source="PRESET", preset="alpine", size=65, seed="4294967295")
    obj = bpy.context.active_object
    s = obj.orogen_terrain
    check(r == {"FINISHED"} and np.array_equal(heights(obj)[:, 2], ref(4294967295)),
          f"Add with seed 4294967295: {r}, the module's heights for that seed")
    s.seed = "4294967296"
    check(s.seed == "4294967295" and "0 to 4294967295" in s.error, f"seed 4294967296 is refused: '{s.error}'")
    s.seed = "-1"
    mod.terrain.flush()
    check(np.array_equal(heights(obj)[:, 2], ref(None)), "seed -1: the project's own seed")
    try:
        r = bpy.ops.mesh.orogen_terrain_add(source="PRESET", preset="alpine", size=65, seed="-2")
    except RuntimeError as e:
        r = str(e)
    check("0 to 4294967295" in str(r), f"Add with seed -2 is refused: {r}")
    me = obj.data
    bpy.data.objects.remove(obj)
    bpy.data.meshes.remove(me)


def check_preset_items(mod):
    """The Add operator's preset list: a placeholder while the module cannot be imported, the presets once it
    can (not the placeholder cached for good)."""
    ops, engine = mod.ops, mod.engine
    real_module = engine.module
    ops._preset_items.clear()  # as if first listed while the module was missing
    ops._presets_found[0] = False
    engine.module = lambda *_a: None
    missing = [i[1] for i in ops._presets(None, bpy.context)]
    engine.module = real_module
    present = [i[0] for i in ops._presets(None, bpy.context)]
    check(missing == ["(orogen module not found)"] and "alpine" in present,
          f"the preset list follows the module: {missing} without it, {len(present)} presets with it")


def main():
    mod = install()
    check_preset_items(mod)
    check_failed_add()
    check_aspect(mod.engine.module())
    check_seeds(mod)
    side = json.load(open(os.path.join(REF, "ref.asc.json")))
    ref = read_asc(os.path.join(REF, "ref.asc"))
    r = bpy.ops.mesh.orogen_terrain_add(source="PRESET", preset="alpine", size=129, seed="3")
    check(r == {"FINISHED"}, f"Add > Mesh > Orogen Terrain: {r}")
    obj = bpy.context.active_object
    me_ptr, obj_ptr = obj.data.as_pointer(), obj.as_pointer()
    check_grid(obj, side, ref, "alpine 129 seed 3")
    s = obj.orogen_terrain
    check("<orogen-project" in s.project, "the project text lives in the object")
    check(any(n.node_id == "ridges" for n in s.nodes) and len(s.params) > 10,
          f"the panel lists {len(s.nodes)} nodes and {len(s.params)} parameters")
    attr = obj.data.color_attributes.get("orogen_colour")
    check(attr is not None and len(attr.data) == len(obj.data.vertices), "material layers: a colour attribute")
    mat = obj.data.materials[0] if obj.data.materials else None
    check(mat is not None and any(n.type == "VERTEX_COLOR" and n.layer_name == "orogen_colour"
                                  for n in mat.node_tree.nodes), "its material reads the colour attribute")
    uv = obj.data.uv_layers.get("UVMap")
    check(uv is not None and tuple(uv.data[0].uv) == (0.0, 1.0), "a UV map with the north-west corner at (0, 1)")
    for n in s.nodes:
        n.expanded = True
    check_panel(mod, obj)
    before = heights(obj)[:, 2].copy()

    octaves = param(obj, "ridges", "octaves")
    octaves.int_value = 6  # the panel's update: doc.set, then a regeneration DELAY_S after the last change
    waiting = np.array_equal(heights(obj)[:, 2], before)
    timer = bpy.app.timers.is_registered(mod.terrain._flush_timer)
    check(waiting and timer, f"a parameter change regenerates on a timer, not at once (mesh unchanged: {waiting}, "
          f"timer registered: {timer})")
    mod.terrain.flush()  # no timer runs while this script does: what it would do
    after = heights(obj)[:, 2]
    check(bpy.context.active_object.as_pointer() == obj_ptr and obj.data.as_pointer() == me_ptr,
          "a parameter change keeps the object and its mesh datablock")
    check(not np.array_equal(before, after), "ridges.octaves=6 changes the heights")
    check(np.array_equal(after.reshape(ref.shape), read_asc(os.path.join(REF, "ref-octaves6.asc"))),
          "ridges.octaves=6 equals orogen generate --set ridges.octaves=6")
    check('key="octaves" value="6"' in s.project, "the object's project text has the new value")

    octaves.int_value = 99  # refused by the core's validation: put back, message shown
    check(octaves.int_value == 6 and "octaves" in s.error, f"a bad value is refused: '{s.error}'")
    octaves.int_value = 8
    mod.terrain.flush()
    check_grid(obj, side, ref, "back to octaves 8")

    check_user_material(obj)
    check_undo_stale(mod, obj)

    png = os.path.join(OUT, "addon.png")
    r = bpy.ops.object.orogen_export_heightmap(filepath=png, bits="16")
    check(r == {"FINISHED"}, f"export: {r}")
    same = open(png, "rb").read() == open(os.path.join(REF, "ref.png"), "rb").read()
    check(same, "the add-on's PNG export has the bytes of orogen generate's")
    mine, theirs = (json.load(open(p + ".json")) for p in (png, os.path.join(REF, "ref.png")))
    check(mine.get("samples") == theirs.get("samples"), "its sidecar's samples hash equals the CLI's")

    for ext in ("png", "exr", "asc"):  # the default bits (Auto): each format's own
        path = os.path.join(OUT, f"auto.{ext}")
        try:
            r = bpy.ops.object.orogen_export_heightmap(filepath=path)
        except RuntimeError as e:
            r = str(e)
        check(r == {"FINISHED"} and os.path.exists(path + ".json"), f"export .{ext} with the default bits: {r}")
    check(open(os.path.join(OUT, "auto.png"), "rb").read() == open(os.path.join(REF, "ref.png"), "rb").read(),
          "the default bits' PNG is orogen generate's (16-bit)")
    check(np.array_equal(read_asc(os.path.join(OUT, "auto.asc")), ref), "the default bits' .asc is the CLI's")

    blend, name = os.path.join(OUT, "terrain.blend"), obj.name
    bpy.ops.wm.save_as_mainfile(filepath=blend)
    bpy.ops.wm.open_mainfile(filepath=blend)
    obj = bpy.data.objects[name]
    bpy.context.view_layer.objects.active = obj
    obj.data.vertices[0].co.z = -1.0
    r = bpy.ops.object.orogen_regenerate()
    check(r == {"FINISHED"}, "a reopened .blend regenerates from the project text it kept")
    check_grid(obj, side, ref, "reopened")


main()
if failures:
    print(f"{len(failures)} check(s) failed:\n  " + "\n  ".join(failures), flush=True)
    sys.exit(1)
print("all Blender add-on checks passed", flush=True)
