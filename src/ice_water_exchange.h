/* LIGGGHTS-ICE: which of fix ice/water's column sums the ranks send each other each step, and
   how they are added up (docs/styles/fix_ice_water.md, "Ranks"). Free of the engine and of MPI,
   so that it can be tested alone (tests/unit/test_ice_water_columns.cpp): the fix passes the
   counts and offsets given here to MPI_Allgatherv.

   Every rank solves the whole column system, so it needs each column's right-hand side
   F_c - G W_c + R_c; but W_c, F_c and the group's springs' reaction only of the columns it holds
   atoms of. A column whose atoms all lie on one rank (all but those at a subdomain's edge and
   those of a piece that drifted over it) needs no exchange of its sums. So, with a column
   "shared" when two or more ranks hold atoms of it, and its "owner" the lowest rank that holds
   atoms of the fix's group in it:
     message 1: per shared column, each rank that carries atoms of it sends its F and sum m u;
     message 2: per column its owner sends F - G W; per column with riders, each rank holding
                them sends their springs' reaction; per shared column, each rank carrying atoms
                of it sends the group's springs' reaction.
   Message 1 is two values per shared column a rank carries; message 2 one per column it owns
   (n / P of them on P ranks), has riders in or shares: small enough to go at once (MPI's eager
   limit) where the all-reduces of 2 n values used before are not. The ranks learn the layout
   from each other's lists of (column, Holds) after each neighbor build: of order n values in
   all, not ranks x n. The parts
   are added in rank order, the same on every rank, from zero: with one or two ranks every sum is
   the one an all-reduce gives, to the bit. */

#ifndef LMP_ICE_WATER_EXCHANGE_H
#define LMP_ICE_WATER_EXCHANGE_H

#include <stdexcept>
#include <vector>

namespace IceWater {

enum Holds { CARRIED = 1, RIDING = 2 };   // what a rank holds of a column: the group's atoms, riders

class Exchange {
 public:
  // pairs[r]: rank r's columns with what it holds of each, (column, Holds bits) in increasing
  // column order, bits != 0 (the columns it holds no atom of are left out), flat: 2 pairs[r]
  // values of `entries` for each rank in turn; n columns; `me` this rank. Every column must be
  // carried by some rank (its mass > 0). Memory: of order n + the ranks' entries, not ranks x n.
  Exchange(const std::vector<int> &pairs, const std::vector<int> &entries, int n, int me) :
    ranks_(pairs.size()), n_(n), me_(me), shared_of_(ranks_), owned_of_(ranks_), riding_of_(ranks_),
    count1_(ranks_), disp1_(ranks_), count2_(ranks_), disp2_(ranks_)
  {
    if (me < 0 || me >= ranks_) throw std::invalid_argument("me: not a rank");
    std::vector<int> holders(n, 0), owner(n, -1);
    size_t e = 0;
    for (int r = 0; r < ranks_; e += 2 * pairs[r], r++) {
      if (pairs[r] < 0 || e + 2 * pairs[r] > entries.size()) throw std::invalid_argument("entries: too few");
      for (int j = 0; j < pairs[r]; j++) {
        const int c = entries[e + 2 * j], bits = entries[e + 2 * j + 1];
        if (c < 0 || c >= n || bits <= 0 || bits > (CARRIED | RIDING) || (j && c <= entries[e + 2 * j - 2]))
          throw std::invalid_argument("entries: a column out of range or order, or no bits");
        holders[c]++;
        if (owner[c] < 0 && (bits & CARRIED)) owner[c] = r;
      }
    }
    if (e != entries.size()) throw std::invalid_argument("entries: too many");
    for (int c = 0; c < n; c++) {
      if (owner[c] < 0) throw std::invalid_argument("a column that no rank carries");
      owned_of_[owner[c]].push_back(c);
    }
    e = 0;
    for (int r = 0; r < ranks_; e += 2 * pairs[r], r++)
      for (int j = 0; j < pairs[r]; j++) {
        const int c = entries[e + 2 * j], bits = entries[e + 2 * j + 1];
        if (bits & RIDING) riding_of_[r].push_back(c);
        if (holders[c] > 1 && (bits & CARRIED)) shared_of_[r].push_back(c);
        if (r == me) held_.push_back(c);
      }
    for (int r = 0, d1 = 0, d2 = 0; r < ranks_; r++) {
      count1_[r] = 2 * shared_of_[r].size();
      count2_[r] = owned_of_[r].size() + riding_of_[r].size() + shared_of_[r].size();
      disp1_[r] = d1;
      disp2_[r] = d2;
      d1 += count1_[r];
      d2 += count2_[r];
    }
  }

  const std::vector<int> &held() const { return held_; }   // the columns this rank holds atoms of
  const std::vector<int> &count1() const { return count1_; }   // per rank, values in message 1
  const std::vector<int> &disp1() const { return disp1_; }
  const std::vector<int> &count2() const { return count2_; }   // and in message 2
  const std::vector<int> &disp2() const { return disp2_; }
  int total1() const { return disp1_[ranks_ - 1] + count1_[ranks_ - 1]; }
  int total2() const { return disp2_[ranks_ - 1] + count2_[ranks_ - 1]; }

  // message 1 from this rank's F and sum m u per column (force[c], moment[c]); then, from all
  // ranks' (recv, rank order), the sums F and sum m u of every column this rank holds
  void pack1(const double *force, const double *moment, std::vector<double> &send) const
  {
    send.clear();
    for (int c : shared_of_[me_]) {
      send.push_back(force[c]);
      send.push_back(moment[c]);
    }
  }
  void unpack1(const double *recv, double *force, double *moment) const
  {
    for (int r = 0; r < ranks_; r++)
      for (int c : shared_of_[r]) force[c] = moment[c] = 0.0;
    for (int r = 0; r < ranks_; r++) {
      const double *v = recv + disp1_[r];
      for (int c : shared_of_[r]) {
        force[c] += *v++;
        moment[c] += *v++;
      }
    }
  }

  // message 2 from this rank's F - G W (of the columns it owns) and its riders' and group's
  // springs' reactions per column; then the right-hand side F - G W + R of every column and the
  // group's reaction summed over the ranks in every column this rank holds (its own elsewhere)
  void pack2(const double *own_rhs, const double *riders, const double *group, std::vector<double> &send) const
  {
    send.clear();
    for (int c : owned_of_[me_]) send.push_back(own_rhs[c]);
    for (int c : riding_of_[me_]) send.push_back(riders[c]);
    for (int c : shared_of_[me_]) send.push_back(group[c]);
  }
  // rider: n values of work space
  void unpack2(const double *recv, double *rhs, double *group, double *rider) const
  {
    for (int c = 0; c < n_; c++) rider[c] = 0.0;
    for (int r = 0; r < ranks_; r++)
      for (int c : shared_of_[r]) group[c] = 0.0;
    for (int r = 0; r < ranks_; r++) {
      const double *v = recv + disp2_[r];
      for (int c : owned_of_[r]) rhs[c] = *v++;
      for (int c : riding_of_[r]) rider[c] += *v++;
      for (int c : shared_of_[r]) group[c] += *v++;
    }
    for (int c = 0; c < n_; c++) rhs[c] += rider[c];
  }

 private:
  int ranks_, n_, me_;
  std::vector<int> held_;                        // this rank's columns
  // per rank: the shared columns it carries atoms of, the columns it owns, those it has riders in
  std::vector<std::vector<int>> shared_of_, owned_of_, riding_of_;
  std::vector<int> count1_, disp1_, count2_, disp2_;
};

}  // namespace IceWater

#endif
