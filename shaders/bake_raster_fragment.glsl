// Position (a = 1: covered; full float), interpolated normal (a = mean
// curvature) and the triangle's own normal per texel (half floats,
// renderer/mesh_bake.c says why): the rays start from these. Here the screen is UV space, so the position's screen derivatives
// lie in the triangle's plane.
in vec3 surface_position;
in vec3 surface_normal;
in float surface_curvature;

layout(location = 0) out vec4 position_out;
layout(location = 1) out vec4 normal_out;
layout(location = 2) out vec4 geometric_out;

void main()
{
    position_out = vec4(surface_position, 1.0);
    vec3 n = normalize(surface_normal);
    normal_out = vec4(n, surface_curvature);
    vec3 across = cross(dFdx(surface_position), dFdy(surface_position));
    vec3 geometric = length(across) > 0.0 ? normalize(across) : n;
    geometric_out = vec4(dot(geometric, n) < 0.0 ? -geometric : geometric, 1.0);
}
