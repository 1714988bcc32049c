#version 450 core
// One triangle covering the viewport, made from gl_VertexID alone (no vertex buffer). vUv runs
// over [0, 1] across the viewport, v upward as in GL.
out vec2 vUv;

void main() {
    const vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    vUv = p;
    gl_Position = vec4(2.0 * p - 1.0, 0.0, 1.0);
}
