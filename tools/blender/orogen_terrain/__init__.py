"""Orogen Terrain: Orogen's terrains as live Blender meshes (docs/python.md, Blender)."""

bl_info = {
    "name": "Orogen Terrain",
    "author": "The Orogen authors",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Add > Mesh > Orogen Terrain; sidebar (N) > Orogen",
    "description": "Terrains from Orogen presets and project files, regenerated as their parameters change",
    "category": "Add Mesh",
}

if "bpy" in locals():  # F8 / reload scripts: pick up edited submodules
    import importlib
    for _m in (engine, terrain_mesh, terrain, props, ops, ui):  # noqa: F821
        importlib.reload(_m)

import bpy  # noqa: E402

from . import engine, terrain_mesh, terrain, props, ops, ui  # noqa: E402,F401


def register():
    props.register()
    for c in ops.CLASSES + ui.CLASSES:
        bpy.utils.register_class(c)
    bpy.types.VIEW3D_MT_mesh_add.append(ui.menu_add)
    for h in (bpy.app.handlers.undo_post, bpy.app.handlers.redo_post):
        h.append(terrain.undo_changed)


def unregister():
    terrain.cancel_pending()
    for h in (bpy.app.handlers.undo_post, bpy.app.handlers.redo_post):
        if terrain.undo_changed in h:
            h.remove(terrain.undo_changed)
    bpy.types.VIEW3D_MT_mesh_add.remove(ui.menu_add)
    for c in reversed(ops.CLASSES + ui.CLASSES):
        bpy.utils.unregister_class(c)
    props.unregister()
