#include "ctl/matlab_syntax.hpp"

#include <string>

#include "ctl/errors.hpp"
#include "ctl/polynomial.hpp"

namespace ctl {

namespace {

Eigen::VectorXd coefficients(Coefficients c) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(c.size()));
  Eigen::Index i = 0;
  for (double x : c) v(i++) = x;
  return v;
}

Eigen::MatrixXd matrix(Rows rows, const char* name) {
  const std::size_t n = rows.size() ? rows.begin()->size() : 0;
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(n));
  Eigen::Index i = 0;
  for (const auto& row : rows) {
    if (row.size() != n)
      throw DimensionError(std::string("ss: the rows of ") + name + " differ in length (" + std::to_string(n) + " and " +
                           std::to_string(row.size()) + ")");
    Eigen::Index j = 0;
    for (double x : row) M(i, j++) = x;
    ++i;
  }
  return M;
}

TransferFunction constant(double k, double Ts) { return tf(Eigen::VectorXd::Constant(1, k), Eigen::VectorXd::Ones(1), Ts); }

}  // namespace

TransferFunction tf(Coefficients num, Coefficients den) { return tf(coefficients(num), coefficients(den)); }
TransferFunction tf(Coefficients num, Coefficients den, double Ts) { return tf(coefficients(num), coefficients(den), Ts); }
TransferFunction tf(const Eigen::VectorXd& num, Coefficients den) { return tf(num, coefficients(den)); }
TransferFunction tf(Coefficients num, const Eigen::VectorXd& den) { return tf(coefficients(num), den); }
TransferFunction tf(double num, const Eigen::VectorXd& den) { return tf(Eigen::VectorXd::Constant(1, num), den); }
TransferFunction tf(double num, Coefficients den) { return tf(num, coefficients(den)); }
TransferFunction tf(double num, double den) { return tf(num, Eigen::VectorXd::Constant(1, den)); }
Eigen::VectorXcd roots(Coefficients p) { return roots(coefficients(p)); }
Eigen::VectorXd poly(std::initializer_list<std::complex<double>> r) {
  Eigen::VectorXcd v(static_cast<Eigen::Index>(r.size()));
  Eigen::Index i = 0;
  for (const std::complex<double>& z : r) v(i++) = z;
  return poly(v);
}
StateSpace ss(Rows A, Rows B, Rows C, Rows D) { return ss(matrix(A, "A"), matrix(B, "B"), matrix(C, "C"), matrix(D, "D")); }

TransferFunction tf_s() { return tf(Eigen::Vector2d(1, 0), Eigen::VectorXd::Ones(1)); }

TransferFunction operator+(const TransferFunction& G1, const TransferFunction& G2) { return parallel(G1, G2); }
TransferFunction operator-(const TransferFunction& G) { return tf(-G.num, G.den, G.Ts); }
TransferFunction operator-(const TransferFunction& G1, const TransferFunction& G2) { return parallel(G1, -G2); }
TransferFunction operator*(const TransferFunction& G1, const TransferFunction& G2) { return series(G1, G2); }
TransferFunction operator/(const TransferFunction& G1, const TransferFunction& G2) {
  if ((G2.num.array() == 0.0).all()) throw ValueError("operator/: the divisor G2 is the zero transfer function");
  return series(G1, tf(G2.den, G2.num, G2.Ts));
}
TransferFunction operator+(const TransferFunction& G, double k) { return G + constant(k, G.Ts); }
TransferFunction operator+(double k, const TransferFunction& G) { return constant(k, G.Ts) + G; }
TransferFunction operator-(const TransferFunction& G, double k) { return G - constant(k, G.Ts); }
TransferFunction operator-(double k, const TransferFunction& G) { return constant(k, G.Ts) - G; }
TransferFunction operator*(const TransferFunction& G, double k) { return G * constant(k, G.Ts); }
TransferFunction operator*(double k, const TransferFunction& G) { return constant(k, G.Ts) * G; }
TransferFunction operator/(const TransferFunction& G, double k) { return G / constant(k, G.Ts); }
TransferFunction operator/(double k, const TransferFunction& G) { return constant(k, G.Ts) / G; }

TransferFunction feedback(const TransferFunction& L) { return feedback(L, 1.0); }
TransferFunction feedback(const TransferFunction& G, double H, int sign) { return feedback(G, constant(H, G.Ts), sign); }

}  // namespace ctl
