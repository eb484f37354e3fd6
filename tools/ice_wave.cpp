// LIGGGHTS-ICE: ice-wave, the wave transmitted into sea ice from an incident wave (seed Sec. IV).
//   ice-wave --period S --thickness M --depth M [--youngs PA] [--poisson NU] [--rho-ice KG_M3]
//            [--rho-water KG_M3] [--amplitude M] [--modes N] [--json]
// prints the open-water and ice-covered wavenumbers k1, k2 (src/ice_wave_dispersion.h), the
// reflection and transmission coefficients R, T of the surface displacement at the free edge of
// a semi-infinite plate (Fox & Squire's matched eigenfunctions, src/ice_wave_transmission.h),
// the transmitted amplitude A2 = |T| A1, and the energy balance |R|^2 + (flux ratio)|T|^2 - 1.
// Defaults: the seed's ice (E = 6 GPa, nu = 0.3, rho_i = 922.5, rho_w = 1025), A1 = 1 m,
// 400 evanescent modes.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include "ice_wave_transmission.h"

namespace {

int usage(const char *msg)
{
  if (msg) fprintf(stderr, "ice-wave: %s\n", msg);
  fprintf(stderr, "usage: ice-wave --period S --thickness M --depth M [--youngs PA] [--poisson NU]\n"
                  "                [--rho-ice KG_M3] [--rho-water KG_M3] [--amplitude M] [--modes N] [--json]\n");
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
  v["--amplitude"] = 1.0;
  v["--modes"] = 400;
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
  const int modes = static_cast<int>(v["--modes"]);
  if (modes < 1 || modes > 5000) return usage("option '--modes' needs a whole number in 1..5000");
  const IceWave::Scattering r = IceWave::scatter(s, modes);
  const double r1 = IceWave::open_water(s, r.k1, d) / (s.omega * s.omega);
  const double r2 = IceWave::ice_covered(s, r.k2, d) / (s.rho_w * s.omega * s.omega);
  const double A2 = std::abs(r.T) * v["--amplitude"];
  if (json)
    printf("{\"omega\": %.17g, \"k1\": %.17g, \"k2\": %.17g, \"L2\": %.17g, \"R_abs\": %.17g, "
           "\"R_arg\": %.17g, \"T_abs\": %.17g, \"T_arg\": %.17g, \"A1\": %.17g, \"A2\": %.17g, "
           "\"flux_ratio\": %.17g, \"energy_residual\": %.3g, \"modes\": %d, \"k1_residual\": %.3g, "
           "\"k2_residual\": %.3g}\n",
           s.omega, r.k1, r.k2, 2.0 * M_PI / r.k2, std::abs(r.R), std::arg(r.R), std::abs(r.T),
           std::arg(r.T), v["--amplitude"], A2, r.flux_ratio, r.energy_residual, modes, r1, r2);
  else
    printf("omega = %.10g 1/s\nk1 = %.10g 1/m (open water, wavelength %.6g m; residual %.2g)\n"
           "k2 = %.10g 1/m (under the ice, wavelength %.6g m; residual %.2g)\n"
           "|R| = %.6f, arg R = %.6f rad\n|T| = %.6f, arg T = %.6f rad\n"
           "A2 = %.6g m for A1 = %.6g m\n"
           "energy: |R|^2 + %.6f |T|^2 - 1 = %.2e (%d evanescent modes)\n",
           s.omega, r.k1, 2.0 * M_PI / r.k1, r1, r.k2, 2.0 * M_PI / r.k2, r2, std::abs(r.R),
           std::arg(r.R), std::abs(r.T), std::arg(r.T), A2, v["--amplitude"], r.flux_ratio,
           r.energy_residual, modes);
  return 0;
}
