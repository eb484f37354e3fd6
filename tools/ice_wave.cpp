// LIGGGHTS-ICE: ice-wave, the open-water and ice-covered wavenumbers of a wave of given period.
//   ice-wave --period S --thickness M --depth M [--youngs PA] [--poisson NU] [--rho-ice KG_M3]
//            [--rho-water KG_M3] [--json]
// prints k1 (open water) and k2 (under the ice) with the residuals of their dispersion
// relations (src/ice_wave_dispersion.h). Defaults: the seed's ice (E = 6 GPa, nu = 0.3,
// rho_i = 922.5, rho_w = 1025). The reflection and transmission coefficients (Fox & Squire)
// are not computed yet.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include "ice_wave_dispersion.h"

namespace {

int usage(const char *msg)
{
  if (msg) fprintf(stderr, "ice-wave: %s\n", msg);
  fprintf(stderr, "usage: ice-wave --period S --thickness M --depth M [--youngs PA] [--poisson NU]\n"
                  "                [--rho-ice KG_M3] [--rho-water KG_M3] [--json]\n");
  return msg ? 2 : 0;
}

}  // namespace

int main(int argc, char **argv)
{
  std::map<std::string, double> v;
  v["--youngs"] = 6.0e9;
  v["--poisson"] = 0.3;
  v["--rho-ice"] = 922.5;
  v["--rho-water"] = 1025.0;
  bool json = false;
  for (int i = 1; i < argc; i++) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage(NULL);
    if (a == "--json") { json = true; continue; }
    if (a != "--period" && a != "--thickness" && a != "--depth" && !v.count(a))
      return usage(("unknown option '" + a + "'").c_str());
    if (i + 1 >= argc) return usage(("option '" + a + "' needs a value").c_str());
    char *end;
    const double x = strtod(argv[++i], &end);
    if (*end || !(x > 0.0) || (a == "--poisson" && x >= 0.5))
      return usage(("option '" + a + "' needs a positive number" + (a == "--poisson" ? " below 0.5" : "")).c_str());
    v[a] = x;
  }
  for (const char *need : {"--period", "--thickness", "--depth"})
    if (!v.count(need)) return usage((std::string(need) + " is required").c_str());

  IceWave::Sea s;
  s.omega = 2.0 * M_PI / v["--period"];
  s.H = v["--depth"];
  s.h = v["--thickness"];
  s.E = v["--youngs"];
  s.nu = v["--poisson"];
  s.rho_i = v["--rho-ice"];
  s.rho_w = v["--rho-water"];
  double d;
  if (IceWave::ice_covered(s, 0.0, d) >= 0.0) {
    fprintf(stderr, "ice-wave: the ice is too heavy for this frequency (rho_i h omega^2 >= rho_w g): no propagating wave\n");
    return 1;
  }
  const double k1 = IceWave::k_open(s), k2 = IceWave::k_ice(s);
  const double r1 = IceWave::open_water(s, k1, d) / (s.omega * s.omega);
  const double r2 = IceWave::ice_covered(s, k2, d) / (s.rho_w * s.omega * s.omega);
  if (json)
    printf("{\"omega\": %.17g, \"k1\": %.17g, \"k2\": %.17g, \"L2\": %.17g, \"k1_residual\": %.3g, "
           "\"k2_residual\": %.3g}\n", s.omega, k1, k2, 2.0 * M_PI / k2, r1, r2);
  else
    printf("omega = %.10g 1/s\nk1 = %.10g 1/m (open water, wavelength %.6g m; residual %.2g)\n"
           "k2 = %.10g 1/m (under the ice, wavelength %.6g m; residual %.2g)\n",
           s.omega, k1, 2.0 * M_PI / k1, r1, k2, 2.0 * M_PI / k2, r2);
  return 0;
}
