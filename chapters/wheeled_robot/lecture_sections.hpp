#pragma once
// Report sections shared by ch12_mobile_robot and case_wheeled_robot: the linear analysis of 12-4
// and the small formatting helpers of both.
#include <ctl/ctl.hpp>
#include <program/program.hpp>

#include <string>

#include "experiment.hpp"

namespace robot {

/// "12.3 mm" (3 significant digits), "-" for NaN.
std::string mm(double metres);
/// "0.833 m", "never" (整定しない under --lang ja) for NaN: a settling distance never reached.
std::string metres(const program::Report& r, double x);
/// Axes for x-y trajectories.
program::Axes xy_axes(const program::Report& r);
void add_xy(program::Axes& ax, const std::string& label, const Trace& t);

/// 12-4: the (12-14) polynomials and poles, kd = 0, ② on the linear model (12-12) against the
/// nonlinear (12-3)-(12-5) (図 12-7, 12-8), and the program's speed loop (12-7) as a discrete
/// system of period h [s]. JSON keys pd_polynomial, pd_poles, pd_poles_kd0, pid_polynomial,
/// pid_poles, linear_vs_nonlinear, speed_loop_poles_ideal, speed_loop_poles_lag.
void linear_analysis_section(program::Report& r, double v1, double h);

}  // namespace robot
