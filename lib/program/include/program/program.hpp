#pragma once
/// \file program.hpp
/// Umbrella header of program support (not part of ctl::ctl): `#include <program/program.hpp>`.
#include "program/figure.hpp"
#include "program/json_codec.hpp"
#include "program/options.hpp"
#include "program/report.hpp"
#include "program/text.hpp"
