/* LIGGGHTS-ICE: the keyword/value checks that the package's styles share, so that every style
   words them the same way: "Illegal <command> command: keyword 'K' needs a value",
   "Illegal <command> command: unknown keyword 'K' (allowed: ...)", and numbers that must be
   finite doubles or ints (the engine's force->numeric takes 1e400 as inf, inumeric wraps
   3000000000). */

#ifndef LMP_ICE_ARGS_H
#define LMP_ICE_ARGS_H

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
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

// The argument `name` of the command as a finite double, or stop saying what it got.
inline double ice_number(Error *error, const char *command, const char *name, const char *str)
{
  char *end = NULL;
  errno = 0;
  const double v = std::strtod(str, &end);
  const bool whole = end != str && (*end == '\0' || (end[0] == '\r' && end[1] == '\0'));
  if (!whole || !std::isfinite(v) || (errno == ERANGE && std::fabs(v) > 1.0)) {
    const std::string msg = std::string("Illegal ") + command + " command: '" + name + "' must be a finite number (got '" +
                            str + "')";
    error->all(FLERR, msg.c_str());
  }
  return v;
}

// The argument `name` of the command as an int, or stop saying what it got.
inline int ice_integer(Error *error, const char *command, const char *name, const char *str)
{
  char *end = NULL;
  errno = 0;
  const long long v = std::strtoll(str, &end, 10);
  const bool whole = end != str && (*end == '\0' || (end[0] == '\r' && end[1] == '\0'));
  if (!whole || errno == ERANGE || v < INT_MIN || v > INT_MAX) {
    const std::string msg = std::string("Illegal ") + command + " command: '" + name + "' must be an integer within " +
                            "+-2147483647 (got '" + str + "')";
    error->all(FLERR, msg.c_str());
  }
  return int(v);
}

}  // namespace LAMMPS_NS

#endif
