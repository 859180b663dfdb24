/* Orbit camera (preview/orbit_camera.h). */
#include "orbit_camera.h"

#include <math.h>

static const float degrees = 3.14159265358979f / 180.0f;

sf_orbit_camera sf_orbit_camera_from(const sf_camera *camera)
{
    sf_orbit_camera orbit = {.fov_y_degrees = camera->fov_y_degrees};
    float offset[3];
    for (int i = 0; i < 3; i++) {
        orbit.target[i] = camera->target[i];
        offset[i] = camera->position[i] - camera->target[i];
    }
    orbit.distance = sqrtf(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]);
    if (orbit.distance > 0) {
        orbit.yaw_degrees = atan2f(offset[0], offset[2]) / degrees;
        orbit.pitch_degrees = asinf(fmaxf(-1, fminf(1, offset[1] / orbit.distance))) / degrees;
    } else {
        orbit.distance = 1;
    }
    return orbit;
}

void sf_orbit_camera_to(const sf_orbit_camera *orbit, sf_camera *camera)
{
    float yaw = orbit->yaw_degrees * degrees, pitch = orbit->pitch_degrees * degrees;
    const float direction[3] = {cosf(pitch) * sinf(yaw), sinf(pitch), cosf(pitch) * cosf(yaw)};
    for (int i = 0; i < 3; i++) {
        camera->target[i] = orbit->target[i];
        camera->position[i] = orbit->target[i] + orbit->distance * direction[i];
        camera->up[i] = i == 1;
    }
    camera->fov_y_degrees = orbit->fov_y_degrees;
}

void sf_orbit_camera_rotate(sf_orbit_camera *orbit, float yaw_degrees, float pitch_degrees)
{
    orbit->yaw_degrees = fmodf(orbit->yaw_degrees + yaw_degrees, 360.0f);
    /* Short of the poles, where "up" would flip. */
    orbit->pitch_degrees = fmaxf(-89.0f, fminf(89.0f, orbit->pitch_degrees + pitch_degrees));
}

void sf_orbit_camera_pan(sf_orbit_camera *orbit, float right, float up)
{
    float yaw = orbit->yaw_degrees * degrees, pitch = orbit->pitch_degrees * degrees;
    /* The camera's right and up vectors for this yaw and pitch. */
    const float right_axis[3] = {cosf(yaw), 0, -sinf(yaw)};
    const float up_axis[3] = {-sinf(pitch) * sinf(yaw), cosf(pitch), -sinf(pitch) * cosf(yaw)};
    float view_height = 2.0f * orbit->distance * tanf(orbit->fov_y_degrees * degrees / 2);
    for (int i = 0; i < 3; i++)
        orbit->target[i] += view_height * (right * right_axis[i] + up * up_axis[i]);
}

void sf_orbit_camera_zoom(sf_orbit_camera *orbit, float factor)
{
    orbit->distance = fmaxf(1e-4f, orbit->distance * factor);
}

void sf_orbit_camera_frame(sf_orbit_camera *orbit, const sf_mesh_bounds *bounds)
{
    for (int i = 0; i < 3; i++)
        orbit->target[i] = bounds->centre[i];
    /* The bounding sphere fills the height with a little margin. */
    float half_fov = orbit->fov_y_degrees * degrees / 2;
    orbit->distance = 1.1f * bounds->radius / sinf(half_fov);
}
