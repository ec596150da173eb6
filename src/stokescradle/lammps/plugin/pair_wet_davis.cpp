/* ----------------------------------------------------------------------
   pair_style wet/davis   (stokescradle's LAMMPS plugin, written for this project)

   Normal lubrication force of R. H. Davis (2019), JFM, Eq. (2.2):
       F = 6 pi mu a*^2 v_r (1 - h/hf)^2 / h      for h_min < h < hf
   with a* = a_i a_j/(a_i+a_j), h = surface gap, v_r = closing speed.
   The force opposes the relative normal motion (repulsive on approach,
   attractive on separation).  Lubrication is OFF for h <= h_min, where a
   linear spring-dashpot on spheres enlarged by h_min/2 acts instead:
       F = kn*(h_min - h) + gamma * v_r,  gamma = 2 zeta sqrt(kn m*)
       zeta = -ln(e_dry)/sqrt(pi^2 + ln^2 e_dry)
   giving the restitution e_dry exactly (contact ends when h = h_min again;
   the dashpot force is NOT clipped, as in the textbook linear model).

   pair_style wet/davis
   pair_coeff I J hf h_min mu kn e_dry
------------------------------------------------------------------------- */

#include "pair_wet_davis.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static constexpr double PI = 3.14159265358979323846;

PairWetDavis::PairWetDavis(LAMMPS *lmp) : Pair(lmp)
{
  single_enable = 0;
  restartinfo = 0;
  writedata = 0;
  finitecutflag = 1;
  hf = hmin = mu = kn = edry = zeta = nullptr;
  maxrad = nullptr;
}

PairWetDavis::~PairWetDavis()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(hf);
    memory->destroy(hmin);
    memory->destroy(mu);
    memory->destroy(kn);
    memory->destroy(edry);
    memory->destroy(zeta);
    memory->destroy(maxrad);
  }
}

void PairWetDavis::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(hf, n, n, "pair:hf");
  memory->create(hmin, n, n, "pair:hmin");
  memory->create(mu, n, n, "pair:mu");
  memory->create(kn, n, n, "pair:kn");
  memory->create(edry, n, n, "pair:edry");
  memory->create(zeta, n, n, "pair:zeta");
  memory->create(maxrad, n, "pair:maxrad");
}

void PairWetDavis::settings(int narg, char ** /*arg*/)
{
  if (narg != 0) error->all(FLERR, "pair_style wet/davis takes no arguments");
}

void PairWetDavis::coeff(int narg, char **arg)
{
  if (narg != 7) error->all(FLERR, "pair_coeff wet/davis: need I J hf h_min mu kn e_dry");
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  double hf_one = utils::numeric(FLERR, arg[2], false, lmp);
  double hmin_one = utils::numeric(FLERR, arg[3], false, lmp);
  double mu_one = utils::numeric(FLERR, arg[4], false, lmp);
  double kn_one = utils::numeric(FLERR, arg[5], false, lmp);
  double e_one = utils::numeric(FLERR, arg[6], false, lmp);

  if (hf_one <= 0.0 || hmin_one <= 0.0 || hmin_one >= hf_one)
    error->all(FLERR, "pair wet/davis: need 0 < h_min < hf");
  if (mu_one < 0.0 || kn_one <= 0.0) error->all(FLERR, "pair wet/davis: need mu >= 0, kn > 0");
  if (e_one <= 0.0 || e_one > 1.0) error->all(FLERR, "pair wet/davis: need 0 < e_dry <= 1");

  const double le = std::log(e_one);
  const double z = -le / std::sqrt(PI * PI + le * le);

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      hf[i][j] = hf_one;
      hmin[i][j] = hmin_one;
      mu[i][j] = mu_one;
      kn[i][j] = kn_one;
      edry[i][j] = e_one;
      zeta[i][j] = z;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients");
}

void PairWetDavis::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "pair wet/davis requires atom attributes radius, rmass (atom_style sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR, "pair wet/davis requires ghost atoms store velocity: comm_modify vel yes");

  neighbor->add_request(this);    // default half list

  // per-type maximum radius, used for the cutoff (radius_i + radius_j + hf)
  const int n = atom->ntypes;
  double *loc = new double[n + 1];
  for (int t = 0; t <= n; t++) loc[t] = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    if (atom->radius[i] > loc[t]) loc[t] = atom->radius[i];
  }
  MPI_Allreduce(loc, maxrad, n + 1, MPI_DOUBLE, MPI_MAX, world);
  delete[] loc;
}

double PairWetDavis::init_one(int i, int j)
{
  if (setflag[i][j] == 0) {
    // simple mixing for unset cross terms
    hf[i][j] = 0.5 * (hf[i][i] + hf[j][j]);
    hmin[i][j] = 0.5 * (hmin[i][i] + hmin[j][j]);
    mu[i][j] = std::sqrt(mu[i][i] * mu[j][j]);
    kn[i][j] = std::sqrt(kn[i][i] * kn[j][j]);
    edry[i][j] = std::sqrt(edry[i][i] * edry[j][j]);
    const double le = std::log(edry[i][j]);
    zeta[i][j] = -le / std::sqrt(PI * PI + le * le);
  }
  hf[j][i] = hf[i][j];
  hmin[j][i] = hmin[i][j];
  mu[j][i] = mu[i][j];
  kn[j][i] = kn[i][j];
  edry[j][i] = edry[i][j];
  zeta[j][i] = zeta[i][j];
  return maxrad[i] + maxrad[j] + hf[i][j];
}

void PairWetDavis::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;

  const int inum = list->inum;
  int *ilist = list->ilist;
  int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double ri = radius[i];
    int *jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      const double delx = xi - x[j][0];
      const double dely = yi - x[j][1];
      const double delz = zi - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double rj = radius[j];
      const double h_f = hf[itype][jtype];
      const double rcut = ri + rj + h_f;
      if (rsq >= rcut * rcut) continue;

      const double r = std::sqrt(rsq);
      const double rinv = 1.0 / r;
      const double h = r - ri - rj;    // surface-to-surface gap

      // relative normal velocity (v_i - v_j).n, n = (x_i - x_j)/r ; < 0 when approaching
      const double vn = ((v[i][0] - v[j][0]) * delx + (v[i][1] - v[j][1]) * dely +
                         (v[i][2] - v[j][2]) * delz) * rinv;

      const double h_m = hmin[itype][jtype];
      double fmag;    // force on i along +n (positive = repulsive)
      double evdwl = 0.0;
      if (h > h_m) {
        // lubrication (Davis 2019, Eq. 2.2); opposes relative normal motion
        const double astar = ri * rj / (ri + rj);
        const double s = 1.0 - h / h_f;
        fmag = -6.0 * PI * mu[itype][jtype] * astar * astar * vn * s * s / h;
      } else {
        // dry contact: linear spring-dashpot on spheres enlarged by h_min/2
        const double delta = h_m - h;
        const double mi = rmass[i], mj = rmass[j];
        const double meff = mi * mj / (mi + mj);
        const double k = kn[itype][jtype];
        const double gamma = 2.0 * zeta[itype][jtype] * std::sqrt(k * meff);
        fmag = k * delta - gamma * vn;
        if (eflag) evdwl = 0.5 * k * delta * delta;
      }

      const double fpair = fmag * rinv;    // f_i = fpair * del
      f[i][0] += delx * fpair;
      f[i][1] += dely * fpair;
      f[i][2] += delz * fpair;
      if (newton_pair || j < nlocal) {
        f[j][0] -= delx * fpair;
        f[j][1] -= dely * fpair;
        f[j][2] -= delz * fpair;
      }
      if (evflag) ev_tally(i, j, nlocal, newton_pair, evdwl, 0.0, fpair, delx, dely, delz);
    }
  }
}
