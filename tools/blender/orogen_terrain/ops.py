"""Operators: add a terrain, regenerate it, export its heightmap, save its project."""
import bpy
from bpy.props import BoolProperty, EnumProperty, IntProperty, StringProperty
from bpy_extras.io_utils import ExportHelper

from . import engine, terrain

_preset_items = []  # Blender needs dynamic enum items kept alive: this list, refilled in place
_presets_found = [False]


def _presets(_self, _context):
    """The presets, listed once the module is found; until then a placeholder naming the import error,
    looked up again on every call (so a module folder set in the preferences later is picked up)."""
    if not _presets_found[0]:
        names = engine.presets() if engine.module(terrain.addon_paths()) else []
        _preset_items.clear()
        _preset_items.extend((n, n, f"The {n} preset") for n in names)
        _presets_found[0] = bool(names)
        if not names:
            _preset_items.append(("", "(orogen module not found)", engine.import_error()))
    return _preset_items


def _terrain_object(context):
    obj = context.active_object
    return obj if obj is not None and obj.type == "MESH" and obj.orogen_terrain.project else None


class OROGEN_OT_add_terrain(bpy.types.Operator):
    """Add an Orogen terrain from a preset or a project file"""
    bl_idname = "mesh.orogen_terrain_add"
    bl_label = "Orogen Terrain"
    bl_options = {"REGISTER", "UNDO"}

    source: EnumProperty(name="From", items=[("PRESET", "Preset", "A built-in preset"),
                                             ("FILE", "Project file", "An Orogen project (.xml)")])
    preset: EnumProperty(name="Preset", items=_presets)
    filepath: StringProperty(name="Project file", subtype="FILE_PATH")
    size: IntProperty(name="Size", description="Samples (vertices) along the longer side; the other side in "
                      "proportion (the project's aspect)", default=257, min=2, max=4097, soft_max=2049)
    own_size: BoolProperty(name="Project's size", default=False,
                           description="The project's own width x height samples instead of Size")
    seed: StringProperty(name="Seed", default="-1",
                         description="The global seed, 0 to 4294967295 (-1: the project's own)")

    def execute(self, context):
        kind = self.source
        name = self.preset if kind == "PRESET" else bpy.path.abspath(self.filepath)
        if not name:
            self.report({"ERROR"}, "Orogen Terrain: choose a preset or a project file")
            return {"CANCELLED"}
        try:
            seed = engine.parse_seed(self.seed)
            terrain.create(context, kind, name, None if self.own_size else self.size, seed)
        except (RuntimeError, ValueError, OSError) as e:
            self.report({"ERROR"}, f"Orogen Terrain: {e}")
            return {"CANCELLED"}
        return {"FINISHED"}


class OROGEN_OT_regenerate(bpy.types.Operator):
    """Evaluate the terrain's document again and update its mesh"""
    bl_idname = "object.orogen_regenerate"
    bl_label = "Regenerate"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return _terrain_object(context) is not None

    def execute(self, context):
        obj = _terrain_object(context)
        if not terrain.regenerate_reporting(obj):
            self.report({"ERROR"}, obj.orogen_terrain.error)
            return {"CANCELLED"}
        return {"FINISHED"}


class OROGEN_OT_export_heightmap(bpy.types.Operator, ExportHelper):
    """Export the terrain's heightmap with its JSON sidecar, as `orogen generate -o` writes it"""
    bl_idname = "object.orogen_export_heightmap"
    bl_label = "Export Heightmap"
    filename_ext = ".png"
    filter_glob: StringProperty(default="*.png;*.tif;*.tiff;*.exr;*.r16;*.raw;*.asc", options={"HIDDEN"})
    check_extension = None  # keep the extension typed: it picks the format
    bits: EnumProperty(name="Bits", default="AUTO", items=[
        ("AUTO", "Auto", "The format's default: 16-bit integer PNG, TIFF and RAW; 32-bit float EXR and ASC"),
        ("16", "16", "16-bit integer (PNG, TIFF, RAW)"), ("8", "8", "8-bit PNG"),
        ("32", "32", "32-bit float TIFF (EXR and ASC are always float)")])

    @classmethod
    def poll(cls, context):
        return _terrain_object(context) is not None

    def execute(self, context):
        obj = _terrain_object(context)
        try:
            m = terrain.require_module()
            m.export(terrain.result(obj), self.filepath, bits=None if self.bits == "AUTO" else int(self.bits))
        except (RuntimeError, ValueError, OSError) as e:
            self.report({"ERROR"}, f"Orogen export: {e}")
            return {"CANCELLED"}
        self.report({"INFO"}, f"Orogen: wrote {self.filepath} and its sidecar")
        return {"FINISHED"}


class OROGEN_OT_save_project(bpy.types.Operator, ExportHelper):
    """Save the terrain's document as an Orogen project file"""
    bl_idname = "object.orogen_save_project"
    bl_label = "Save Project"
    filename_ext = ".xml"
    filter_glob: StringProperty(default="*.xml", options={"HIDDEN"})

    @classmethod
    def poll(cls, context):
        return _terrain_object(context) is not None

    def execute(self, context):
        try:
            terrain.document(_terrain_object(context)).save(self.filepath)
        except (RuntimeError, ValueError, OSError) as e:
            self.report({"ERROR"}, f"Orogen: {e}")
            return {"CANCELLED"}
        return {"FINISHED"}


CLASSES = (OROGEN_OT_add_terrain, OROGEN_OT_regenerate, OROGEN_OT_export_heightmap, OROGEN_OT_save_project)
