// The one compilation of the Eigen decompositions that eigen_instances.hpp declares.
#define CTL_EIGEN_INSTANCE template
#include "eigen_instances.hpp"
