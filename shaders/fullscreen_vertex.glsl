// One triangle covering the screen, from gl_VertexID alone (no buffers),
// at the far plane so a depth test of LEQUAL keeps only empty pixels.
out vec2 screen_position; // -1..1

void main()
{
    vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    screen_position = corner * 2.0 - 1.0;
    gl_Position = vec4(screen_position, 1.0, 1.0);
}
