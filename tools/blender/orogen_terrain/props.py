"""The terrain's settings on the object (`Object.orogen_terrain`): the project text, size, seed, and the
panel's node and parameter items."""
import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty, IntProperty,
                       StringProperty)

from . import terrain

_enum_items = {}  # choices text -> the items list (Blender needs dynamic enum items kept alive)


def _choices(self, _context):
    items = _enum_items.get(self.choices)
    if items is None:
        items = [(c, c, "") for c in self.choices.split("\n") if c] or [("", "(none)", "")]
        _enum_items[self.choices] = items
    return items


def _param_changed(self, _context):
    if not terrain.quiet():
        terrain.set_param(self)


def _settings_changed(self, _context):
    if not terrain.quiet() and self.project:
        terrain.schedule(self.id_data)


def _seed_changed(self, _context):
    if not terrain.quiet():
        terrain.set_seed(self)


class OrogenParam(bpy.types.PropertyGroup):
    node_id: StringProperty()
    key: StringProperty()
    label: StringProperty()
    kind: StringProperty(default="FLOAT")  # engine.KINDS
    min: FloatProperty()
    max: FloatProperty()
    unit: StringProperty()
    help: StringProperty()
    allowed: StringProperty()  # the range in words: "between 1 and 16"
    choices: StringProperty()  # an enum's names, one a line
    float_value: FloatProperty(name="Value", update=_param_changed, precision=4)
    int_value: IntProperty(name="Value", update=_param_changed)
    bool_value: BoolProperty(name="Value", update=_param_changed)
    enum_value: EnumProperty(name="Value", items=_choices, update=_param_changed)
    text_value: StringProperty(name="Value", update=_param_changed)

    def value_prop(self):
        return self.kind.lower() + "_value"


class OrogenNode(bpy.types.PropertyGroup):
    node_id: StringProperty()
    node_name: StringProperty()
    node_type: StringProperty()
    expanded: BoolProperty(name="Show", description="Show this node's parameters")


class OrogenTerrainSettings(bpy.types.PropertyGroup):
    project: StringProperty(name="Project", description="The document's project XML (saved in the .blend)")
    base_dir: StringProperty(name="Base folder", description="Relative input paths resolve against it",
                             subtype="DIR_PATH")
    source: StringProperty(name="Source", description="The preset or project file it was created from")
    size: IntProperty(name="Size", description="Samples (vertices) along the longer side; the other side in "
                      "proportion (the project's aspect)", default=257, min=2, max=4097, soft_max=2049,
                      update=_settings_changed)
    own_size: BoolProperty(name="Project's size", default=False, update=_settings_changed,
                           description="The project's own width x height samples instead of Size")
    seed: StringProperty(name="Seed", default="-1", update=_seed_changed,
                         description="The global seed, 0 to 4294967295 (-1: the project's own)")
    seed_ok: StringProperty(default="-1")  # the last accepted seed, put back when a typed one is refused
    use_colours: BoolProperty(name="Material colours", default=True, update=_settings_changed,
                              description="The material layers' colours as the colour attribute")
    nodes: CollectionProperty(type=OrogenNode)
    params: CollectionProperty(type=OrogenParam)
    status: StringProperty()
    error: StringProperty()


CLASSES = (OrogenParam, OrogenNode, OrogenTerrainSettings)


def register():
    for c in CLASSES:
        bpy.utils.register_class(c)
    bpy.types.Object.orogen_terrain = bpy.props.PointerProperty(type=OrogenTerrainSettings)


def unregister():
    del bpy.types.Object.orogen_terrain
    for c in reversed(CLASSES):
        bpy.utils.unregister_class(c)
