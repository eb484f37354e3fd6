/* LIGGGHTS-ICE: dump ice/bond/vtk, the bonds of bond_style ice as VTK line cells and the break
   events as points, with a .pvd index that ParaView opens as a time series.
   Doc: docs/styles/dump_ice_bond_vtk.md */

#ifdef DUMP_CLASS

DumpStyle(ice/bond/vtk,DumpIceBondVTK)

#else

#ifndef LMP_DUMP_ICE_BOND_VTK_H
#define LMP_DUMP_ICE_BOND_VTK_H

#include <string>
#include <vector>
#include "bond_ice.h"
#include "dump.h"

namespace LAMMPS_NS {

class DumpIceBondVTK : public Dump {
 public:
  DumpIceBondVTK(class LAMMPS *, int, char **);
  void write();

 protected:
  void init_style();
  void write_header(bigint) {}
  void pack(int *) {}
  void write_data(int, double *) {}

 private:
  class BondIce *bond;
  std::string stem;                    // filename without .pvd
  size_t cursor;                       // events of this rank's log already gathered
  std::vector<IceBreakEvent> breaks;   // rank 0: every break since the dump was defined
  std::vector<std::pair<double, std::string> > series;   // rank 0: (time, file stem) per frame

  // each: "" when written, else "FILE: reason" (rank 0)
  std::string write_bonds(const std::vector<IceBondValues> &, const std::string &);
  std::string write_breaks(const std::string &);
  std::string write_pvd();
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal dump ice/bond/vtk command: ...

The syntax is 'dump ID group ice/bond/vtk N file.pvd'.

E: Dump ice/bond/vtk requires bond_style ice

Define bond_style ice before the run that uses the dump.

E: Dump ice/bond/vtk: cannot write FILE: ...

A frame or the .pvd index could not be written (e.g. the disk is full); the file is removed
(the .pvd keeps its previous version) and the run stops.

*/
