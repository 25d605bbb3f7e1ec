#include "edges/edge.h"

#include <algorithm>

namespace mg::edges {

std::vector<int> Edge::domains() const {
  std::vector<int> d;
  for (const EdgeFace& f : faces)
    for (int x : {f.domain_in, f.domain_out})
      if (x > 0) d.push_back(x);
  std::sort(d.begin(), d.end());
  d.erase(std::unique(d.begin(), d.end()), d.end());
  return d;
}

bool Edge::runs_ccw(const EdgeFace& f) const {
  assert(f.tangent_to >= 0 || f.surface == surfaces[0] || f.surface == surfaces[1]);
  // With T = sign (n1 x n2): a face on surface 1 extends from the edge along
  // w = other_sign (n2 - (n1.n2) n1), and its left side n1 x T equals
  // -sign (n2 - (n1.n2) n1), so the face is on the left iff sign * other_sign < 0.
  // On surface 2, n2 x T = sign (n1 - (n1.n2) n2): left iff sign * other_sign > 0.
  // A face on a tangent surface runs as the surface it stands in for, the
  // other way round if its normal is opposite.
  const int s = sign * f.other_sign;
  const bool first = f.tangent_to >= 0 ? f.tangent_to == 0 : f.surface == surfaces[0];
  return (first ? s < 0 : s > 0) != f.flipped;
}

}  // namespace mg::edges
