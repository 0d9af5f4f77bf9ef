#pragma once
// Surface normals and curvature of an AlignCloud (PCL's NormalEstimation over a radius, in CloudNormals.cpp),
// each normal turned towards the viewpoint its point was seen from: the features of the global search
// depend on the normals' signs, and the free-space check on which side of a surface the rig stood.
#include "clients/analyze/align/AlignCloud.hpp"

namespace thermolio::analyze::align {

// Fills cloud.normals and cloud.curvature from the neighbours within radius_m. A point with fewer than three
// neighbours gets a zero normal and NaN curvature. Throws std::invalid_argument unless radius_m > 0.
void estimate_normals(AlignCloud& cloud, double radius_m);

}  // namespace thermolio::analyze::align
