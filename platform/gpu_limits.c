#include "sf_gpu_limits.h"
#include "sf_gl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* GL_ATI_meminfo's query: free kilobytes, largest block, and the same for
 * auxiliary memory. glad is not generated with the extension (the build
 * tree's loader would have to be made again), so the name is checked by
 * hand and the enum given here. */
enum { TEXTURE_FREE_MEMORY_ATI = 0x87FC };

static bool has_extension(const char *name)
{
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; i++)
        if (strcmp((const char *)glGetStringi(GL_EXTENSIONS, (GLuint)i), name) == 0)
            return true;
    return false;
}

/* MemAvailable: what the system can give without swapping. */
static double available_system_bytes(void)
{
    FILE *meminfo = fopen("/proc/meminfo", "r");
    if (!meminfo)
        return -1;
    char line[256];
    double kib = -1;
    while (kib < 0 && fgets(line, sizeof line, meminfo))
        if (sscanf(line, "MemAvailable: %lf kB", &kib) != 1)
            kib = -1;
    fclose(meminfo);
    return kib < 0 ? -1 : kib * 1024;
}

static bool software_renderer(void)
{
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    return renderer && (strncmp(renderer, "llvmpipe", 8) == 0 ||
                        strncmp(renderer, "softpipe", 8) == 0);
}

sf_gpu_limits sf_gpu_limits_query(void)
{
    sf_gpu_limits limits = {.free_bytes = -1, .free_source = NULL};
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limits.max_texture_size);
    GLint kib[4] = {0};
    if (has_extension("GL_NVX_gpu_memory_info")) {
        glGetIntegerv(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, kib);
        limits.free_bytes = kib[0] * 1024.0;
        limits.free_source = "GL_NVX_gpu_memory_info";
    } else if (has_extension("GL_ATI_meminfo")) {
        glGetIntegerv(TEXTURE_FREE_MEMORY_ATI, kib);
        limits.free_bytes = kib[0] * 1024.0;
        limits.free_source = "GL_ATI_meminfo";
    } else if (software_renderer()) {
        limits.free_bytes = available_system_bytes();
        limits.free_source = "a software renderer: the system's available memory";
    }
    const char *cap = getenv("SKINFORGE_GPU_MEMORY_MIB");
    double cap_mib = cap && cap[0] ? strtod(cap, NULL) : -1;
    if (cap_mib >= 0 && (limits.free_bytes < 0 || cap_mib * 1048576 < limits.free_bytes)) {
        limits.free_bytes = cap_mib * 1048576;
        limits.free_source = "SKINFORGE_GPU_MEMORY_MIB";
    }
    return limits;
}

/* "6.0 GiB", "512 MiB". */
static void describe_bytes(double bytes, char *out, size_t size)
{
    if (bytes >= 1024.0 * 1048576)
        snprintf(out, size, "%.1f GiB", bytes / (1024.0 * 1048576));
    else
        snprintf(out, size, "%.0f MiB", bytes / 1048576);
}

bool sf_gpu_limits_check(const sf_gpu_limits *limits, const sf_gpu_need *need, sf_error *err)
{
    int side = need->width > need->height ? need->width : need->height;
    if (side > limits->max_texture_size)
        return sf_error_set(err, "%s is %dx%d, past this GPU's texture limit of %d a side "
                            "(GL_MAX_TEXTURE_SIZE)", need->what, need->width, need->height,
                            limits->max_texture_size);
    double free_bytes = limits->free_bytes + need->released;
    if (limits->free_bytes >= 0 && need->bytes > free_bytes) {
        char needed[32], available[32];
        describe_bytes(need->bytes, needed, sizeof needed);
        describe_bytes(free_bytes, available, sizeof available);
        return sf_error_set(err, "%s needs %s of GPU memory; this GPU has %s free (%s)",
                            need->what, needed, available, limits->free_source);
    }
    return true;
}

int sf_gpu_mip_levels(int width, int height)
{
    int levels = 1;
    for (int size = width > height ? width : height; size > 1; size /= 2)
        levels++;
    return levels;
}

static int texel_bytes(unsigned internal_format)
{
    switch (internal_format) {
    case GL_RGBA32F: return 16;
    case GL_RGBA16F: case GL_RG32F: return 8;
    case GL_R16F: return 2;
    default: return 4; /* GL_RGBA8, GL_RG16F, GL_R32F, GL_R32UI, GL_DEPTH_COMPONENT32F */
    }
}

double sf_gpu_texture_bytes(unsigned internal_format, int width, int height, int levels)
{
    double texels = 0;
    for (int level = 0; level < levels; level++) {
        int w = width >> level, h = height >> level;
        texels += (double)(w > 1 ? w : 1) * (h > 1 ? h : 1);
    }
    return texels * texel_bytes(internal_format);
}
