/* Plugin registration for pair_style wet/davis.
   The pip wheel ships no lammpsplugin.h / version.h, so the registration
   struct is declared here with the same C layout LAMMPS's loader expects
   (src/lammpsplugin.h, LAMMPS >= 2021):
     version, style, name, info, author, creator (union of 2 factory ptrs), handle */

#include "pair_wet_davis.h"

using namespace LAMMPS_NS;

extern "C" {
typedef void *(wd_factory1)(void *);                 // creator for pair/bond/.../command
typedef void *(wd_factory2)(void *, int, char **);   // creator for fix/compute/region
typedef struct {
  const char *version;    // LAMMPS version the plugin was compiled for (only informational)
  const char *style;      // "pair"
  const char *name;       // style name used in the input
  const char *info;       // printed on load
  const char *author;
  union {
    wd_factory1 *v1;
    wd_factory2 *v2;
  } creator;
  void *handle;           // DSO handle passed in by the loader (reference counting)
} wd_lammpsplugin_t;
typedef void (*wd_regfunc)(wd_lammpsplugin_t *, void *);
}

static Pair *wet_davis_creator(LAMMPS *lmp)
{
  return new PairWetDavis(lmp);
}

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle,
                                                                          void *regfunc)
{
  wd_lammpsplugin_t plugin;
  plugin.version = "22 Jul 2025";
  plugin.style = "pair";
  plugin.name = "wet/davis";
  plugin.info = "wet/davis: the film force of Davis (2019), Eq. 2.2, a dry spring-dashpot at h_min and a "
                "capillary bridge (stokescradle)";
  plugin.author = "the stokescradle developers";
  plugin.creator.v1 = (wd_factory1 *) &wet_davis_creator;
  plugin.handle = handle;
  (*(wd_regfunc) regfunc)(&plugin, lmp);
}
