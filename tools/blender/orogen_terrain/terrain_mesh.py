"""The terrain's grid mesh, its colour attribute and its material.

Axes (docs/python.md, Blender): Blender X is east (a row's samples, west to east), Y is north (row 0, the
heightmap's first, is the north edge at +Y), Z is up, heights in metres above 0 m; 1 Blender unit = 1 m.
The grid is centred on the object's origin: the north-west sample is vertex 0 at (-X/2, +Y/2, h[0, 0]).
"""
import bpy
import numpy as np

COLOUR_ATTRIBUTE = "orogen_colour"
MATERIAL_NAME = "Orogen Terrain"
MATERIAL_TAG = "orogen_terrain"  # custom property on the material the add-on made (the only one it edits)
GREY = (0.45, 0.42, 0.38, 1.0)


def grid_positions(heights, size_x, size_y):
    """(H*W, 3) float32 vertex positions, row by row from the north-west corner."""
    h, w = heights.shape
    co = np.empty((h, w, 3), dtype=np.float32)
    co[:, :, 0] = (np.arange(w, dtype=np.float64) * (size_x / (w - 1)) - size_x / 2.0)[None, :]
    co[:, :, 1] = (size_y / 2.0 - np.arange(h, dtype=np.float64) * (size_y / (h - 1)))[:, None]
    co[:, :, 2] = heights
    return co.reshape(-1, 3)


def grid_quads(w, h):
    """(quads, 4) vertex indices: north-west, south-west, south-east, north-east (counter-clockwise from
    above, so the faces' normals point up)."""
    idx = np.arange(w * h, dtype=np.int32).reshape(h, w)
    quads = np.stack([idx[:-1, :-1], idx[1:, :-1], idx[1:, 1:], idx[:-1, 1:]], axis=-1)
    return quads.reshape(-1, 4)


def apply_heights(me, heights, size_x, size_y):
    """Puts the heights into the mesh datablock `me`: only the positions when its grid is already
    W x H, else its geometry rebuilt (the datablock itself is kept)."""
    heights = np.ascontiguousarray(heights, dtype=np.float32)
    h, w = heights.shape
    co = grid_positions(heights, size_x, size_y)
    same = len(me.vertices) == w * h and tuple(me.get("orogen_grid", ())) == (w, h)
    if not same:
        me.clear_geometry()
        quads = grid_quads(w, h)
        me.vertices.add(w * h)
        me.loops.add(quads.size)
        me.polygons.add(len(quads))
        me.loops.foreach_set("vertex_index", quads.ravel())
        me.polygons.foreach_set("loop_start", np.arange(0, quads.size, 4, dtype=np.int32))
        me.polygons.foreach_set("loop_total", np.full(len(quads), 4, dtype=np.int32))
        me.polygons.foreach_set("use_smooth", np.ones(len(quads), dtype=bool))
        add_uvs(me, quads, w, h)
        me["orogen_grid"] = (w, h)
    me.vertices.foreach_set("co", co.ravel())
    me.update(calc_edges=not same)


def add_uvs(me, quads, w, h):
    """UV map "UVMap": the heightmap image's layout (u west to east, v south to north, so an exported
    colour or normal map, row 0 north, drapes over it as it is)."""
    u = np.arange(w, dtype=np.float32) / (w - 1)
    v = 1.0 - np.arange(h, dtype=np.float32) / (h - 1)
    uv = np.stack(np.broadcast_arrays(u[None, :], v[:, None]), axis=-1).reshape(-1, 2)
    layer = me.uv_layers.new(name="UVMap")
    layer.data.foreach_set("uv", uv[quads.ravel()].ravel())


def apply_colours(me, colour):
    """The material layers' linear RGB (H x W x 3, or None) as the point colour attribute."""
    attr = me.color_attributes.get(COLOUR_ATTRIBUTE)
    if colour is None:
        if attr is not None:
            me.color_attributes.remove(attr)
        return False
    if attr is None:
        attr = me.color_attributes.new(COLOUR_ATTRIBUTE, "FLOAT_COLOR", "POINT")
    rgb = np.asarray(colour, dtype=np.float32).reshape(-1, 3)
    rgba = np.ones((len(rgb), 4), dtype=np.float32)
    rgba[:, :3] = rgb
    attr.data.foreach_set("color", rgba.ravel())
    me.color_attributes.active_color = attr
    return True


def ensure_material(obj, has_colour):
    """The object's first material. One the add-on made (tagged with the custom property MATERIAL_TAG) is a
    Principled BSDF whose base colour is the colour attribute (or a plain grey when the document has no
    material layers); any other material is the user's and left as it is. Without any, the add-on's is made."""
    me = obj.data
    mat = me.materials[0] if len(me.materials) else None
    if mat is None:
        mat = bpy.data.materials.new(MATERIAL_NAME)
        mat[MATERIAL_TAG] = True
        mat.use_nodes = True
        bsdf = next((n for n in mat.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
        if bsdf is not None:
            bsdf.inputs["Roughness"].default_value = 0.9
            bsdf.inputs["Base Color"].default_value = GREY
        if len(me.materials):
            me.materials[0] = mat
        else:
            me.materials.append(mat)
    if not mat.get(MATERIAL_TAG) or mat.node_tree is None:
        return mat
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = next((n for n in nodes if n.type == "BSDF_PRINCIPLED"), None)
    if bsdf is None:
        return mat
    attr = nodes.get("Orogen Colour")
    if has_colour and attr is None:
        attr = nodes.new("ShaderNodeVertexColor")
        attr.name = attr.label = "Orogen Colour"
        attr.layer_name = COLOUR_ATTRIBUTE
        attr.location = (bsdf.location.x - 300, bsdf.location.y)
        links.new(attr.outputs["Color"], bsdf.inputs["Base Color"])
    elif not has_colour and attr is not None:
        nodes.remove(attr)
        bsdf.inputs["Base Color"].default_value = GREY
    return mat
