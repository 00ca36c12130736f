// The discrete Gaussian kernel shared by the blur and foveation passes and their tests (docs/foveation.md).
#pragma once

#include <vector>

namespace vrg::optics {

// ceil(3·sigma): the default radius, covering 99.7% of the continuous kernel's mass.
int default_gaussian_radius(double sigma_px);

// Weights w(0..radius) of the symmetric kernel exp(-d²/(2σ²)), normalised so w(0) + 2·Σ w(d) = 1.
// sigma 0 (or radius 0) is the identity: w = [1].
std::vector<double> gaussian_half_kernel(double sigma_px, int radius_px);

// The binomial kernel of 2·radius + 1 taps, C(2r, r+d)/4^r (EE267's [1 4 6 4 1]/16 is radius 2, sigma 1 px;
// [1 8 28 56 70 56 28 8 1]/256 is radius 4, sigma √2 px; docs/foveation.md), as w(0..radius).
std::vector<double> binomial_half_kernel(int radius);

// The sigma of a Gaussian whose response exp(−2π²σ²f²) falls to one half at `cutoff_cycles_per_px` (docs/foveation.md,
// choosing a Gaussian): sqrt(ln 2 / 2) / (π·f). Used to blur a foveation layer at the frequency its MAR can no longer show.
double gaussian_sigma_for_half_response(double cutoff_cycles_per_px);

}  // namespace vrg::optics
