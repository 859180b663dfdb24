/* Skin mode's specular lobe (shaders/skin_specular.glsl): 0.85 of a GGX
 * lobe at the roughness and 0.15 of one at 1.5 x (each clamped to
 * 0.02..1, alpha = roughness^2), height-correlated Smith visibility and
 * Schlick's Fresnel at F0 = ((ior - 1) / (ior + 1))^2. brdf() below is
 * that file's formulas in double precision.
 *  - white furnace: the BRDF times n.l over the hemisphere is at most 1
 *    with F0 = 1, nearly 1 at low roughness, and with skin's F0 close to
 *    Schlick's F(n.v) at low roughness;
 *  - on a sphere lit by one directional light, the specular view equals
 *    pi I (n.l) brdf(n, v, l) at every pixel (n from the normal view, v
 *    the pixel's ray), its peak where the analytic sphere puts it, and
 *    the texture set's specular map scales it, while the thesis's
 *    Skin_spec (skin.specular) does not. */
#include "sf_colour.h"
#include "sf_gl_context.h"
#include "sf_renderer.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double pi = 3.14159265358979323846;
static const double lobe_scale[2] = {1.0, 1.5}, lobe_weight[2] = {0.85, 0.15};

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void normalise(double a[3])
{
    double length = sqrt(dot3(a, a));
    for (int i = 0; i < 3; i++)
        a[i] /= length;
}

static double lobe_roughness(double roughness, int lobe)
{
    return fmin(fmax(roughness * lobe_scale[lobe], 0.02), 1.0);
}

static double ggx_distribution(double n_dot_h, double alpha)
{
    double a2 = alpha * alpha, d = n_dot_h * n_dot_h * (a2 - 1) + 1;
    return a2 / (pi * d * d);
}

static double ggx_lobe(double n_dot_h, double n_dot_v, double n_dot_l, double roughness)
{
    double alpha = roughness * roughness, a2 = alpha * alpha;
    double lambda_v = n_dot_l * sqrt(n_dot_v * n_dot_v * (1 - a2) + a2);
    double lambda_l = n_dot_v * sqrt(n_dot_l * n_dot_l * (1 - a2) + a2);
    return ggx_distribution(n_dot_h, alpha) * 0.5 / fmax(lambda_v + lambda_l, 1e-7);
}

static double schlick(double f0, double cosine)
{
    return f0 + (1 - f0) * pow(1 - fmin(fmax(cosine, 0), 1), 5);
}

static double brdf(const double n[3], const double v[3], const double l[3], double roughness,
                   double f0)
{
    double n_dot_l = dot3(n, l), n_dot_v = dot3(n, v);
    if (n_dot_l <= 0 || n_dot_v <= 0)
        return 0;
    double h[3] = {v[0] + l[0], v[1] + l[1], v[2] + l[2]};
    normalise(h);
    double n_dot_h = fmax(dot3(n, h), 0), lobes = 0;
    for (int lobe = 0; lobe < 2; lobe++)
        lobes += lobe_weight[lobe] *
                 ggx_lobe(n_dot_h, n_dot_v, n_dot_l, lobe_roughness(roughness, lobe));
    return schlick(f0, dot3(v, h)) * lobes;
}

/* The directional albedo: the integral of brdf n.l over the hemisphere
 * about n = +z, seen at angle theta_v, by importance sampling half vectors
 * from each lobe's D (the two lobes a mixture of equal parts), 2^16
 * Hammersley points. */
static double albedo(double theta_v, double roughness, double f0)
{
    enum { SAMPLES = 1 << 16 };
    const double n[3] = {0, 0, 1}, v[3] = {sin(theta_v), 0, cos(theta_v)};
    double sum = 0;
    for (unsigned i = 0; i < SAMPLES; i++) {
        int lobe = (int)(i & 1);
        unsigned k = i >> 1, reversed = 0;
        for (int b = 0; b < 32; b++)
            reversed |= ((k >> b) & 1u) << (31 - b);
        double xi0 = (k + 0.5) / (SAMPLES / 2), xi1 = reversed * 2.3283064365386963e-10;
        double alpha = pow(lobe_roughness(roughness, lobe), 2);
        double phi = 2 * pi * xi0;
        double cos_t = sqrt((1 - xi1) / (1 + (alpha * alpha - 1) * xi1));
        double sin_t = sqrt(fmax(1 - cos_t * cos_t, 0));
        double h[3] = {sin_t * cos(phi), sin_t * sin(phi), cos_t};
        double v_dot_h = dot3(v, h);
        double l[3];
        for (int a = 0; a < 3; a++)
            l[a] = 2 * v_dot_h * h[a] - v[a];
        if (l[2] <= 0 || v_dot_h <= 0)
            continue;
        double pdf = 0;
        for (int m = 0; m < 2; m++)
            pdf += 0.5 * ggx_distribution(cos_t, pow(lobe_roughness(roughness, m), 2)) * cos_t /
                   (4 * v_dot_h);
        sum += brdf(n, v, l, roughness, f0) * l[2] / pdf;
    }
    return sum / SAMPLES;
}

/* Tolerances: with F0 = 1 at most 1.005 (the estimate's noise), and at
 * roughness 0.1 at least 0.97 where n.v >= 0.5; with F0 = 0.028 at
 * roughness 0.1, within 5% of F(n.v) where n.v >= 0.5. */
static void check_furnace(void)
{
    const double angles[4] = {0, 30, 60, 80}, roughness[5] = {0.1, 0.3, 0.5, 0.8, 1.0};
    for (int a = 0; a < 4; a++)
        for (int r = 0; r < 5; r++) {
            double theta = angles[a] * pi / 180;
            double white = albedo(theta, roughness[r], 1.0);
            double skin = albedo(theta, roughness[r], 0.028);
            double fresnel = schlick(0.028, cos(theta));
            printf("furnace: view %2g deg, roughness %.1f: F0 1 -> %.4f, F0 0.028 -> %.4f "
                   "(F(n.v) %.4f)\n", angles[a], roughness[r], white, skin, fresnel);
            CHECK(white <= 1.005 && skin <= white);
            if (r == 0 && cos(theta) >= 0.5) {
                CHECK(white >= 0.97);
                CHECK(fabs(skin / fresnel - 1) <= 0.05);
            }
        }
}

enum { FRAME = 128 };

typedef sf_test_skin fixture;

static const double toward_light[3] = {0.4082, 0.4082, 0.8165}; /* (1, 1, 2) / sqrt 6 */

/* The unit direction from pixel (x, y) (rows top-down) back to the camera
 * at +4 z looking down -z, as the compose pass builds it from the pixel's
 * centre; and where that ray meets the unit sphere (false if it misses or
 * grazes, n.v < 0.3). */
static bool pixel_ray(const sf_camera *camera, int x, int y, double v[3], double hit[3])
{
    double tan_half = tan(0.5 * camera->fov_y_degrees * pi / 180);
    double d[3] = {(2 * (x + 0.5) / FRAME - 1) * tan_half, (1 - 2 * (y + 0.5) / FRAME) * tan_half,
                   -1};
    normalise(d);
    for (int i = 0; i < 3; i++)
        v[i] = -d[i];
    double b = camera->position[2] * d[2], c = camera->position[2] * camera->position[2] - 1;
    double discriminant = b * b - c;
    if (discriminant <= 0)
        return false;
    double t = -b - sqrt(discriminant);
    for (int i = 0; i < 3; i++)
        hit[i] = t * d[i];
    hit[2] += camera->position[2];
    return dot3(hit, v) >= 0.3;
}

static float at(const sf_image *image, int x, int y)
{
    return ((const float *)image->pixels)[4 * ((size_t)y * image->width + x)];
}

/* Half floats' spacing about v (the HDR target is RGBA16F). */
static double half_spacing(double v)
{
    v = fabs(v);
    return v < 1.0 / 16384 ? 1.0 / 16777216 : ldexp(1.0, ilogb(v) - 10);
}

/* The specular view against the CPU at every sphere pixel whose expected
 * value is at least 1% of the peak: within 3% or two half-float spacings
 * (the compose pass works in float, the G-buffer normal and the HDR
 * target are half floats: the CPU takes the same stored normal). The
 * brightest GPU pixel within 1.5 pixels of the brightest on the analytic
 * sphere. Returns the GPU's peak value. */
static double check_against_cpu(fixture *f, float roughness, float ior)
{
    f->settings.skin.roughness = roughness;
    f->settings.skin.ior = ior;
    sf_image specular = {0}, normals = {0};
    f->settings.view = SF_VIEW_NORMAL;
    bool ok = sf_test_draw(f->renderer, &f->scene, &f->settings, &normals);
    f->settings.view = SF_VIEW_SPECULAR;
    ok = ok && sf_test_draw(f->renderer, &f->scene, &f->settings, &specular);
    double f0 = pow((ior - 1.0) / (ior + 1.0), 2), peak = 0, gpu_peak = 0, worst = 0;
    int peak_at[2] = {0, 0}, gpu_at[2] = {0, 0}, compared = 0, bad = 0;
    double *expected = calloc(FRAME * FRAME, sizeof *expected);
    for (int y = 0; ok && y < FRAME; y++)
        for (int x = 0; x < FRAME; x++) {
            double v[3], hit[3], n[3];
            if (!pixel_ray(&f->scene.camera, x, y, v, hit))
                continue;
            for (int i = 0; i < 3; i++)
                n[i] = 2.0 * ((const float *)normals.pixels)[4 * (y * FRAME + x) + i] - 1;
            normalise(n);
            expected[y * FRAME + x] = pi * dot3(n, toward_light) * brdf(n, v, toward_light, roughness, f0);
            double analytic = pi * dot3(hit, toward_light) * brdf(hit, v, toward_light, roughness, f0);
            if (analytic > peak)
                peak = analytic, peak_at[0] = x, peak_at[1] = y;
            if (at(&specular, x, y) > gpu_peak)
                gpu_peak = at(&specular, x, y), gpu_at[0] = x, gpu_at[1] = y;
        }
    for (int i = 0; ok && i < FRAME * FRAME; i++) {
        double want = expected[i], got = at(&specular, i % FRAME, i / FRAME);
        if (want < 0.01 * peak)
            continue;
        double error = fabs(got - want);
        compared++;
        worst = fmax(worst, error / want);
        bad += error > fmax(0.03 * want, 2 * half_spacing(want));
    }
    double distance = hypot(peak_at[0] - gpu_at[0], peak_at[1] - gpu_at[1]);
    printf("specular roughness %.1f ior %.1f: %d pixels compared, %d beyond tolerance, worst "
           "%.2f%%; peak %.4f at (%d, %d), CPU %.4f at (%d, %d)\n", roughness, ior, compared,
           bad, 100 * worst, gpu_peak, gpu_at[0], gpu_at[1], peak, peak_at[0], peak_at[1]);
    CHECK(!ok || (compared > 100 && bad == 0));
    CHECK(!ok || distance <= 1.5);
    free(expected);
    sf_image_free(&specular);
    sf_image_free(&normals);
    return gpu_peak;
}

int main(void)
{
    check_furnace();
    fixture f;
    sf_mesh sphere;
    sf_error err = {0};
    if (!sf_test_open_skin(&f))
        goto done;
    if (!sf_mesh_make_sphere(&(sf_sphere_desc){.segments = 256, .rings = 128}, &sphere, &err)) {
        CHECK_MSG(false, "%s", err.message);
        goto done;
    }
    if (!sf_test_set_mesh(f.renderer, &sphere))
        goto done;
    f.scene.light_count = 1;
    f.scene.lights[0] = (sf_light){
        .type = SF_LIGHT_DIRECTIONAL,
        .direction = {(float)-toward_light[0], (float)-toward_light[1], (float)-toward_light[2]},
        .colour = {1, 1, 1}, .intensity = 1};
    f.scene.environment_intensity = 0;
    f.scene.camera = (sf_camera){.position = {0, 0, 4}, .up = {0, 1, 0}, .fov_y_degrees = 32};
    f.scene.width = f.scene.height = FRAME;
    f.settings.lightmap_size = 256;
    f.settings.skin.specular = 0.3f; /* the thesis's Skin_spec: no effect in skin mode */
    f.settings.effects.reflections = false;
    f.settings.effects.shadows = f.settings.effects.transmission = false;
    check_against_cpu(&f, 0.3f, 1.4f);
    double full = check_against_cpu(&f, 0.5f, 2.0f);
    /* A specular map of 0.5 halves the lobe (within two half-float
     * spacings). */
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    set.constants[SF_CHANNEL_SPECULAR][0] = 0.5f;
    sf_renderer_set_texture_set(f.renderer, &set);
    f.settings.view = SF_VIEW_SPECULAR;
    sf_image half = {0};
    if (sf_test_draw(f.renderer, &f.scene, &f.settings, &half)) {
        double peak = 0;
        for (int i = 0; i < FRAME * FRAME; i++)
            peak = fmax(peak, ((const float *)half.pixels)[4 * i]);
        printf("specular map 0.5: peak %.4f, %.3f of the map at 1's\n", peak, peak / full);
        CHECK(fabs(peak - 0.5 * full) <= 2 * half_spacing(full));
    }
    sf_renderer_set_texture_set(f.renderer, NULL);
    sf_image_free(&half);
done:
    sf_test_close_skin(&f);
    return sf_test_finish("test_skin_specular");
}
