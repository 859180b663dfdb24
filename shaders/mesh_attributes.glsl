// The vertex layout of sf_vertex (include/skinforge/sf_mesh.h), as the renderer's
// vertex array binds it (renderer/renderer.c).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 tangent;
layout(location = 3) in vec2 uv;
