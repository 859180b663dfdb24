/* Small helpers shared by the tests: checks that count failures, temporary
 * directories, running the CLI and capturing what it prints. */
#ifndef SF_TEST_UTIL_H
#define SF_TEST_UTIL_H

#include "sf_renderer.h"

#include <stdbool.h>
#include <stdio.h>
#include <sys/types.h>

extern int sf_test_failures;

#define CHECK(cond)                                                          \
    do {                                                                     \
        if (!(cond)) {                                                       \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, \
                    #cond);                                                  \
            sf_test_failures++;                                              \
        }                                                                    \
    } while (0)

#define CHECK_MSG(cond, ...)                                                 \
    do {                                                                     \
        if (!(cond)) {                                                       \
            fprintf(stderr, "%s:%d: CHECK failed: %s: ", __FILE__, __LINE__, \
                    #cond);                                                  \
            fprintf(stderr, __VA_ARGS__);                                    \
            fputc('\n', stderr);                                             \
            sf_test_failures++;                                              \
        }                                                                    \
    } while (0)

/* |a - b| <= tolerance */
#define CHECK_NEAR(a, b, tolerance)                                           \
    do {                                                                      \
        double a_ = (a), b_ = (b);                                            \
        if (!(a_ - b_ <= (tolerance) && b_ - a_ <= (tolerance))) {            \
            fprintf(stderr, "%s:%d: CHECK_NEAR failed: %s = %.9g, %s = %.9g\n", \
                    __FILE__, __LINE__, #a, a_, #b, b_);                      \
            sf_test_failures++;                                               \
        }                                                                     \
    } while (0)

/* Prints the summary and returns the exit code for main. */
int sf_test_finish(const char *name);

/* Prints "SKIP: reason" and exits with 77 (CTest's skip code here). */
_Noreturn void sf_test_skip(const char *format, ...)
    __attribute__((format(printf, 1, 2)));

/* A fresh, empty directory under the build tree for this test. */
const char *sf_test_tmpdir(const char *name);

/* Writes text to a file (test inputs). */
bool sf_test_write_file(const char *path, const char *text);
bool sf_test_file_exists(const char *path);

/* How many leftover temporaries folder holds: entries whose name has
 * ".tmp-", which every temporary of an atomic write has (sf_file_temp_path
 * in platform/file.c names files ".NAME.tmp-PID-N.EXT" and, through
 * sf_file_temp_folder, a new set's folder ".DIR.tmp-PID-N"). A write that
 * failed or was cut short must leave none (docs/reliability.md, "Writes").
 * recursive: in its subfolders too, at any depth (an export's targets). */
int sf_test_count_temporaries(const char *folder, bool recursive);

/* Runs the skinforge CLI with the given arguments (a shell-quoted string),
 * captures stderr and stdout (joined) into out (NUL-terminated, truncated to
 * size) and returns the exit status (-1 if it did not exit normally). */
int sf_test_run_cli(const char *arguments, char *out, size_t size);
/* The same of any shell command (another program: the examples). */
int sf_test_run(const char *command, char *out, size_t size);

/* Starts the skinforge binary with arguments (NULL-terminated) as a child
 * process, its stdout and stderr joined into *from_child. in_child (may be
 * NULL) runs in the child just before exec, given value: a file-size
 * limit, an alarm. The child's pid, or -1. */
pid_t sf_test_start_cli(const char *const *arguments, void (*in_child)(unsigned long value),
                        unsigned long value, int *from_child);

/* Reads what the child printed until it closes its end, into out
 * (NUL-terminated, truncated to size), and waits for it; its wait status. */
int sf_test_finish_cli(pid_t pid, int from_child, char *out, size_t size);

/* The path of a shared asset (../shared/assets/NAME), or skip the test with
 * a SKIP line naming it when absent. */
const char *sf_test_shared_asset(const char *name);

/* What every rendering test starts with: a GL context from the default
 * preference list (the test is skipped, saying why, when none starts), the
 * colour config and a renderer. Returns false, with a failed check, when
 * the config or the renderer cannot be made. */
typedef struct sf_gl_context sf_gl_context;
typedef struct sf_colour_config sf_colour_config;
typedef struct sf_renderer sf_renderer;
bool sf_test_open_renderer(sf_gl_context **context, sf_colour_config **colour,
                           sf_renderer **renderer);
void sf_test_close_renderer(sf_gl_context *context, sf_colour_config *colour,
                            sf_renderer *renderer);

/* Uploads the mesh and frees it; false with a failed check when the
 * renderer refuses it. */
typedef struct sf_mesh sf_mesh;
bool sf_test_set_mesh(sf_renderer *renderer, sf_mesh *mesh);

/* Gives the renderer the procedural studio at `height` (width 2 height);
 * false with a failed check when it cannot. */
bool sf_test_set_studio(sf_renderer *renderer, int height);

/* Draws a frame and reads the presented view as scene-linear RGBA float;
 * false with a failed check when either fails. */
bool sf_test_draw(sf_renderer *renderer, const sf_scene *scene,
                  const sf_render_settings *settings, sf_image *out);

/* What the skin-mode tests (tests/test_skin_*.c) share: a renderer with
 * a small studio (which draws need, though these tests light by lights),
 * skin mode's default settings with bump mapping and SSAO off, and a zeroed
 * scene. Returns false, with a failed check, when it cannot. */
typedef struct sf_test_skin {
    sf_gl_context *context;
    sf_colour_config *colour;
    sf_renderer *renderer;
    sf_scene scene;
    sf_render_settings settings;
} sf_test_skin;
bool sf_test_open_skin(sf_test_skin *f);
void sf_test_close_skin(sf_test_skin *f);

/* One white directional light of intensity 1 straight down (-y), no
 * environment light, a 32 x 32 frame from above: the lightmap holds the
 * light's n.l alone. */
void sf_test_light_from_above(sf_scene *scene);

/* Skin mode's impulse (tests/test_skin_*.c): a flat rectangle at y = 0,
 * width_mm along x (u) by depth_mm along z (v, decreasing z), its UVs
 * spanning [0, 1]^2, in mm (metres_per_unit 0.001, not fitted). It is one UV
 * chart of 3 x 3 cells whose vertices are split only for their normals: the
 * cell that is exactly texel (texel_x, texel_y) of a lightmap_size lightmap
 * faces +y, every other faces -y, so a light from above lights that one
 * texel alone. */
bool sf_test_make_impulse_plane(float width_mm, float depth_mm, int lightmap_size,
                                int texel_x, int texel_y, sf_mesh *out);

/* A concave right angle (tests/test_ssao.c, test_gtao.c): a floor (y = 0,
 * normal +Y, z from -1 to 1) and a wall (z = -1, normal +Z, y from 0 to 2),
 * 4 wide (x from -2 to 2), meeting along the line y = 0, z = -1; each quad
 * its own UV chart, split vertices (flat normals), 100 mm a unit (not
 * fitted). False, with a failed check, when out of memory. */
bool sf_test_make_corner(sf_mesh *out);
/* Looking along the corner's bisector at the crease, which runs across the
 * middle row, each face at 45 degrees to the view (40 degrees of field). */
extern const sf_camera sf_test_corner_camera;

/* The spread of one channel of an RGBA float image about pixel (cx, cy):
 * its sum and its second moments along x and y (pixels^2). */
typedef struct sf_test_spread {
    double total, variance_x, variance_y;
} sf_test_spread;
sf_test_spread sf_test_measure_spread(const sf_image *image, int channel, int cx, int cy);

#endif
