/* Inputs that are not what they claim (docs/reliability.md, "Reads"), given
 * to the skinforge binary run as a child process under a 30 s alarm: each
 * must end promptly (before, a FIFO blocked and /dev/zero was read until
 * memory ran out), exit 1 and print one line naming the file and why:
 *  - crafted binary PLY files: a face indexing past the vertex array, a
 *    negative index, a face claiming more indices than the file holds
 *    (each crashed assimp's post-processing), and a point cloud;
 *  - a FIFO and /dev/zero as --albedo-map, --env, --scene, --preset, a
 *    preset to generate and an image node's file; a directory as an image
 *    and as a mesh; a 17 MiB preset;
 *  - an OBJ with NaN and infinite vertices;
 *  - a glTF whose buffer is ../../../../etc/passwd;
 *  - what the fuzzers found: a PLY whose body is glued to "end_header",
 *    an OFF file that crashed assimp and one whose header claims four
 *    billion faces (tests/fuzz/regressions/mesh/), while an OFF file with
 *    texture coordinates, comments and no last line break still loads;
 *  - a PNG cut short, as a map and an environment: skinforge's line
 *    alone, not libpng's before it; and the EXR the image fuzzer found
 *    (tests/fuzz/regressions/image/), refused from its header at once.
 * In-process: a resource outside the model's folder loads when the caller
 * allows it, and sf_mesh_check refuses a mesh built in code with a NaN or
 * an index past its vertices. */
#include "sf_image.h"
#include "sf_mesh.h"
#include "test_util.h"

#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* A hang is forever; this bound only has to outlast a refusal's start-up
 * (a GL context, the shaders) in the Sanitize build on two loaded cores,
 * which reached 5 s. */
enum { TIMEOUT_S = 30 };

static char tmp[4096]; /* this test's directory */
static char output[16384];

static void set_alarm(unsigned long seconds)
{
    alarm((unsigned)seconds); /* an alarm outlives exec */
}

/* Runs skinforge with arguments (NULL-terminated) under the alarm; what it
 * printed goes to output. Its wait status. */
static int run(const char *const *arguments)
{
    int from_child;
    pid_t pid = sf_test_start_cli(arguments, set_alarm, TIMEOUT_S, &from_child);
    return pid < 0 ? -1 : sf_test_finish_cli(pid, from_child, output, sizeof output);
}

/* The child finished within the alarm, exited 1, and printed one line that
 * contains expected. */
static void expect_refused(const char *const *arguments, const char *expected)
{
    int status = run(arguments);
    const char *what = arguments[1] && arguments[2] ? arguments[2] : arguments[1];
    CHECK_MSG(!(WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM),
              "%s %s: still running after %d s", arguments[0], what, TIMEOUT_S);
    CHECK_MSG(WIFEXITED(status) && WEXITSTATUS(status) == 1,
              "%s %s: status %#x, expected exit 1; printed:\n%s", arguments[0], what, status,
              output);
    const char *newline = strchr(output, '\n');
    CHECK_MSG(strncmp(output, "skinforge: error: ", 18) == 0 && newline && !newline[1],
              "%s %s: expected one error line, got:\n%s", arguments[0], what, output);
    CHECK_MSG(strstr(output, expected), "%s %s printed:\n%s\nexpected it to contain: %s",
              arguments[0], what, output, expected);
}

static void expect_model_refused(const char *model, const char *expected)
{
    char out[4200];
    snprintf(out, sizeof out, "%s/out.png", tmp);
    expect_refused((const char *[]){"render", "--model", model, "--size", "8x8", "--out",
                                    out, NULL},
                   expected);
}

static bool write_bytes(const char *path, const void *bytes, size_t size)
{
    FILE *file = fopen(path, "wb");
    bool ok = file && fwrite(bytes, 1, size, file) == size;
    return file && fclose(file) == 0 && ok;
}

/* A binary PLY with three vertices (x, y, z, s, t) and the face bytes
 * given after them, saying it has `faces` faces. */
static void write_ply(const char *name, int faces, const void *face_bytes, size_t size,
                      char *path, size_t path_size)
{
    char header[512];
    int length = snprintf(header, sizeof header,
                          "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                          "property float x\nproperty float y\nproperty float z\n"
                          "property float s\nproperty float t\nelement face %d\n"
                          "property list uchar int vertex_indices\nend_header\n",
                          faces);
    static const float vertices[3][5] = {{0, 0, 0, 0, 0}, {1, 0, 0, 1, 0}, {0, 1, 0, 0, 1}};
    char bytes[1024];
    memcpy(bytes, header, (size_t)length);
    memcpy(bytes + length, vertices, sizeof vertices);
    if (size) /* a point cloud has none */
        memcpy(bytes + length + sizeof vertices, face_bytes, size);
    snprintf(path, path_size, "%s/%s", tmp, name);
    CHECK(write_bytes(path, bytes, (size_t)length + sizeof vertices + size));
}

/* One face: a count byte, then three little-endian int32 indices. */
static void face(unsigned char count, int32_t a, int32_t b, int32_t c, unsigned char out[13])
{
    int32_t indices[3] = {a, b, c};
    out[0] = count;
    memcpy(out + 1, indices, sizeof indices); /* the test machines are little-endian */
}

/* libpng's own "libpng error: ..." line no longer comes before
 * skinforge's: a PNG cut short, as a map and as an environment. */
static void check_library_messages(void)
{
    char png[4200], cut[4200], out[4200];
    snprintf(png, sizeof png, "%s/whole.png", tmp);
    snprintf(cut, sizeof cut, "%s/cut.png", tmp);
    snprintf(out, sizeof out, "%s/out.png", tmp);
    sf_image image = {0};
    sf_error err = {0};
    CHECK(sf_image_alloc(&image, 64, 64, 3, SF_PIXEL_U8, &err));
    for (size_t i = 0; image.pixels && i < sf_image_size_bytes(&image); i++)
        ((unsigned char *)image.pixels)[i] = (unsigned char)(i * 7919 % 251); /* no runs */
    CHECK_MSG(sf_image_write(png, &image, NULL, &err), "%s", err.message);
    sf_image_free(&image);
    FILE *whole = fopen(png, "rb");
    unsigned char start[200];
    size_t length = whole ? fread(start, 1, sizeof start, whole) : 0;
    if (whole)
        fclose(whole);
    CHECK(length == sizeof start && write_bytes(cut, start, length));
    expect_refused((const char *[]){"render", "--albedo-map", cut, "--size", "8x8", "--out", out,
                                    NULL},
                   "cut.png: cannot read image: ");
    CHECK_MSG(!strstr(output, "libpng error"), "libpng's own line came through: %s", output);
    expect_refused((const char *[]){"render", "--env", cut, "--size", "8x8", "--out", out, NULL},
                   "cut.png: cannot read image: ");
    /* What the image fuzzer found: a 452-byte EXR naming a 1.9 GB attribute,
     * which OpenEXR made room for, seconds of work, before it failed. */
    expect_refused((const char *[]){"render", "--env",
                                    SKINFORGE_SOURCE_DIR
                                    "/tests/fuzz/regressions/image/attribute-past-the-end.exr",
                                    "--size", "8x8", "--out", out, NULL},
                   "OpenEXR attribute 'Software' claims 1953063469 bytes, past the file's end");
}

static void check_crafted_meshes(void)
{
    char path[4200];
    unsigned char bytes[13];

    face(3, 0, 1, 9000, bytes);
    write_ply("past.ply", 1, bytes, sizeof bytes, path, sizeof path);
    expect_model_refused(path, "past.ply: mesh 0: face 0 indexes vertex 9000 of 3");

    face(3, 0, -1, 2, bytes);
    write_ply("negative.ply", 1, bytes, sizeof bytes, path, sizeof path);
    expect_model_refused(path, "negative.ply: mesh 0: face 0 indexes vertex -1 of 3");

    /* 200 indices claimed, 3 present: refused by the PLY check, before
     * assimp reads past its buffer. */
    face(200, 0, 1, 2, bytes);
    write_ply("short.ply", 1, bytes, sizeof bytes, path, sizeof path);
    expect_model_refused(path, "short.ply: PLY element 'face' 0: a list of 200 items is past "
                               "the file's end");

    /* What the fuzzers found (tests/fuzz/regressions/mesh/): a binary body
     * glued to "end_header", which assimp read as more header, and an OFF
     * file that crashed assimp inside aiImportFileEx, now read in a child
     * process whose crash is the message. */
    expect_model_refused(SKINFORGE_SOURCE_DIR
                         "/tests/fuzz/regressions/mesh/end-header-glued-to-body.ply",
                         "PLY header line 11 is not a header line");
    expect_model_refused(SKINFORGE_SOURCE_DIR "/tests/fuzz/regressions/mesh/off-header-counts.off",
                         "off-header-counts.off: cannot load mesh: assimp's reader crashed on "
                         "it (");
    /* 68 bytes counting 276,447,231 faces: assimp made each one (seconds,
     * gigabytes) before it found the body short. */
    expect_model_refused(SKINFORGE_SOURCE_DIR
                         "/tests/fuzz/regressions/mesh/off-face-count-past-the-file.off",
                         "OFF header counts 2 vertices and 276447231 faces, more than the "
                         "file's 68 bytes can hold");
    snprintf(path, sizeof path, "%s/textured.off", tmp);
    CHECK(sf_test_write_file(path, "# a triangle\nSTOFF\n# counts\n3 1 0\n0 0 0 0 0\n"
                                   "1 0 0 1 0\n0 1 0 0 1\n3 0 1 2"));
    char arguments[12400], output_line[512];
    snprintf(arguments, sizeof arguments, "render --model %s --size 8x8 --out %s/off.png", path,
             tmp);
    CHECK_MSG(sf_test_run_cli(arguments, output_line, sizeof output_line) == 0,
              "a valid OFF file was refused: %s", output_line);

    write_ply("cloud.ply", 0, NULL, 0, path, sizeof path);
    expect_model_refused(path, "cloud.ply: only points and lines, no triangles");
    CHECK_MSG(!strstr(output, "orphaned"), "assimp's words came through: %s", output);

    snprintf(path, sizeof path, "%s/nan.obj", tmp);
    CHECK(sf_test_write_file(path, "v 0 0 0\nv nan 0 0\nv 0 1 inf\n"
                                   "vt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n"));
    expect_model_refused(path, "nan.obj: mesh 'defaultobject': 2 vertices are NaN or infinite");

    expect_model_refused(tmp, "not a regular file (a directory)");
}

/* A glTF in tmp/model/ whose buffer (positions, then UVs, of one
 * triangle) is the file `uri` names. */
static void write_gltf(const char *uri, char *path, size_t path_size)
{
    char text[2048];
    snprintf(text, sizeof text,
             "{\"asset\": {\"version\": \"2.0\"}, \"scenes\": [{\"nodes\": [0]}],\n"
             " \"nodes\": [{\"mesh\": 0}],\n"
             " \"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 0, "
             "\"TEXCOORD_0\": 1}}]}],\n"
             " \"buffers\": [{\"uri\": \"%s\", \"byteLength\": 60}],\n"
             " \"bufferViews\": [{\"buffer\": 0, \"byteLength\": 36},\n"
             "                  {\"buffer\": 0, \"byteOffset\": 36, \"byteLength\": 24}],\n"
             " \"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": 3, "
             "\"type\": \"VEC3\", \"min\": [0, 0, 0], \"max\": [1, 1, 0]},\n"
             "               {\"bufferView\": 1, \"componentType\": 5126, \"count\": 3, "
             "\"type\": \"VEC2\"}]}\n",
             uri);
    snprintf(path, path_size, "%s/model", tmp);
    mkdir(path, 0755);
    snprintf(path, path_size, "%s/model/triangle.gltf", tmp);
    CHECK(sf_test_write_file(path, text));
}

static void check_resources(void)
{
    char path[4200];
    write_gltf("../../../../etc/passwd", path, sizeof path);
    expect_model_refused(path, "triangle.gltf: resource '../../../../etc/passwd' is outside "
                               "the model's folder");

    /* A buffer beside the model's folder: refused, unless the caller
     * allows resources anywhere. */
    static const float buffer[15] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1};
    char buffer_path[4200];
    snprintf(buffer_path, sizeof buffer_path, "%s/triangle.bin", tmp);
    CHECK(write_bytes(buffer_path, buffer, sizeof buffer));
    write_gltf("../triangle.bin", path, sizeof path);
    sf_mesh mesh;
    sf_error err = {0};
    CHECK(!sf_mesh_open(&(sf_mesh_load_desc){.path = path}, &mesh, &err));
    CHECK_MSG(strstr(err.message, "resource '../triangle.bin' is outside"), "%s", err.message);
    bool loaded = sf_mesh_open(&(sf_mesh_load_desc){.path = path, .resources_anywhere = 1},
                               &mesh, &err);
    CHECK_MSG(loaded && mesh.triangle_count == 1, "%s", loaded ? "" : err.message);
    if (loaded)
        sf_mesh_free(&mesh);
}

/* FIFO and /dev/zero wherever a file is read; a directory as an image. */
static void check_not_regular(void)
{
    char fifo[4200], preset[4200], out[4200];
    snprintf(fifo, sizeof fifo, "%s/fifo", tmp);
    CHECK(mkfifo(fifo, 0644) == 0);
    snprintf(out, sizeof out, "%s/out.png", tmp);
    const char *const specials[2][2] = {{fifo, "(a FIFO)"}, {"/dev/zero", "(a device)"}};
    for (int s = 0; s < 2; s++) {
        const char *special = specials[s][0];
        char expected[4300];
        snprintf(expected, sizeof expected, "%s: not a regular file %s", special,
                 specials[s][1]);
        const char *flags[] = {"--albedo-map", "--env", "--scene", "--preset"};
        for (size_t f = 0; f < sizeof flags / sizeof flags[0]; f++)
            expect_refused((const char *[]){"render", "--model", "plane", flags[f], special,
                                            "--size", "8x8", "--out", out, NULL},
                           expected);
        expect_refused((const char *[]){"generate", special, "--out", out, NULL}, expected);

        /* An image node's file, located in the preset. */
        char text[4400];
        snprintf(text, sizeof text,
                 "{\"name\": \"special\", \"nodes\": {\"i\": {\"type\": \"image\", "
                 "\"params\": {\"file\": \"%s\"}}}, \"outputs\": {\"albedo\": \"i\"}}\n",
                 special);
        snprintf(preset, sizeof preset, "%s/image_node_%d.json", tmp, s);
        CHECK(sf_test_write_file(preset, text));
        expect_refused((const char *[]){"generate", preset, "--out", out, NULL}, expected);
        CHECK(strstr(output, "nodes.i.params.file: "));
    }
    expect_refused((const char *[]){"render", "--model", "plane", "--albedo-map", tmp,
                                    "--size", "8x8", "--out", out, NULL},
                   "not a regular file (a directory)");
    CHECK_MSG(!strstr(output, "Not a PNG"), "OIIO's words came through: %s", output);
}

static void check_size_limit(void)
{
    char preset[4200], out[4200];
    snprintf(preset, sizeof preset, "%s/huge.json", tmp);
    snprintf(out, sizeof out, "%s/huge", tmp);
    int fd = open(preset, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    CHECK(fd >= 0 && ftruncate(fd, 17 << 20) == 0); /* sparse: no 17 MiB written */
    if (fd >= 0)
        close(fd);
    expect_refused((const char *[]){"generate", preset, "--out", out, NULL},
                   "huge.json: too large: 17.0 MiB (the limit for presets, scenes and "
                   "scripts is 16 MiB)");
}

/* Meshes made in code meet the same check before they reach the GPU. */
static void check_mesh_check(void)
{
    sf_mesh plane;
    sf_error err = {0};
    CHECK(sf_mesh_make_plane(&(sf_plane_desc){0}, &plane, &err));
    CHECK(sf_mesh_check(&plane, &err));
    plane.indices[4] = plane.vertex_count;
    CHECK(!sf_mesh_check(&plane, &err));
    CHECK_MSG(strstr(err.message, "triangle 1 indexes vertex 4 of 4"), "%s", err.message);
    plane.indices[4] = 0;
    plane.vertices[2].uv[1] = NAN;
    CHECK(!sf_mesh_check(&plane, &err));
    CHECK_MSG(strstr(err.message, "1 of 4 vertices have NaN or infinite values"), "%s",
              err.message);
    sf_mesh_free(&plane);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "%s", sf_test_tmpdir("hostile_inputs"));
    check_crafted_meshes();
    check_library_messages();
    check_resources();
    check_not_regular();
    check_size_limit();
    check_mesh_check();
    return sf_test_finish("test_hostile_inputs");
}
