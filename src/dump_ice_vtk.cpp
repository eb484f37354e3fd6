/* LIGGGHTS-ICE: dump ice/vtk (see dump_ice_vtk.h).

   dump ID group ice/vtk N name.pvd [attribute ...]
   every N steps writes, beside name.pvd, the frame name_STEP_PART.vtp (STEP zero-padded to 8
   digits, dump_modify pad changes it) for four parts:
     particles  the group's atoms (points) with id, radius and the attributes of dump custom/vtk
                (the engine's dump particle machinery gathers and packs them);
     bonds      the intact bonds with either atom in the group, lines between the atom centres,
                cell data id1 id2 strain fn fs mb mt sigma tau strength_used;
     breaks     every bond broken since the dump was defined, one vertex at the contact point of
                its two atoms as they are now, point data direction (the axis now) mode sigma tau
                (at breakage) step time id1 id2 x_broken (where it broke) opening;
     cracks     the crack face of each break: the bond's cross-section (radius R = min(r_i, r_j))
                normal to the axis through the contact point, a line in a quasi-2D layer, an
                octagon in 3D, with the breaks' data as cell data;
   and rewrites name.pvd, which lists the four parts per frame at one time value: the simulation
   time, or an equal-style variable (dump_modify ID time v_tau). Every file carries field data
   TimeValue, time_s and step. The XML files are binary with the arrays inline (base64, zlib),
   points in double precision; no appended data section (an appended section breaks the XML
   parser of ParaView 5.11 with the libexpat of a current Debian 12).
   Every file is written whole or not at all: the VTK writer writes into memory, the file is
   written with checked writes (a file not written whole is removed), name.pvd goes through a
   temporary file so that the previous index stays when it cannot be written; a failed write
   stops the run ("Dump ice/vtk: cannot write FILE: <reason>"). Gathered on rank 0; with
   dump_modify ID pieces yes each rank writes its own piece of every part,
   name_STEP_PART_RANK.vtp (its atoms, its bonds, the breaks it computed), and rank 0 an index
   name_STEP_PART.pvtp of the pieces, which the .pvd lists: nothing is gathered, a rank's memory
   and work follow its own atoms. A piece's breaks stand at their atoms as this rank sees them
   (owned or ghost); a break whose atoms have both left its reach stays where it broke. */

#include "dump_ice_vtk.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <unistd.h>
#include <vtkAbstractArray.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkXMLPolyDataWriter.h>
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "dump_particle.h"
#include "error.h"
#include "force.h"
#include "ice_bond_kernel.h"
#include "ice_gather.h"
#include "input.h"
#include "io_check.h"
#include "neighbor.h"
#include "update.h"
#include "variable.h"

using namespace LAMMPS_NS;

namespace LAMMPS_NS {

// dump custom/vtk's particle data (gather, pack, vectors, computes, fixes, variables), with the
// points in double precision
class IceParticleFrame : public DumpParticle {
 public:
  IceParticleFrame(LAMMPS *lmp, int igroup, int nclusterprocs, int multiproc, int nevery, int filewriter,
                   int fileproc) :
    DumpParticle(lmp, igroup, nclusterprocs, multiproc, nevery, filewriter, fileproc) {}

  // all ranks take part; the writer gets the particles, the others an empty data set
  vtkSmartPointer<vtkPolyData> gather()
  {
    if (points) points->SetDataTypeToDouble();   // the writer: before the first point goes in
    vtkSmartPointer<vtkMultiBlockDataSet> blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    prepare_mbSet(blocks, true);
    vtkPolyData *poly = blocks->GetNumberOfBlocks() ? vtkPolyData::SafeDownCast(blocks->GetBlock(0)) : NULL;
    return poly ? vtkSmartPointer<vtkPolyData>(poly) : vtkSmartPointer<vtkPolyData>::New();
  }
};

}

namespace {

// the attributes dump custom/vtk takes (its doc page); c_ID, f_ID and v_name besides
const char *const ATTRIBUTES[] = {
  "id", "mol", "id_multisphere", "type", "element", "mass", "density", "rho", "p", "x", "y", "z", "xs", "ys", "zs",
  "xu", "yu", "zu", "xsu", "ysu", "zsu", "ix", "iy", "iz", "vx", "vy", "vz", "fx", "fy", "fz", "q", "mux", "muy",
  "muz", "mu", "radius", "diameter", "omegax", "omegay", "omegaz", "angmomx", "angmomy", "angmomz", "tqx", "tqy",
  "tqz"};

// the parts of a frame, in the .pvd's order
const char *const PARTS[4] = {"particles", "bonds", "breaks", "cracks"};

bool known_attribute(const char *a)
{
  if (!strncmp(a, "c_", 2) || !strncmp(a, "f_", 2) || !strncmp(a, "v_", 2)) return a[2] != '\0';
  for (size_t k = 0; k < sizeof(ATTRIBUTES) / sizeof(ATTRIBUTES[0]); k++)
    if (!strcmp(a, ATTRIBUTES[k])) return true;
  return false;
}

template <class A> vtkSmartPointer<A> array(const char *name, int ncomp, vtkIdType n)
{
  vtkSmartPointer<A> a = vtkSmartPointer<A>::New();
  a->SetName(name);
  a->SetNumberOfComponents(ncomp);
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
  const int closed = IOCheck::close_error(out);
  if (!err) err = closed;
  if (!err) return "";
  unlink(file.c_str());
  return file + ": " + (err > 0 ? strerror(err) : "a write to it failed");
}

// binary, arrays inline (base64, zlib): no appended data section
std::string write_polydata(vtkPolyData *poly, const std::string &file)
{
  vtkSmartPointer<vtkXMLPolyDataWriter> w = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  w->SetInputData(poly);
  w->SetDataModeToBinary();
  w->SetCompressorTypeToZLib();
  w->WriteToOutputStringOn();   // Write() reports no failed file write (VTK 9.1)
  w->Write();
  if (w->GetErrorCode() != vtkErrorCode::NoError)
    return file + ": the VTK writer failed (" + vtkErrorCode::GetStringFromErrorCode(w->GetErrorCode()) + ")";
  return put_file(file, w->GetOutputString());
}

void add_field(vtkPolyData *poly, const char *name, double value)
{
  vtkSmartPointer<vtkDoubleArray> a = array<vtkDoubleArray>(name, 1, 1);
  a->SetValue(0, value);
  poly->GetFieldData()->AddArray(a);
}

// the breaks' data, one tuple per break (point data of the breaks, cell data of the cracks)
void add_break_arrays(vtkDataSetAttributes *to, const std::vector<DumpIceVTK::BreakNow> &now)
{
  const vtkIdType n = now.size();
  vtkSmartPointer<vtkDoubleArray> dir = array<vtkDoubleArray>("direction", 3, n), at = array<vtkDoubleArray>("x_broken", 3, n);
  vtkSmartPointer<vtkDoubleArray> sigma = array<vtkDoubleArray>("sigma", 1, n), tau = array<vtkDoubleArray>("tau", 1, n);
  vtkSmartPointer<vtkDoubleArray> time = array<vtkDoubleArray>("time", 1, n), open = array<vtkDoubleArray>("opening", 1, n);
  vtkSmartPointer<vtkIntArray> mode = array<vtkIntArray>("mode", 1, n), step = array<vtkIntArray>("step", 1, n);
  vtkSmartPointer<vtkIntArray> id1 = array<vtkIntArray>("id1", 1, n), id2 = array<vtkIntArray>("id2", 1, n);
  for (vtkIdType k = 0; k < n; k++) {
    const IceBreakEvent &e = *now[k].event;
    dir->SetTuple(k, now[k].n);
    at->SetTuple(k, e.x);
    sigma->SetValue(k, e.sigma);
    tau->SetValue(k, e.tau);
    time->SetValue(k, e.time);
    open->SetValue(k, now[k].opening);
    mode->SetValue(k, e.mode);
    step->SetValue(k, (int) e.step);
    id1->SetValue(k, e.tag_i);
    id2->SetValue(k, e.tag_j);
  }
  vtkAbstractArray *all[] = {dir, mode, sigma, tau, step, time, id1, id2, at, open};
  for (size_t k = 0; k < sizeof(all) / sizeof(all[0]); k++) to->AddArray(all[k]);
}

// the XML type name of a VTK array's values (as vtkXMLWriter writes them)
const char *xml_type(vtkAbstractArray *a)
{
  switch (a->GetDataType()) {
    case VTK_DOUBLE: return "Float64";
    case VTK_FLOAT: return "Float32";
    case VTK_INT: return "Int32";
    case VTK_UNSIGNED_INT: return "UInt32";
    case VTK_SHORT: return "Int16";
    case VTK_UNSIGNED_SHORT: return "UInt16";
    case VTK_CHAR: case VTK_SIGNED_CHAR: return "Int8";
    case VTK_UNSIGNED_CHAR: return "UInt8";
    default: return a->GetDataTypeSize() == 8 ? "Int64" : "Int32";   // vtkIdType, long
  }
}

// the <PDataArray> declarations of a piece's point or cell arrays
std::string declare_arrays(vtkDataSetAttributes *data)
{
  std::string text;
  char line[512];
  for (int k = 0; k < data->GetNumberOfArrays(); k++) {
    vtkAbstractArray *a = data->GetAbstractArray(k);
    if (!a || !a->GetName()) continue;
    snprintf(line, sizeof(line), "      <PDataArray type=\"%s\" Name=\"%s\" NumberOfComponents=\"%d\"/>\n",
             xml_type(a), a->GetName(), a->GetNumberOfComponents());
    text += line;
  }
  return text;
}

// the index of a part's pieces (ParaView's parallel poly data): the arrays as in `like`, one
// piece a rank, named after stem
std::string pvtp_text(vtkPolyData *like, const std::string &stem, int nprocs)
{
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PPolyData\" version=\"0.1\" "
                     "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <PPolyData GhostLevel=\"0\">\n";
  text += "    <PPointData>\n" + declare_arrays(like->GetPointData()) + "    </PPointData>\n";
  text += "    <PCellData>\n" + declare_arrays(like->GetCellData()) + "    </PCellData>\n";
  text += "    <PPoints>\n      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
          "    </PPoints>\n";
  char line[1024];
  for (int r = 0; r < nprocs; r++) {
    snprintf(line, sizeof(line), "    <Piece Source=\"%s_%d.vtp\"/>\n", stem.c_str(), r);
    text += line;
  }
  return text + "  </PPolyData>\n</VTKFile>\n";
}

std::string base_name(const std::string &path)
{
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

DumpIceVTK::DumpIceVTK(LAMMPS *lmp, int narg, char **arg) :
  Dump(lmp, narg, arg), particles(NULL), own(NULL), pieces(false), bond(NULL), cursor(0)
{
  if (narg < 5) error->all(FLERR, "Illegal dump ice/vtk command: expected 'dump ID group ice/vtk N file.pvd [attribute ...]'");
  const std::string name(filename);
  if (name.size() < 5 || name.compare(name.size() - 4, 4, ".pvd") != 0 || strpbrk(filename, "*%"))
    error->all(FLERR, "Illegal dump ice/vtk command: the file name must end in .pvd "
               "(and hold no * or %: frames get their own files)");
  stem = name.substr(0, name.size() - 4);
  padflag = 8;     // name_00001000_particles.vtp: frames sort by name
  clearstep = 1;   // the particles' computes are invoked at the frames (as dump custom/vtk)
  // the particles' attributes: the user's, then id and radius (always written; duplicates go)
  std::vector<char *> attrs;
  for (int k = 5; k < narg; k++) {
    if (!known_attribute(arg[k]))
      error->all(FLERR, ("Illegal dump ice/vtk command: unknown particle attribute '" + std::string(arg[k]) +
                         "' (allowed: those of dump custom/vtk, e.g. id type x y z vx vy vz radius, or c_ID, "
                         "c_ID[N], f_ID, f_ID[N], v_name)").c_str());
    attrs.push_back(arg[k]);
  }
  static char id[] = "id", radius[] = "radius";
  attrs.push_back(id);
  attrs.push_back(radius);
  particles = new IceParticleFrame(lmp, igroup, nclusterprocs, multiproc, force->inumeric(FLERR, arg[3]), filewriter,
                                   fileproc);
  particles->parse_parameters(attrs.size(), &attrs[0], true);
  // one writer per rank, in a cluster of one: the engine's dump particle packs this rank's atoms
  own = new IceParticleFrame(lmp, igroup, 1, comm->nprocs, force->inumeric(FLERR, arg[3]), 1, comm->me);
  own->parse_parameters(attrs.size(), &attrs[0], true);
}

DumpIceVTK::~DumpIceVTK()
{
  delete particles;
  delete own;
}

void DumpIceVTK::init_style()
{
  bond = force->bond ? dynamic_cast<BondIce *>(force->bond) : NULL;
  if (!bond) error->all(FLERR, "Dump ice/vtk requires bond_style ice");
  bond->request_event_log();
  if (cursor > bond->event_log().size()) cursor = 0;
  particles->init_style();
  own->init_style();
  if (!time_name.empty()) {
    const int ivar = input->variable->find(const_cast<char *>(time_name.c_str()));
    if (ivar < 0)
      error->all(FLERR, ("Dump ice/vtk: the time variable '" + time_name + "' of dump_modify time does not exist").c_str());
    if (!input->variable->equalstyle(ivar))
      error->all(FLERR, ("Dump ice/vtk: the time variable '" + time_name + "' of dump_modify time is not "
                         "equal-style").c_str());
  }
}

int DumpIceVTK::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "time") == 0) {
    if (narg < 2 || (strcmp(arg[1], "seconds") != 0 && (strncmp(arg[1], "v_", 2) != 0 || !arg[1][2])))
      error->all(FLERR, "Illegal dump_modify command: time needs 'v_name' (an equal-style variable) or 'seconds'");
    time_name = strcmp(arg[1], "seconds") == 0 ? "" : arg[1] + 2;
    return 2;
  }
  if (strcmp(arg[0], "pieces") == 0) {
    if (narg < 2 || (strcmp(arg[1], "yes") != 0 && strcmp(arg[1], "no") != 0))
      error->all(FLERR, "Illegal dump_modify command: pieces needs 'yes' (each rank writes its own piece) or 'no'");
    pieces = strcmp(arg[1], "yes") == 0;
    return 2;
  }
  own->modify_param(narg, arg);
  return particles->modify_param(narg, arg);
}

bigint DumpIceVTK::memory_usage()
{
  return Dump::memory_usage() + particles->memory_usage() + own->memory_usage() +
         (bigint) breaks.capacity() * sizeof(IceBreakEvent);
}

double DumpIceVTK::time_value()
{
  if (time_name.empty()) return update->get_cur_time();
  return input->variable->compute_equal(input->variable->find(const_cast<char *>(time_name.c_str())));
}

void DumpIceVTK::write()
{
  const double t = time_value();
  char frame[64];
  snprintf(frame, sizeof(frame), "_%0*lld", padflag, (long long) update->ntimestep);
  const std::string prefix = stem + frame;
  vtkSmartPointer<vtkPolyData> parts[4];
  parts[0] = (pieces ? own : particles)->gather();

  // this rank's bonds with either atom in the group
  int **bondlist = neighbor->bondlist;
  int *mask = atom->mask;
  std::vector<IceBondValues> mine, all;
  IceBondValues v;
  for (int n = 0; n < neighbor->nbondlist; n++) {
    if (!(mask[bondlist[n][0]] & groupbit) && !(mask[bondlist[n][1]] & groupbit)) continue;
    bond->bond_values(n, v);
    mine.push_back(v);
  }

  // the breaks since the last frame: this rank's own (pieces), or every rank's on rank 0
  const std::vector<IceBreakEvent> &log = bond->event_log();
  std::vector<BreakNow> now;
  if (pieces) {
    breaks.insert(breaks.end(), log.begin() + cursor, log.end());
    locate_own_breaks(now);
  } else {
    ice_gather_to_root(world, mine, 0, all);
    std::vector<IceBreakEvent> fresh;
    ice_gather_to_root(world, log, cursor, fresh);
    if (me == 0) breaks.insert(breaks.end(), fresh.begin(), fresh.end());
    locate_breaks(now);
  }
  cursor = log.size();

  std::string failed;   // "FILE: reason" of a file this rank could not write
  if (pieces || me == 0) {
    parts[1] = bond_lines(pieces ? mine : all);
    parts[2] = break_points(now);
    parts[3] = crack_faces(now);
    for (int k = 0; k < 4; k++) {
      add_field(parts[k], "TimeValue", t);
      add_field(parts[k], "time_s", update->get_cur_time());
      add_field(parts[k], "step", (double) update->ntimestep);
    }
    failed = write_parts(parts, prefix);
    if (me == 0 && failed.empty()) {
      series.push_back(std::make_pair(t, base_name(prefix)));
      failed = write_pvd();
      if (!failed.empty()) series.pop_back();
    }
  }
  // a failed write stops every rank; rank 0 names its file, another rank's piece is named by it
  int stop = !failed.empty(), any = 0;
  MPI_Allreduce(&stop, &any, 1, MPI_INT, MPI_MAX, world);
  if (!any) return;
  if (stop && me != 0) error->one(FLERR, ("Dump ice/vtk: cannot write " + failed).c_str());
  error->all(FLERR, ("Dump ice/vtk: cannot write " +
                     (failed.empty() ? std::string("a piece of another rank (its message is above)") : failed)).c_str());
}

// Rank 0's breaks with their atoms where they are now: rank 0 sends the atoms' IDs, each rank
// fills in the ones it owns. An atom no rank owns (deleted) leaves the break where it was.
void DumpIceVTK::locate_breaks(std::vector<BreakNow> &now)
{
  int n = me == 0 ? 2 * (int) breaks.size() : 0;
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  if (n == 0) return;
  std::vector<int> tags(n);
  if (me == 0)
    for (size_t k = 0; k < breaks.size(); k++) {
      tags[2 * k] = breaks[k].tag_i;
      tags[2 * k + 1] = breaks[k].tag_j;
    }
  MPI_Bcast(&tags[0], n, MPI_INT, 0, world);
  std::vector<double> mine(5 * (size_t) n, 0.0), found(me == 0 ? 5 * (size_t) n : 0);
  for (int k = 0; k < n; k++) {
    const int m = atom->map(tags[k]);
    if (m < 0 || m >= atom->nlocal) continue;
    for (int c = 0; c < 3; c++) mine[5 * k + c] = atom->x[m][c];
    mine[5 * k + 3] = atom->radius[m];
    mine[5 * k + 4] = 1.0;
  }
  MPI_Reduce(&mine[0], me == 0 ? &found[0] : NULL, 5 * n, MPI_DOUBLE, MPI_SUM, 0, world);
  if (me != 0) return;
  now.resize(breaks.size());
  for (size_t k = 0; k < breaks.size(); k++) place_break(breaks[k], &found[10 * k], &found[10 * k + 5], now[k]);
}

// With pieces: this rank's breaks, their atoms where this rank sees them (owned or ghost).
void DumpIceVTK::locate_own_breaks(std::vector<BreakNow> &now)
{
  now.resize(breaks.size());
  for (size_t k = 0; k < breaks.size(); k++) {
    double f[2][5] = {{0.0}};
    const int tags[2] = {breaks[k].tag_i, breaks[k].tag_j};
    for (int a = 0; a < 2; a++) {
      const int m = atom->map(tags[a]);
      if (m < 0) continue;
      for (int c = 0; c < 3; c++) f[a][c] = atom->x[m][c];
      f[a][3] = atom->radius[m];
      f[a][4] = 1.0;
    }
    place_break(breaks[k], f[0], f[1], now[k]);
  }
}

// A break as it stands: its atoms at fi, fj ({x, y, z, radius, 1}; a last value other than 1: not
// found, the break stays where it was).
void DumpIceVTK::place_break(const IceBreakEvent &e, const double *fi, const double *fj, BreakNow &b)
{
  b.event = &e;
  double d[3], dbreak = 0.0;
  for (int c = 0; c < 3; c++) {
    const double db = e.xj[c] - e.xi[c];
    dbreak += db * db;
  }
  if (fi[4] != 1.0 || fj[4] != 1.0) {   // an atom is gone: where it broke
    for (int c = 0; c < 3; c++) {
      b.xi[c] = e.xi[c];
      b.xj[c] = e.xj[c];
      d[c] = e.xj[c] - e.xi[c];
    }
    b.ri = b.rj = 0.5 * std::sqrt(dbreak);
  } else {
    for (int c = 0; c < 3; c++) d[c] = fj[c] - fi[c];
    domain->minimum_image(d);
    for (int c = 0; c < 3; c++) {
      b.xi[c] = fi[c];
      b.xj[c] = fi[c] + d[c];
    }
    b.ri = fi[3];
    b.rj = fj[3];
  }
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double ci = IceBond::contact_offset(len, b.ri, b.rj);
  for (int c = 0; c < 3; c++) {
    b.n[c] = len > 0.0 ? d[c] / len : e.n[c];
    b.p[c] = b.xi[c] + ci * b.n[c];
  }
  b.opening = len - std::sqrt(dbreak);
}

// the intact bonds, lines between the atom centres (j: the image nearest i)
vtkSmartPointer<vtkPolyData> DumpIceVTK::bond_lines(const std::vector<IceBondValues> &all)
{
  const vtkIdType n = all.size();
  vtkSmartPointer<vtkPoints> pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(2 * n);
  vtkSmartPointer<vtkCellArray> lines = vtkSmartPointer<vtkCellArray>::New();
  vtkSmartPointer<vtkIntArray> id1 = array<vtkIntArray>("id1", 1, n), id2 = array<vtkIntArray>("id2", 1, n);
  const char *names[] = {"strain", "fn", "fs", "mb", "mt", "sigma", "tau", "strength_used"};
  vtkSmartPointer<vtkDoubleArray> arr[8];
  for (int k = 0; k < 8; k++) arr[k] = array<vtkDoubleArray>(names[k], 1, n);
  for (vtkIdType c = 0; c < n; c++) {
    const vtkIdType ids[2] = {2 * c, 2 * c + 1};
    lines->InsertNextCell(2, ids);
    const IceBondValues &b = all[c];
    pts->SetPoint(2 * c, b.xi);
    pts->SetPoint(2 * c + 1, b.xj);
    id1->SetValue(c, b.tag_i);
    id2->SetValue(c, b.tag_j);
    const double val[8] = {b.strain, b.fn, b.fs, b.mb, b.mt, b.sigma, b.tau, b.strength_used};
    for (int j = 0; j < 8; j++) arr[j]->SetValue(c, val[j]);
  }
  vtkSmartPointer<vtkPolyData> poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetLines(lines);
  poly->GetCellData()->AddArray(id1);
  poly->GetCellData()->AddArray(id2);
  for (int k = 0; k < 8; k++) poly->GetCellData()->AddArray(arr[k]);
  return poly;
}

// one vertex per break at the contact point of its atoms now
vtkSmartPointer<vtkPolyData> DumpIceVTK::break_points(const std::vector<BreakNow> &now)
{
  const vtkIdType n = now.size();
  vtkSmartPointer<vtkPoints> pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  vtkSmartPointer<vtkCellArray> verts = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType k = 0; k < n; k++) {
    pts->SetPoint(k, now[k].p);
    verts->InsertNextCell(1, &k);
  }
  vtkSmartPointer<vtkPolyData> poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  poly->SetVerts(verts);
  add_break_arrays(poly->GetPointData(), now);
  return poly;
}

// the crack face of each break: the bond's cross-section, radius R = min(r_i, r_j), normal to
// the axis through the contact point; a line in the x-y plane (quasi-2D), an octagon in 3D
vtkSmartPointer<vtkPolyData> DumpIceVTK::crack_faces(const std::vector<BreakNow> &now)
{
  const int corners = bond->quasi2d() ? 2 : 8;
  vtkSmartPointer<vtkPoints> pts = vtkSmartPointer<vtkPoints>::New();
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(corners * (vtkIdType) now.size());
  vtkSmartPointer<vtkCellArray> faces = vtkSmartPointer<vtkCellArray>::New();
  std::vector<vtkIdType> ids(corners);
  for (size_t k = 0; k < now.size(); k++) {
    const BreakNow &b = now[k];
    const double R = std::min(b.ri, b.rj), *n = b.n;
    // u, w: unit vectors normal to the axis (u in x-y)
    double u[3] = {-n[1], n[0], 0.0}, lu = std::sqrt(u[0] * u[0] + u[1] * u[1]);
    if (lu < 1e-6) { u[0] = 1.0; u[1] = 0.0; lu = 1.0; }
    for (int c = 0; c < 3; c++) u[c] /= lu;
    const double w[3] = {n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
    for (int q = 0; q < corners; q++) {
      const double a = 2.0 * M_PI * q / corners, cu = R * std::cos(a), cw = R * std::sin(a);
      ids[q] = corners * (vtkIdType) k + q;
      pts->SetPoint(ids[q], b.p[0] + cu * u[0] + cw * w[0], b.p[1] + cu * u[1] + cw * w[1], b.p[2] + cu * u[2] + cw * w[2]);
    }
    faces->InsertNextCell(corners, &ids[0]);
  }
  vtkSmartPointer<vtkPolyData> poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(pts);
  if (corners == 2) poly->SetLines(faces);
  else poly->SetPolys(faces);
  add_break_arrays(poly->GetCellData(), now);
  return poly;
}

// The frame's parts, prefix_PART.vtp (rank 0), or with pieces this rank's prefix_PART_RANK.vtp
// and on rank 0 the parts' indices prefix_PART.pvtp; "" when written, else "FILE: reason" of
// the first file that could not be
std::string DumpIceVTK::write_parts(vtkSmartPointer<vtkPolyData> *parts, const std::string &prefix)
{
  char piece[32] = ".vtp";
  if (pieces) snprintf(piece, sizeof(piece), "_%d.vtp", me);
  for (int k = 0; k < 4; k++) {
    const std::string part = prefix + "_" + PARTS[k];
    std::string failed = write_polydata(parts[k], part + piece);
    if (failed.empty() && pieces && me == 0) failed = put_file(part + ".pvtp", pvtp_text(parts[k], base_name(part), nprocs));
    if (!failed.empty()) return failed;
  }
  return "";
}

// name.pvd, through name.pvd.tmp: a failed write leaves the previous index
std::string DumpIceVTK::write_pvd()
{
  const std::string file = stem + ".pvd", tmp = file + ".tmp";
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  char line[1024];
  for (size_t k = 0; k < series.size(); k++)
    for (int part = 0; part < 4; part++) {
      snprintf(line, sizeof(line), "  <DataSet timestep=\"%.12g\" part=\"%d\" name=\"%s\" file=\"%s_%s.%s\"/>\n",
               series[k].first, part, PARTS[part], series[k].second.c_str(), PARTS[part], pieces ? "pvtp" : "vtp");
      text += line;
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
