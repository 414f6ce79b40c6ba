// CMA-ES (Hansen's covariance matrix adaptation evolution strategy) in its standard form,
// minimising a function of n variables through ask / tell. Compact, after Hansen's
// purecma.py; Debian ships no C++ CMA-ES library. Deterministic for a given seed.
#pragma once

#include <Eigen/Dense>
#include <random>
#include <vector>

namespace lintel::tune {

class Cmaes {
 public:
  // Starts at `mean` with step size `sigma` (in the units of the variables). `lambda` <= 0
  // takes the default population size 4 + 3 ln n.
  Cmaes(const Eigen::VectorXd& mean, double sigma, unsigned seed, int lambda = 0);

  // A new population of `lambda()` points.
  std::vector<Eigen::VectorXd> Ask();
  // Their values (lower is better), in the order Ask returned them.
  void Tell(const std::vector<Eigen::VectorXd>& points, const std::vector<double>& values);

  int lambda() const { return lambda_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  double sigma() const { return sigma_; }
  int generation() const { return generation_; }

 private:
  void UpdateEigen();

  int n_, lambda_, mu_;
  Eigen::VectorXd weights_;
  double mueff_, cc_, cs_, c1_, cmu_, damps_, chi_n_;
  Eigen::VectorXd mean_, pc_, ps_;
  Eigen::MatrixXd C_, B_;
  Eigen::VectorXd D_;  // square roots of C's eigenvalues
  double sigma_;
  int generation_ = 0;
  std::mt19937 rng_;
};

}  // namespace lintel::tune
