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

   Optional capillary bridge (Davis 2019, Sec. 6.1), per type pair:
       pair_coeff I J hf h_min mu kn e_dry [sigma S] [theta DEG] [volume V]
   With sigma > 0 (surface tension; theta the contact angle, 0 <= theta < 90
   degrees, default 0) an attractive force acts while the films overlap,
   h < hf, also in dry contact (h <= h_min: the bridge holds a pair shut,
   the spring-dashpot pushes back):
     * no volume: the thin-film capillary pressure force of Sec. 6.1,
           F = 2 pi a* sigma cos(theta),
       forming when the films touch and rupturing when they part (h = hf);
     * volume V > 0: the pendular bridge of Willett et al. (2000),
           F = 2 pi R sigma cos(theta) / (1 + 2.1 S+ + 10 S+^2),
           S+ = (S/2) sqrt(R/V),  R = 2 a*
       (R = 2 a*: the Derjaguin form for unequal spheres, R for equal ones),
       S = max(h - h_min, 0) the separation from dry contact (the bridge's
       solids touch at h_min: roughness), rupturing at
           S_c = (1 + theta/2) V^(1/3)   (theta in radians, Lian et al. 1993).
       At S = 0 this is 4 pi a* sigma cos(theta), twice the thin-film form.
   The style keeps no pair history, so a bridge forms where it ruptures: at
   min(S_c, hf - h_min), inside the films (a bridge drawn out beyond the film
   edge, S_c > hf - h_min, ruptures at the film edge here).
   The bridge's potential (-integral of F up to its rupture) is tallied in
   the pair energy with the spring's.  With sigma = 0 (the default) the law
   above is computed exactly as without the keywords.
------------------------------------------------------------------------- */

#include "pair_wet_davis.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <algorithm>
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
  hf = hmin = mu = kn = edry = zeta = sigma = costh = theta = volume = nullptr;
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
    memory->destroy(sigma);
    memory->destroy(costh);
    memory->destroy(theta);
    memory->destroy(volume);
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
  memory->create(sigma, n, n, "pair:sigma");
  memory->create(costh, n, n, "pair:costh");
  memory->create(theta, n, n, "pair:theta");
  memory->create(volume, n, n, "pair:volume");
  memory->create(maxrad, n, "pair:maxrad");
}

void PairWetDavis::settings(int narg, char ** /*arg*/)
{
  if (narg != 0) error->all(FLERR, "pair_style wet/davis takes no arguments");
}

void PairWetDavis::coeff(int narg, char **arg)
{
  if (narg < 7 || narg % 2 == 0)
    error->all(FLERR, "pair_coeff wet/davis: need I J hf h_min mu kn e_dry [sigma S] [theta DEG] [volume V]");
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

  // the bridge's keywords, in any order; theta is given in degrees and kept in radians
  double sigma_one = 0.0, theta_one = 0.0, volume_one = 0.0;
  bool bridge_only = false;    // theta or volume given: they need a bridge (sigma > 0)
  for (int a = 7; a < narg; a += 2) {
    const bool is_sigma = strcmp(arg[a], "sigma") == 0, is_theta = strcmp(arg[a], "theta") == 0;
    if (!is_sigma && !is_theta && strcmp(arg[a], "volume") != 0)
      error->all(FLERR, "pair_coeff wet/davis: unknown keyword {} (sigma, theta or volume)", arg[a]);
    const double x = utils::numeric(FLERR, arg[a + 1], false, lmp);
    if (is_sigma) {
      if (!(x >= 0.0)) error->all(FLERR, "pair wet/davis: need sigma >= 0 (0: no bridge)");
      sigma_one = x;
    } else if (is_theta) {
      if (!(x >= 0.0 && x < 90.0)) error->all(FLERR, "pair wet/davis: need 0 <= theta < 90 (degrees)");
      theta_one = x * PI / 180.0;
      bridge_only = true;
    } else {
      if (!(x > 0.0)) error->all(FLERR, "pair wet/davis: need volume > 0 (absent: the thin-film bridge)");
      volume_one = x;
      bridge_only = true;
    }
  }
  if (bridge_only && sigma_one == 0.0) error->all(FLERR, "pair wet/davis: theta and volume need sigma > 0");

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
      sigma[i][j] = sigma_one;
      theta[i][j] = theta_one;
      costh[i][j] = std::cos(theta_one);
      volume[i][j] = volume_one;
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
    // one liquid of two: sigma geometric (no bridge if either has none), the angle arithmetic,
    // and a volume only if both give one (else the thin-film bridge)
    sigma[i][j] = std::sqrt(sigma[i][i] * sigma[j][j]);
    theta[i][j] = 0.5 * (theta[i][i] + theta[j][j]);
    costh[i][j] = std::cos(theta[i][j]);
    volume[i][j] = (volume[i][i] > 0.0 && volume[j][j] > 0.0) ? 0.5 * (volume[i][i] + volume[j][j]) : 0.0;
  }
  hf[j][i] = hf[i][j];
  hmin[j][i] = hmin[i][j];
  mu[j][i] = mu[i][j];
  kn[j][i] = kn[i][j];
  edry[j][i] = edry[i][j];
  zeta[j][i] = zeta[i][j];
  sigma[j][i] = sigma[i][j];
  theta[j][i] = theta[i][j];
  costh[j][i] = costh[i][j];
  volume[j][i] = volume[i][j];
  return maxrad[i] + maxrad[j] + hf[i][j];
}

/* the pull of the bridge of a type pair at gap h < hf (header comment), and its potential
   ``energy`` (minus the work of the pull from h to its rupture gap) */
double PairWetDavis::bridge(int itype, int jtype, double astar, double h, double &energy) const
{
  const double h_f = hf[itype][jtype], h_m = hmin[itype][jtype], vol = volume[itype][jtype];
  const double pull = 2.0 * PI * astar * sigma[itype][jtype] * costh[itype][jtype];
  if (vol == 0.0) {
    energy = -pull * (h_f - h);
    return pull;
  }
  // Willett et al. (2000) with R = 2 a*; the pull of a gap below h_min is that of S = 0
  const double R = 2.0 * astar;
  const double k = 0.5 * std::sqrt(R / vol);                     // S+ = k S
  const double s_end = std::min((1.0 + 0.5 * theta[itype][jtype]) * std::cbrt(vol), h_f - h_m);
  const double S = std::max(h - h_m, 0.0);
  if (S >= s_end) {
    energy = 0.0;
    return 0.0;
  }
  // integral of dS / (1 + 2.1 k S + 10 (k S)^2) = (2 / (k D)) atan((20 k S + 2.1) / D), D^2 = 40 - 2.1^2
  const double D = std::sqrt(40.0 - 2.1 * 2.1);
  const double F0 = 2.0 * PI * R * sigma[itype][jtype] * costh[itype][jtype];
  const double work = F0 * 2.0 / (k * D) *
      (std::atan((20.0 * k * s_end + 2.1) / D) - std::atan((20.0 * k * S + 2.1) / D));
  const double sp = k * S;
  energy = -work - F0 * std::max(h_m - h, 0.0);
  return F0 / (1.0 + 2.1 * sp + 10.0 * sp * sp);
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
      if (sigma[itype][jtype] > 0.0 && h < h_f) {
        double ebridge;
        fmag -= bridge(itype, jtype, ri * rj / (ri + rj), h, ebridge);
        if (eflag) evdwl += ebridge;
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
