// LIGGGHTS-ICE: ice-wave, the wave transmitted into sea ice from an incident wave (seed Sec. IV).
//   ice-wave --period S --thickness M --depth M [--youngs PA] [--poisson NU] [--rho-ice KG_M3]
//            [--rho-water KG_M3] [--amplitude M] [--modes N] [--json]
// prints the open-water and ice-covered wavenumbers k1, k2 (src/ice_wave_dispersion.h), the
// reflection and transmission coefficients R, T of the surface displacement at the free edge of
// a semi-infinite plate (Fox & Squire's matched eigenfunctions, src/ice_wave_transmission.h),
// the transmitted amplitude A2 = |T| A1, and the energy balance |R|^2 + (flux ratio)|T|^2 - 1.
// Defaults: the seed's ice (E = 6 GPa, nu = 0.3, rho_i = 922.5, rho_w = 1025), A1 = 1 m,
// 400 evanescent modes. Inputs outside the model stop with exit status 2, a solution that fails
// its checks (roots, linear system, energy) with exit status 1; nothing is printed then.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include "ice_wave_transmission.h"

namespace {

// Tolerances of the checks on a solution: Newton steps left at the roots, backward error of the
// matching system, and the energy balance (below 4e-6 with the default modes at the seed's cases).
const double ROOT_TOL = 1e-10, SOLVE_TOL = 1e-10, ENERGY_TOL = 1e-3;

int usage(const std::string &msg)
{
  if (!msg.empty()) fprintf(stderr, "ice-wave: %s\n", msg.c_str());
  fprintf(stderr, "usage: ice-wave --period S --thickness M --depth M [--youngs PA] [--poisson NU]\n"
                  "                [--rho-ice KG_M3] [--rho-water KG_M3] [--amplitude M] [--modes N] [--json]\n");
  return msg.empty() ? 0 : 2;
}

int failure(const std::string &msg)
{
  fprintf(stderr, "ice-wave: %s\n", msg.c_str());
  return 1;
}

std::string num(double x)
{
  char b[32];
  snprintf(b, sizeof b, "%.4g", x);
  return b;
}

// The ranges the solver is tested over (tests/test_ice_wave_tool.py, docs/tools/ice_wave.md): past
// them double precision overflows or the long-wave and thin-plate limits are reached to rounding.
struct Range {
  const char *option, *unit;
  double lo, hi;
};
const Range RANGES[] = {{"--period", "s", 0.0, 1e12},
                        {"--thickness", "m", 1e-12, HUGE_VAL},
                        {"--youngs", "Pa", 1e-30, 1e15},
                        {"--rho-water", "kg/m^3", 1.0, 1e5}};

std::string range_text(const Range &r)
{
  if (r.lo == 0.0) return "at most " + num(r.hi) + " " + r.unit;
  if (r.hi == HUGE_VAL) return "at least " + num(r.lo) + " " + r.unit;
  return "in " + num(r.lo) + ".." + num(r.hi) + " " + r.unit;
}

// The limits of the model and of the tested ranges, as a message naming the argument, or "" when
// the inputs are within them.
std::string outside_model(const std::map<std::string, double> &v, const IceWave::Sea &s)
{
  for (const Range &r : RANGES)
    if (v.at(r.option) < r.lo || v.at(r.option) > r.hi)
      return std::string("option '") + r.option + "' must be " + range_text(r);
  if (s.nu >= 0.5) return "option '--poisson' needs a number below 0.5";
  if (!(s.rho_w > s.rho_i))
    return "--rho-water must exceed --rho-ice (" + num(s.rho_i) + " kg/m^3): the ice must float";
  if (!(s.h < s.H))
    return "--thickness must be below --depth (" + num(s.H) + " m): the plate and its draft "
           "rho_i h / rho_w must fit in the water";
  if (!(s.net_restoring() > 0.0))
    return "--period must exceed 2 pi sqrt(rho_i h / (rho_w g)) = " +
           num(2.0 * M_PI * std::sqrt(s.rho_i * s.h / (s.rho_w * IceWave::GRAVITY))) +
           " s for this ice: the plate's inertia rho_i h omega^2 must stay below the buoyancy rho_w g";
  return "";
}

// What a solution (for an incident amplitude A1) fails of its checks, or "" when it passes them all.
std::string failed_check(const IceWave::Scattering &r, double A1)
{
  const double values[] = {2.0 * M_PI / r.k1, 2.0 * M_PI / r.k2, std::abs(r.R), std::arg(r.R), std::abs(r.T) * A1,
                           std::arg(r.T), r.flux_ratio, r.energy_residual, r.solve_residual, r.root_error};
  for (double x : values)
    if (!std::isfinite(x)) return "the solution is not finite: these inputs are beyond what double precision resolves";
  if (r.root_error > ROOT_TOL)
    return "a root of the dispersion relations did not converge (relative error " + num(r.root_error) + ")";
  if (r.solve_residual > SOLVE_TOL)
    return "the matching system was not solved accurately (backward error " + num(r.solve_residual) + ")";
  if (!(std::fabs(r.energy_residual) <= ENERGY_TOL))
    return "the energy balance is off by " + num(r.energy_residual) + " (tolerance " + num(ENERGY_TOL) +
           "): not converged, raise --modes";
  return "";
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
    if (a == "--help" || a == "-h") return usage("");
    if (a == "--json") { json = true; continue; }
    if (a != "--period" && a != "--thickness" && a != "--depth" && !v.count(a))
      return usage("unknown option '" + a + "'");
    if (i + 1 >= argc) return usage("option '" + a + "' needs a value");
    char *end;
    errno = 0;
    const double x = strtod(argv[++i], &end);
    if (*end || end == argv[i] || errno == ERANGE || !std::isfinite(x) || !(x > 0.0))
      return usage("option '" + a + "' needs a positive number within the range of double precision");
    v[a] = x;
  }
  for (const char *need : {"--period", "--thickness", "--depth"})
    if (!v.count(need)) return usage(std::string(need) + " is required");
  if (!(v["--modes"] <= 5000.0) || v["--modes"] != std::floor(v["--modes"]))
    return usage("option '--modes' needs a whole number in 1..5000");
  const int modes = static_cast<int>(v["--modes"]);

  IceWave::Sea s;
  s.omega = 2.0 * M_PI / v["--period"];
  s.H = v["--depth"];
  s.h = v["--thickness"];
  s.E = v["--youngs"];
  s.nu = v["--poisson"];
  s.rho_i = v["--rho-ice"];
  s.rho_w = v["--rho-water"];
  const std::string outside = outside_model(v, s);
  if (!outside.empty()) return usage(outside);

  const IceWave::Scattering r = IceWave::scatter(s, modes);
  const std::string failed = failed_check(r, v["--amplitude"]);
  if (!failed.empty()) return failure(failed);
  double d;
  const double r1 = IceWave::open_water(s, r.k1, d) / (s.omega * s.omega);
  const double r2 = IceWave::ice_covered(s, r.k2, d) / (s.rho_w * s.omega * s.omega);
  const double A2 = std::abs(r.T) * v["--amplitude"];
  if (json)
    printf("{\"omega\": %.17g, \"k1\": %.17g, \"k2\": %.17g, \"L2\": %.17g, \"R_abs\": %.17g, "
           "\"R_arg\": %.17g, \"T_abs\": %.17g, \"T_arg\": %.17g, \"A1\": %.17g, \"A2\": %.17g, "
           "\"flux_ratio\": %.17g, \"energy_residual\": %.3g, \"modes\": %d, \"k1_residual\": %.3g, "
           "\"k2_residual\": %.3g, \"root_error\": %.3g, \"solve_residual\": %.3g, \"matched_depth\": %.17g}\n",
           s.omega, r.k1, r.k2, 2.0 * M_PI / r.k2, std::abs(r.R), std::arg(r.R), std::abs(r.T),
           std::arg(r.T), v["--amplitude"], A2, r.flux_ratio, r.energy_residual, modes, r1, r2,
           r.root_error, r.solve_residual, r.depth);
  else
    printf("omega = %.10g 1/s\nk1 = %.10g 1/m (open water, wavelength %.6g m; residual %.2g)\n"
           "k2 = %.10g 1/m (under the ice, wavelength %.6g m; residual %.2g)\n"
           "|R| = %.6f, arg R = %.6f rad\n|T| = %.6f, arg T = %.6f rad\n"
           "A2 = %.6g m for A1 = %.6g m\n"
           "energy: |R|^2 + %.6f |T|^2 - 1 = %.2e (%d evanescent modes over %.6g m of water)\n"
           "checks: roots to %.1e, matching system to %.1e\n",
           s.omega, r.k1, 2.0 * M_PI / r.k1, r1, r.k2, 2.0 * M_PI / r.k2, r2, std::abs(r.R),
           std::arg(r.R), std::abs(r.T), std::arg(r.T), A2, v["--amplitude"], r.flux_ratio,
           r.energy_residual, modes, r.depth, r.root_error, r.solve_residual);
  return 0;
}
