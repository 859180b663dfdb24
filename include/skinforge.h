/* libskinforge: procedural skin materials and their real-time rendering,
 * as a C library (docs/library.md). One include gives all of it:
 *
 *   sf_error.h        errors: returned, with the file and place in the message
 *   sf_gl_context.h   a GL 4.5 context (headless EGL/OSMesa, a GLFW window),
 *                     or the caller's own (sf_gl_load)
 *   sf_generator.h    presets (sf_preset_*) and the GPU generator: preset to
 *                     texture set (GL textures, or read back into memory)
 *   sf_texture_set.h  the maps the generator makes and the renderer draws
 *   sf_mesh.h         meshes: files (assimp), built-ins
 *   sf_mesh_bake.h    a model's AO, thickness and curvature baked on the GPU
 *   sf_environment.h  HDR environments
 *   sf_scene.h        camera, lights, model, environment (scene files)
 *   sf_renderer.h     mesh, texture set, environment to a frame, and timings
 *   sf_session.h      all of them open at once, as the command line uses them
 *   sf_export.h       texture sets written for other engines (glTF, Unreal, ...)
 *   sf_colour.h       OpenColorIO: colour spaces, display views
 *   sf_image.h        images in memory, read and written through OpenImageIO
 *   sf_file.h, sf_file_set.h  files written whole or not at all
 *   sf_json.h         JSON read with line:column messages (jansson)
 *   sf_node.h         the generator's node types, for listing them
 *   sf_gpu_limits.h   what the GPU can hold, asked before allocating
 *   sf_clock.h        a monotonic clock
 *
 * Everything is prefixed sf_ (types, functions) or SF_ (constants).
 * Descriptors are structs where zero means default; objects are opaque
 * handles (sf_renderer *, sf_generator *) made by _create and freed by
 * _destroy; functions that can fail return false or NULL and fill an
 * sf_error. */
#ifndef SKINFORGE_H
#define SKINFORGE_H

/* The version of these headers. Within a major version the API and ABI
 * only grow (docs/library.md, "API and ABI"); CMakeLists.txt reads the
 * project's version from these three lines. */
#define SF_VERSION_MAJOR 0
#define SF_VERSION_MINOR 2
#define SF_VERSION_PATCH 0
#define SF_VERSION_NUMBER (SF_VERSION_MAJOR * 10000 + SF_VERSION_MINOR * 100 + SF_VERSION_PATCH)

#include "skinforge/sf_api.h"
#include "skinforge/sf_clock.h"
#include "skinforge/sf_colour.h"
#include "skinforge/sf_environment.h"
#include "skinforge/sf_error.h"
#include "skinforge/sf_export.h"
#include "skinforge/sf_file.h"
#include "skinforge/sf_file_set.h"
#include "skinforge/sf_generator.h"
#include "skinforge/sf_gl_context.h"
#include "skinforge/sf_gpu_limits.h"
#include "skinforge/sf_image.h"
#include "skinforge/sf_json.h"
#include "skinforge/sf_mesh.h"
#include "skinforge/sf_mesh_bake.h"
#include "skinforge/sf_mesh_maps.h"
#include "skinforge/sf_node.h"
#include "skinforge/sf_renderer.h"
#include "skinforge/sf_scene.h"
#include "skinforge/sf_session.h"
#include "skinforge/sf_texture_set.h"

SF_API_BEGIN

/* The library's own version, "MAJOR.MINOR.PATCH", and as SF_VERSION_NUMBER
 * counts it: a program built against other headers can compare. */
const char *sf_version(void);
int sf_version_number(void);

SF_API_END

#endif
