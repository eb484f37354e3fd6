/* LIGGGHTS-ICE: the keyword/value checks that the package's styles share, so that every style
   words them the same way: "Illegal <command> command: keyword 'K' needs a value" and
   "Illegal <command> command: unknown keyword 'K' (allowed: ...)". */

#ifndef LMP_ICE_ARGS_H
#define LMP_ICE_ARGS_H

#include <string>
#include "error.h"

namespace LAMMPS_NS {

// Stop unless the keyword arg[iarg] is followed by a value.
inline void ice_need_value(Error *error, const char *command, int iarg, int narg, char **arg)
{
  if (iarg + 1 < narg) return;
  const std::string msg = std::string("Illegal ") + command + " command: keyword '" + arg[iarg] + "' needs a value";
  error->all(FLERR, msg.c_str());
}

// Stop on a keyword the command does not know, naming the ones it does.
inline void ice_unknown_keyword(Error *error, const char *command, const char *key, const char *allowed)
{
  const std::string msg = std::string("Illegal ") + command + " command: unknown keyword '" + key +
                          "' (allowed: " + allowed + ")";
  error->all(FLERR, msg.c_str());
}

}  // namespace LAMMPS_NS

#endif
