#include "csg/keywords.h"

#include <algorithm>

namespace mg::csg {

namespace {

using R = Word::Role;

// Netgen's algebraic3d words (its manual and the words Netgen 6.2 reads).
// Supported ones first within each role, so that a tie in closest_word
// suggests what we can read.
const Word kWords[] = {
    {"algebraic3d", R::Statement, true},
    {"solid", R::Statement, true},
    {"tlo", R::Statement, true},
    {"define", R::Statement, true},
    {"boundingbox", R::Statement, true},
    {"point", R::Statement, true},
    {"singular", R::Statement, true},
    {"curve2d", R::Statement, true},
    {"curve3d", R::Statement, true},
    {"identify", R::Statement, true},
    {"boundarycondition", R::Statement, true},
    {"boundaryconditionname", R::Statement, true},
    {"constant", R::Other, true},
    {"and", R::Operator, true},
    {"or", R::Operator, true},
    {"not", R::Operator, true},
    {"plane", R::Solid, true},
    {"plain", R::Solid, true},
    {"sphere", R::Solid, true},
    {"cylinder", R::Solid, true},
    {"cone", R::Solid, true},
    {"orthobrick", R::Solid, true},
    {"ellipsoid", R::Solid, true},
    {"ellipticcylinder", R::Solid, true},
    {"torus", R::Solid, true},
    {"ellipticcone", R::Solid, true},
    {"polyhedron", R::Solid, true},
    {"revolution", R::Solid, true},
    {"translate", R::Solid, true},
    {"rotate", R::Solid, true},
    {"multitranslate", R::Solid, true},
    {"multirotate", R::Solid, true},
    {"brick", R::Solid, true},
    {"extrusion", R::Solid, true},
    // Netgen 6.2's scanner knows these, its parser stops at them with
    // "unknown primary tube" (measured): no meaning to follow.
    {"tube", R::Solid, false, "Netgen 6.2 reserves it but gives it no meaning (its parser refuses it too)"},
    {"gencyl", R::Solid, false, "Netgen 6.2 reserves it but gives it no meaning (its parser refuses it too)"},
};

}  // namespace

const Word* find_word(const std::string& w) {
  for (const Word& k : kWords)
    if (w == k.name) return &k;
  return nullptr;
}

std::vector<std::string> words_of(Word::Role role) {
  std::vector<std::string> out;
  for (const Word& k : kWords)
    if (k.role == role) out.push_back(k.name);
  return out;
}

int edit_distance(const std::string& a, const std::string& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      const int sub = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + sub});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string closest_word(const std::string& w, const std::vector<std::string>& candidates) {
  // Hostile input may have names of a million letters: no typo of a
  // keyword is that long, and the distance table would be huge.
  if (w.size() > 64) return {};
  const int len = static_cast<int>(w.size());
  const int limit = std::min(len - 1, len <= 4 ? 1 : len <= 8 ? 2 : 3);
  std::string best;
  int best_d = limit + 1;
  for (const std::string& c : candidates) {
    if (c == w) return {};
    const int d = edit_distance(w, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace mg::csg
