/* The preview's camera: orbiting a target at a distance, as modelling tools
 * do (left drag orbits, right or middle drag pans, the wheel zooms). +Y is
 * up, as in the scene's frame (include/skinforge/sf_scene.h). */
#ifndef SF_ORBIT_CAMERA_H
#define SF_ORBIT_CAMERA_H

#include "sf_mesh.h"
#include "sf_scene.h"

typedef struct sf_orbit_camera {
    float target[3];
    float distance;
    float yaw_degrees;        /* about +Y; 0 looks from +Z toward -Z */
    float pitch_degrees;      /* above the target's horizon, -89 to 89 */
    float fov_y_degrees;
} sf_orbit_camera;

/* The orbit that puts a scene camera where it is. */
sf_orbit_camera sf_orbit_camera_from(const sf_camera *camera);
void sf_orbit_camera_to(const sf_orbit_camera *orbit, sf_camera *camera);
void sf_orbit_camera_rotate(sf_orbit_camera *orbit, float yaw_degrees, float pitch_degrees);
/* Moves the target across the view by fractions of the view's height. */
void sf_orbit_camera_pan(sf_orbit_camera *orbit, float right, float up);
/* factor < 1 comes closer. */
void sf_orbit_camera_zoom(sf_orbit_camera *orbit, float factor);
/* Aims at the bounds' centre from a distance that shows all of them. */
void sf_orbit_camera_frame(sf_orbit_camera *orbit, const sf_mesh_bounds *bounds);

#endif
