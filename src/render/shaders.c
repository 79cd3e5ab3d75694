/* nutate — the renderer's GLSL programs: shader text from a directory or embedded
 * (shaders/NAME.glsl, cmake's nt_embed), compiled, linked, uniforms located. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "embedded.h"
#include "renderer_internal.h"

static char *read_text_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    char *buf = NULL;
    if (fseek(f, 0, SEEK_END) == 0) {
        long n = ftell(f);
        if (n >= 0 && fseek(f, 0, SEEK_SET) == 0 && (buf = malloc((size_t)n + 1)) != NULL) {
            if (fread(buf, 1, (size_t)n, f) != (size_t)n) {
                free(buf);
                buf = NULL;
            } else {
                buf[n] = '\0';
            }
        }
    }
    fclose(f);
    return buf;
}

/* The shader text for `stem`: from dir when given, else embedded. *owned is set when the text
 * was allocated and must be freed. */
static const char *shader_text(const char *dir, const char *stem, char **owned, nt_error *err)
{
    *owned = NULL;
    if (dir && dir[0]) {
        char path[1200];
        snprintf(path, sizeof path, "%s/%s.glsl", dir, stem);
        *owned = read_text_file(path);
        if (!*owned)
            nt_error_set(err, NT_ERR_INPUT, "%s: cannot read shader", path);
        return *owned;
    }
    for (int i = 0; i < nt_embedded_shaders_count; i++)
        if (strcmp(nt_embedded_shaders[i].stem, stem) == 0)
            return nt_embedded_shaders[i].text;
    nt_error_set(err, NT_ERR_INTERNAL, "shader %s.glsl is not embedded", stem);
    return NULL;
}

static nt_result compile_shader(nt_renderer *r, const char *dir, GLenum type, const char *stem, GLuint *out,
                                nt_error *err)
{
    nt_gl *gl = &r->gl;
    char *owned;
    const char *src = shader_text(dir, stem, &owned, err);
    if (!src)
        return err ? err->code : NT_ERR_INPUT;
    GLuint s = gl->CreateShader(type);
    gl->ShaderSource(s, 1, &src, NULL);
    gl->CompileShader(s);
    free(owned);
    GLint ok = 0;
    gl->GetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[600] = "";
        gl->GetShaderInfoLog(s, (GLsizei)sizeof log, NULL, log);
        gl->DeleteShader(s);
        return nt_error_set(err, dir ? NT_ERR_INPUT : NT_ERR_GL, "shader %s.glsl does not compile: %s", stem, log);
    }
    *out = s;
    return NT_OK;
}

nt_result nt_render_link_program(nt_renderer *r, const char *dir, const char *vs, const char *fs, program *p,
                                 nt_error *err)
{
    nt_gl *gl = &r->gl;
    GLuint v = 0, f = 0;
    nt_result res = compile_shader(r, dir, GL_VERTEX_SHADER, vs, &v, err);
    if (res != NT_OK)
        return res;
    res = compile_shader(r, dir, GL_FRAGMENT_SHADER, fs, &f, err);
    if (res != NT_OK) {
        gl->DeleteShader(v);
        return res;
    }
    GLuint id = gl->CreateProgram();
    gl->AttachShader(id, v);
    gl->AttachShader(id, f);
    gl->LinkProgram(id);
    gl->DeleteShader(v);
    gl->DeleteShader(f);
    GLint ok = 0;
    gl->GetProgramiv(id, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[600] = "";
        gl->GetProgramInfoLog(id, (GLsizei)sizeof log, NULL, log);
        gl->DeleteProgram(id);
        return nt_error_set(err, dir ? NT_ERR_INPUT : NT_ERR_GL, "shaders %s + %s do not link: %s", vs, fs, log);
    }
    p->id = id;
#define LOC(name) p->name = gl->GetUniformLocation(id, #name)
    LOC(u_model);
    LOC(u_normal_matrix);
    LOC(u_view_proj);
    LOC(u_color);
    LOC(u_pattern);
    LOC(u_eye);
    LOC(u_key_dir);
    LOC(u_fill_dir);
    LOC(u_emissive);
    LOC(u_viewport);
    LOC(u_top);
    LOC(u_bottom);
#undef LOC
    return NT_OK;
}
