#include "sf_gl_program.h"
#include "sf_embedded.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { MAX_INCLUDES = 32 };

typedef struct source_buffer {
    char *text;
    size_t length, capacity;
    char included[MAX_INCLUDES][128]; /* files already pasted in */
    int included_count;
} source_buffer;

static bool append(source_buffer *buffer, const char *text, size_t length)
{
    if (buffer->length + length + 1 > buffer->capacity) {
        size_t capacity = buffer->capacity ? buffer->capacity : 16384;
        while (capacity < buffer->length + length + 1)
            capacity *= 2;
        char *grown = realloc(buffer->text, capacity);
        if (!grown)
            return false;
        buffer->text = grown;
        buffer->capacity = capacity;
    }
    memcpy(buffer->text + buffer->length, text, length);
    buffer->length += length;
    buffer->text[buffer->length] = '\0';
    return true;
}

static bool append_line_directive(source_buffer *buffer, int line)
{
    char directive[32];
    snprintf(directive, sizeof directive, "#line %d\n", line);
    return append(buffer, directive, strlen(directive));
}

/* Pastes shaders/NAME, resolving its #include lines; each file once. */
static bool append_file(source_buffer *buffer, const char *name, sf_error *err)
{
    for (int i = 0; i < buffer->included_count; i++)
        if (strcmp(buffer->included[i], name) == 0)
            return true;
    if (buffer->included_count == MAX_INCLUDES || strlen(name) >= 128)
        return sf_error_set(err, "shaders/%s: too many or too long includes", name);
    snprintf(buffer->included[buffer->included_count++], 128, "%s", name);

    char path[160];
    snprintf(path, sizeof path, "shaders/%s", name);
    const char *text = sf_embedded_file(path, NULL);
    if (!text)
        return sf_error_set(err, "%s: no such embedded shader", path);
    if (!append_line_directive(buffer, 1))
        return sf_error_set(err, "out of memory");
    int line_number = 1;
    for (const char *line = text; *line; line_number++) {
        const char *end = strchr(line, '\n');
        size_t length = end ? (size_t)(end - line + 1) : strlen(line);
        char included[128];
        if (sscanf(line, " #include \"%127[^\"]\"", included) == 1) {
            if (!append_file(buffer, included, err))
                return sf_error_prefix(err, "%s:%d", path, line_number);
            if (!append_line_directive(buffer, line_number + 1))
                return sf_error_set(err, "out of memory");
        } else if (!append(buffer, line, length)) {
            return sf_error_set(err, "out of memory");
        }
        line += length;
    }
    return append(buffer, "\n", 1) || sf_error_set(err, "out of memory");
}

static GLuint compile(GLenum stage, const char *name, const char *prelude,
                      sf_error *err)
{
    source_buffer buffer = {0};
    static const char version[] = "#version 450 core\n";
    bool ok = append(&buffer, version, strlen(version)) &&
              (!prelude || append(&buffer, prelude, strlen(prelude)));
    if (!ok) {
        free(buffer.text);
        return sf_error_set(err, "out of memory"), 0;
    }
    if (!append_file(&buffer, name, err)) {
        free(buffer.text);
        return 0;
    }
    GLuint shader = glCreateShader(stage);
    const GLchar *source = buffer.text;
    glShaderSource(shader, 1, &source, NULL);
    glCompileShader(shader);
    free(buffer.text);
    GLint compiled = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    if (!compiled) {
        char log[768];
        glGetShaderInfoLog(shader, sizeof log, NULL, log);
        glDeleteShader(shader);
        return sf_error_set(err, "shaders/%s: compile error: %s", name, log), 0;
    }
    return shader;
}

static GLuint link(const GLuint *shaders, int count, const char *name, sf_error *err)
{
    GLuint program = glCreateProgram();
    for (int i = 0; i < count; i++)
        glAttachShader(program, shaders[i]);
    glLinkProgram(program);
    for (int i = 0; i < count; i++)
        glDeleteShader(shaders[i]);
    GLint linked = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    if (!linked) {
        char log[768];
        glGetProgramInfoLog(program, sizeof log, NULL, log);
        glDeleteProgram(program);
        return sf_error_set(err, "shaders/%s: link error: %s", name, log), 0;
    }
    return program;
}

GLuint sf_gl_program_compute(const char *name, const char *prelude, sf_error *err)
{
    GLuint shader = compile(GL_COMPUTE_SHADER, name, prelude, err);
    return shader ? link(&shader, 1, name, err) : 0;
}

GLuint sf_gl_program_graphics(const char *vertex_name, const char *fragment_name,
                              const char *prelude, sf_error *err)
{
    GLuint shaders[2];
    shaders[0] = compile(GL_VERTEX_SHADER, vertex_name, prelude, err);
    if (!shaders[0])
        return 0;
    shaders[1] = compile(GL_FRAGMENT_SHADER, fragment_name, prelude, err);
    if (!shaders[1]) {
        glDeleteShader(shaders[0]);
        return 0;
    }
    return link(shaders, 2, fragment_name, err);
}
