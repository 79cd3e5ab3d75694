#version 330 core
// nutate - traces and the ground grid: positions with a per-vertex fade.
layout(location = 0) in vec3 a_pos;
layout(location = 1) in float a_fade;
uniform mat4 u_view_proj;
out float v_fade;
void main()
{
    v_fade = a_fade;
    gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
