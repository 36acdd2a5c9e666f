// The graded tests of 演習7 (controllability, observability, raw and minimal transfer functions and
// their poles): one TEST per item, named ex07.itemK_what, with its points and a hint for the
// student (GRADE). Each runs the program on the lecture's data and on seeded random variants
// (grade::check_variants: an answer typed in from the lecture fails) and compares with references
// computed here by ctl from the data it generated — never with numbers of the program under test,
// nor with numbers written into this file (the lecture's data is data).
#include <Eigen/Dense>
#include <ctl/ctl.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "exercise_inputs.hpp"
#include "grader.hpp"
#include "shared.hpp"

using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using grade::json;

namespace {

json ex07_lecture() { return ctl_test::lecture_input("ex07"); }

// Random variants: A = T J T⁻¹ with modes λ₁, λ₂ (real) and σ ± jω; b₁ reaches every mode, b₂
// misses one (a real mode or the pair), c₁ sees every mode, c₂ misses another one — so the
// answers are a mix of full and deficient ranks and of cancelled and kept modes.
json ex07_random(std::mt19937_64& g) {
  for (;;) {
    const double l1 = grade::uniform(g, -3.0, -0.3), l2 = grade::uniform(g, 0.2, 1.5), s = grade::uniform(g, -1.0, 0.5),
                 w = grade::uniform(g, 0.8, 2.0);
    const MatrixXd J = grade::real_modes({l1, l2}, s, w);
    const MatrixXd T = grade::random_matrix(g, 4, 4, -1.0, 1.0) + 1.5 * MatrixXd::Identity(4, 4);
    if (ctl::cond(T) > 10.0) continue;
    const MatrixXd Ti = T.inverse();
    VectorXd b1 = grade::random_matrix(g, 4, 1, 0.5, 1.5).col(0), b2 = grade::random_matrix(g, 4, 1, 0.5, 1.5).col(0);
    VectorXd c1 = grade::random_matrix(g, 4, 1, 0.5, 1.5).col(0), c2 = grade::random_matrix(g, 4, 1, 0.5, 1.5).col(0);
    const int hide_b = grade::uniform_int(g, 0, 2), hide_c = grade::uniform_int(g, 0, 2);
    // 0: λ₁, 1: λ₂, 2: the pair
    auto hide = [](VectorXd& v, int which) {
      if (which == 2) v(2) = v(3) = 0.0;
      else v(which) = 0.0;
    };
    hide(b2, hide_b);
    hide(c2, (hide_b + 1 + hide_c % 2) % 3);  // another mode than b₂'s
    const MatrixXd A = T * J * Ti;
    return {{"A", grade::to_json(A)},
            {"bs", json::array({grade::to_json(VectorXd(T * b1)), grade::to_json(VectorXd(T * b2))})},
            {"cs", json::array({grade::to_json(VectorXd(Ti.transpose() * c1)), grade::to_json(VectorXd(Ti.transpose() * c2))})}};
  }
}

struct Ex07Data {
  MatrixXd A;
  std::vector<MatrixXd> bs, cs;
};
Ex07Data ex07_data(const json& d) {
  Ex07Data p{grade::matrix(d["A"], "A"), {}, {}};
  for (const json& b : d["bs"]) p.bs.push_back(grade::vector(b, "b"));
  for (const json& c : d["cs"]) p.cs.push_back(grade::vector(c, "c").transpose());
  return p;
}

// An orthonormal basis of the range of M: its left singular vectors for the singular values
// above 1e-10·scale (scale: the size of the unreduced matrix M comes from, so that rounding left
// in a reduced block is not mistaken for a direction).
MatrixXd ex07_range(const MatrixXd& M, double scale) {
  return ctl::orth(M, 1e-10 * std::max(scale, 1e-300));
}

// The A of the controllable and observable part of (A, b, c) (Kalman decomposition by the SVD:
// the controllable subspace range ctrb, then the part of it seen from c); 0 x 0 when G = 0.
MatrixXd ex07_minimal_A(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  const MatrixXd C = ctl::ctrb(A, b), Vc = ex07_range(C, C.norm());
  if (Vc.cols() == 0) return MatrixXd(0, 0);
  const MatrixXd Ac = Vc.transpose() * A * Vc, cc = c * Vc;
  const MatrixXd Vo = ex07_range(ctl::obsv(Ac, cc).transpose(), ctl::obsv(A, c).norm());
  return Vo.transpose() * Ac * Vo;
}

// The dimension of the controllable and observable part: the rank of the Hankel matrix obsv·ctrb,
// with a threshold relative to ‖obsv‖·‖ctrb‖ (the rounding of the product is of that size, far
// above eps·σ₁ of the product when obsv or ctrb is ill-conditioned).
int ex07_order(const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  const MatrixXd O = ctl::obsv(A, c), C = ctl::ctrb(A, b);
  return ctl::rank(O * C, 1e-10 * O.norm() * C.norm());
}

// A transfer function {num, den} of the answer against c(sI - A)⁻¹b.
bool same_tf_values(const std::string& what, const json& tf, const MatrixXd& A, const MatrixXd& b, const MatrixXd& c) {
  return grade::same_values(what, grade::tf_of(tf, what), [&](std::complex<double> s) { return grade::ss_value(A, b, c, 0.0, s); });
}

// The degree of a polynomial once leading coefficients at rounding level (|p_k| <= 1e-9·max|p|) are dropped.
Eigen::Index effective_degree(const VectorXd& p) {
  const double big = p.cwiseAbs().maxCoeff();
  Eigen::Index k = 0;
  while (k < p.size() - 1 && std::abs(p(k)) <= 1e-9 * big) ++k;
  return p.size() - 1 - k;
}

// The ranks accepted for a controllability/observability matrix M of the random variants, whose
// modes are exactly hidden or well visible: the rank at 1e-10·‖M‖, or more when the extra singular
// values are at rounding level (below 1e-12·σ₁: rank() with an eps-sized default tolerance, as
// MATLAB's rank, may count those).
bool ex07_rank_ok(const std::string& what, const json& got, const MatrixXd& M) {
  const VectorXd sv = ctl::singular_values(M);
  const int want = ctl::rank(M, 1e-10 * M.norm());
  const double r = grade::number(got);
  for (int k = want; k <= static_cast<int>(sv.size()); ++k) {
    if (k > want && !(sv(k - 1) <= 1e-12 * sv(0))) break;
    if (r == k) return true;
  }
  return grade::close(what, r, want, 0.0, 0.0);
}

// 演習7-1 (controllability: (A, b) for each b of bs) and 7-2 (observability: (c, A) for each c of
// cs): one answer {matrix, rank, <verdict>} per pair, checked against the matrix and its rank; the verdict
// must be true exactly when the rank is n. False (after grade::wrong) at the first wrong answer.
bool ex07_check_ranks(const grade::Variant& v, const json& answer, bool controllability) {
  const Ex07Data d = ex07_data(v.data);
  const std::vector<MatrixXd>& vectors = controllability ? d.bs : d.cs;
  const std::string matrix_name = controllability ? "controllability matrix" : "observability matrix";
  const std::string verdict_key = controllability ? "controllable" : "observable";
  const Eigen::Index n = d.A.rows();
  const json& pairs = grade::get(answer, "pairs");
  if (!grade::is_list(pairs, vectors.size(), v.label + ": expected one answer per " + (controllability ? "b" : "c")))
    return false;
  for (std::size_t k = 0; k < vectors.size(); ++k) {
    const std::string number = std::to_string(k + 1);
    const std::string what = v.label + ", " + (controllability ? "(A, b" + number + ")" : "(c" + number + ", A)");
    const MatrixXd M = controllability ? ctl::ctrb(d.A, vectors[k]) : ctl::obsv(d.A, vectors[k]);
    if (!grade::close(what + ": the " + matrix_name, grade::matrix(grade::get(pairs[k], "matrix"), "matrix"), M, 1e-9, 1e-12))
      return false;
    if (!ex07_rank_ok(what + ": rank of the " + matrix_name, grade::get(pairs[k], "rank"), M)) return false;
    const int rank = static_cast<int>(grade::number(grade::get(pairs[k], "rank")));
    const json& verdict = grade::get(pairs[k], verdict_key);
    if (!verdict.is_boolean() || verdict.get<bool>() != (rank == n)) {
      grade::wrong(what + ": " + verdict_key + " must be " + std::string(rank == n ? "true" : "false"));
      return false;
    }
  }
  return true;
}

TEST(ex07, item1_controllability) {
  GRADE(2, "演習7-1: for each b of bs, the controllability matrix [b, Ab, ..., A^(n-1)b], its rank and whether (A, b) "
           "is controllable (rank n). Reread 7-1 (7-5); ctl::ctrb and ctl::rank, or ctl::controllable_rank.");
  grade::check_variants("1", ex07_lecture(), ex07_random,
                        [](const grade::Variant& v, const json& a) { return ex07_check_ranks(v, a, true); });
}

TEST(ex07, item2_observability) {
  GRADE(2, "演習7-2: for each c of cs, the observability matrix [c; cA; ...; cA^(n-1)], its rank and whether (c, A) "
           "is observable (rank n). Reread 7-2 (7-12); ctl::obsv and ctl::rank, or ctl::observable_rank.");
  grade::check_variants("2", ex07_lecture(), ex07_random,
                        [](const grade::Variant& v, const json& a) { return ex07_check_ranks(v, a, false); });
}

// 演習7-3, 7-4: one answer per pair (c, b), the c of cs in the outer loop, each checked by `check`
// (`what` names the pair); false at the first pair whose check fails.
using Ex07PairCheck =
    std::function<bool(const Ex07Data& d, const MatrixXd& b, const MatrixXd& c, const json& p, const std::string& what)>;
bool ex07_check_pairs(const grade::Variant& v, const json& answer, const Ex07PairCheck& check) {
  const Ex07Data d = ex07_data(v.data);
  const json& pairs = grade::get(answer, "pairs");
  if (!grade::is_list(pairs, d.bs.size() * d.cs.size(), v.label + ": expected one answer per pair (c, b)")) return false;
  for (std::size_t i = 0; i < d.cs.size(); ++i)
    for (std::size_t j = 0; j < d.bs.size(); ++j)
      if (!check(d, d.bs[j], d.cs[i], pairs[i * d.bs.size() + j],
                 v.label + ", (c" + std::to_string(i + 1) + ", A, b" + std::to_string(j + 1) + ")"))
        return false;
  return true;
}

TEST(ex07, item3_transfer_functions) {
  GRADE(4, "演習7-3: for every c of cs and b of bs, c(sI - A)^-1 b with the denominator |sI - A| (raw), and the same "
           "function with the uncontrollable and unobservable modes cancelled (minimal: the denominator has the degree "
           "of the controllable and observable part). Reread 3-3 (3-20) and 7-1, 7-2; ctl::ss2tf, ctl::minreal or "
           "ctl::controllability_staircase.");
  grade::check_variants("3", ex07_lecture(), ex07_random, [](const grade::Variant& v, const json& a) {
    return ex07_check_pairs(v, a, [](const Ex07Data& d, const MatrixXd& b, const MatrixXd& c, const json& p,
                                     const std::string& what) {
      const json& raw = grade::get(p, "raw");
      if (!same_tf_values(what + ", raw", raw, d.A, b, c)) return false;
      if (!grade::same_polynomial(what + ", raw: the denominator |sI - A|", grade::vector(grade::get(raw, "den"), "den"),
                                  ctl::charpoly(d.A), 1e-8))
        return false;
      // the minimal one: structure (the degree and the polynomial of its denominator: no fitted one
      // such as s^n passes) before values
      const json& minimal = grade::get(p, "minimal");
      const int order = ex07_order(d.A, b, c);
      const VectorXd den = grade::vector(grade::get(minimal, "den"), "den");
      const Eigen::Index deg = effective_degree(den);
      if (deg != order) {
        grade::wrong(what + ", minimal: the denominator has degree " + std::to_string(deg) + ", expected " +
                     std::to_string(order) + " (the dimension of the controllable and observable part)");
        return false;
      }
      if (order > 0 && !grade::same_polynomial(what + ", minimal: the denominator (that of the controllable and observable part)",
                                               den.tail(deg + 1), ctl::charpoly(ex07_minimal_A(d.A, b, c)), 1e-7))
        return false;
      return same_tf_values(what + ", minimal", minimal, d.A, b, c);
    });
  });
}

TEST(ex07, item4_poles) {
  GRADE(2, "演習7-4: i) |sI - A| and its n roots; ii) for every pair (c, b) the roots of the denominator of its minimal "
           "transfer function (item 3). Reread 5-1 and 7-1, 7-2; ctl::roots(ctl::charpoly(A)), ctl::roots(G.den).");
  grade::check_variants("4", ex07_lecture(), ex07_random, [](const grade::Variant& v, const json& a) {
    return ex07_check_pairs(v, a, [](const Ex07Data& d, const MatrixXd& b, const MatrixXd& c, const json& p,
                                     const std::string& what) {
      if (!grade::same_polynomial(what + ": i) |sI - A|", grade::vector(grade::get(p, "charpoly"), "charpoly"), ctl::charpoly(d.A), 1e-8))
        return false;
      if (!grade::same_roots(what + ": i) roots of |sI - A|", grade::complex_vector(grade::get(p, "from_A"), "from_A"),
                             ctl::charpoly(d.A), 1e-7))
        return false;
      const MatrixXd Am = ex07_minimal_A(d.A, b, c);
      const VectorXcd got = grade::complex_vector(grade::get(p, "from_tf"), "from_tf");
      if (got.size() != Am.rows()) {
        grade::wrong(what + ": ii) " + std::to_string(got.size()) + " poles of the minimal transfer function, expected " +
                     std::to_string(Am.rows()));
        return false;
      }
      if (Am.rows() > 0 && !grade::same_roots(what + ": ii) poles of the minimal transfer function", got, ctl::charpoly(Am), 1e-6))
        return false;
      return true;
    });
  });
}

}  // namespace
