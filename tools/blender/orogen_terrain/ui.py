"""The Orogen panel (3D view sidebar, tab Orogen), the Add > Mesh entry and the add-on's preferences."""
import bpy

from . import engine
from .ops import OROGEN_OT_add_terrain, OROGEN_OT_export_heightmap, OROGEN_OT_regenerate, OROGEN_OT_save_project


class OrogenPreferences(bpy.types.AddonPreferences):
    bl_idname = __package__
    module_path: bpy.props.StringProperty(
        name="Module folder", subtype="DIR_PATH",
        description="A folder holding the orogen module, used when the add-on's own lib/ has none")

    def draw(self, _context):
        self.layout.prop(self, "module_path")
        if engine.module() is None and engine.import_error():
            self.layout.label(text=engine.import_error(), icon="ERROR")


class VIEW3D_PT_orogen_terrain(bpy.types.Panel):
    bl_label = "Orogen Terrain"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Orogen"

    @classmethod
    def poll(cls, context):
        obj = context.active_object
        return obj is not None and obj.type == "MESH" and bool(obj.orogen_terrain.project)

    def draw(self, context):
        s = context.active_object.orogen_terrain
        layout = self.layout
        layout.label(text=s.source or "(project)", icon="RNDCURVE")
        col = layout.column(align=True)
        col.prop(s, "own_size")
        sub = col.row(align=True)
        sub.enabled = not s.own_size
        sub.prop(s, "size")
        col.prop(s, "seed")
        layout.prop(s, "use_colours")
        row = layout.row(align=True)
        row.operator(OROGEN_OT_regenerate.bl_idname, icon="FILE_REFRESH")
        row.operator(OROGEN_OT_export_heightmap.bl_idname, text="Export", icon="EXPORT")
        layout.operator(OROGEN_OT_save_project.bl_idname, icon="FILE_TICK")
        if s.status:
            layout.label(text=s.status)
        if s.error:
            box = layout.box()
            for line in s.error.splitlines() or [s.error]:
                box.label(text=line, icon="ERROR")
        for node in s.nodes:
            self.draw_node(layout, s, node)

    @staticmethod
    def draw_node(layout, s, node):
        box = layout.box()
        icon = "TRIA_DOWN" if node.expanded else "TRIA_RIGHT"
        box.prop(node, "expanded", text=f"{node.node_name} ({node.node_type})", icon=icon, emboss=False)
        if not node.expanded:
            return
        for p in s.params:
            if p.node_id != node.node_id:
                continue
            row = box.row()
            split = row.split(factor=0.62)
            split.prop(p, p.value_prop(), text=p.label)
            if p.kind in ("FLOAT", "INT"):
                split.label(text=f"{p.min:g}..{p.max:g} {p.unit}".strip())
            elif p.kind != "TEXT":
                split.label(text=p.unit)


def menu_add(self, _context):
    self.layout.operator(OROGEN_OT_add_terrain.bl_idname, text="Orogen Terrain", icon="RNDCURVE")


CLASSES = (OrogenPreferences, VIEW3D_PT_orogen_terrain)
