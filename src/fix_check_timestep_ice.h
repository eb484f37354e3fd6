/* LIGGGHTS-ICE: fix check/timestep/ice, the critical time step of a bonded ice packing.
   Doc: docs/styles/fix_check_timestep_ice.md */

#ifdef FIX_CLASS

FixStyle(check/timestep/ice,FixCheckTimestepIce)

#else

#ifndef LMP_FIX_CHECK_TIMESTEP_ICE_H
#define LMP_FIX_CHECK_TIMESTEP_ICE_H

#include "fix.h"
#include <vector>
#include "ice_bond_kernel.h"

namespace LAMMPS_NS {

class FixCheckTimestepIce : public Fix {
 public:
  FixCheckTimestepIce(class LAMMPS *, int, char **);
  ~FixCheckTimestepIce();
  int setmask();
  void init();
  void setup(int);
  void end_of_step();
  double compute_vector(int);

  int pack_comm(int, int *, double *, int, int *);
  void unpack_comm(int, int, double *);
  int pack_reverse_comm(int, int, double *);
  void unpack_reverse_comm(int, int *, double *);

 private:
  double fraction;     // allowed dt / dt_crit
  double closed;       // allowed dt / dt_closed (0: not enforced, only reported)
  bool stop;           // error (true) or warning (false) when dt > fraction * dt_crit
  int every;           // re-check every N steps (0: only at setup)
  int maxiter;
  class BondIce *bond;
  double kcn, kcs;     // contact stiffness of touching bonded pairs
  double dt_crit, lambda;
  double dt_closed;    // dt_crit with the contacts closed that the bonds' compression closes
  double closing_gap;  // the largest gap an intact bond was created across [m]
  int nmax;
  double **s, **u, **y;   // per-atom 6-vectors: iterate M^1/2 u, displacement u, M^-1/2 K u
  double **comm_src;   // the array being communicated
  std::vector<char> unbonded;   // local and ghost atoms without an intact bond (rattlers)

  void check();
  double estimate(double gap);
  double find_closing_gap();
  void find_unbonded();
  double estimate_unbonded();
  void apply_stiffness(double gap);
  void add_response(const IceBond::Coeffs &c, int a, int b, double kn_contact, double ks_contact, bool to_b);
  void scale_by_inverse_root_mass(double **src, double **dst);
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal fix check/timestep/ice command: ...

The message names the keyword or value that is wrong and what is allowed.

E: Fix check/timestep/ice: time step ... exceeds ... of the critical time step ...

Lower the time step (the message gives a safe one) or raise 'fraction' if you know better.

E: Fix check/timestep/ice: time step ... is ... times the critical time step ... with the bonded pairs' contacts closed ...

Only with 'closed f': lower the time step (the message gives one) for a long run.

*/
