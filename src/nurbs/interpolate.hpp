// Global B-spline interpolation (Piegl & Tiller §9.2.1): the poles of a
// B-spline through given points at given parameters; used by loft().
// Plumbing for the exact constructions (no paper section).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace silimp {

// Knots by averaging the parameters (Piegl & Tiller eq. 9.8): clamped, on
// [params.front(), params.back()], params.size() + degree + 1 of them.
std::vector<double> averagedKnots(const std::vector<double>& params, int degree);

// Poles (one row each) of the B-spline of `degree` over `knots` that takes
// the value points.row(k) at params[k] (as many points as poles; any number
// of coordinates, e.g. homogeneous ones). Throws InputError when the
// system is singular.
Eigen::MatrixXd interpolatePoles(const std::vector<double>& knots, int degree, const std::vector<double>& params,
                                 const Eigen::MatrixXd& points);

}  // namespace silimp
