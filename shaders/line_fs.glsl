#version 330 core
in float v_fade;
uniform vec4 u_color;  // sRGB, straight alpha
out vec4 frag;
void main()
{
    frag = vec4(u_color.rgb, u_color.a * v_fade);
}
