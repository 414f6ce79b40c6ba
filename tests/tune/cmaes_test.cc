// CMA-ES finds the minimum of standard test functions, and is repeatable for a seed.
#include "core/tune/cmaes.h"

#include <gtest/gtest.h>

namespace lintel::tune {
namespace {

double Minimise(const std::function<double(const Eigen::VectorXd&)>& f, Eigen::VectorXd start,
                double sigma, int evaluations, unsigned seed, Eigen::VectorXd* at = nullptr) {
  Cmaes cma(start, sigma, seed);
  double best = f(start);
  for (int n = 0; n < evaluations;) {
    const auto points = cma.Ask();
    std::vector<double> values;
    for (const auto& x : points) {
      values.push_back(f(x));
      if (values.back() < best) {
        best = values.back();
        if (at) *at = x;
      }
    }
    n += static_cast<int>(points.size());
    cma.Tell(points, values);
  }
  return best;
}

TEST(Cmaes, ShiftedEllipsoid) {
  const Eigen::VectorXd target = Eigen::VectorXd::LinSpaced(8, -1, 2);
  auto f = [&](const Eigen::VectorXd& x) {
    double s = 0;
    for (int i = 0; i < x.size(); ++i) s += std::pow(10.0, i / 2.0) * std::pow(x[i] - target[i], 2);
    return s;
  };
  Eigen::VectorXd at;
  EXPECT_LT(Minimise(f, Eigen::VectorXd::Zero(8), 0.5, 4000, 3, &at), 1e-8);
  EXPECT_LT((at - target).norm(), 1e-3);
}

TEST(Cmaes, Rosenbrock) {
  auto f = [](const Eigen::VectorXd& x) {
    double s = 0;
    for (int i = 0; i + 1 < x.size(); ++i)
      s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
    return s;
  };
  EXPECT_LT(Minimise(f, Eigen::VectorXd::Zero(5), 0.3, 8000, 1), 1e-6);
}

TEST(Cmaes, SameSeedSameSearch) {
  Cmaes a(Eigen::VectorXd::Zero(4), 0.3, 42), b(Eigen::VectorXd::Zero(4), 0.3, 42),
      c(Eigen::VectorXd::Zero(4), 0.3, 43);
  const auto pa = a.Ask(), pb = b.Ask(), pc = c.Ask();
  ASSERT_EQ(pa.size(), 8u);  // 4 + floor(3 ln 4)
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i], pb[i]);
  EXPECT_NE(pa[0], pc[0]);
}

}  // namespace
}  // namespace lintel::tune
