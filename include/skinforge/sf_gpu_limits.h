/* sf_gpu_limits: what the current context's GPU can hold, asked before
 * anything is allocated, so that a size past it is refused with a message
 * naming the limit and the need, instead of a GL error after the work
 * (docs/reliability.md, "GPU limits"). */
#ifndef SF_GPU_LIMITS_H
#define SF_GPU_LIMITS_H

#include "sf_api.h"
#include "sf_error.h"

SF_API_BEGIN

typedef struct sf_gpu_limits {
    int max_texture_size;     /* GL_MAX_TEXTURE_SIZE */
    double free_bytes;        /* < 0: nothing tells */
    const char *free_source;  /* what told free_bytes, for messages */
} sf_gpu_limits;

/* Needs a current context. Free memory comes from GL_NVX_gpu_memory_info
 * or GL_ATI_meminfo where the driver has them; on Mesa's software
 * rasterisers (llvmpipe, softpipe), whose textures are the process's own
 * memory, from the system's available memory (/proc/meminfo). Where
 * $SKINFORGE_GPU_MEMORY_MIB is set, free memory counts as at most that
 * (a GPU shared with other work; tests). */
sf_gpu_limits sf_gpu_limits_query(void);

/* A group of textures made together: the lightmap's targets, an image. */
typedef struct sf_gpu_need {
    const char *what;         /* "the lightmap", "the image": the message's subject */
    int width, height;        /* its largest texture; 0: no size check */
    double bytes;             /* all of it; 0: no memory check */
    double released;          /* bytes freed just before (the targets it replaces) */
} sf_gpu_need;

/* False with err when a side is past max_texture_size ("the image is
 * 65536x1, past this GPU's texture limit of 16384 a side
 * (GL_MAX_TEXTURE_SIZE)") or the bytes past the free memory plus the
 * released ("the lightmap needs 6.0 GiB of GPU memory; this GPU has 4.0
 * GiB free (GL_NVX_gpu_memory_info)"). */
bool sf_gpu_limits_check(const sf_gpu_limits *limits, const sf_gpu_need *need, sf_error *err);

/* Mip levels of a full chain for a width x height texture. */
int sf_gpu_mip_levels(int width, int height);
/* Bytes of a texture of a GL internal format (the ones skinforge makes:
 * RGBA32F, RGBA16F, RG32F, RGBA8, DEPTH_COMPONENT32F) with `levels` mips. */
double sf_gpu_texture_bytes(unsigned internal_format, int width, int height, int levels);

SF_API_END
#endif
