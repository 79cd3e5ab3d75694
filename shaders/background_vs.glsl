#version 330 core
// nutate - the background: a dark vertical gradient with a soft lift behind the scene's centre,
// evaluated at the corners of a 32 x 18 grid covering the viewport (no vertex buffer: the
// corners come from gl_VertexID) and interpolated across the cells. A dark, slow gradient is
// indistinguishable from the per-pixel one, and llvmpipe then runs a trivial fragment shader
// (the per-pixel version cost ~5 ms of CPU a 1280 x 720 frame).
uniform vec4 u_viewport;   // x, y, w, h in px
uniform vec3 u_top;        // sRGB
uniform vec3 u_bottom;     // sRGB
out vec3 v_color;
const int NX = 32;
const int NY = 18;
void main()
{
    int cell = gl_VertexID / 6, k = gl_VertexID % 6;
    // two triangles a cell: (0,0) (1,0) (0,1), (1,0) (1,1) (0,1)
    int ox = (k == 1 || k == 3 || k == 4) ? 1 : 0;
    int oy = (k == 2 || k == 4 || k == 5) ? 1 : 0;
    vec2 uv = vec2(float(cell % NX + ox) / float(NX), float(cell / NX + oy) / float(NY));  // y = 0 at the top
    vec3 c = mix(u_top, u_bottom, smoothstep(0.0, 1.0, uv.y));
    float d = length((uv - vec2(0.5, 0.45)) * vec2(u_viewport.z / u_viewport.w, 1.0));
    c += vec3(0.030, 0.036, 0.050) * (1.0 - smoothstep(0.0, 0.75, d));
    v_color = c;
    gl_Position = vec4(uv * 2.0 - 1.0, 0.999, 1.0);
}
