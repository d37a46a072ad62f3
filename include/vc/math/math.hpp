#pragma once
// All of vc::math: vectors, matrices, geometry, transforms, camera, projections, quaternions,
// arcball. Conventions are in docs/math.md.

#include "vc/math/arcball.hpp"
#include "vc/math/camera.hpp"
#include "vc/math/geometry.hpp"
#include "vc/math/mat.hpp"
#include "vc/math/print.hpp"
#include "vc/math/projection.hpp"
#include "vc/math/quaternion.hpp"
#include "vc/math/transform.hpp"
#include "vc/math/vec.hpp"
