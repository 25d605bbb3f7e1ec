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

}  // namespace mg::edges
