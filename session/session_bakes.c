/* A model's bakes, once per mesh and settings (include/skinforge/sf_session.h). */
#include "sf_session.h"

#include <string.h>

int sf_model_bakes_size(const sf_mesh_bake_desc *desc, int texture_size)
{
    if (desc->size)
        return desc->size;
    int size = texture_size / 4;
    return size < SF_BAKE_MIN_SIZE     ? SF_BAKE_MIN_SIZE
           : size > SF_BAKE_DEFAULT_SIZE ? SF_BAKE_DEFAULT_SIZE
                                         : size;
}

bool sf_model_bakes_update(sf_model_bakes *bakes, const sf_mesh *mesh,
                           const sf_mesh_bake_desc *desc, sf_error *err)
{
    /* Kept where every later command finds them (the bake cache): a
     * model's bake costs once per machine. */
    static char cache[4096];
    sf_mesh_bake_desc cached = *desc;
    if (!cached.cache_folder && (cache[0] || sf_mesh_bake_default_cache(cache, sizeof cache)))
        cached.cache_folder = cache;
    sf_mesh_bake_desc resolved;
    if (!sf_mesh_bake_desc_resolve(&cached, &resolved, err))
        return false;
    uint64_t mesh_hash = sf_mesh_hash(mesh);
    if (bakes->maps.size && bakes->mesh_hash == mesh_hash &&
        memcmp(&bakes->desc, &resolved, sizeof resolved) == 0)
        return true;
    if (!bakes->baker && !(bakes->baker = sf_mesh_baker_create(err)))
        return false;
    sf_mesh_maps maps;
    sf_mesh_bake_stats stats;
    if (!sf_mesh_bake(bakes->baker, mesh, &resolved, &maps, &stats, err))
        return false;
    sf_mesh_maps_release(&bakes->maps);
    bakes->maps = maps;
    bakes->stats = stats;
    bakes->mesh_hash = mesh_hash;
    bakes->desc = resolved;
    return true;
}

void sf_model_bakes_release(sf_model_bakes *bakes)
{
    if (bakes->maps.size)
        sf_mesh_maps_release(&bakes->maps);
    sf_mesh_baker_destroy(bakes->baker);
    memset(bakes, 0, sizeof *bakes);
}
