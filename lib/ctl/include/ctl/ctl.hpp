#pragma once
/// \file ctl.hpp
/// Umbrella header of the Control Workbench library: `#include <ctl/ctl.hpp>` and use `ctl::`.
/// It brings Eigen's whole dense module: members such as A.inverse(), A.eigenvalues() and
/// A.determinant() are declared by <Eigen/Core> but defined in the other modules, so a file with
/// only the Core would compile them and then fail to link.
#include <Eigen/Dense>

#include "ctl/errors.hpp"
#include "ctl/linalg.hpp"
#include "ctl/polynomial.hpp"
#include "ctl/expm.hpp"
#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"
#include "ctl/matlab_syntax.hpp"
#include "ctl/interconnect.hpp"
#include "ctl/transfer_matrix.hpp"
#include "ctl/zpk.hpp"
#include "ctl/analysis.hpp"
#include "ctl/response.hpp"
#include "ctl/discretization.hpp"
#include "ctl/ode.hpp"
#include "ctl/autodiff.hpp"
#include "ctl/mechanics.hpp"
#include "ctl/lyapunov_function.hpp"
#include "ctl/frequency.hpp"
#include "ctl/damp.hpp"
#include "ctl/pade.hpp"
#include "ctl/norms.hpp"
#include "ctl/model_reduction.hpp"
#include "ctl/modal_form.hpp"
#include "ctl/model_frequency.hpp"
#include "ctl/lyapunov.hpp"
#include "ctl/riccati.hpp"
#include "ctl/placement.hpp"
#include "ctl/observer.hpp"
#include "ctl/regulator.hpp"
#include "ctl/kalman.hpp"
#include "ctl/servo.hpp"
