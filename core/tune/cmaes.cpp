// CMA-ES update equations (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016).
#include "core/tune/cmaes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lintel::tune {

Cmaes::Cmaes(const Eigen::VectorXd& mean, double sigma, unsigned seed, int lambda)
    : n_(static_cast<int>(mean.size())), mean_(mean), sigma_(sigma), rng_(seed) {
  const double n = n_;
  lambda_ = lambda > 0 ? lambda : 4 + static_cast<int>(std::floor(3 * std::log(n)));
  mu_ = lambda_ / 2;
  weights_.resize(mu_);
  for (int i = 0; i < mu_; ++i) weights_[i] = std::log(mu_ + 0.5) - std::log(i + 1.0);
  weights_ /= weights_.sum();
  mueff_ = 1.0 / weights_.squaredNorm();
  cc_ = (4 + mueff_ / n) / (n + 4 + 2 * mueff_ / n);
  cs_ = (mueff_ + 2) / (n + mueff_ + 5);
  c1_ = 2 / ((n + 1.3) * (n + 1.3) + mueff_);
  cmu_ = std::min(1 - c1_, 2 * (mueff_ - 2 + 1 / mueff_) / ((n + 2) * (n + 2) + mueff_));
  damps_ = 1 + 2 * std::max(0.0, std::sqrt((mueff_ - 1) / (n + 1)) - 1) + cs_;
  chi_n_ = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
  pc_ = Eigen::VectorXd::Zero(n_);
  ps_ = Eigen::VectorXd::Zero(n_);
  C_ = Eigen::MatrixXd::Identity(n_, n_);
  B_ = Eigen::MatrixXd::Identity(n_, n_);
  D_ = Eigen::VectorXd::Ones(n_);
}

std::vector<Eigen::VectorXd> Cmaes::Ask() {
  std::normal_distribution<double> normal;
  std::vector<Eigen::VectorXd> points;
  for (int k = 0; k < lambda_; ++k) {
    Eigen::VectorXd z(n_);
    for (int i = 0; i < n_; ++i) z[i] = normal(rng_);
    points.push_back(mean_ + sigma_ * (B_ * D_.cwiseProduct(z)));
  }
  return points;
}

void Cmaes::Tell(const std::vector<Eigen::VectorXd>& points, const std::vector<double>& values) {
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  const Eigen::VectorXd old = mean_;
  mean_ = Eigen::VectorXd::Zero(n_);
  for (int i = 0; i < mu_; ++i) mean_ += weights_[i] * points[order[i]];
  const Eigen::VectorXd y = (mean_ - old) / sigma_;
  // C^(-1/2) y through the eigen decomposition.
  const Eigen::VectorXd c_inv_sqrt_y = B_ * (B_.transpose() * y).cwiseQuotient(D_);
  ps_ = (1 - cs_) * ps_ + std::sqrt(cs_ * (2 - cs_) * mueff_) * c_inv_sqrt_y;
  ++generation_;
  const double ps_norm = ps_.norm() / std::sqrt(1 - std::pow(1 - cs_, 2.0 * generation_));
  const bool hsig = ps_norm / chi_n_ < 1.4 + 2.0 / (n_ + 1);
  pc_ = (1 - cc_) * pc_ + (hsig ? std::sqrt(cc_ * (2 - cc_) * mueff_) : 0.0) * y;
  Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(n_, n_);
  for (int i = 0; i < mu_; ++i) {
    const Eigen::VectorXd yi = (points[order[i]] - old) / sigma_;
    rank_mu += weights_[i] * yi * yi.transpose();
  }
  const double c1a = c1_ * (1 - (hsig ? 0.0 : cc_ * (2 - cc_)));
  C_ = (1 - c1a - cmu_) * C_ + c1_ * pc_ * pc_.transpose() + cmu_ * rank_mu;
  sigma_ *= std::exp(std::min(1.0, (cs_ / damps_) * (ps_.norm() / chi_n_ - 1)));
  UpdateEigen();
}

void Cmaes::UpdateEigen() {
  C_ = (C_ + C_.transpose()) / 2;  // keep it symmetric against rounding
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(C_);
  B_ = eigen.eigenvectors();
  D_ = eigen.eigenvalues().cwiseMax(1e-20).cwiseSqrt();
}

}  // namespace lintel::tune
