/* LIGGGHTS-ICE: dump ice/vtk, the ice as one VTK time series: per frame the particles, the intact
   bonds of bond_style ice as lines, the breaks as points and the crack faces they opened, all at
   the atoms' current places, listed in a .pvd index that ParaView opens in one go.
   Doc: docs/styles/dump_ice_vtk.md */

#ifdef DUMP_CLASS

DumpStyle(ice/vtk,DumpIceVTK)

#else

#ifndef LMP_DUMP_ICE_VTK_H
#define LMP_DUMP_ICE_VTK_H

#include <string>
#include <vector>
#include "bond_ice.h"
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include "dump.h"

namespace LAMMPS_NS {

class DumpIceVTK : public Dump {
 public:
  DumpIceVTK(class LAMMPS *, int, char **);
  ~DumpIceVTK();
  void write();

  // A break as it stands now: where its two atoms are (j: the image nearest i).
  struct BreakNow {
    const IceBreakEvent *event;
    double xi[3], xj[3], ri, rj;
    double p[3], n[3];    // the contact point (dividing i-j in the ratio of the radii), the axis
    double opening;       // |x_j - x_i| now less at the break [m]
  };

 protected:
  void init_style();
  int modify_param(int, char **);
  void write_header(bigint) {}
  void pack(int *) {}
  void write_data(int, double *) {}
  bigint memory_usage();

 private:
  class IceParticleFrame *particles;   // the engine's dump particle machinery (dump custom/vtk's)
  class IceParticleFrame *own;         // the same for this rank's atoms only (dump_modify pieces yes)
  bool pieces;                         // each rank writes its own piece, rank 0 the .pvtp indices
  class BondIce *bond;
  std::string stem;                    // filename without .pvd
  std::string time_name;               // dump_modify time v_NAME; "" = simulation time
  size_t cursor;                       // events of this rank's log already gathered
  std::vector<IceBreakEvent> breaks;   // every break since the dump was defined (rank 0; pieces:
                                       // this rank's)
  std::vector<std::pair<double, std::string> > series;   // rank 0: (time value, frame stem)

  double time_value();
  void locate_breaks(std::vector<BreakNow> &now);
  void locate_own_breaks(std::vector<BreakNow> &now);
  void place_break(const IceBreakEvent &e, const double *fi, const double *fj, BreakNow &b);
  std::string write_parts(vtkSmartPointer<vtkPolyData> *parts, const std::string &prefix);
  vtkSmartPointer<vtkPolyData> bond_lines(const std::vector<IceBondValues> &);
  vtkSmartPointer<vtkPolyData> break_points(const std::vector<BreakNow> &);
  vtkSmartPointer<vtkPolyData> crack_faces(const std::vector<BreakNow> &);
  std::string write_pvd();   // "" when written, else "FILE: reason" (rank 0)
};

}

#endif
#endif

/* ERROR/WARNING messages:

E: Illegal dump ice/vtk command: ...

The syntax is 'dump ID group ice/vtk N file.pvd [attribute ...]' with the attributes of dump
custom/vtk; the message names the argument and what is allowed.

E: Illegal dump_modify command: time ...

'dump_modify ID time v_name' (an equal-style variable) or 'time seconds'.

E: Dump ice/vtk requires bond_style ice

Define bond_style ice before the run that uses the dump.

E: Illegal dump_modify command: pieces ...

'dump_modify ID pieces yes' (each rank writes its own piece) or 'pieces no' (rank 0 gathers).

E: Dump ice/vtk: cannot write FILE: ...

A frame or the .pvd index could not be written (e.g. the disk is full); the file is removed
(the .pvd keeps its previous version) and the run stops.

*/
