/* LIGGGHTS-ICE: dump ice/bond/vtk (see dump_ice_bond_vtk.h).

   dump ID group ice/bond/vtk N name.pvd
   every N steps writes name_STEP_bonds.vtp (intact bonds with either atom in the group, as
   lines, state 0, cell data id1 id2 strain fn fs mb mt sigma tau strength_used; then every bond
   broken so far, where it broke, state 1 tensile or 2 shear, with sigma and tau at breakage) and
   name_STEP_breaks.vtp (every break so far, as points at the contact point; point data
   direction mode sigma tau step time id1 id2), and rewrites name.pvd, which lists both per
   frame (two parts of one time series, time = simulation time). Gathered on rank 0.
   Every file is written whole or not at all: the VTK writer writes into memory, the file is
   written with checked writes (a file not written whole is removed), name.pvd goes through a
   temporary file so that the previous index stays when it cannot be written; a failed write
   stops the run ("Dump ice/bond/vtk: cannot write FILE: <reason>"). */

#include "dump_ice_bond_vtk.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <unistd.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>
#include "atom.h"
#include "error.h"
#include "force.h"
#include "ice_gather.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {

vtkSmartPointer<vtkDoubleArray> double_array(const char *name, int ncomp, vtkIdType n)
{
  vtkSmartPointer<vtkDoubleArray> a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(ncomp);
  a->SetNumberOfTuples(n);
  return a;
}

vtkSmartPointer<vtkIntArray> int_array(const char *name, vtkIdType n)
{
  vtkSmartPointer<vtkIntArray> a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

// "" if text went into file whole, else "FILE: reason" (and the file is removed)
std::string put_file(const std::string &file, const std::string &text)
{
  errno = 0;
  FILE *out = fopen(file.c_str(), "wb");
  if (!out) return file + ": " + strerror(errno ? errno : EIO);
  int err = 0;
  if (!text.empty() && fwrite(text.data(), 1, text.size(), out) != text.size()) err = errno ? errno : EIO;
  errno = 0;
  if (fclose(out) != 0 && !err) err = errno ? errno : EIO;
  if (!err) return "";
  unlink(file.c_str());
  return file + ": " + strerror(err);
}

std::string write_polydata(vtkPolyData *poly, const std::string &file)
{
  vtkSmartPointer<vtkXMLPolyDataWriter> w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  w->SetInputData(poly);
  w->WriteToOutputStringOn();   // Write() reports no failed file write (VTK 9.1)
  w->Write();
  if (w->GetErrorCode() != vtkErrorCode::NoError)
    return file + ": the VTK writer failed (" + vtkErrorCode::GetStringFromErrorCode(w->GetErrorCode()) + ")";
  return put_file(file, w->GetOutputString());
}

std::string base_name(const std::string &path)
{
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

DumpIceBondVTK::DumpIceBondVTK(LAMMPS *lmp, int narg, char **arg) :
  Dump(lmp, narg, arg), bond(NULL), cursor(0)
{
  if (narg != 5) error->all(FLERR, "Illegal dump ice/bond/vtk command: expected 'dump ID group ice/bond/vtk N file.pvd'");
  const std::string name(filename);
  if (name.size() < 5 || name.compare(name.size() - 4, 4, ".pvd") != 0 || strpbrk(filename, "*%"))
    error->all(FLERR, "Illegal dump ice/bond/vtk command: the file name must end in .pvd "
               "(and hold no * or %: frames get their own files)");
  stem = name.substr(0, name.size() - 4);
}

void DumpIceBondVTK::init_style()
{
  bond = force->bond ? dynamic_cast<BondIce *>(force->bond) : NULL;
  if (!bond) error->all(FLERR, "Dump ice/bond/vtk requires bond_style ice");
  bond->request_event_log();
  if (cursor > bond->event_log().size()) cursor = 0;
}

void DumpIceBondVTK::write()
{
  // this rank's bonds with either atom in the group
  int **bondlist = neighbor->bondlist;
  int *mask = atom->mask;
  std::vector<IceBondValues> mine;
  IceBondValues v;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    if (!(mask[bondlist[n][0]] & groupbit) && !(mask[bondlist[n][1]] & groupbit)) continue;
    bond->bond_values(n, v);
    mine.push_back(v);
  }
  std::vector<IceBondValues> all;
  ice_gather_to_root(world, mine, 0, all);

  const std::vector<IceBreakEvent> &log = bond->event_log();
  std::vector<IceBreakEvent> fresh;
  ice_gather_to_root(world, log, cursor, fresh);
  cursor = log.size();

  std::string failed;   // rank 0: "FILE: reason" of a file it could not write
  if (me == 0) {
    breaks.insert(breaks.end(), fresh.begin(), fresh.end());
    char frame[64];
    snprintf(frame, sizeof(frame), "_" BIGINT_FORMAT, update->ntimestep);
    const std::string prefix = stem + frame;
    failed = write_bonds(all, prefix + "_bonds.vtp");
    if (failed.empty()) failed = write_breaks(prefix + "_breaks.vtp");
    if (failed.empty()) {
      series.push_back(std::make_pair(update->get_cur_time(), base_name(prefix)));
      failed = write_pvd();
      if (!failed.empty()) series.pop_back();
    }
  }
  int stop = !failed.empty();
  MPI_Bcast(&stop, 1, MPI_INT, 0, world);
  if (stop) error->all(FLERR, ("Dump ice/bond/vtk: cannot write " + failed).c_str());
}

// Intact bonds (state 0) at the atoms' current places, then every bond broken so far (state 1
// tensile, 2 shear) where it was when it broke, with its stresses at breakage.
std::string DumpIceBondVTK::write_bonds(const std::vector<IceBondValues> &all, const std::string &file)
{
  const vtkIdType nintact = all.size(), n = nintact + breaks.size();
  vtkSmartPointer<vtkPoints> pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(2 * n);
  vtkSmartPointer<vtkCellArray> lines = vtkSmartPointer<vtkCellArray>::New();
  vtkSmartPointer<vtkIntArray> id1 = int_array("id1", n), id2 = int_array("id2", n);
  vtkSmartPointer<vtkIntArray> state = int_array("state", n);
  const char *names[] = {"strain", "fn", "fs", "mb", "mt", "sigma", "tau", "strength_used"};
  vtkSmartPointer<vtkDoubleArray> arr[8];
  for (int k = 0; k < 8; k++) arr[k] = double_array(names[k], 1, n);
  for (vtkIdType c = 0; c < n; c++) {
    vtkIdType ids[2] = {2 * c, 2 * c + 1};
    lines->InsertNextCell(2, ids);
    if (c < nintact) {
      const IceBondValues &b = all[c];
      pts->SetPoint(2 * c, b.xi);
      pts->SetPoint(2 * c + 1, b.xj);
      id1->SetValue(c, b.tag_i);
      id2->SetValue(c, b.tag_j);
      state->SetValue(c, IceBond::INTACT);
      const IceBond::Coeffs &k = bond->coeffs(b.type);
      const double used = std::max(b.sigma / k.sigma_max, b.tau / k.tau_max);
      const double val[8] = {b.strain, b.fn, b.fs, b.mb, b.mt, b.sigma, b.tau, used};
      for (int j = 0; j < 8; j++) arr[j]->SetValue(c, val[j]);
    } else {
      const IceBreakEvent &e = breaks[c - nintact];
      pts->SetPoint(2 * c, e.xi);
      pts->SetPoint(2 * c + 1, e.xj);
      id1->SetValue(c, e.tag_i);
      id2->SetValue(c, e.tag_j);
      state->SetValue(c, e.mode);
      const double nan = std::numeric_limits<double>::quiet_NaN();   // not kept for broken bonds
      const double val[8] = {nan, nan, nan, nan, nan, e.sigma, e.tau, nan};
      for (int j = 0; j < 8; j++) arr[j]->SetValue(c, val[j]);
    }
  }
  vtkSmartPointer<vtkPolyData> poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetLines(lines);
  poly->GetCellData()->AddArray(state);
  poly->GetCellData()->AddArray(id1);
  poly->GetCellData()->AddArray(id2);
  for (int k = 0; k < 8; k++) poly->GetCellData()->AddArray(arr[k]);
  return write_polydata(poly, file);
}

std::string DumpIceBondVTK::write_breaks(const std::string &file)
{
  const vtkIdType n = breaks.size();
  vtkSmartPointer<vtkPoints> pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  vtkSmartPointer<vtkCellArray> verts = vtkSmartPointer<vtkCellArray>::New();
  vtkSmartPointer<vtkDoubleArray> dir = double_array("direction", 3, n);
  vtkSmartPointer<vtkDoubleArray> sigma = double_array("sigma", 1, n), tau = double_array("tau", 1, n);
  vtkSmartPointer<vtkDoubleArray> time = double_array("time", 1, n);
  vtkSmartPointer<vtkIntArray> mode = int_array("mode", n), step = int_array("step", n);
  vtkSmartPointer<vtkIntArray> id1 = int_array("id1", n), id2 = int_array("id2", n);
  for (vtkIdType p = 0; p < n; p++) {
    const IceBreakEvent &e = breaks[p];
    pts->SetPoint(p, e.x);
    verts->InsertNextCell(1, &p);
    dir->SetTuple(p, e.n);
    sigma->SetValue(p, e.sigma);
    tau->SetValue(p, e.tau);
    time->SetValue(p, e.time);
    mode->SetValue(p, e.mode);
    step->SetValue(p, (int) e.step);
    id1->SetValue(p, e.tag_i);
    id2->SetValue(p, e.tag_j);
  }
  vtkSmartPointer<vtkPolyData> poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetVerts(verts);
  vtkPointData *pd = poly->GetPointData();
  pd->AddArray(dir);
  pd->AddArray(mode);
  pd->AddArray(sigma);
  pd->AddArray(tau);
  pd->AddArray(step);
  pd->AddArray(time);
  pd->AddArray(id1);
  pd->AddArray(id2);
  return write_polydata(poly, file);
}

// name.pvd, through name.pvd.tmp: a failed write leaves the previous index
std::string DumpIceBondVTK::write_pvd()
{
  const std::string file = stem + ".pvd", tmp = file + ".tmp";
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  char line[1024];
  for (size_t k = 0; k < series.size(); k++) {
    for (int part = 0; part < 2; part++) {
      snprintf(line, sizeof(line), "  <DataSet timestep=\"%.10g\" part=\"%d\" name=\"%s\" file=\"%s_%s.vtp\"/>\n",
               series[k].first, part, part ? "breaks" : "bonds", series[k].second.c_str(), part ? "breaks" : "bonds");
      text += line;
    }
  }
  text += "</Collection>\n</VTKFile>\n";
  const std::string failed = put_file(tmp, text);
  if (!failed.empty()) return file + failed.substr(tmp.size());   // named as the .pvd
  if (rename(tmp.c_str(), file.c_str()) != 0) {
    const std::string why = file + ": " + strerror(errno);
    unlink(tmp.c_str());
    return why;
  }
  return "";
}
