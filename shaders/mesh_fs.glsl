#version 330 core
// nutate - Blinn-Phong with a key light, a cool fill light and a rim, computed in linear light
// and written sRGB-encoded (the FBO is plain RGBA8 holding sRGB values, as nt_image does).
in vec3 v_world;
in vec3 v_normal;
in vec3 v_obj;
uniform vec4 u_color;      // sRGB, straight alpha
uniform int u_pattern;     // 0 none, 1 hull sectors, 2 wheel mark, 3 box panels
uniform vec3 u_eye;        // world
uniform vec3 u_key_dir;    // world, towards the light
uniform vec3 u_fill_dir;   // world, towards the light
uniform float u_emissive;  // 0..1: share of flat colour (arrows read better a little flat)
out vec4 frag;

vec3 to_linear(vec3 c) { return pow(c, vec3(2.2)); }
vec3 to_srgb(vec3 c) { return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)); }

vec3 pattern_color(vec3 base)
{
    if (u_pattern == 1) {
        float a = atan(v_obj.y, v_obj.x);               // -pi..pi around the body's z
        float sector = floor((a + 3.14159265) / (3.14159265 / 4.0));
        vec3 c = mod(sector, 2.0) < 0.5 ? base : base * vec3(0.78, 0.80, 0.86);
        if (abs(a) < 0.16)                               // one orange stripe: shows the spin
            c = vec3(1.0, 0.50, 0.16);
        if (abs(v_obj.z) < 0.025)   // a dark belt round the middle
            c *= 0.45;
        return c;
    }
    if (u_pattern == 2) {
        float a = atan(v_obj.y, v_obj.x);
        float r = length(v_obj.xy);
        vec3 c = base;
        if (abs(a) < 0.35 && r > 0.25) c = vec3(0.98, 0.96, 0.90);
        if (r > 0.88) c *= 0.6;
        return c;
    }
    if (u_pattern == 3) {
        // A box: a two-tone checker of octants (2 x 2 panels a face, matching across edges),
        // dark seams between panels, an orange band over the +x half.
        vec3 q = v_obj;
        bool odd = (q.x > 0.0) != (q.y > 0.0) != (q.z > 0.0);
        vec3 c = odd ? base * vec3(0.80, 0.82, 0.88) : base;
        vec3 aq = abs(q);
        float seam = 0.012;
        int near = int(aq.x < seam) + int(aq.y < seam) + int(aq.z < seam);
        if (near > 0) c *= 0.55;
        if (q.x > 0.0 && aq.z < 0.07) c = vec3(1.0, 0.50, 0.16);
        return c;
    }
    return base;
}

void main()
{
    vec3 n = normalize(v_normal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = normalize(u_eye - v_world);
    vec3 base = to_linear(pattern_color(u_color.rgb));
    float key = max(dot(n, u_key_dir), 0.0);
    float fill = max(dot(n, u_fill_dir), 0.0);
    vec3 hk = normalize(u_key_dir + v);
    float spec = pow(max(dot(n, hk), 0.0), 48.0);
    float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0);
    vec3 lit = base * (0.16 + 0.95 * key + 0.28 * fill * vec3(0.75, 0.85, 1.0))
             + vec3(0.45) * spec + 0.18 * rim * vec3(0.6, 0.75, 1.0);
    vec3 c = mix(lit, base * 1.05, u_emissive);
    frag = vec4(to_srgb(c), u_color.a);
}
