// The discrete Gaussian kernel shared by the blur and foveation passes and their tests (REFERENCE.md section 2).
#pragma once

#include <vector>

namespace vrg::optics {

// ceil(3·sigma): the default radius, covering 99.7% of the continuous kernel's mass.
int default_gaussian_radius(double sigma_px);

// Weights w(0..radius) of the symmetric kernel exp(-d²/(2σ²)), normalised so w(0) + 2·Σ w(d) = 1.
// sigma 0 (or radius 0) is the identity: w = [1].
std::vector<double> gaussian_half_kernel(double sigma_px, int radius_px);

}  // namespace vrg::optics
