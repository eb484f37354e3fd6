/* LIGGGHTS-ICE: the package's global restart sections, with a length and a checksum.

   A fix's global restart data (what Fix::write_restart writes after the engine's int size) is
     char magic[8] "ICERST1", int32 n (number of values), int32 0, uint64 checksum, double value[n]
   the checksum being the 64-bit FNV-1a hash of the magic, n, the 0 and the values. Reading
   checks the magic, n against the values the fix expects and the checksum, and stops naming
   the fix when one does not match (data of the layouts before this one have no magic: they are
   refused). Used by fix ice/bond/history and fix wave/ice, as is the per-atom reader
   ice_restart_peratom. */

#ifndef LMP_ICE_RESTART_SECTION_H
#define LMP_ICE_RESTART_SECTION_H

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>
#include "error.h"

namespace LAMMPS_NS {

namespace IceRestartSection {

static const char MAGIC[8] = {'I', 'C', 'E', 'R', 'S', 'T', '1', '\0'};
static const size_t HEADER_BYTES = 24;   // magic, n, 0, checksum

inline uint64_t fnv1a(const void *data, size_t n, uint64_t h = 14695981039346656037ULL)
{
  const unsigned char *p = static_cast<const unsigned char *>(data);
  for (size_t i = 0; i < n; i++) {
    h ^= p[i];
    h *= 1099511628211ULL;
  }
  return h;
}

// the section's bytes (the checksum over all of them but its own 8)
inline std::vector<char> pack(const double *values, int n)
{
  std::vector<char> bytes(HEADER_BYTES + n * sizeof(double), 0);
  const int32_t count = n, zero = 0;
  memcpy(&bytes[0], MAGIC, 8);
  memcpy(&bytes[8], &count, 4);
  memcpy(&bytes[12], &zero, 4);
  if (n > 0) memcpy(&bytes[HEADER_BYTES], values, n * sizeof(double));
  uint64_t h = fnv1a(&bytes[0], 16);
  h = fnv1a(&bytes[HEADER_BYTES], n * sizeof(double), h);
  memcpy(&bytes[16], &h, 8);
  return bytes;
}

}  // namespace IceRestartSection

// Fix::write_restart on proc 0: the engine's int size, then the section
inline void ice_restart_write(FILE *fp, const double *values, int n)
{
  const std::vector<char> bytes = IceRestartSection::pack(values, n);
  const int size = bytes.size();
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(&bytes[0], 1, bytes.size(), fp);
}

// Fix::restart on every proc: the n values of the section in buf, or a stop naming the fix
// (what: e.g. "Fix ice/bond/history", id: the fix's ID)
inline const double *ice_restart_read(const char *buf, int n, const char *what, const char *id,
                                      Error *error)
{
  using namespace IceRestartSection;
  const std::string who = std::string(what) + " (ID " + id + "): ";
  if (memcmp(buf, MAGIC, 8) != 0)
    error->all(FLERR, (who + "the restart file holds its data in a layout without length and "
                       "checksum (written by LIGGGHTS-ICE before restart checksums), or damaged; "
                       "it cannot be read: write the restart file again with this version").c_str());
  int32_t count, zero;
  uint64_t stored;
  memcpy(&count, buf + 8, 4);
  memcpy(&zero, buf + 12, 4);
  memcpy(&stored, buf + 16, 8);
  if (count != n || zero != 0) {
    char str[128];
    snprintf(str, sizeof(str), "its restart data hold %d values, this version reads %d: "
             "the data are corrupt or from another version", int(count), n);
    error->all(FLERR, (who + str).c_str());
  }
  uint64_t h = fnv1a(buf, 16);
  h = fnv1a(buf + HEADER_BYTES, n * sizeof(double), h);
  if (h != stored)
    error->all(FLERR, (who + "its restart data are corrupt (their checksum does not match)").c_str());
  return reinterpret_cast<const double *>(buf + HEADER_BYTES);
}

// Fix::unpack_restart: the n per-atom values of atom i that the fix nth in the engine's list
// wrote (Fix::pack_restart's count n + 1 first), or a stop with what_else when the count is
// another
inline const double *ice_restart_peratom(double **extra, int i, int nth, int n, Error *error,
                                         const char *what_else)
{
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra[i][m]);
  if (static_cast<int>(extra[i][m]) != n + 1) error->one(FLERR, what_else);
  return &extra[i][m + 1];
}

}  // namespace LAMMPS_NS

#endif
