/* The default model: a creature bust in the spirit of the thesis's test model
 * (Davy Jones): a head, a neck-and-shoulders piece and a beard of tapered
 * tentacles that hang from the lower face and curl up at their tips.
 *
 * Every part is a closed grid of rings from one pole to another, laid out as
 * the UV sphere of mesh_procedural.c is, so every part is one rectangular UV
 * chart (u around the part, v along it) with a seam and two poles, as on a
 * real asset. The charts share one atlas at one texel density.
 *
 * Frame: +Y up, facing +Z; the head is about 1.2 units (0.25 m) tall. All
 * arithmetic is plain double on fixed inputs and a fixed hash, so the same
 * desc gives the same bytes on every run. */
#include "sf_mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double pi = 3.14159265358979323846;
static const double head_height_metres = 0.25, head_height_units = 1.2;

enum { tentacle_count = 16, part_count = 2 + tentacle_count };

/* Grid columns (around) and rows (pole to pole) of each part at detail 2,
 * the default; detail N scales both by N / 2. */
typedef struct grid_size {
    int columns, rows;
} grid_size;
static const grid_size head_grid = {192, 128}, bust_grid = {96, 48}, tentacle_grid = {16, 80};
static const int default_detail = 2, max_detail = 8;
enum { head_part = 0, bust_part = 1, first_tentacle_part = 2 };

/* Space between charts in the atlas: 8 texels of a 1024 map, enough for
 * mipmapped and dilated maps not to bleed from one part into the next. */
static const double atlas_gutter = 1.0 / 128;

/* --- Vectors -------------------------------------------------------------- */

typedef struct vec3 {
    double x, y, z;
} vec3;

static const vec3 up = {0, 1, 0}, down = {0, -1, 0};

static vec3 add(vec3 a, vec3 b) { return (vec3){a.x + b.x, a.y + b.y, a.z + b.z}; }
static vec3 subtract(vec3 a, vec3 b) { return (vec3){a.x - b.x, a.y - b.y, a.z - b.z}; }
static vec3 scale(vec3 a, double s) { return (vec3){a.x * s, a.y * s, a.z * s}; }
static double dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static double length(vec3 a) { return sqrt(dot(a, a)); }

static vec3 cross(vec3 a, vec3 b)
{
    return (vec3){a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

static vec3 normalised(vec3 a)
{
    double l = length(a);
    return l > 0 ? scale(a, 1 / l) : a;
}

/* 0 at edge0, 1 at edge1, smooth between (edge0 may be the larger). */
static double smoothstep(double edge0, double edge1, double x)
{
    double t = (x - edge0) / (edge1 - edge0);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    return t * t * (3 - 2 * t);
}

/* --- Parts ---------------------------------------------------------------- */

/* One part: rows + 1 rings of `columns` points, from a pole (row 0) to a pole
 * (row `rows`). Its chart is width (the longest ring) by height (the mean
 * length pole to pole) in model units before the atlas scales it. */
typedef struct part {
    int columns, rows;
    vec3 *points;         /* (rows + 1) * columns, see point_slot */
    double *arc_length;   /* per row: mean distance from row 0 */
    double width, height;
    double atlas_u, atlas_v; /* the chart's lower-left corner */
} part;

/* Where a grid point lives in points (and its normal in the normal sums): a
 * pole is one point whatever the column, and column `columns` is column 0. */
static size_t point_slot(const part *p, int row, int column)
{
    if (row == 0 || row == p->rows)
        column = 0;
    return (size_t)row * p->columns + column % p->columns;
}

static vec3 *point_at(const part *p, int row, int column)
{
    return &p->points[point_slot(p, row, column)];
}

/* The vertex of a grid point within its part: a pole row has one vertex per
 * column (at the middle of its u range, so the chart stays a rectangle), the
 * rows between have columns + 1, the last at u = 1 (the seam). */
static uint32_t part_vertex(const part *p, int row, int column)
{
    if (row == 0)
        return (uint32_t)column;
    return (uint32_t)p->columns + (uint32_t)(row - 1) * (uint32_t)(p->columns + 1) +
           (uint32_t)column;
}

static uint32_t part_vertex_count(const part *p)
{
    return part_vertex(p, p->rows, p->columns);
}

static uint32_t part_triangle_count(const part *p)
{
    return 2 * (uint32_t)p->columns * (uint32_t)(p->rows - 1);
}

/* --- The head ------------------------------------------------------------- */

/* The head is a radius for every direction from its centre, so however the
 * features below push it in and out it cannot intersect itself. */
static const vec3 head_centre = {0, 0.32, 0};

/* A smooth bump on the head: centre (head-local, near the surface), extent
 * along x, y and z, and how far it pushes the surface out (in if negative);
 * mirrored ones come in pairs at +x and -x. */
typedef struct head_feature {
    vec3 centre, extent;
    double height;
    bool mirrored;
} head_feature;

static const head_feature head_features[] = {
    {{0.00, -0.40, 0.30}, {0.26, 0.16, 0.22}, 0.080, false},   /* jaw and chin */
    {{0.00, -0.47, 0.36}, {0.10, 0.06, 0.08}, 0.025, false},   /* point of the chin */
    {{0.00, 0.13, 0.43}, {0.26, 0.04, 0.12}, 0.035, false},    /* brow ridge */
    {{0.14, 0.04, 0.42}, {0.075, 0.05, 0.12}, -0.070, true},   /* eye socket */
    {{0.14, 0.035, 0.40}, {0.04, 0.03, 0.08}, 0.035, true},    /* eyeball */
    {{0.00, -0.04, 0.46}, {0.035, 0.12, 0.10}, 0.060, false},  /* nose bridge */
    {{0.00, -0.14, 0.47}, {0.05, 0.045, 0.08}, 0.050, false},  /* nose tip */
    {{0.045, -0.15, 0.44}, {0.03, 0.03, 0.06}, 0.025, true},   /* nostril wing */
    {{0.24, -0.02, 0.35}, {0.09, 0.055, 0.10}, 0.035, true},   /* cheekbone */
    {{0.22, -0.18, 0.32}, {0.08, 0.07, 0.10}, -0.020, true},   /* cheek hollow */
    {{0.00, -0.25, 0.46}, {0.13, 0.025, 0.10}, -0.015, false}, /* mouth */
    {{0.30, -0.30, 0.05}, {0.10, 0.08, 0.12}, 0.030, true},    /* angle of the jaw */
    {{0.36, 0.18, 0.15}, {0.06, 0.08, 0.10}, -0.015, true},    /* temple */
    {{0.26, 0.36, -0.05}, {0.22, 0.26, 0.35}, 0.025, true},    /* top of the skull */
    {{0.40, 0.00, -0.04}, {0.05, 0.10, 0.06}, 0.045, true},    /* ear */
    {{0.00, 0.30, -0.35}, {0.30, 0.25, 0.20}, 0.030, false},   /* back of the skull */
};

static double bump(vec3 point, vec3 centre, vec3 extent)
{
    double x = (point.x - centre.x) / extent.x, y = (point.y - centre.y) / extent.y,
           z = (point.z - centre.z) / extent.z;
    return exp(-(x * x + y * y + z * z));
}

static double head_radius(vec3 direction)
{
    /* An ellipsoid, narrower toward the jaw and the face and pulled in at
     * the nape, under the skull, where the neck starts. */
    double front = smoothstep(-0.3, 0.3, direction.z);
    double low = smoothstep(0.0, -0.8, direction.y);
    double half_width = 0.40 - 0.07 * low - 0.03 * front;
    double half_height = 0.60;
    double half_depth = (0.50 - 0.12 * low) * (1 - front) + 0.47 * front;
    double x = direction.x / half_width, y = direction.y / half_height,
           z = direction.z / half_depth;
    double radius = 1 / sqrt(x * x + y * y + z * z);
    vec3 surface = scale(direction, radius);
    double offset = 0;
    for (size_t i = 0; i < sizeof head_features / sizeof head_features[0]; i++) {
        const head_feature *f = &head_features[i];
        offset += f->height * bump(surface, f->centre, f->extent);
        if (f->mirrored) {
            vec3 mirror = {-f->centre.x, f->centre.y, f->centre.z};
            offset += f->height * bump(surface, mirror, f->extent);
        }
    }
    return radius + offset;
}

/* Latitude-longitude directions as on the UV sphere: row 0 at +Y, the seam
 * at -Z, u = 0.5 facing +Z. */
static void fill_head(part *p)
{
    for (int row = 0; row <= p->rows; row++) {
        double latitude = pi * row / p->rows;
        bool pole = row == 0 || row == p->rows;
        double ring_radius = pole ? 0 : sin(latitude);
        double height = row == 0 ? 1 : row == p->rows ? -1 : cos(latitude);
        for (int column = 0; column < p->columns; column++) {
            double longitude = 2 * pi * column / p->columns - pi;
            vec3 direction = {ring_radius * sin(longitude), height,
                              ring_radius * cos(longitude)};
            *point_at(p, row, column) =
                add(head_centre, scale(direction, head_radius(direction)));
        }
    }
}

/* --- Swept parts: the bust and the tentacles ------------------------------ */

/* One ring of a swept part: its centre, the direction the part runs there,
 * the direction of the middle of the chart (u = 0.5; the seam is opposite)
 * and the ellipse's radii along that direction and across it. */
typedef struct ring {
    vec3 centre, forward, front;
    double radius_front, radius_across;
} ring;

static void fill_swept(part *p, const ring *rings)
{
    for (int row = 0; row <= p->rows; row++) {
        const ring *r = &rings[row];
        /* across = front x forward makes front-to-back, row-to-row winding
         * counter-clockwise seen from outside, as on the head. */
        vec3 across = cross(r->front, r->forward);
        bool pole = row == 0 || row == p->rows;
        for (int column = 0; column < p->columns; column++) {
            double angle = 2 * pi * column / p->columns - pi;
            vec3 offset = add(scale(r->front, r->radius_front * cos(angle)),
                              scale(across, r->radius_across * sin(angle)));
            *point_at(p, row, column) = pole ? r->centre : add(r->centre, offset);
        }
    }
}

/* The neck and shoulders, top to bottom, as elliptical sections with
 * Catmull-Rom splines between them. The top is closed inside the head, the
 * bottom is the flat cut of a bust with a rounded edge. The rows are spread
 * evenly between sections, so the sections are about evenly spaced along
 * the outline. */
typedef struct bust_section {
    double y, half_width, half_depth, centre_z;
} bust_section;

static const bust_section bust_sections[] = {
    {0.16, 0.00, 0.00, -0.06},    /* top pole, inside the head */
    {0.16, 0.20, 0.21, -0.06},
    {0.00, 0.21, 0.22, -0.07},
    {-0.25, 0.22, 0.23, -0.08},   /* neck */
    {-0.42, 0.26, 0.26, -0.08},   /* base of the neck */
    {-0.52, 0.42, 0.29, -0.07},   /* trapezius */
    {-0.60, 0.60, 0.32, -0.06},
    {-0.68, 0.70, 0.35, -0.05},   /* top of the shoulder */
    {-0.78, 0.73, 0.37, -0.04},
    {-0.87, 0.71, 0.38, -0.04},
    {-0.915, 0.63, 0.34, -0.04},  /* rounded bottom edge */
    {-0.925, 0.47, 0.255, -0.04}, /* the cut */
    {-0.925, 0.31, 0.17, -0.04},
    {-0.925, 0.15, 0.085, -0.04},
    {-0.925, 0.00, 0.00, -0.04},  /* bottom pole */
};
enum { bust_section_count = sizeof bust_sections / sizeof bust_sections[0] };

static double catmull_rom(const double p[4], double t)
{
    return 0.5 * (2 * p[1] + (p[2] - p[0]) * t +
                  (2 * p[0] - 5 * p[1] + 4 * p[2] - p[3]) * t * t +
                  (3 * p[1] - p[0] - 3 * p[2] + p[3]) * t * t * t);
}

static void bust_rings(int rows, ring *rings)
{
    int last = bust_section_count - 1;
    for (int row = 0; row <= rows; row++) {
        double position = (double)last * row / rows;
        int i = row == rows ? last - 1 : (int)position;
        double t = position - i;
        /* The four sections around this row, the ends repeated. */
        const bust_section *s[4] = {&bust_sections[i > 0 ? i - 1 : 0], &bust_sections[i],
                                    &bust_sections[i + 1],
                                    &bust_sections[i + 2 < last ? i + 2 : last]};
        double y[4], half_width[4], half_depth[4], centre_z[4];
        for (int k = 0; k < 4; k++) {
            y[k] = s[k]->y, half_width[k] = s[k]->half_width;
            half_depth[k] = s[k]->half_depth, centre_z[k] = s[k]->centre_z;
        }
        rings[row] = (ring){{0, catmull_rom(y, t), catmull_rom(centre_z, t)}, down, {0, 0, 1},
                            catmull_rom(half_depth, t), catmull_rom(half_width, t)};
    }
}

/* A tentacle's centre line starts inside the head, heads outward and down,
 * droops toward hang_direction and ends in a curl about curl_axis whose
 * curvature grows along it (a spiral that tightens toward the tip). */
typedef struct tentacle {
    vec3 root, start_direction, hang_direction, curl_axis;
    double length, root_radius, tip_radius;
    double droop;       /* turn toward hang_direction, radians per unit */
    double curl_start;  /* fraction of the length */
    double curl_angle;  /* total turn of the curl, radians */
} tentacle;

enum tentacle_property {
    VARY_ROOT, VARY_LENGTH, VARY_THICKNESS, VARY_DROOP, VARY_SPLAY,
    VARY_CURL_START, VARY_CURL_ANGLE, VARY_CURL_DIRECTION, VARY_CURL_TILT,
};

/* A fixed hash of (tentacle, property) in [0, 1) (MurmurHash3's finaliser):
 * the tentacles differ from each other, but every build is the same. */
static double vary(int tentacle, enum tentacle_property property)
{
    uint32_t h = (uint32_t)tentacle * 0x9E3779B9u ^ ((uint32_t)property + 1) * 0x85EBCA6Bu;
    h ^= h >> 16;
    h *= 0x85EBCA6Bu;
    h ^= h >> 13;
    h *= 0xC2B2AE35u;
    h ^= h >> 16;
    return h / 4294967296.0;
}

static double radians(double degrees) { return degrees * pi / 180; }

static tentacle design_tentacle(int index)
{
    tentacle t;
    memset(&t, 0, sizeof t);
    /* Roots in an arc around the lower face, from the left jaw (-1) to the
     * right (+1); every other root sits higher, on the cheeks and upper lip,
     * so neighbours hang at different depths instead of side by side. */
    double across = -1 + 2.0 * index / (tentacle_count - 1);
    double side = fabs(across);
    bool upper = index % 2 == 1;
    double azimuth = radians(76 * across + 6 * (vary(index, VARY_ROOT) - 0.5));
    double elevation = -radians(upper ? 20 + 6 * (1 - side) : 40 + 10 * (1 - side));
    vec3 direction = {sin(azimuth) * cos(elevation), sin(elevation),
                      cos(azimuth) * cos(elevation)};
    vec3 surface = add(head_centre, scale(direction, head_radius(direction)));
    vec3 outward = {sin(azimuth), 0, cos(azimuth)};

    t.root_radius = (upper ? 0.034 : 0.042) + 0.014 * vary(index, VARY_THICKNESS);
    t.tip_radius = 0.005;
    /* Deep enough that the closed root end stays inside the head. */
    t.root = subtract(surface, scale(direction, 1.5 * t.root_radius));
    t.start_direction = normalised(add(outward, scale(down, 1.2)));
    /* Not quite straight down: the beard fans out a little. */
    double splay = 0.1 + 0.25 * vary(index, VARY_SPLAY);
    t.hang_direction = normalised(add(down, scale(outward, splay)));
    /* Longest at the chin, shorter toward the ears and on the upper row. */
    t.length = (0.62 + 0.45 * (1 - side * side)) * (upper ? 0.8 : 1) *
               (0.85 + 0.3 * vary(index, VARY_LENGTH));
    t.droop = 2.5 + 2 * vary(index, VARY_DROOP);
    t.curl_start = 0.35 + 0.2 * vary(index, VARY_CURL_START);
    t.curl_angle = 5 + 4 * vary(index, VARY_CURL_ANGLE);
    /* The tip curls outward, turned up to 55 degrees to either side; a
     * little tilt of the axis off the horizontal opens the curl into a
     * helix, so its turns do not run into each other. */
    double turn = radians(110 * (vary(index, VARY_CURL_DIRECTION) - 0.5));
    vec3 bend = {outward.x * cos(turn) + outward.z * sin(turn), 0,
                 outward.z * cos(turn) - outward.x * sin(turn)};
    double tilt = 0.5 * (vary(index, VARY_CURL_TILT) - 0.5);
    t.curl_axis = normalised(add(cross(down, bend), scale(up, tilt)));
    return t;
}

/* One step of h along the centre line, travelled units from the root. */
static void advance(const tentacle *t, double travelled, double h, vec3 *position,
                    vec3 *direction)
{
    double along = travelled / t->length;
    vec3 turn = {0, 0, 0};
    if (along < t->curl_start) {
        /* Toward the hang direction, faster the farther it is from it. */
        vec3 to_hang = subtract(t->hang_direction,
                                scale(*direction, dot(*direction, t->hang_direction)));
        turn = scale(to_hang, t->droop);
    } else if (along < 1) {
        /* The curl's curvature grows linearly from 0 (a clothoid) and
         * integrates to curl_angle over the rest of the length. */
        double curl_length = t->length * (1 - t->curl_start);
        double x = (along - t->curl_start) / (1 - t->curl_start);
        double curvature = 2 * t->curl_angle / curl_length * x;
        turn = scale(cross(t->curl_axis, *direction), curvature);
    }
    *direction = normalised(add(*direction, scale(turn, h)));
    *position = add(*position, scale(*direction, h));
}

static void tentacle_rings(const tentacle *t, int rows, ring *rings)
{
    enum { steps_per_row = 8 };
    /* Past the length the tube closes in a round cap of the tip radius. */
    double total = t->length + t->tip_radius;
    vec3 position = t->root, direction = t->start_direction;
    /* The front (the middle of the chart) starts on the inside of the curl,
     * outward from the face, so the seam faces the chest; it is carried
     * along without twisting (parallel transport). */
    vec3 front = normalised(cross(t->curl_axis, direction));
    double travelled = 0;
    rings[0] = (ring){position, direction, front, 0, 0}; /* the closed root */
    for (int row = 1; row <= rows; row++) {
        /* Rows crowd toward the tip, where the curl is tightest: their
         * spacing falls linearly to a quarter of that at the root. */
        double x = (double)(row - 1) / (rows - 1);
        double target = total * (1.6 * x - 0.6 * x * x);
        double h = (target - travelled) / steps_per_row;
        for (int step = 0; step < steps_per_row; step++)
            advance(t, travelled + step * h, h, &position, &direction);
        travelled = target;
        front = normalised(subtract(front, scale(direction, dot(front, direction))));
        double along = travelled / t->length, radius;
        if (along <= 1) {
            radius = t->tip_radius + (t->root_radius - t->tip_radius) * pow(1 - along, 0.75);
        } else {
            double into_cap = (travelled - t->length) / t->tip_radius;
            radius = t->tip_radius * sqrt(fmax(0, 1 - into_cap * into_cap));
        }
        rings[row] = (ring){position, direction, front, radius, radius};
    }
}

/* --- Atlas ---------------------------------------------------------------- */

/* The chart's size: the longest ring around, the mean length pole to pole,
 * and each row's mean distance from row 0 (v follows it, so texels are
 * evenly spread along the part however its rows are spaced). */
static void measure_chart(part *p)
{
    p->width = 0;
    p->arc_length[0] = 0;
    for (int row = 0; row <= p->rows; row++) {
        double around = 0, along = 0;
        for (int column = 0; column < p->columns; column++) {
            vec3 point = *point_at(p, row, column);
            around += length(subtract(*point_at(p, row, column + 1), point));
            if (row > 0)
                along += length(subtract(point, *point_at(p, row - 1, column)));
        }
        p->width = fmax(p->width, around);
        if (row > 0)
            p->arc_length[row] = p->arc_length[row - 1] + along / p->columns;
    }
    p->height = p->arc_length[p->rows];
}

/* Shelf packing, at atlas_scale atlas units per model unit: charts go tallest
 * first, left to right, into the first shelf (a row of charts as tall as its
 * first) with room, else into a new shelf below the last. Each chart keeps
 * half a gutter of space on every side. True if everything fits in [0,1]^2;
 * with place set it also records each chart's corner. */
static bool pack_charts(part *parts, const int *tallest_first, double atlas_scale,
                        bool place)
{
    double shelf_top[part_count], shelf_filled[part_count];
    int shelves = 0;
    double bottom = 1; /* of the lowest shelf; shelves stack down from v = 1 */
    for (int k = 0; k < part_count; k++) {
        part *p = &parts[tallest_first[k]];
        double cell_width = p->width * atlas_scale + atlas_gutter;
        double cell_height = p->height * atlas_scale + atlas_gutter;
        int shelf = 0;
        while (shelf < shelves && shelf_filled[shelf] + cell_width > 1)
            shelf++;
        if (shelf == shelves) {
            if (cell_width > 1 || bottom - cell_height < 0)
                return false;
            shelf_top[shelf] = bottom;
            shelf_filled[shelf] = 0;
            bottom -= cell_height;
            shelves++;
        }
        if (place) {
            p->atlas_u = shelf_filled[shelf] + atlas_gutter / 2;
            p->atlas_v = shelf_top[shelf] - cell_height + atlas_gutter / 2;
        }
        shelf_filled[shelf] += cell_width;
    }
    return true;
}

/* Places every chart at the largest common scale that fits (bisection: at
 * scale 0 only the gutters take room, and they fit). Returns the scale. */
static double place_charts(part *parts)
{
    int order[part_count];
    double largest = 0;
    for (int i = 0; i < part_count; i++) {
        /* Insertion sort, tallest first; ties keep the parts' order. */
        int k = i;
        while (k > 0 && parts[order[k - 1]].height < parts[i].height) {
            order[k] = order[k - 1];
            k--;
        }
        order[k] = i;
        largest = fmax(largest, fmax(parts[i].width, parts[i].height));
    }
    double fits = 0, too_big = 1 / largest;
    for (int i = 0; i < 50; i++) {
        double middle = 0.5 * (fits + too_big);
        if (pack_charts(parts, order, middle, false))
            fits = middle;
        else
            too_big = middle;
    }
    pack_charts(parts, order, fits, true);
    return fits;
}

/* --- Output --------------------------------------------------------------- */

typedef struct grid_corner {
    int row, column;
} grid_corner;

static void store(vec3 v, float out[3])
{
    out[0] = (float)v.x, out[1] = (float)v.y, out[2] = (float)v.z;
}

/* Writes one triangle at indices and adds its area-weighted normal to its
 * corners' sums (so a vertex's normal is smooth and agrees with the
 * winding). Returns where the next triangle goes. */
static uint32_t *emit_triangle(const part *p, uint32_t base, const grid_corner corners[3],
                               vec3 *normal_sums, uint32_t *indices)
{
    vec3 a = *point_at(p, corners[0].row, corners[0].column);
    vec3 b = *point_at(p, corners[1].row, corners[1].column);
    vec3 c = *point_at(p, corners[2].row, corners[2].column);
    vec3 face = cross(subtract(b, a), subtract(c, a));
    for (int k = 0; k < 3; k++) {
        size_t slot = point_slot(p, corners[k].row, corners[k].column);
        normal_sums[slot] = add(normal_sums[slot], face);
        indices[k] = base + part_vertex(p, corners[k].row, corners[k].column);
    }
    return indices + 3;
}

/* Appends the part's vertices at base and its triangles at indices. */
static void emit_part(const part *p, double atlas_scale, uint32_t base, sf_vertex *vertices,
                      uint32_t *indices, vec3 *normal_sums)
{
    memset(normal_sums, 0, sizeof *normal_sums * (size_t)(p->rows + 1) * p->columns);
    uint32_t *next = indices;
    for (int row = 0; row < p->rows; row++) {
        for (int column = 0; column < p->columns; column++) {
            grid_corner top_left = {row, column}, top_right = {row, column + 1};
            grid_corner bottom_left = {row + 1, column}, bottom_right = {row + 1, column + 1};
            /* Next to a pole one side of the quad is a point: one triangle
             * remains, on the pole vertex of this column. */
            if (row == 0)
                top_right = top_left;
            if (row + 1 == p->rows)
                bottom_right = bottom_left;
            if (row > 0)
                next = emit_triangle(p, base, (grid_corner[3]){top_left, bottom_left, top_right},
                                     normal_sums, next);
            if (row + 1 < p->rows)
                next = emit_triangle(p, base,
                                     (grid_corner[3]){top_right, bottom_left, bottom_right},
                                     normal_sums, next);
        }
    }
    for (int row = 0; row <= p->rows; row++) {
        bool pole = row == 0 || row == p->rows;
        for (int column = 0; column < (pole ? p->columns : p->columns + 1); column++) {
            sf_vertex *vertex = &vertices[base + part_vertex(p, row, column)];
            store(*point_at(p, row, column), vertex->position);
            store(normalised(normal_sums[point_slot(p, row, column)]), vertex->normal);
            double u = (column + (pole ? 0.5 : 0.0)) / p->columns;
            /* Row 0 at the top of the chart. */
            vertex->uv[0] = (float)(p->atlas_u + atlas_scale * p->width * u);
            vertex->uv[1] = (float)(p->atlas_v + atlas_scale * (p->height - p->arc_length[row]));
        }
    }
}

/* Gives the part its grid at this detail and the memory for it. */
static bool allocate_part(part *p, grid_size grid, int detail)
{
    p->columns = grid.columns * detail / default_detail;
    p->rows = grid.rows * detail / default_detail;
    p->points = calloc((size_t)(p->rows + 1) * p->columns, sizeof *p->points);
    p->arc_length = calloc((size_t)p->rows + 1, sizeof *p->arc_length);
    return p->points && p->arc_length;
}

static void free_parts(part *parts)
{
    for (int i = 0; i < part_count; i++) {
        free(parts[i].points);
        free(parts[i].arc_length);
    }
}

/* Shapes every part and measures its chart. */
static void shape_parts(part *parts, ring *rings)
{
    fill_head(&parts[head_part]);
    bust_rings(parts[bust_part].rows, rings);
    fill_swept(&parts[bust_part], rings);
    for (int i = 0; i < tentacle_count; i++) {
        part *p = &parts[first_tentacle_part + i];
        tentacle t = design_tentacle(i);
        tentacle_rings(&t, p->rows, rings);
        fill_swept(p, rings);
    }
    for (int i = 0; i < part_count; i++)
        measure_chart(&parts[i]);
}

bool sf_mesh_make_creature(const sf_creature_desc *desc, sf_mesh *out, sf_error *err)
{
    memset(out, 0, sizeof *out);
    int detail = desc->detail ? desc->detail : default_detail;
    if (detail < 1 || detail > max_detail)
        return sf_error_set(err, "creature: detail %d: expected 0 (the default) or 1 to %d",
                            desc->detail, max_detail);
    part parts[part_count];
    memset(parts, 0, sizeof parts);
    bool allocated = true;
    size_t most_points = 0;
    int most_rows = 0;
    uint32_t vertex_count = 0, triangle_count = 0;
    for (int i = 0; i < part_count; i++) {
        part *p = &parts[i];
        grid_size grid = i == head_part ? head_grid : i == bust_part ? bust_grid : tentacle_grid;
        allocated = allocate_part(p, grid, detail) && allocated;
        size_t points = (size_t)(p->rows + 1) * p->columns;
        most_points = points > most_points ? points : most_points;
        most_rows = p->rows > most_rows ? p->rows : most_rows;
        vertex_count += part_vertex_count(p);
        triangle_count += part_triangle_count(p);
    }
    /* Scratch: the rings of one swept part, the normal sums of one part. */
    ring *rings = calloc((size_t)most_rows + 1, sizeof *rings);
    vec3 *normal_sums = calloc(most_points, sizeof *normal_sums);
    out->vertices = calloc(vertex_count, sizeof *out->vertices);
    out->indices = calloc((size_t)triangle_count * 3, sizeof *out->indices);
    if (allocated && rings && normal_sums && out->vertices && out->indices) {
        shape_parts(parts, rings);
        double atlas_scale = place_charts(parts);
        uint32_t base = 0, *indices = out->indices;
        for (int i = 0; i < part_count; i++) {
            emit_part(&parts[i], atlas_scale, base, out->vertices, indices, normal_sums);
            base += part_vertex_count(&parts[i]);
            indices += 3 * part_triangle_count(&parts[i]);
        }
    } else {
        sf_mesh_free(out);
        allocated = false;
    }
    free_parts(parts);
    free(rings);
    free(normal_sums);
    if (!allocated)
        return sf_error_set(err, "creature: out of memory for %u vertices", vertex_count);
    out->vertex_count = vertex_count;
    out->triangle_count = triangle_count;
    out->fit_scale = 1.0f;
    out->metres_per_unit = (float)(head_height_metres / head_height_units);
    sf_mesh_compute_tangents(out);
    return true;
}
