#pragma once
/// \file checks.hpp
/// Argument checks shared by every public function of ctl. Each throws a ctl::Error whose
/// message is "<function>: <argument> <what was expected> (<what was given>)", so a student
/// reading it knows which call and which argument to look at.
#include <Eigen/Core>
#include <string>

namespace ctl {
struct StateSpace;
struct TransferFunction;
}

namespace ctl::check {

/// Throws ValueError unless every entry of M is finite (no NaN, no Inf).
void finite(const char* function, const char* argument, const Eigen::MatrixXd& M);
/// Complex version of finite().
void finite_complex(const char* function, const char* argument, const Eigen::MatrixXcd& M);
/// Throws DimensionError if M has no entries.
void nonempty(const char* function, const char* argument, const Eigen::MatrixXd& M);
/// Throws DimensionError unless M is square (and non-empty).
void square(const char* function, const char* argument, const Eigen::MatrixXd& M);
/// Throws DimensionError unless M is rows x cols.
void size(const char* function, const char* argument, const Eigen::MatrixXd& M, Eigen::Index rows,
          Eigen::Index cols);
/// Throws DimensionError unless M has `rows` rows.
void rows(const char* function, const char* argument, const Eigen::MatrixXd& M, Eigen::Index rows);
/// Throws DimensionError unless M has `cols` columns.
void cols(const char* function, const char* argument, const Eigen::MatrixXd& M, Eigen::Index cols);
/// Throws ValueError unless M is symmetric to relative tolerance 100·eps·max(1, ‖M‖₁).
void symmetric(const char* function, const char* argument, const Eigen::MatrixXd& M);
/// Throws ValueError unless x is finite.
void finite_scalar(const char* function, const char* argument, double x);
/// Throws ValueError unless x is finite and > 0 (time steps, sample times, final times).
void positive(const char* function, const char* argument, double x);
/// Throws ValueError unless x is finite and >= 0 (tolerances: 0 means exact comparisons).
void nonnegative(const char* function, const char* argument, double x);
/// Checks a model that may have been filled by hand as ss() does: A n x n (n >= 0), B n x m,
/// C p x n, D p x m (DimensionError naming sys.A ... sys.D), finite entries and Ts >= 0
/// (ValueError).
void model(const char* function, const StateSpace& sys);
/// The same for a model argument of another name: messages name <argument>.A ... <argument>.Ts.
void model(const char* function, const std::string& argument, const StateSpace& sys);
/// Checks a transfer function that may have been filled by hand: num and den non-empty
/// (DimensionError naming <argument>.num / <argument>.den), finite, den not the zero polynomial
/// and Ts >= 0 (ValueError).
void transfer_function(const char* function, const char* argument, const TransferFunction& G);
/// Throws ValueError unless the two models' sample times Ts1 and Ts2 are equal (a block diagram
/// joins continuous with continuous, or discrete models of one sample time).
void same_sample_time(const char* function, double Ts1, double Ts2);
/// "r x c", for messages.
std::string shape(const Eigen::MatrixXd& M);

}  // namespace ctl::check
