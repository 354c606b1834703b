#include "visibility.hpp"

namespace shizuku::viewer {

bool buried(const FluidParticles& f, std::size_t i) {
  if (i >= f.neighbours.size() || f.neighbours[i] < kBuriedNeighbours) return false;
  return i >= f.flags.size() || f.flags[i] == 0;
}

std::size_t pack_visible_first(const FluidParticles& f, bool cull, std::vector<float>* out) {
  const std::size_t n = f.size();
  out->resize(4 * n);
  float* front = out->data();
  float* back = out->data() + 4 * n;  // buried particles fill the buffer from its end
  for (std::size_t i = 0; i < n; ++i) {
    const float flags = i < f.flags.size() ? float(f.flags[i]) : 0.0f;
    float* p = cull && buried(f, i) ? (back -= 4) : ((front += 4) - 4);
    p[0] = f.x[i];
    p[1] = f.y[i];
    p[2] = f.z[i];
    p[3] = flags;
  }
  return std::size_t(front - out->data()) / 4;
}

}  // namespace shizuku::viewer
