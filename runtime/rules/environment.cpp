#include "rules/environment.h"

#include <cstddef>

namespace mg::rules {

void Environment::clear(int dim) {
  dim_ = dim;
  finalized_ = false;
  x_.clear();
  face_.clear();
  first_.clear();
  incident_.clear();
}

void Environment::finalize() {
  const int np = npoints();
  first_.assign(np + 1, 0);
  for (int v : face_) ++first_[v + 1];
  for (int p = 0; p < np; ++p) first_[p + 1] += first_[p];
  incident_.resize(face_.size());
  fill_.assign(first_.begin(), first_.end() - 1);  // a member: no allocation per step
  const int nf = nfaces();
  bool repeated = false;
  if (dim_ == 3) {
    // The loop below, unrolled for triangles (the 3D step's hot path; a
    // face listing a point twice is degenerate: it is recorded once).
    for (int f = 0; f < nf; ++f) {
      const int* v = &face_[3 * static_cast<size_t>(f)];
      const int a = v[0], b = v[1], c = v[2];
      incident_[fill_[a]++] = f;
      if (b != a) incident_[fill_[b]++] = f;
      if (c != a && c != b) incident_[fill_[c]++] = f;
      repeated |= b == a || c == a || c == b;
    }
  } else {
    for (int f = 0; f < nf; ++f) {
      const int* v = &face_[static_cast<size_t>(f) * dim_];
      for (int i = 0; i < dim_; ++i) {
        // A face listing a point twice is degenerate; record it once.
        bool seen = false;
        for (int j = 0; j < i; ++j) seen |= v[j] == v[i];
        if (!seen) incident_[fill_[v[i]]++] = f;
        repeated |= seen;
      }
    }
  }
  if (repeated) {
    // Shrink the lists of points that appeared twice in one face.
    int w = 0;
    for (int p = 0; p < np; ++p) {
      const int b = first_[p], e = fill_[p];
      first_[p] = w;
      for (int k = b; k < e; ++k) incident_[w++] = incident_[k];
    }
    first_[np] = w;
    incident_.resize(w);
  }
  finalized_ = true;
}

}  // namespace mg::rules
