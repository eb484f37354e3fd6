// Unit tests of the water under the floe's columns (src/ice_water_columns.h): the added-mass
// operator against the dense matrix of its definition (a sum over modes, no FFT), the implicit
// solve against a dense Cholesky solve (Eigen), the energies against their closed forms on a
// single mode, a mass-spring column system's free oscillation against omega^2 = G/(M + K_n), and
// the ranks' messages (src/ice_water_exchange.h) against the sums over all ranks done densely.
#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>
#include "ice_water_columns.h"
#include "ice_water_exchange.h"

using namespace IceWater;

namespace {

const Water SEA = {100.0, 1025.0, 9.81};
const double LENGTH = 104.7, AREA = 0.5 * 0.1;   // 0.5 m columns of a 0.1 m thick layer

// K_n = rho_w S / (k tanh kH), k = 2 pi n / L; 0 for the mean
double added_mass(int n)
{
  if (n == 0) return 0.0;
  const double k = 2.0 * M_PI * n / LENGTH;
  return SEA.density * AREA / (k * std::tanh(k * SEA.depth));
}

// the circulant matrix of the operator: K_cd = 1/N sum_m K_|m| cos(2 pi m (c - d) / N)
Eigen::MatrixXd dense_added_mass(int N)
{
  Eigen::MatrixXd K(N, N);
  for (int c = 0; c < N; c++)
    for (int d = 0; d < N; d++) {
      double s = 0.0;
      for (int m = 0; m < N; m++) s += added_mass(m <= N / 2 ? m : N - m) * std::cos(2.0 * M_PI * m * (c - d) / N);
      K(c, d) = s / N;
    }
  return K;
}

std::vector<double> random_vector(int N, double lo, double hi, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> v(N);
  for (double &x : v) x = u(gen);
  return v;
}

}  // namespace

TEST(WaterColumns, AddedMassMatchesItsDenseMatrix)
{
  for (int N : {16, 33, 210}) {   // even, odd, not a power of two
    Columns cols(N, LENGTH, AREA, SEA);
    const std::vector<double> v = random_vector(N, -1.0, 1.0, N);
    std::vector<double> out(N);
    cols.apply_added_mass(v.data(), out.data());
    const Eigen::VectorXd ref = dense_added_mass(N) * Eigen::Map<const Eigen::VectorXd>(v.data(), N);
    for (int c = 0; c < N; c++) EXPECT_NEAR(out[c], ref(c), 1e-12 * ref.cwiseAbs().maxCoeff()) << N << " " << c;
  }
}

TEST(WaterColumns, SolveMatchesDenseCholesky)
{
  for (int N : {64, 45}) {   // even and odd counts (the spectrum has a Nyquist mode or not)
    Columns cols(N, LENGTH, AREA, SEA);
    const std::vector<double> mass = random_vector(N, 20.0, 40.0, 7);   // masses that differ by up to 2x
    cols.set_masses(mass);
    const std::vector<double> rhs = random_vector(N, -1e3, 1e3, 8);
    std::vector<double> a(N, 0.0);
    const int it = cols.solve(rhs, a, 1e-13, 200);
    ASSERT_GT(it, 0) << N;
    Eigen::MatrixXd A = dense_added_mass(N);
    for (int c = 0; c < N; c++) A(c, c) += mass[c];
    const Eigen::VectorXd ref = A.llt().solve(Eigen::Map<const Eigen::VectorXd>(rhs.data(), N));
    for (int c = 0; c < N; c++) EXPECT_NEAR(a[c], ref(c), 1e-11 * ref.cwiseAbs().maxCoeff()) << N;
    // started from the answer, no iteration is needed; equal masses: the preconditioner is exact
    EXPECT_EQ(cols.solve(rhs, a, 1e-10, 200), 0) << N;
    std::vector<double> c(N, 0.0);
    EXPECT_EQ(cols.solve(rhs, c, 1e-13, 2), -1) << N;   // unequal masses: not in 2 iterations
    cols.set_masses(std::vector<double>(N, 30.0));
    std::vector<double> b(N, 0.0);
    EXPECT_LE(cols.solve(rhs, b, 1e-13, 200), 1) << N;
    // no force: a = 0 from any start (not 0/0 in the first step of the iteration)
    std::vector<double> z = random_vector(N, -1.0, 1.0, 9);
    EXPECT_EQ(cols.solve(std::vector<double>(N, 0.0), z, 1e-13, 200), 0) << N;
    for (int c = 0; c < N; c++) EXPECT_EQ(z[c], 0.0) << N;
  }
}

TEST(WaterColumns, EnergiesOfOneMode)
{
  const int N = 128, n = 3;
  Columns cols(N, LENGTH, AREA, SEA);
  std::vector<double> w(N);
  for (int c = 0; c < N; c++) w[c] = 0.2 * std::cos(2.0 * M_PI * n * (c + 0.5) / N + 0.4);
  // sum of cos^2 over the columns is N/2
  EXPECT_NEAR(cols.potential(w), 0.5 * SEA.density * SEA.gravity * AREA * 0.04 * N / 2, 1e-9);
  EXPECT_NEAR(cols.kinetic(w), 0.5 * added_mass(n) * 0.04 * N / 2, 1e-9 * added_mass(n));
  std::vector<double> flat(N, 0.3);   // the mean has no added mass
  EXPECT_NEAR(cols.kinetic(flat), 0.0, 1e-9);
}

// Columns of mass M on springs G under the water, mode n: omega^2 = G / (M + K_n), by
// velocity Verlet with the implicit solve, over 20 periods
TEST(WaterColumns, ColumnModeOscillatesAtItsFrequency)
{
  const int N = 32, n = 2;
  const double M = 25.0;
  Columns cols(N, LENGTH, AREA, SEA);
  cols.set_masses(std::vector<double>(N, M));
  const double G = cols.stiffness(), omega = std::sqrt(G / (M + added_mass(n)));
  const double period = 2.0 * M_PI / omega, dt = period / 2000.0;
  std::vector<double> W(N), V(N, 0.0), a(N, 0.0), rhs(N);
  for (int c = 0; c < N; c++) W[c] = 0.01 * std::cos(2.0 * M_PI * n * c / N);
  auto accel = [&]() {
    for (int c = 0; c < N; c++) rhs[c] = -G * W[c];
    ASSERT_GE(cols.solve(rhs, a, 1e-13, 200), 0);
  };
  accel();
  const double E0 = cols.potential(W);
  const int steps = 20 * 2000;
  std::vector<double> crossings;   // downward zero crossings of column 0, interpolated
  for (int s = 0; s < steps; s++) {
    const double before = W[0];
    for (int c = 0; c < N; c++) V[c] += 0.5 * dt * a[c];
    for (int c = 0; c < N; c++) W[c] += dt * V[c];
    accel();
    for (int c = 0; c < N; c++) V[c] += 0.5 * dt * a[c];
    if (before > 0.0 && W[0] <= 0.0) crossings.push_back((s + before / (before - W[0])) * dt);
  }
  ASSERT_EQ(crossings.size(), 20u);
  // the period from 19 cycles, to the Verlet phase error (omega dt)^2 / 24 = 4e-7
  EXPECT_NEAR((crossings.back() - crossings.front()) / 19.0 / period, 1.0, 2e-6);
  double kin = 0.0;
  for (int c = 0; c < N; c++) kin += 0.5 * M * V[c] * V[c];
  EXPECT_NEAR(kin + cols.kinetic(V) + cols.potential(W), E0, 1e-5 * E0);
}

TEST(WaterColumns, RefusesBadInput)
{
  EXPECT_THROW(Columns(1, LENGTH, AREA, SEA), std::invalid_argument);
  EXPECT_THROW(Columns(8, -1.0, AREA, SEA), std::invalid_argument);
  const Water dry = {0.0, 1025.0, 9.81};
  EXPECT_THROW(Columns(8, LENGTH, AREA, dry), std::invalid_argument);
  Columns cols(8, LENGTH, AREA, SEA);
  std::vector<double> mass(8, 1.0);
  mass[3] = 0.0;
  EXPECT_THROW(cols.set_masses(mass), std::invalid_argument);
}

// the slack spring: nothing within +-gap, then linear; the force -stretch is minus the energy's
// derivative (central differences) on both sides and at the gap's edges, where both are continuous
TEST(WaterColumns, SlackSpringIsTheDerivativeOfItsEnergy)
{
  const double gap = 0.1, h = 1e-6;
  for (double delta : {-2.0, -0.3, -0.1 - 2e-6, -0.05, 0.0, 0.07, 0.1 + 2e-6, 0.35, 3.0}) {
    const double derivative = (slack_energy(delta + h, gap) - slack_energy(delta - h, gap)) / (2.0 * h);
    EXPECT_NEAR(slack_stretch(delta, gap), derivative, 1e-8) << delta;
  }
  EXPECT_EQ(slack_stretch(0.0999, gap), 0.0);
  EXPECT_EQ(slack_stretch(-0.0999, gap), 0.0);
  EXPECT_DOUBLE_EQ(slack_stretch(0.35, gap), 0.25);
  EXPECT_DOUBLE_EQ(slack_stretch(-0.35, gap), -0.25);
  EXPECT_DOUBLE_EQ(slack_energy(-0.35, gap), 0.03125);
  EXPECT_DOUBLE_EQ(slack_stretch(0.35, 0.0), 0.35);   // no slack: the plain spring
  EXPECT_NEAR(slack_stretch(0.1 + 1e-12, gap), 0.0, 2e-12);   // continuous at the edge
}

namespace {

// the Exchange of rank `me` from what every rank holds of each column (holds[r n + c]), as
// fix ice/water gathers it: per rank its (column, bits) pairs
Exchange plan(const std::vector<int> &holds, int ranks, int n, int me)
{
  std::vector<int> pairs(ranks, 0), entries;
  for (int r = 0; r < ranks; r++)
    for (int c = 0; c < n; c++)
      if (holds[r * n + c]) {
        pairs[r]++;
        entries.insert(entries.end(), {c, holds[r * n + c]});
      }
  return Exchange(pairs, entries, n, me);
}

// P ranks in one process, holding columns as given: their parts of F, sum m u and the reactions
// random; the messages put together as MPI_Allgatherv would. Every rank must hold exactly the
// columns it has atoms of, and end with the right-hand side F - G W + R of every column, and F,
// sum m u and the group's reaction of each column it holds, as the sums over all ranks (rank
// order, from 0: to the bit); on one or two ranks these are the sums an all-reduce gives, to the
// bit. Returns how many columns were held by more than one rank.
int check_exchange(const std::vector<int> &holds, int ranks, int n, std::mt19937 &gen)
{
  const double G = 3.0;
  std::uniform_real_distribution<double> value(-1.0, 1.0), chance(0.0, 1.0);
  std::vector<std::vector<double>> F(ranks, std::vector<double>(n, 0.0)), mu = F, group = F, rider = F;
  for (int r = 0; r < ranks; r++)
    for (int c = 0; c < n; c++) {
      if (holds[r * n + c] & CARRIED) F[r][c] = value(gen), mu[r][c] = value(gen), group[r][c] = value(gen);
      if (holds[r * n + c] & RIDING) rider[r][c] = value(gen);
    }
  std::vector<double> mass(n);
  for (double &m : mass) m = 1.0 + chance(gen);
  // the dense reference: every part of every rank added in rank order
  std::vector<double> Fs(n, 0.0), mus(n, 0.0), groups(n, 0.0), riders(n, 0.0), rhs(n);
  for (int r = 0; r < ranks; r++)
    for (int c = 0; c < n; c++) {
      Fs[c] += F[r][c];
      mus[c] += mu[r][c];
      groups[c] += group[r][c];
      riders[c] += rider[r][c];
    }
  for (int c = 0; c < n; c++) rhs[c] = (Fs[c] - G * (mus[c] / mass[c])) + riders[c];
  std::vector<Exchange> plans;
  for (int me = 0; me < ranks; me++) plans.push_back(plan(holds, ranks, n, me));
  int shared = 0;
  for (int c = 0; c < n; c++) {
    int holders = 0;
    for (int r = 0; r < ranks; r++) holders += holds[r * n + c] != 0;
    shared += holders > 1;
  }
  for (int me = 0; me < ranks; me++) {   // the columns it has atoms of, carried or riding
    std::vector<int> mine;
    for (int c = 0; c < n; c++)
      if (holds[me * n + c]) mine.push_back(c);
    EXPECT_EQ(plans[me].held(), mine) << ranks << " ranks, rank " << me;
  }
  std::vector<double> all, send;
  for (int me = 0; me < ranks; me++) {   // message 1
    plans[me].pack1(F[me].data(), mu[me].data(), send);
    EXPECT_EQ(int(send.size()), plans[0].count1()[me]);
    all.insert(all.end(), send.begin(), send.end());
  }
  EXPECT_EQ(int(all.size()), plans[0].total1());
  std::vector<std::vector<double>> own(ranks, std::vector<double>(n, 0.0));
  for (int me = 0; me < ranks; me++) {
    plans[me].unpack1(all.data(), F[me].data(), mu[me].data());
    for (int c : plans[me].held()) {
      EXPECT_EQ(F[me][c], Fs[c]);
      EXPECT_EQ(mu[me][c], mus[c]);
      own[me][c] = F[me][c] - G * (mu[me][c] / mass[c]);
    }
  }
  all.clear();
  for (int me = 0; me < ranks; me++) {   // message 2
    plans[me].pack2(own[me].data(), rider[me].data(), group[me].data(), send);
    EXPECT_EQ(int(send.size()), plans[0].count2()[me]);
    all.insert(all.end(), send.begin(), send.end());
  }
  EXPECT_EQ(int(all.size()), plans[0].total2());
  for (int me = 0; me < ranks; me++) {
    std::vector<double> got(n, NAN), work(n);
    plans[me].unpack2(all.data(), got.data(), group[me].data(), work.data());
    for (int c = 0; c < n; c++) EXPECT_EQ(got[c], rhs[c]) << ranks << " ranks, rank " << me << ", column " << c;
    for (int c : plans[me].held()) EXPECT_EQ(group[me][c], groups[c]);
  }
  return shared;
}

}  // namespace

// random layouts: every column carried by the rank whose subdomain it lies in, some also by
// others (an edge's or a drifted piece's atoms), riders here and there
TEST(WaterColumns, RanksExchangeWhatTheirColumnsNeed)
{
  const int n = 40;
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> chance(0.0, 1.0);
  for (int ranks : {1, 2, 3, 5}) {
    std::vector<int> holds(ranks * n, 0);
    for (int c = 0; c < n; c++) {
      holds[(c * ranks / n) * n + c] |= CARRIED;
      for (int r = 0; r < ranks; r++) {
        if (chance(gen) < 0.15) holds[r * n + c] |= CARRIED;
        if (chance(gen) < 0.2) holds[r * n + c] |= RIDING;
      }
    }
    const int shared = check_exchange(holds, ranks, n, gen);
    EXPECT_TRUE(ranks == 1 ? shared == 0 : shared > 0) << ranks << " ranks";
    EXPECT_THROW(plan(std::vector<int>(ranks * n, RIDING), ranks, n, 0), std::invalid_argument);
  }
}

// more ranks than columns, a rank that holds nothing, a column held through riders only by one
// rank and carried by another; the gathered lists checked for range and order
TEST(WaterColumns, RanksExchangeAtTheEdges)
{
  std::mt19937 gen(11);
  // 5 ranks, 3 columns: rank 3 has a rider in column 1 only, rank 4 nothing
  const std::vector<int> holds = {CARRIED, 0, 0,   0, CARRIED, 0,   0, CARRIED, CARRIED | RIDING,
                                  0, RIDING, 0,   0, 0, 0};
  EXPECT_EQ(check_exchange(holds, 5, 3, gen), 1);
  EXPECT_EQ(plan(holds, 5, 3, 4).held(), std::vector<int>());
  EXPECT_EQ(plan(holds, 5, 3, 4).count2()[4], 0);
  EXPECT_EQ(plan(holds, 5, 3, 1).count2()[1], 2);   // it owns column 1 (the lowest rank carrying it), shared
  EXPECT_THROW(Exchange({1}, {3, CARRIED}, 3, 0), std::invalid_argument);   // column out of range
  EXPECT_THROW(Exchange({2}, {1, CARRIED, 0, CARRIED}, 2, 0), std::invalid_argument);   // out of order
  EXPECT_THROW(Exchange({2}, {0, CARRIED}, 2, 0), std::invalid_argument);   // too few entries
  EXPECT_THROW(Exchange({1}, {0, 0}, 1, 0), std::invalid_argument);   // no bits
  EXPECT_THROW(Exchange({1}, {0, CARRIED}, 1, 1), std::invalid_argument);   // not a rank
}
