#version 330 core
// nutate - a dark vertical gradient with a soft lift behind the scene's centre.
uniform vec4 u_viewport;   // x, y, w, h in px (y: rows from the top of the image)
uniform vec3 u_top;        // sRGB
uniform vec3 u_bottom;     // sRGB
out vec4 frag;
void main()
{
    vec2 uv = (gl_FragCoord.xy - u_viewport.xy) / u_viewport.zw;  // y = 0 at the top
    vec3 c = mix(u_top, u_bottom, smoothstep(0.0, 1.0, uv.y));
    float d = length((uv - vec2(0.5, 0.45)) * vec2(u_viewport.z / u_viewport.w, 1.0));
    c += vec3(0.030, 0.036, 0.050) * (1.0 - smoothstep(0.0, 0.75, d));
    frag = vec4(c, 1.0);
}
