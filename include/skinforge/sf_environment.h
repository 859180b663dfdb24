/* sf_environment: the light surrounding the model, an equirectangular
 * radiance map (scene-linear Rec.709), from a file (.hdr, .exr) or made here
 * (the default studio).
 *
 * Mapping (shaders/environment.glsl has the same), the convention of
 * Blender, three.js and most HDR sites: for a unit direction d in the
 * scene's frame (+Y up), u = 0.5 + atan2(d.z, d.x) / (2 pi) and
 * v = 0.5 + asin(d.y) / pi, v = 1 the file's top row. So the image's centre
 * column lies toward +X, u = 0.75 toward +Z (the default camera), u = 0.25
 * toward -Z and the left and right edges toward -X. */
#ifndef SF_ENVIRONMENT_H
#define SF_ENVIRONMENT_H

#include "sf_api.h"
#include "sf_error.h"
#include "sf_image.h"

SF_API_BEGIN

typedef struct sf_environment {
    sf_image radiance;         /* SF_PIXEL_FLOAT, 3 channels, width = 2 height */
    /* Irradiance E(n) as 9 spherical-harmonic coefficients per colour
     * channel (Ramamoorthi and Hanrahan 2001, "An efficient representation
     * for irradiance environment maps", eq. 7-8), at intensity 1, before
     * rotation. Diffuse radiance = albedo / pi * E(n). */
    float irradiance_sh[9][3];
} sf_environment;

/* Reads an equirectangular HDR or EXR (2:1). */
bool sf_environment_load(const char *path, sf_environment *out, sf_error *err);

/* The default studio: a sky gradient over a dark floor, a sun and two soft
 * boxes. height 0 = 512 (1024x512). */
bool sf_environment_make_studio(int height, sf_environment *out, sf_error *err);

/* Evaluates the irradiance SH for direction d (tests compare with a direct
 * integration; the shader evaluates the same polynomial). */
void sf_environment_irradiance(const sf_environment *environment,
                               const float direction[3], float out[3]);

void sf_environment_free(sf_environment *environment);

SF_API_END
#endif
