#pragma once
// The smoothing filters of vc::imgproc in one include: box (box.hpp), Gaussian (gaussian.hpp),
// median (median.hpp), bilateral (bilateral.hpp), and the general linear filters they build on
// (separable.hpp, convolve.hpp).
#include "vc/imgproc/bilateral.hpp"
#include "vc/imgproc/box.hpp"
#include "vc/imgproc/convolve.hpp"
#include "vc/imgproc/gaussian.hpp"
#include "vc/imgproc/median.hpp"
#include "vc/imgproc/separable.hpp"
