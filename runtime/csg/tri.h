// Three-valued answers of the box tests and their Boolean tables (section 2.3):
// 'is the box inside the solid?' is answered No, Yes or Maybe.
#pragma once

namespace mg::csg {

enum class Tri { No, Yes, Maybe };

// Intersection table of section 2.3.
constexpr Tri tri_and(Tri a, Tri b) {
  if (a == Tri::No || b == Tri::No) return Tri::No;
  if (a == Tri::Yes && b == Tri::Yes) return Tri::Yes;
  return Tri::Maybe;
}
// Union table.
constexpr Tri tri_or(Tri a, Tri b) {
  if (a == Tri::Yes || b == Tri::Yes) return Tri::Yes;
  if (a == Tri::No && b == Tri::No) return Tri::No;
  return Tri::Maybe;
}
// Complement table.
constexpr Tri tri_not(Tri a) {
  return a == Tri::No ? Tri::Yes : a == Tri::Yes ? Tri::No : Tri::Maybe;
}

}  // namespace mg::csg
