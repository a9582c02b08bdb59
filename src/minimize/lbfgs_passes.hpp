#pragma once
// The vector passes of erythro's L-BFGS iteration (lbfgs.cpp; issue 17): the two-loop recursion,
// the correction pair, the line search's trial point and directional derivative, each one fused
// pass over the vectors (size n, flat positions or gradients: um or pN).
//
// A vector of at most kSingleBlock entries (N <= 2730 particles in 3D) is one block, longer ones
// are cut into blocks of kBlock consecutive entries. Every dot product is summed block by block,
// the blocks' sums added in block order; inside a block in Eigen 3.4's order for a vectorised sum
// on SSE2 (two packets of two doubles, packet sums, then the tail), so a vector of one block gives
// exactly the bits of Eigen's dot(), which LBFGS++'s solver used before
// (tests/minimize/lbfgs_passes_test.cpp). Longer vectors share their blocks among the run's
// threads (core/parallel.hpp): the result depends on n, never on the number of threads. The
// passes are compiled for SSE2 and AVX2 (core/isa_clones.hpp), the same bits either way.
// Allocates nothing after construction.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace erythro::detail {

class LbfgsPasses {
 public:
  static constexpr std::ptrdiff_t kSingleBlock = 8192;
  // Blocks of longer vectors: 12 at N = 7682, 46 at 30722. (Blocks of 8192, 3 at 7682, share
  // badly between 2 threads: the T3.3 rest at 7682 took 0.920 against 0.857 s; docs/performance.md.)
  static constexpr std::ptrdiff_t kBlock = 2048;

  explicit LbfgsPasses(std::ptrdiff_t n);
  std::ptrdiff_t size() const { return n_; }

  // out = a u; returns w . out.
  double scale_dot(double* out, double a, const double* u, const double* w);
  // out = out - a u; returns w . out.
  double sub_dot(double* out, double a, const double* u, const double* w);
  // out = (out - a u) / theta; returns w . out.
  double sub_div_dot(double* out, double a, const double* u, double theta, const double* w);
  // out = out + a u; returns w . out.
  double add_dot(double* out, double a, const double* u, const double* w);
  // s = x1 - x0, y = g1 - g0; returns (s . y, y . y, g1 . g1).
  std::array<double, 3> correction(double* s, double* y, const double* x1, const double* x0, const double* g1,
                                   const double* g0);
  // d = -g; returns (d . d, g . d).
  std::array<double, 2> negate(double* d, const double* g);
  // a . b
  double dot(const double* a, const double* b);
  // x = x0 + t d
  void step(double* x, const double* x0, double t, const double* d);
  // dst = src
  void copy(double* dst, const double* src);

  // One pass's operands (the kinds above).
  enum class Kind { ScaleDot, SubDot, SubDivDot, AddDot, Correction, Negate, Dot, Step, Copy };
  struct Args {
    double* out = nullptr;
    double* out2 = nullptr;
    const double* u = nullptr;
    const double* v = nullptr;
    const double* w = nullptr;
    const double* z = nullptr;
    double a = 0.0;
    double b = 0.0;
  };

 private:
  std::array<double, 3> run(Kind kind, const Args& args);

  std::ptrdiff_t n_ = 0;
  std::ptrdiff_t block_ = kBlock;  // entries per block
  int blocks_ = 0;
  std::vector<std::array<double, 3>> partial_;  // per block (scratch)
};

// L-BFGS's history of correction pairs (LBFGS++'s BFGSMat without its L-BFGS-B parts): m pairs
// (s, y) of n entries each, the newest replacing the oldest.
class LbfgsHistory {
 public:
  LbfgsHistory(std::ptrdiff_t n, int m);
  void clear();  // no pairs, theta 1
  // Stores the pair s = x1 - x0, y = g1 - g0 (BFGSMat::add_correction); returns g1 . g1.
  double add(LbfgsPasses& passes, const double* x1, const double* x0, const double* g1, const double* g0);
  // drt = -H g by the two-loop recursion (BFGSMat::apply_Hv with a = -1); returns g . drt. At
  // least one pair must be stored.
  double direction(LbfgsPasses& passes, double* drt, const double* g);
  int pairs() const { return ncorr_; }
  std::ptrdiff_t size() const { return n_; }
  int memory() const { return m_; }

 private:
  double* s(int j) { return s_.data() + static_cast<std::ptrdiff_t>(j) * n_; }
  double* y(int j) { return y_.data() + static_cast<std::ptrdiff_t>(j) * n_; }
  std::ptrdiff_t n_;
  int m_;
  Eigen::MatrixXd s_, y_;  // n x m, pair j in column j
  std::vector<double> ys_, alpha_;
  int ncorr_ = 0, ptr_ = 0;
  double theta_ = 1.0;
};

}  // namespace erythro::detail
