/* LIGGGHTS-ICE: bond_style ice, the sea-ice bond of the seed paper (Eqs. 4-10).
   Physics in ice_bond_kernel.h; per-bond history in fix_ice_bond_history.h; doc in
   docs/styles/bond_ice.md. */

#ifdef BOND_CLASS

BondStyle(ice,BondIce)

#else

#ifndef LMP_BOND_ICE_H
#define LMP_BOND_ICE_H

#include <string>
#include <vector>
#include "bond.h"
#include "ice_atom_records.h"
#include "ice_bond_kernel.h"

namespace LAMMPS_NS {
namespace IceBond { struct Batch; }

// One broken bond, kept for the step in which it broke.
struct IceBreakEvent {
  bigint step;
  double time;
  int tag_i, tag_j;    // tag_i < tag_j
  double x[3];         // contact point
  double n[3];         // bond axis, i to j
  double xi[3], xj[3]; // atom positions (j: the image closest to i)
  int mode;            // IceBond::TENSILE or IceBond::SHEAR
  double sigma, tau;   // Eqs. 9-10 at breakage
};

// The state of one bond of the neighbor bond list, for output.
struct IceBondValues {
  int tag_i, tag_j, type;
  double xi[3], xj[3];   // atom positions (j: the image closest to i)
  double length, strain; // current length, (length - r0)/r0
  double fn, fs, mb, mt; // F_b^n (compression positive), |F_b^s|, |M_b^s|, M_b^n
  double sigma, tau;     // Eqs. 9-10
  double strength_used;  // max(sigma / sigma_max, tau / tau_max) with the bond's own strengths
};

class BondIce : public Bond {
 public:
  BondIce(class LAMMPS *);
  ~BondIce();
  void init_style();
  void compute(int, int);
  void settings(int, char **);
  void coeff(int, char **);
  double equilibrium_distance(int);
  void write_restart(FILE *);
  void read_restart(FILE *);
  double single(int, double, int, int, double &);
  double memory_usage();

  class FixIceBondHistory *history();  // created on first use
  // Break events are logged (this rank's, since the log was asked for) only while an output
  // style has asked for them.
  void request_event_log() { log_events_ = true; }
  const std::vector<IceBreakEvent> &event_log() const { return event_log_; }
  void bond_values(int n, IceBondValues &out);   // entry n of neighbor->bondlist, now
  bool quasi2d() const { return quasi2d_; }
  int history_values() const { return quasi2d_ ? IceBond::NHISTORY_PLANE : IceBond::NHISTORY; }   // per bond
  // fix ice/contact/energy reads the contacts' forces and torques on the atoms where the bonds'
  // compute starts: the engine clears the forces before the pair style and adds the bonds'
  // after it, and the atoms still have the velocities that moved them.
  void tally_contacts_with(class FixIceContactEnergy *fix) { contact_ledger_ = fix; }
  const IceBond::Coeffs &coeffs(int type) const { return coeffs_[type]; }
  // bond n's coefficients: its type's, times the mean of its atoms' stiffness_scale (kn, ks)
  // and strength_scale (sigma_max, tau_max) factors where bond_style ice has them
  IceBond::Coeffs bond_coeffs(int n) const;
  bool scaled() const { return scale_fix_[0] || scale_fix_[1]; }
  int pairing() const { return pairing_; }
  double strength_factor(int type, int tag_lo, int tag_hi) const;

 protected:
  int pairing_;          // IceBond::SEED or IceBond::POTYONDY
  bool quasi2d_;         // a single layer in x-y: IceBond::step_plane
  int plane_groupbits_;  // quasi2d: the groups of the fixes ice/2d
  class FixIceContactEnergy *contact_ledger_;
  bool breakable_;       // evaluate Eqs. 9-10 and break bonds
  int seed_;             // for per-bond random strengths
  std::string scale_name_[2];          // fix property/atom scalars: stiffness, strength factors
  class FixPropertyAtom *scale_fix_[2];   // found in init_style; NULL: no such factor
  std::vector<IceBond::Coeffs> coeffs_;
  std::vector<double> weibull_;   // Weibull modulus per type; 0 = every bond at full strength
  class FixIceBondHistory *hist_;
  std::vector<int> broken_;       // bondlist entries broken this step
  int nbroken_mode_[3];           // this rank's breaks this step, by mode
  bool log_events_;
  std::vector<IceBreakEvent> event_log_;

  void allocate();
  IceBond::Batch *batch_;         // the force loop's working rows (bond_ice.cpp)
  IceRecords::Records records_;   // the atoms' kinematics this step, when the contact loop has none
  template <bool Plane> const double *atom_records(bool needed);
  void gather(int first, int nlanes);
  void setup_bonds();
  void log_event(int lane);
  IceBond::History row_history(int n) const;
  double lane_energy(int n, int lane) const;
  template <bool Plane> double lane_power(int lane, int a, int b) const;
  double released_;               // elastic energy of this rank's bonds broken this step
  template <bool Plane, bool Breakable> void compute_bonds();
  void remove_broken();
  void ev_tally_xyz(int, int, double, const double *, const double *);
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal bond_style ice command: ...

A keyword or value of bond_style ice is wrong; the message names it and what is allowed.

E: Incorrect args for bond coefficients: bond_coeff N ...

bond_coeff for style ice takes 'kn ks sigma_max tau_max' or 'youngs E D', each with optional
keywords; the message names the bad one.

E: Bond style ice quasi2d yes: the bond of atoms I and J is not in the x-y plane ...

quasi2d steps bonds in the x-y plane; both atoms of every bond must have the same z (a single
layer, kept in the plane by fix ice/2d).

E: Bond style ice requires ...

A prerequisite is missing: atom_style hybrid granular molecular, newton_bond on, or
'communicate single vel yes'.

*/
