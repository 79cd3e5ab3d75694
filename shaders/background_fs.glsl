#version 330 core
// nutate - the background's colour, interpolated from the grid corners (background_vs.glsl).
in vec3 v_color;
out vec4 frag;
void main()
{
    frag = vec4(v_color, 1.0);
}
