/* ----------------------------------------------------------------------
   DSPH package for LAMMPS: discontinuous SPH operators at material interfaces.
------------------------------------------------------------------------- */

#include "compute_dsph_approx.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"
#include "variable.h"

#include "dsph_kernel.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static constexpr int NCOLUMNS = 6;

/* ---------------------------------------------------------------------- */

ComputeDSPHApprox::ComputeDSPHApprox(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), variable_name(nullptr), ivariable(-1), cutoff(0.0), ghost_range(0.0),
    method(dsph::Method::dsph), key_point(dsph::KeyPoint::self),
    jump_threshold(dsph::kDefaultJumpThreshold), list(nullptr), nmax(0), output(nullptr),
    sample(nullptr), volume(nullptr), counts{0.0, 0.0}
{
  if (narg < 8)
    utils::missing_cmd_args(
        FLERR, "compute dsph/approx (needs v_name cutoff RC method M [xk K] [threshold T])", error);
  if (!atom->rho_flag)
    error->all(FLERR,
               "Compute dsph/approx requires an atom style with per-atom density (atom_style sph)");

  if (strncmp(arg[3], "v_", 2) != 0 || arg[3][2] == '\0')
    error->all(
        FLERR, 3,
        "Compute dsph/approx: the sampled field must be an atom-style variable v_name, got {}",
        arg[3]);
  variable_name = utils::strdup(arg[3] + 2);

  bool have_cutoff = false, have_method = false, have_xk = false, have_threshold = false;
  for (int iarg = 4; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      utils::missing_cmd_args(FLERR, fmt::format("compute dsph/approx {}", arg[iarg]), error);
    const std::string keyword = arg[iarg];
    const std::string value = arg[iarg + 1];
    if (keyword == "cutoff") {
      cutoff = utils::numeric(FLERR, value, false, lmp);
      if (!(cutoff > 0.0) || !std::isfinite(cutoff))
        error->all(FLERR, iarg + 1, "Compute dsph/approx cutoff must be a positive number, got {}",
                   value);
      have_cutoff = true;
    } else if (keyword == "method") {
      if (!dsph::parse_method(value, method))
        error->all(FLERR, iarg + 1,
                   "Unknown compute dsph/approx method {} (allowed: isph, cspm, dsph, adaptive)",
                   value);
      have_method = true;
    } else if (keyword == "xk") {
      if (!dsph::parse_key_point(value, key_point))
        error->all(FLERR, iarg + 1,
                   "Unknown compute dsph/approx xk {} (allowed: self, nearest, second)", value);
      have_xk = true;
    } else if (keyword == "threshold") {
      jump_threshold = utils::numeric(FLERR, value, false, lmp);
      if (!dsph::is_valid_jump_threshold(jump_threshold))
        error->all(FLERR, iarg + 1,
                   "Compute dsph/approx threshold must be a positive finite number, got {}", value);
      have_threshold = true;
    } else {
      error->all(FLERR, iarg,
                 "Unknown compute dsph/approx keyword {} (allowed: cutoff, method, xk, threshold)",
                 keyword);
    }
  }
  if (!have_cutoff)
    error->all(FLERR, "Compute dsph/approx needs the keyword cutoff (support radius)");
  if (!have_method)
    error->all(FLERR,
               "Compute dsph/approx needs the keyword method (isph, cspm, dsph or adaptive)");
  if (have_xk && method != dsph::Method::dsph)
    error->all(FLERR, "Compute dsph/approx keyword xk applies to method dsph only");
  if (have_threshold && method != dsph::Method::adaptive)
    error->all(FLERR, "Compute dsph/approx keyword threshold applies to method adaptive only");

  peratom_flag = 1;
  size_peratom_cols = NCOLUMNS;
  vector_flag = 1;
  size_vector = 2;
  extvector = 1;
  vector = counts;
  comm_forward = 2;
  type_count.assign(atom->ntypes + 1, 0);
}

/* ---------------------------------------------------------------------- */

ComputeDSPHApprox::~ComputeDSPHApprox()
{
  delete[] variable_name;
  memory->destroy(output);
  memory->destroy(sample);
  memory->destroy(volume);
}

/* ---------------------------------------------------------------------- */

void ComputeDSPHApprox::init()
{
  ivariable = input->variable->find(variable_name);
  if (ivariable < 0)
    error->all(FLERR, "Variable {} for compute dsph/approx does not exist", variable_name);
  if (!input->variable->atomstyle(ivariable))
    error->all(FLERR, "Variable {} for compute dsph/approx is not atom-style", variable_name);
  if (!atom->rmass_flag)
    for (int itype = 1; itype <= atom->ntypes; ++itype)
      if (!atom->mass_setflag[itype])
        error->all(FLERR, "Compute dsph/approx: mass of atom type {} is not set", itype);

  // Like compute rdf: the occasional list reaches cutoff + skin, which ghosts must cover.
  const double skin = neighbor->skin;
  ghost_range = comm->cutghostuser;
  if (force->pair) ghost_range = MAX(ghost_range, force->pair->cutforce + skin);
  if (cutoff + skin > ghost_range)
    error->all(FLERR,
               "Compute dsph/approx cutoff plus skin {} exceeds the ghost atom range {}: use a "
               "pair style with "
               "that cutoff or comm_modify cutoff to increase it",
               cutoff + skin, ghost_range);
  if ((neighbor->style == Neighbor::MULTI) || (neighbor->style == Neighbor::MULTI_OLD))
    error->all(FLERR, "Compute dsph/approx requires neighbor style bin or nsq");
  neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL)
      ->set_cutoff(cutoff + skin);
}

/* ---------------------------------------------------------------------- */

void ComputeDSPHApprox::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

void ComputeDSPHApprox::grow(int nall)
{
  if (nall <= nmax) return;
  nmax = atom->nmax > nall ? atom->nmax : nall;
  memory->destroy(output);
  memory->destroy(sample);
  memory->destroy(volume);
  memory->create(output, nmax, NCOLUMNS, "dsph/approx:output");
  memory->create(sample, nmax, "dsph/approx:sample");
  memory->create(volume, nmax, "dsph/approx:volume");
  array_atom = output;
}

/* ----------------------------------------------------------------------
   Key point of interface atom i: the nearest or second-nearest atom of another type.
   Atoms within the occasional list's cutoff are all in the list; beyond it every
   local and ghost atom is searched, and a key point is trusted only within the range
   that ghosts are guaranteed to cover.
------------------------------------------------------------------------- */

int ComputeDSPHApprox::find_key_point(int i, const int *neighbours, int n_neighbours)
{
  const int dim = domain->dimension;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const double *xi = atom->x[i];
  const int itype = type[i];
  const bool want_second =
      key_point == dsph::KeyPoint::second && atom->natoms - type_count[itype] > 1;

  auto wanted_distance_squared = [&](const dsph::KeyPointSearch &search) -> double {
    if (!search.has_nearest()) return INFINITY;
    if (want_second) return search.has_second() ? search.second_distance_squared() : INFINITY;
    return search.nearest_distance_squared();
  };

  dsph::KeyPointSearch search;
  for (int n = 0; n < n_neighbours; ++n) {
    const int j = neighbours[n];
    if (type[j] != itype) search.offer(j, dsph::distance_squared(xi, atom->x[j], dim), tag[j]);
  }
  if (wanted_distance_squared(search) < cutoff * cutoff) return search.pick(key_point);

  const int nall = atom->nlocal + atom->nghost;
  search = dsph::KeyPointSearch();
  for (int j = 0; j < nall; ++j)
    if (type[j] != itype) search.offer(j, dsph::distance_squared(xi, atom->x[j], dim), tag[j]);
  // On one rank without periodic images every atom is local: whatever was found is right.
  bool all_atoms_local = comm->nprocs == 1;
  for (int d = 0; d < dim; ++d) all_atoms_local = all_atoms_local && !domain->periodicity[d];
  const double trusted = ghost_range - neighbor->skin;
  if (!all_atoms_local && !(wanted_distance_squared(search) <= trusted * trusted))
    error->one(FLERR,
               "Compute dsph/approx: the {} key point of atom {} lies beyond the ghost atom range "
               "{}; increase it "
               "with comm_modify cutoff",
               dsph::key_point_name(key_point), tag[i], trusted);
  return search.pick(key_point);
}

/* ---------------------------------------------------------------------- */

void ComputeDSPHApprox::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  grow(nall);

  // The field and the volumes are sampled by the owners and sent to the ghosts: ghost
  // densities are stale after fix sph's final integration.
  input->variable->compute_atom(ivariable, 0, sample, 1, 0);
  const int *type = atom->type;
  const double *rho = atom->rho;
  for (int i = 0; i < nlocal; ++i) {
    const double mass = atom->rmass_flag ? atom->rmass[i] : atom->mass[type[i]];
    if (!(rho[i] > 0.0) || !std::isfinite(rho[i]))
      error->one(FLERR, "Compute dsph/approx: atom {} has non-positive or non-finite density {}",
                 atom->tag[i], rho[i]);
    volume[i] = mass / rho[i];
  }
  comm->forward_comm(this);

  if (key_point != dsph::KeyPoint::self) {
    std::vector<bigint> local_count(atom->ntypes + 1, 0);
    for (int i = 0; i < nlocal; ++i) ++local_count[type[i]];
    MPI_Allreduce(local_count.data(), type_count.data(), atom->ntypes + 1, MPI_LMP_BIGINT, MPI_SUM,
                  world);
  }

  neighbor->build_one(list);
  const dsph::CubicSplineKernel kernel(domain->dimension, 0.5 * cutoff);
  const dsph::ParticleView view{atom->x[0], volume, type, sample};
  const int *mask = atom->mask;
  double local_counts[2] = {0.0, 0.0};

  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    double *row = output[i];
    for (int k = 0; k < NCOLUMNS; ++k) row[k] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    candidates.resize(jnum);
    for (int n = 0; n < jnum; ++n) candidates[n] = jlist[n] & NEIGHMASK;

    int key = -1;
    if (method == dsph::Method::dsph && key_point != dsph::KeyPoint::self) {
      if (dsph::is_interface(kernel, view, i, candidates.data(), jnum))
        key = find_key_point(i, candidates.data(), jnum);
    }
    const dsph::Approximation result =
        dsph::approximate(kernel, method, view, i, candidates.data(), jnum, key, jump_threshold);
    row[0] = result.interface ? 1.0 : 0.0;
    row[1] = result.f;
    row[2] = result.grad[0];
    row[3] = result.grad[1];
    row[4] = result.grad[2];
    row[5] = result.fallback ? 1.0 : 0.0;
    local_counts[0] += row[0];
    local_counts[1] += row[5];
  }
  MPI_Allreduce(local_counts, counts, 2, MPI_DOUBLE, MPI_SUM, world);
}

/* ---------------------------------------------------------------------- */

void ComputeDSPHApprox::compute_vector()
{
  invoked_vector = update->ntimestep;
  if (invoked_peratom != update->ntimestep) compute_peratom();
}

/* ---------------------------------------------------------------------- */

int ComputeDSPHApprox::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/,
                                         int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; ++k) {
    buf[m++] = sample[list_[k]];
    buf[m++] = volume[list_[k]];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void ComputeDSPHApprox::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    sample[i] = buf[m++];
    volume[i] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double ComputeDSPHApprox::memory_usage()
{
  return static_cast<double>(nmax) * (NCOLUMNS + 2) * sizeof(double);
}
