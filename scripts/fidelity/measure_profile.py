# Checks cycles_scene.py's radius mapping by measurement: renders in Cycles
# a flat slab of the scene's material under a sun from straight above, half
# of it shadowed by a knife edge, and measures per channel the variance of
# the light that diffuses across the edge. The edge response is the CDF of
# the profile's 1-D marginal, whose variance is the per-axis variance V that
# the mapping aims at (skinforge's k^2 sum w_i v_i).
#
#   blender -b --factory-startup --python measure_profile.py -- \
#       SCENE.json OUTDIR [--samples N]
#
# Writes OUTDIR/profile.exr and prints target and measured V per channel,
# with a standard error from 4 interleaved sets of rows. Not part of
# `make fidelity` (about 7 minutes on 2 cores at 512 samples); its numbers
# are in docs/renderer.md.
import argparse
import json
import math
import os
import sys

import bpy
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cycles_scene import DEON_VARIANCES_MM2, DEON_WEIGHTS, cycles_radius_mm  # noqa: E402

HALF_WIDTH_MM = 15.0  # the frame spans x = -15..15 mm across the edge
PIXEL_MM = 0.05
ROWS = 480  # along the edge, averaged (in 4 interleaved sets for the error)


def black_material():
    """Absorbs everything: the occluder must not bounce light back."""
    mat = bpy.data.materials.new("black")
    mat.use_nodes = True
    mat.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0, 0, 0, 1)
    mat.node_tree.nodes["Principled BSDF"].inputs["Specular"].default_value = 0.0
    return mat


def subsurface_material(material):
    """The scene's subsurface closure alone (Subsurface Scattering node,
    Random Walk): the Principled BSDF's specular and retro-reflection lobes
    would add an unscattered spike to the edge response."""
    mat = bpy.data.materials.new("subsurface")
    mat.use_nodes = True
    nodes = mat.node_tree.nodes
    nodes.remove(nodes["Principled BSDF"])
    sss = nodes.new("ShaderNodeSubsurfaceScattering")
    sss.falloff = "RANDOM_WALK"
    radius_mm = cycles_radius_mm(material["albedo"], material["scatter_radius_mm"],
                                 material["ior"])
    sss.inputs["Color"].default_value = list(material["albedo"]) + [1.0]
    sss.inputs["Scale"].default_value = 1.0
    sss.inputs["Radius"].default_value = [r / 1000.0 for r in radius_mm]
    sss.inputs["IOR"].default_value = material["ior"]
    sss.inputs["Anisotropy"].default_value = 0.0
    mat.node_tree.links.new(sss.outputs["BSSRDF"], nodes["Material Output"].inputs["Surface"])
    return mat


def edge_variance(esf, x_mm, half_width_mm):
    """Mean and variance of the line spread function f = F' from the edge
    spread function F over |x| <= L, normalised to 0 and 1 at the ends:
    mean = L - integral F, E[x^2] = L^2 - 2 integral x F (by parts)."""
    inside = np.abs(x_mm) <= half_width_mm
    x, f = x_mm[inside], esf[inside]
    ends = max(int(0.05 * len(x)), 2)  # the outer 5 % on each side
    f = (f - f[:ends].mean()) / (f[-ends:].mean() - f[:ends].mean())
    width = x[-1] - x[0] + PIXEL_MM
    half = width / 2.0
    mean = half - f.sum() * PIXEL_MM
    second = half ** 2 - 2.0 * (x * f).sum() * PIXEL_MM
    return mean, second - mean ** 2


def main():
    parser = argparse.ArgumentParser(prog="measure_profile.py")
    parser.add_argument("scene")
    parser.add_argument("outdir")
    parser.add_argument("--samples", type=int, default=512)
    args = parser.parse_args(sys.argv[sys.argv.index("--") + 1:])
    with open(args.scene) as f:
        material = json.load(f)["material"]
    os.makedirs(args.outdir, exist_ok=True)

    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    # The slab: 200 x 200 mm, 40 mm thick (semi-infinite for these radii),
    # top face at z = 0.
    bpy.ops.mesh.primitive_cube_add(size=1.0, location=(0, 0, -0.02))
    slab = bpy.context.active_object
    slab.scale = (0.2, 0.2, 0.04)
    slab.data.materials.append(subsurface_material(material))
    # The knife edge: a black plane over x < 0, 10 mm above the slab, that
    # the camera does not see; with the sun straight down its shadow edge is
    # the line x = 0.
    bpy.ops.mesh.primitive_plane_add(size=0.2, location=(-0.1, 0, 0.01))
    occluder = bpy.context.active_object
    occluder.visible_camera = False
    occluder.data.materials.append(black_material())

    sun = bpy.data.lights.new("sun", "SUN")
    sun.energy = math.pi
    sun.angle = 0.0
    scene.collection.objects.link(bpy.data.objects.new("sun", sun))  # -Z: straight down

    camera = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    camera.data.type = "ORTHO"
    camera.data.sensor_fit = "HORIZONTAL"
    camera.data.ortho_scale = 2.0 * HALF_WIDTH_MM / 1000.0
    camera.location = (0, 0, 0.1)  # looking down -Z, +X to the right
    scene.collection.objects.link(camera)
    scene.camera = camera

    scene.world = bpy.data.worlds.new("black")
    scene.world.use_nodes = True
    scene.world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    render = scene.render
    render.engine = "CYCLES"
    render.resolution_x = int(round(2.0 * HALF_WIDTH_MM / PIXEL_MM))
    render.resolution_y = ROWS
    render.resolution_percentage = 100
    scene.cycles.device = "CPU"
    scene.cycles.samples = args.samples
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.cycles.pixel_filter_type = "BOX"
    scene.cycles.filter_width = 0.01
    render.image_settings.file_format = "OPEN_EXR"
    render.image_settings.color_depth = "32"
    render.filepath = os.path.join(args.outdir, "profile.exr")
    bpy.ops.render.render(write_still=True)

    image = bpy.data.images.load(render.filepath)
    pixels = np.array(image.pixels[:], dtype=np.float64).reshape(ROWS, render.resolution_x, 4)
    x_mm = (np.arange(render.resolution_x) + 0.5) * PIXEL_MM - HALF_WIDTH_MM
    print("measure_profile: channel, target V (mm^2), measured V +- standard error,"
          " measured mean (mm), window")
    for channel, name in enumerate("RGB"):
        target = material["scatter_radius_mm"][channel] ** 2 * sum(
            w * v for w, v in zip(DEON_WEIGHTS[channel], DEON_VARIANCES_MM2))
        # The window: 12 standard deviations each side, at most the frame.
        window = min(HALF_WIDTH_MM, 12.0 * math.sqrt(target))
        # One edge response per channel, from all rows and from every 4th.
        mean, variance = edge_variance(pixels[..., channel].mean(axis=0), x_mm, window)
        sets = [edge_variance(pixels[i::4, :, channel].mean(axis=0), x_mm, window)[1]
                for i in range(4)]
        error = np.std(sets, ddof=1) / 2.0
        print("measure_profile: %s %.4f %.4f +- %.4f %+.4f +-%.1f mm"
              % (name, target, variance, error, mean, window))


main()
