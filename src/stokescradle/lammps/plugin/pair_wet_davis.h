/* pair_style wet/davis : normal lubrication (Davis 2019, JFM, Eq. 2.2) + linear
   spring-dashpot dry contact at gap h_min + an optional capillary bridge (Sec. 6.1)
   (stokescradle; see pair_wet_davis.cpp). */
#ifndef LMP_PAIR_WET_DAVIS_H
#define LMP_PAIR_WET_DAVIS_H

#include "pair.h"

namespace LAMMPS_NS {

class PairWetDavis : public Pair {
 public:
  PairWetDavis(class LAMMPS *);
  ~PairWetDavis() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;

 protected:
  double **hf, **hmin, **mu, **kn, **edry, **zeta;    // per type pair
  double **sigma, **costh, **theta, **volume;         // per type pair: the bridge (theta in rad)
  double *maxrad;                                     // per type max radius
  void allocate();
  double bridge(int, int, double, double, double &) const;
};

}    // namespace LAMMPS_NS
#endif
