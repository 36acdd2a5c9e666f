#pragma once
/// \file ctl.hpp
/// Umbrella header of the Control Workbench library: `#include <ctl/ctl.hpp>` and use `ctl::`.
#include "ctl/errors.hpp"
#include "ctl/checks.hpp"
#include "ctl/linalg.hpp"
#include "ctl/polynomial.hpp"
#include "ctl/expm.hpp"
#include "ctl/state_space.hpp"
#include "ctl/transfer_function.hpp"
#include "ctl/analysis.hpp"
#include "ctl/response.hpp"
#include "ctl/ode.hpp"
#include "ctl/frequency.hpp"
#include "ctl/figure.hpp"
#include "ctl/report.hpp"
#include "ctl/riccati.hpp"
#include "ctl/placement.hpp"
#include "ctl/observer.hpp"
