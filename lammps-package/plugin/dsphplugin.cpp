/* ----------------------------------------------------------------------
   DSPH package for LAMMPS, loaded as a plugin: registers every DSPH style.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "compute_dsph_approx.h"
#include "fix_dsph.h"
#include "pair_dsph.h"

using namespace LAMMPS_NS;

static Compute *dsph_approx_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeDSPHApprox(lmp, argc, argv);
}

static Pair *dsph_pair_creator(LAMMPS *lmp)
{
  return new PairDSPH(lmp);
}

static Fix *dsph_fix_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixDSPH(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;

  plugin.version = LAMMPS_VERSION;
  plugin.style = "compute";
  plugin.name = "dsph/approx";
  plugin.info = "DSPH operators (ISPH, CSPM, DSPH) applied to an atom-style variable";
  plugin.author = "DSPH package developers";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &dsph_approx_creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "pair";
  plugin.name = "dsph";
  plugin.info = "Multi-material SPH with DSPH density and strain rates at interfaces";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &dsph_pair_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "dsph";
  plugin.info = "Time integration and per-atom state of pair style dsph";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &dsph_fix_creator;
  (*register_plugin)(&plugin, lmp);
}
