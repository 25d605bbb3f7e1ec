// Proves over a rule's whole tolerance region (region.h) what checker.cpp
// proves in reference position, so that the runtime's exact validation never
// rejects a placement for the rule's own geometry. For every deviation the
// matcher accepts in the proof class:
//
//  - every element stays positively oriented and non-degenerate (signed
//    size > kEps): PROVEN, by branch and bound over boxes of z. The signed
//    size is a polynomial in z (degree dim: each vertex is affine in z); on
//    a box of centre zc and half-widths r it is bounded below by its value
//    at zc minus the sum of |coefficient|·r-products of its Taylor terms,
//    which are computed exactly. Boxes that miss the region are dropped.
//  - every element lies in one free-zone part (the same part for all
//    deviations) and every new point in some part, the part being the convex
//    hull of its moved corners, as the runtime builds it: PROVEN. A point
//    that moves exactly as a corner does, or as a fixed blend of two, is
//    inside for every deviation. Otherwise branch and bound again, on its
//    signed depth in the hull, phi(z) = min over unit u of
//    max_j u·(C_j(z) − q(z)) (depth inside, −distance outside), which
//    changes by at most max_j |(G_j − G_q)(z − zc)| on a box.
//  - no free-zone corner reaches behind the base: PROVEN exactly (the
//    minimum of an affine function over a product of balls is closed-form).
//  - elements that share no side do not overlap: SAMPLED only, at the
//    deviations of region::samples (principal-axis ends and diagonals of
//    every point, in all combinations). Elements sharing a side cannot
//    overlap while both are positive (they lie on opposite sides of it), so
//    only the other pairs are sampled.
//
// A proof that needs more than a bound number of boxes is given up with a
// warning (the property held at every sample). Before branch and bound the
// samples are tried, so a violation is reported at a plain deviation such as
// an axis end when there is one. Shape quality (minquality) is proven in
// reference position only: away from it the runtime's quality floor ranks
// and rejects.
#pragma once

#include "rulec/diagnostics.h"
#include "rulec/records.h"

namespace rulec {

// The class whose tolerances check_rules proves rules over (README).
inline constexpr int kDefaultProofClass = 1;
// Boxes one branch and bound may split before it gives up (with a
// warning). The shipped rules need at most ~100k; a thin margin needs far
// more. The fuzz target passes a small budget: it runs every proof's code,
// each input in bounded time.
inline constexpr long kDefaultMaxBoxes = 200000;

// Reports violations through diag, as errors if `errors` (rulec --check),
// else as warnings (a plain --emit-cpp, the build: the runtime validates every
// placement exactly, so a rule that fails here wastes steps but makes no bad
// mesh); proofs given up are warnings either way.
void check_region(const RuleRecord& r, int proof_class, bool errors, Diagnostics& diag,
                  long max_boxes = kDefaultMaxBoxes);

}  // namespace rulec
