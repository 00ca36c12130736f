// Guenter's sampling factors chosen to minimise the rendered pixel count (docs/foveation.md: "the
// factors may be chosen to minimise the total pixel count").
//
// The cost is a chain: layer i renders the square bounded by e(s_{i+1}) at 1/s_i, so its pixels depend only on
// (s_i, s_{i+1}); the outer layer's depend only on s_n. A backward dynamic programme over a fixed grid therefore finds
// the exact minimum over every increasing choice of grid factors in O(n·G²) cheap steps (G = 1501: about 2.3 million
// for 4 layers, a few milliseconds), where a coordinate descent could stop in a local minimum of this
// piecewise-constant cost. One fixed grid also makes the result deterministic and monotone in m: a larger m shrinks
// every square, so every candidate's cost, and their minimum, can only fall.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/diagnostics.hpp"
#include "optics/display.hpp"
#include "optics/foveation.hpp"

namespace vrg::optics {
namespace {

constexpr int grid_steps = 1500;             // s = 1 + k/100, k = 0..1500: [1, 16]
constexpr uint64_t unreachable = std::numeric_limits<uint64_t>::max();

double grid_factor(int k) { return double(100 + k) / 100.0; }  // exact for the hand-picked factors 1.5, 2, 3, ...

// What layer i costs when the next layer's factor is grid_factor(k): its square depends on k alone.
struct Boundary {
  detail::PixelSquare square;
  bool empty, covers;
};

}  // namespace

std::vector<double> optimal_sampling_factors(const FoveationGeometry& g, const AcuityModel& a, int layers) {
  detail::validate_geometry(g, a);
  if (layers < 1 || layers > 4)
    throw InputError("foveation: layers must be 1 to 4, got " + std::to_string(layers));
  if (layers == 1) return {1.0};

  const double w_star = display_mar_deg(g.pixel_pitch_mm, g.viewer_distance_mm);  // docs/foveation.md: ω* = 2·VA
  const int count = grid_steps + 1;
  const size_t n_grid = size_t(count);
  std::vector<Boundary> bound(n_grid);
  std::vector<uint64_t> whole(n_grid);  // the whole display rendered at 1/s
  for (int k = 0; k < count; ++k) {
    const double s = grid_factor(k);
    const detail::PixelSquare sq = detail::layer_square(g, layer_eccentricity_deg(a, w_star, s));
    bound[size_t(k)] = {sq, sq.empty(), sq.covers(g.display_px)};
    whole[size_t(k)] = uint64_t(detail::render_size(int(g.display_px.width), s)) *
                       detail::render_size(int(g.display_px.height), s);
  }

  // next[j]: least cost of layers i+1..n given layer i+1 samples at grid_factor(j); choice[i][j]: the argmin.
  std::vector<uint64_t> next(whole), cost(n_grid);
  std::vector<std::vector<int>> choice(size_t(layers), std::vector<int>(n_grid, -1));
  for (int i = layers - 1; i >= 1; --i) {  // layer i (1-based) with factor grid_factor(j)
    std::fill(cost.begin(), cost.end(), unreachable);
    const int j_first = i == 1 ? 0 : 1, j_last = i == 1 ? 0 : grid_steps;
    for (int j = j_first; j <= j_last; ++j) {
      const double s = grid_factor(j);
      for (int k = j + 1; k < count; ++k) {
        if (next[size_t(k)] == unreachable) continue;
        const Boundary& b = bound[size_t(k)];
        uint64_t c;
        if (b.empty) {
          c = next[size_t(k)];  // layer i is dropped
        } else if (b.covers) {  // layer i is the outermost; the rest are dropped
          if (whole[size_t(j)] < cost[size_t(j)]) {
            cost[size_t(j)] = whole[size_t(j)];
            choice[size_t(i)][size_t(j)] = k;
          }
          break;  // squares grow with k: every larger k covers too, at this same cost
        } else {
          const uint64_t w = detail::render_size(b.square.x1 - b.square.x0, s);
          const uint64_t h = detail::render_size(b.square.y1 - b.square.y0, s);
          c = w * h + next[size_t(k)];
        }
        if (c < cost[size_t(j)]) {  // strict: ties keep the smaller factor
          cost[size_t(j)] = c;
          choice[size_t(i)][size_t(j)] = k;
        }
      }
    }
    next.swap(cost);
  }

  std::vector<double> factors{1.0};
  for (int i = 1, j = 0; i < layers; ++i) {
    j = choice[size_t(i)][size_t(j)];
    factors.push_back(grid_factor(j));
  }
  return factors;
}

}  // namespace vrg::optics
