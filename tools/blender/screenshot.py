"""The docs' picture of the add-on (docs/images/blender-terrain.png), made headless:
  tools/blender/screenshot.sh [OUT.png]
runs  blender -b --factory-startup --python-exit-code 1 --python screenshot.py -- ZIP OUT.png  with a temporary
user folder: the add-on installed from the zip, Add > Mesh > Orogen Terrain (alpine, 513, seed 3), its
material layers' colour attribute in the material, a sun and a sky, Cycles on the CPU at 640x360."""
import math
import sys

import bpy
from mathutils import Vector

ZIP, OUT = sys.argv[sys.argv.index("--") + 1:][:2]

bpy.ops.preferences.addon_install(filepath=ZIP, overwrite=True)
bpy.ops.preferences.addon_enable(module="orogen_terrain")
for obj in list(bpy.data.objects):  # the factory scene's cube, camera and light
    bpy.data.objects.remove(obj)
r = bpy.ops.mesh.orogen_terrain_add(source="PRESET", preset="alpine", size=513, seed="3")
assert r == {"FINISHED"}, r
terrain = bpy.context.active_object
print(terrain.orogen_terrain.status, flush=True)

scene = bpy.context.scene
cam_data = bpy.data.cameras.new("Camera")
cam_data.lens, cam_data.clip_start, cam_data.clip_end = 32.0, 10.0, 100000.0
cam = bpy.data.objects.new("Camera", cam_data)
scene.collection.objects.link(cam)
cam.location = Vector((-10500.0, -12500.0, 8200.0))  # south-west of the terrain, looking north-east
target = Vector((0.0, 300.0, 600.0))
cam.rotation_euler = (target - cam.location).to_track_quat("-Z", "Y").to_euler()
scene.camera = cam

sun_data = bpy.data.lights.new("Sun", "SUN")
sun_data.energy, sun_data.angle = 3.2, math.radians(1.0)
sun = bpy.data.objects.new("Sun", sun_data)
scene.collection.objects.link(sun)
sun.rotation_euler = (math.radians(58.0), 0.0, math.radians(-125.0))  # low from the north-west

world = bpy.data.worlds.new("Sky") if scene.world is None else scene.world
scene.world = world
world.use_nodes = True
world.node_tree.nodes["Background"].inputs["Color"].default_value = (0.50, 0.66, 0.90, 1.0)
world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.45

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = 24
scene.cycles.use_denoising = False  # Debian's Blender is built without OpenImageDenoise
scene.render.resolution_x, scene.render.resolution_y, scene.render.resolution_percentage = 640, 360, 100
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGB"
scene.view_settings.view_transform = "Standard"
scene.render.filepath = OUT
bpy.ops.render.render(write_still=True)
print("wrote", OUT, flush=True)
