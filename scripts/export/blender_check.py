# The export as Blender takes it (docs/export.md, "Checked in Blender"):
# imports the gltf target's .glb with Blender's own glTF importer, runs the
# blender target's build_material.py on the imported mesh as a user would,
# and renders the result with Cycles. Fails (exit 1 through
# --python-exit-code) on the first thing Blender does not load as
# docs/export.md says it should.
#
#   blender -b --factory-startup --python-exit-code 1 --python blender_check.py -- DIR SIZE
#
# DIR holds skinforge export's gltf/ and blender/ folders of one preset at
# SIZE texels (`make blender-check` makes them for every shipped preset).
# Writes DIR/blender-check.png (the Cycles render).
import colorsys
import json
import math
import os
import struct
import sys

import bpy
from mathutils import Vector


class CheckFailed(Exception):
    pass


def check(condition, what):
    if not condition:
        raise CheckFailed(what)
    print("blender_check: ok:", what)


def linked_from(socket):
    """The node feeding an input socket, or None."""
    return socket.links[0].from_node if socket.is_linked else None


def upstream_images(socket, depth=4):
    """The images of the image texture nodes upstream of socket, through at
    most depth nodes (a Normal Map, a Separate RGB, a Mix, a Bump)."""
    node = linked_from(socket)
    if node is None or depth == 0:
        return []
    if node.type == "TEX_IMAGE":
        return [node.image]
    return [image for source in node.inputs for image in upstream_images(source, depth - 1)]


def upstream_image(socket, part):
    """The image upstream of socket whose name holds part, or None."""
    return next((i for i in upstream_images(socket) if i is not None and part in i.name), None)


def check_image(image, size, colour_space, what):
    check(image is not None, "%s: its image texture feeds it" % what)
    # Reading the pixels loads the file; one that does not load has none.
    check(len(image.pixels) == 4 * size * size, "%s: %s loads (%d values)"
          % (what, image.name, len(image.pixels)))
    check(tuple(image.size) == (size, size),
          "%s: %s is %dx%d (got %dx%d)" % (what, image.name, size, size, *image.size))
    check(image.colorspace_settings.name == colour_space,
          "%s: %s is %s (got %s)" % (what, image.name, colour_space,
                                     image.colorspace_settings.name))


def glb_json(path):
    """The JSON chunk of a binary glTF: what the importer should have read."""
    with open(path, "rb") as f:
        magic, _, _, length, kind = struct.unpack("<4sIIII", f.read(20))
        check(magic == b"glTF" and kind == 0x4E4F534A, "%s starts with its JSON chunk" % path)
        return json.loads(f.read(length))


def import_gltf(folder, name, size):
    """Blender's importer on the .glb: the mesh, and a Principled BSDF
    whose base colour, roughness (the ORM's G) and normal are textures."""
    path = os.path.join(folder, "gltf", name + ".glb")
    check(os.path.isfile(path), "%s exists" % path)
    # Shading: Smooth, as docs/export.md says: Debian 12's Blender 3.4.1
    # importer fails on its default (Normals) with "module 'numpy' has no
    # attribute 'bool'", Debian's numpy 1.24 having dropped the alias.
    bpy.ops.import_scene.gltf(filepath=path, import_shading="SMOOTH")
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    check(len(meshes) == 1, "the .glb imports one mesh (got %d)" % len(meshes))
    mesh = meshes[0]
    check(len(mesh.data.polygons) > 1000 and mesh.data.uv_layers,
          "the mesh has %d faces and UVs" % len(mesh.data.polygons))
    material = mesh.active_material
    check(material is not None and material.use_nodes, "the mesh has a node material")
    bsdf = next((n for n in material.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
    check(bsdf is not None, "the importer made a Principled BSDF")
    check_image(upstream_image(bsdf.inputs["Base Color"], "base_color"), size, "sRGB",
                "glTF base colour")
    check_image(upstream_image(bsdf.inputs["Roughness"], "orm"), size, "Non-Color",
                "glTF roughness (the ORM's G)")
    check_image(upstream_image(bsdf.inputs["Normal"], "normal"), size, "Non-Color",
                "glTF normal")
    ior = glb_json(path)["materials"][0]["extensions"]["KHR_materials_ior"]["ior"]
    check(abs(bsdf.inputs["IOR"].default_value - ior) < 1e-3,
          "KHR_materials_ior: IOR %.3f (the file's %.3f)" % (bsdf.inputs["IOR"].default_value, ior))
    metallic = bsdf.inputs["Metallic"]
    check(upstream_image(metallic, "orm") is not None if metallic.is_linked
          else metallic.default_value == 0.0, "metallic: the ORM's B, or 0")
    return mesh


def run_build_material(folder, name, size, mesh):
    """build_material.py from its folder, the imported mesh selected, as
    docs/export.md tells a user to run it."""
    script = os.path.join(folder, "blender", "build_material.py")
    check(os.path.isfile(script), "%s exists" % script)
    for o in bpy.context.scene.objects:
        o.select_set(o == mesh)
    bpy.context.view_layer.objects.active = mesh
    with open(script) as f:
        code = compile(f.read(), script, "exec")
    imported = mesh.active_material
    namespace = {"__file__": script, "__name__": "__main__"}
    exec(code, namespace)
    # Named NAME, or NAME.001 beside the importer's material of that name.
    material = mesh.active_material
    check(material is not None and material != imported and material.name.startswith(name),
          "build_material.py put a new material on the selected mesh (%s)" %
          (material.name if material else None))
    bsdf = material.node_tree.nodes.get("Principled BSDF")
    check_image(upstream_image(bsdf.inputs["Base Color"], "_base_color"), size, "sRGB", "base colour")
    check_image(upstream_image(bsdf.inputs["Roughness"], "_roughness"), size, "Non-Color", "roughness")
    check_image(upstream_image(bsdf.inputs["Normal"], "_normal"), size, "Non-Color", "normal")
    check_image(upstream_image(bsdf.inputs["Normal"], "_height"), size, "Non-Color", "bump")
    check_image(upstream_image(bsdf.inputs["Base Color"], "_ao"), size, "Non-Color",
                "base colour x AO")
    check(bsdf.subsurface_method == "RANDOM_WALK", "subsurface: Random Walk")
    radius = list(bsdf.inputs["Subsurface Radius"].default_value)
    expected = [r / 1000.0 for r in namespace["RADIUS_MM"]]  # Unit Scale 1: metres
    check(all(abs(a - b) <= 1e-6 + 1e-4 * b for a, b in zip(radius, expected)),
          "subsurface radius %s m from the mean free path %s mm" %
          (["%.5f" % r for r in radius], ["%.3f" % r for r in namespace["RADIUS_MM"]]))
    check(min(radius) > 0, "every channel scatters")
    return bsdf


def mean_rgb(image):
    pixels = image.pixels[:]
    count = len(pixels) // 4
    return [sum(pixels[c::4]) / count for c in range(3)]


def render(folder, mesh, bsdf):
    """Cycles, a uniform white world, the camera on the mesh's bounding
    box: the mesh covers the frame's middle, in the base colour's hue."""
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    scene.cycles.samples = 64
    scene.cycles.device = "CPU"
    scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
    scene.render.resolution_x = scene.render.resolution_y = 128
    scene.render.film_transparent = True
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    scene.view_settings.view_transform = "Standard"
    world = bpy.data.worlds.new("white")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (1, 1, 1, 1)
    scene.world = world
    corners = [mesh.matrix_world @ Vector(c) for c in mesh.bound_box]
    centre = sum(corners, Vector()) / 8
    extent = max((c - centre).length for c in corners)
    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(camera)
    camera.data.angle = math.radians(40)
    # In front of the model: glTF's +Z (forward) is Blender's -Y.
    camera.location = centre + Vector((0, -1, 0.2)).normalized() * extent * 2.6
    camera.rotation_euler = (centre - camera.location).to_track_quat("-Z", "Y").to_euler()
    scene.camera = camera
    path = os.path.join(folder, "blender-check.png")
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    result = bpy.data.images.load(path)
    pixels = result.pixels[:]
    covered = [pixels[i:i + 3] for i in range(0, len(pixels), 4) if pixels[i + 3] > 0.5]
    share = len(covered) / (len(pixels) // 4)
    check(0.05 < share < 0.95, "the model covers %.0f%% of the render" % (share * 100))
    skin = [sum(p[c] for p in covered) / len(covered) for c in range(3)]
    base = mean_rgb(upstream_image(bsdf.inputs["Base Color"], "_base_color"))
    hue = colorsys.rgb_to_hsv(*skin)[0] * 360
    base_hue = colorsys.rgb_to_hsv(*base)[0] * 360
    difference = min(abs(hue - base_hue), 360 - abs(hue - base_hue))
    check(difference < 25, "the render's hue %.0f, the base colour's %.0f" % (hue, base_hue))
    print("blender_check: render in", path)


def main():
    folder, size = sys.argv[sys.argv.index("--") + 1:][:2]
    size = int(size)
    # The material's name is the preset's, which names the .glb.
    glbs = [f for f in os.listdir(os.path.join(folder, "gltf")) if f.endswith(".glb")]
    if len(glbs) != 1:
        print("blender_check: FAILED: expected one .glb in %s/gltf, found %d" % (folder, len(glbs)))
        sys.exit(1)
    name = glbs[0][:-len(".glb")]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    try:
        mesh = import_gltf(folder, name, size)
        bsdf = run_build_material(folder, name, size, mesh)
        render(folder, mesh, bsdf)
    except CheckFailed as failure:
        print("blender_check: FAILED:", failure)
        sys.exit(1)
    print("blender_check: Blender %s loads the gltf and blender targets of %s"
          % (bpy.app.version_string, name))


main()
