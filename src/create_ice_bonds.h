/* LIGGGHTS-ICE: create_ice_bonds, bond every close pair of a packing with bond_style ice.
   Doc: docs/styles/create_ice_bonds.md */

#ifdef COMMAND_CLASS

CommandStyle(create_ice_bonds,CreateIceBonds)

#else

#ifndef LMP_CREATE_ICE_BONDS_H
#define LMP_CREATE_ICE_BONDS_H

#include "pointers.h"

namespace LAMMPS_NS {

class CreateIceBonds : protected Pointers {
 public:
  CreateIceBonds(class LAMMPS *lmp) : Pointers(lmp) {}
  void command(int, char **);

 private:
  static constexpr double MAX_DIAMETER_GAP = 0.1;   // keyword diameter: the mean within 10 % of D
  void check_reach(int groupbit, double tol);
  void check_diameter(int groupbit, double D);
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal create_ice_bonds command: ...

The message names the argument that is wrong and what is allowed.

E: Illegal create_ice_bonds command: tol T reaches beyond the neighbor lists ...

A gap of tol x radius must lie within the neighbor cutoff (pair cutoff + skin) for the pair to
be found; lower tol or raise the skin.

E: create_ice_bonds: the group's spheres have a mean diameter of ... from 'diameter D'

The deck's D (the stiffnesses of Eqs. 11-12, a layer's depth) is not the packing's mean
diameter: give the deck -var D with the packing's, or make the packing for D.

E: create_ice_bonds: atom N would get more than M bonds

Raise 'extra bond per atom' in the data file header, or lower the gap tolerance.

*/
