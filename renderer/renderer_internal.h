/* State shared by the renderer's passes (renderer/pass_*.c). Private to
 * renderer/. */
#ifndef SF_RENDERER_INTERNAL_H
#define SF_RENDERER_INTERNAL_H

#include "sf_gl.h"
#include "sf_renderer.h"

/* Mirrors shaders/frame_uniforms.glsl (std140): every pass reads it from
 * uniform buffer binding 0. */
typedef struct sf_frame_uniforms {
    float view_projection[16];
    float camera_position[4];
    float camera_right[4];      /* w: tan(fov_y / 2) * aspect */
    float camera_up[4];         /* w: tan(fov_y / 2) */
    float camera_forward[4];
    float light_vector[SF_MAX_LIGHTS][4];   /* xyz: direction toward the light (w 0) or position (w 1) */
    float light_radiance[SF_MAX_LIGHTS][4]; /* rgb: colour * intensity */
    float irradiance_sh[9][4];  /* rgb, already times the environment intensity */
    float environment[4];       /* x intensity, y cos(rotation), z sin(rotation) */
    float material[4];          /* x specular, y exponent, z normal strength */
    int light_count;
    int padding[3];
} sf_frame_uniforms;

/* The frame's render targets. */
typedef struct sf_frame_targets {
    int width, height;
    GLuint hdr_colour;     /* RGBA16F, scene-linear */
    GLuint depth;          /* DEPTH32F */
    GLuint display_colour; /* RGBA8, display-encoded */
    GLuint framebuffer;    /* hdr_colour + depth */
} sf_frame_targets;

/* Texture units the passes agree on. */
enum {
    SF_UNIT_ENVIRONMENT = 0,
    SF_UNIT_CHANNELS = 1,     /* + sf_channel */
    SF_UNIT_DISPLAY_LUTS = 8, /* OCIO's lookup tables from here */
};

typedef struct sf_pass_forward {
    GLuint program;
} sf_pass_forward;
bool sf_pass_forward_create(sf_pass_forward *pass, sf_error *err);
/* Reads: the mesh (vertex array), the texture set, frame uniforms.
 * Writes: targets->hdr_colour and targets->depth. */
void sf_pass_forward_run(const sf_pass_forward *pass, const sf_frame_targets *targets,
                         GLuint vertex_array, GLsizei index_count,
                         const sf_texture_set *set);
void sf_pass_forward_destroy(sf_pass_forward *pass);

typedef struct sf_pass_background {
    GLuint program;
    GLuint empty_vertex_array;
} sf_pass_background;
bool sf_pass_background_create(sf_pass_background *pass, sf_error *err);
/* Reads: targets->depth, the environment map, frame uniforms.
 * Writes: targets->hdr_colour where nothing was drawn. */
void sf_pass_background_run(const sf_pass_background *pass,
                            const sf_frame_targets *targets, GLuint environment);
void sf_pass_background_destroy(sf_pass_background *pass);

typedef struct sf_pass_display {
    GLuint program;
    GLint exposure_location;
    int lut_count;
    GLuint luts[8];
    GLenum lut_targets[8];
} sf_pass_display;
bool sf_pass_display_create(sf_pass_display *pass, const sf_colour_config *colour,
                            const char *display, const char *view, sf_error *err);
/* Reads: targets->hdr_colour. Writes: targets->display_colour. */
void sf_pass_display_run(const sf_pass_display *pass, const sf_frame_targets *targets,
                         float exposure);
void sf_pass_display_destroy(sf_pass_display *pass);

#endif
