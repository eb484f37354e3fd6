/* LIGGGHTS-ICE: fix ice/breaks (see fix_ice_breaks.h).

   fix ID group ice/breaks file NAME
   appends one line per broken bond, in the step it breaks (or in the setup of the run or
   minimization where it broke), sorted by step and atom IDs:
   step time id1 id2 x y z nx ny nz mode sigma tau   (mode 1 tensile, 2 shear).
   The file is flushed after each step's lines; a failed write stops the run
   ("Fix ice/breaks: cannot write FILE: <reason>"). A step in which no bond broke anywhere (the
   bonds' global count of breaks, the same on every rank, unchanged) costs no message. */

#include "fix_ice_breaks.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>
#include "bond_ice.h"
#include "comm.h"
#include "error.h"
#include "fix_ice_bond_history.h"
#include "force.h"
#include "ice_gather.h"
#include "io_check.h"   // the engine's checked writes (patches/0005)

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
bool earlier(const IceBreakEvent &a, const IceBreakEvent &b)
{
  if (a.step != b.step) return a.step < b.step;
  if (a.tag_i != b.tag_i) return a.tag_i < b.tag_i;
  return a.tag_j < b.tag_j;
}
}  // namespace

FixIceBreaks::FixIceBreaks(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg), fp(NULL), bond(NULL), cursor(0), counted(0)
{
  if (narg != 5 || strcmp(arg[3], "file") != 0)
    error->all(FLERR, "Illegal fix ice/breaks command: expected 'fix ID group ice/breaks file NAME'");
  name = arg[4];
  int err = 0;
  if (comm->me == 0) {
    fp = fopen(arg[4], "w");
    if (!fp) {
      std::string msg = std::string("Fix ice/breaks: cannot open file '") + arg[4] + "'";
      error->one(FLERR, msg.c_str());
    }
    fprintf(fp, "# bond breaks: step time id1 id2 x y z nx ny nz mode(1 tensile, 2 shear) sigma tau\n");
    err = IOCheck::flush_error(fp);
  }
  IOCheck::stop_if_failed(error, world, err, "Fix ice/breaks", name);
}

FixIceBreaks::~FixIceBreaks()
{
  if (fp) fclose(fp);
}

int FixIceBreaks::setmask()
{
  return END_OF_STEP | MIN_POST_FORCE;
}

void FixIceBreaks::init()
{
  bond = force->bond ? dynamic_cast<BondIce *>(force->bond) : NULL;
  if (!bond) error->all(FLERR, "Fix ice/breaks requires bond_style ice");
  bond->request_event_log();
  cursor = bond->event_log().size();
  counted = bond->history()->broken;
}

// the breaks of a run's (or a minimization's) setup, e.g. of a 'run 0', which has no steps
void FixIceBreaks::setup(int)
{
  write_new();
}

void FixIceBreaks::min_setup(int)
{
  write_new();
}

void FixIceBreaks::min_post_force(int)
{
  write_new();
}

void FixIceBreaks::end_of_step()
{
  write_new();
}

void FixIceBreaks::write_new()
{
  // every break of a step is in its rank's log and in the global count by the step's end
  const bigint broken = bond->history()->broken;
  if (broken == counted) return;
  counted = broken;
  const std::vector<IceBreakEvent> &log = bond->event_log();
  std::vector<IceBreakEvent> all;
  ice_gather_to_root(world, log, cursor, all);
  cursor = log.size();
  int err = 0;
  if (comm->me == 0) {
    std::sort(all.begin(), all.end(), earlier);
    for (size_t k = 0; k < all.size(); k++) {
      const IceBreakEvent &e = all[k];
      fprintf(fp, BIGINT_FORMAT " %.10g %d %d %.10g %.10g %.10g %.8g %.8g %.8g %d %.8g %.8g\n", e.step,
              e.time, e.tag_i, e.tag_j, e.x[0], e.x[1], e.x[2], e.n[0], e.n[1], e.n[2], e.mode, e.sigma, e.tau);
    }
    err = IOCheck::flush_error(fp);
  }
  IOCheck::stop_if_failed(error, world, err, "Fix ice/breaks", name);
}
