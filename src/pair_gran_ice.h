/* LIGGGHTS-ICE: pair_style gran/ice, the seed's contact law (Eqs. 1-3) in a loop of its own.
   Physics in ice_contact_kernel.h; doc in docs/styles/pair_gran_ice.md. */

#ifdef PAIR_CLASS

PairStyle(gran/ice,PairGranIce)

#else

#ifndef LMP_PAIR_GRAN_ICE_H
#define LMP_PAIR_GRAN_ICE_H

#include <vector>
#include "ice_atom_records.h"
#include "pair_gran.h"

namespace LAMMPS_NS {

// A granular pair style of the engine (PairGran: its neighbor lists, its contact history fix,
// restart, compute pair/gran/local), with the force loop of the one law the package uses in
// place of the general contact-model template.
class PairGranIce : public PairGran {
 public:
  PairGranIce(class LAMMPS *);
  void settings(int, char **);
  void init_style();
  void init_granular();
  void read_restart_settings(FILE *, const int major, const int minor);
  bool contact_match(const std::string mtype, const std::string model);
  int64_t hashcode();
  double stressStrainExponent() { return 1.0; }   // linear (Hertz would be 1.5)
  // The plane's records of this force evaluation (packed by the contact loop, which runs before
  // the bonds), for bond_style ice to read instead of packing its own, once: NULL if there are
  // none for n atoms of this step (plane no, taken already, or packed for compute
  // pair/gran/local or under rRESPA).
  const double *take_plane_records(int n);
  bool plane() const { return plane_; }   // plane yes: forces in x-y and torques about z only
  double memory_usage();

 protected:
  void compute_force(int eflag, int vflag, int addflag);

 private:
  std::vector<double> kn_, kt_, mu_;   // per type pair, index (itype - 1) ntypes + jtype - 1
  bool plane_;                         // a layer in the x-y plane: IceContact::touch_plane
  void register_history();
  void check_plane();
  IceRecords::Records records_;       // plane: the atoms' kinematics this step
  int records_fresh_;                  // their atoms' count until bond_style ice takes them, else -1
  bigint records_step_;                // the step they were packed in
  struct Settings {
    bool newton, compute, update;   // newton_pair, forces computed, springs advanced
    double dt, close2;              // time step, contactDistanceFactor^2
    int dnum;                       // history values per contact
    int **flags;                    // the neighbor list's contact flags and history, per atom
    double **hist;
  };
  Settings settings_now();
  template <class Visit> void each_listed(const Settings &on, Visit visit);
  template <bool Tally> void space_loop(int addflag);
  template <bool Tally> void plane_loop(int addflag);
  void tally(int addflag, int i, int j, double *shear, const double fi[3], const double ti[3], const double del[3]);
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal pair_style gran/ice command: ...

'pair_style gran/ice [plane yes|no]'; the stiffnesses and friction come from fix
property/global kn, kt and coefficientFriction.

E: Pair style gran/ice plane yes ...

The plane form needs every atom kept in one x-y plane by 'fix ID all ice/2d'.

E: Pair style gran/ice needs fix property/global ...

Define kn, kt and coefficientFriction per atom-type pair (input/common/contact.in does).

E: Pair style gran/ice does not ...

A feature of pair gran's other models (stored contact forces, multicontact, fix relax) was
asked for; use pair_style gran for it.

*/
