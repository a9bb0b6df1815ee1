// The pixels the edge rays cast again (geometry_edge_rays.hpp).
#include "geometry_edge_rays.hpp"

#include <stdexcept>

namespace skydome::fusion_internal {

// Why 4-neighbours suffice for a straight edge: if a sub-ray at offset o (|o_x|, |o_y| <= 3/8
// px) lies across the edge from the centre, n.o > c > 0 for the edge's normal n and the centre's
// distance c, and then max(|n_x|, |n_y|) >= (n.o) / (2 * 3/8) > c: the 4-neighbour along that
// axis lies across the edge too. Only an object thinner than a pixel between centres is missed.
std::vector<std::size_t> SolidityBoundaryPixels(std::span<const std::size_t> pixels,
                                                std::span<const std::uint8_t> solid, int width_px, int height_px) {
  if (pixels.size() != solid.size()) throw std::invalid_argument("SolidityBoundaryPixels: sizes differ");
  const std::size_t w = static_cast<std::size_t>(width_px), n = w * static_cast<std::size_t>(height_px);
  // Per image pixel: 0 not cast, 1 cast and not solid, 2 cast and solid.
  std::vector<std::uint8_t> kind(n, 0);
  for (std::size_t k = 0; k < pixels.size(); ++k) kind[pixels[k]] = solid[k] ? 2 : 1;
  const auto differs = [&](std::size_t i, std::uint8_t own) { return kind[i] != 0 && kind[i] != own; };
  std::vector<std::size_t> edge;
  for (std::size_t k = 0; k < pixels.size(); ++k) {
    const std::size_t i = pixels[k], x = i % w;
    const std::uint8_t own = kind[i];
    if ((x > 0 && differs(i - 1, own)) || (x + 1 < w && differs(i + 1, own)) || (i >= w && differs(i - w, own)) ||
        (i + w < n && differs(i + w, own))) {
      edge.push_back(k);
    }
  }
  return edge;
}

}  // namespace skydome::fusion_internal
