#include "rulec/match_plan.h"

namespace rulec {

void make_plan(RuleRecord& r) {
  using mg::rules::PlanStep;
  using mg::rules::StepKind;
  const int dim = r.dim, nf = static_cast<int>(r.front.size());
  std::vector<bool> bound(r.npoints(), false), covered(nf, false);
  for (int p = 0; p < dim; ++p) bound[p] = true;
  if (nf > 0) covered[0] = true;
  r.plan.clear();
  auto count_bound = [&](int f) {
    int n = 0;
    for (int i = 0; i < dim; ++i) n += bound[r.front[f].pts[i]];
    return n;
  };
  for (;;) {
    int check = -1, walk = -1, lonely = -1;
    for (int f = 0; f < nf; ++f) {
      if (covered[f]) continue;
      const int n = count_bound(f);
      if (n == dim && check < 0) check = f;
      if (n > 0 && n < dim && walk < 0) walk = f;
      if (n == 0 && lonely < 0) lonely = f;
    }
    if (check >= 0) {
      r.plan.push_back({StepKind::Check, static_cast<std::uint8_t>(check), 0, 0});
      covered[check] = true;
    } else if (walk >= 0) {
      std::uint8_t anchor = 0;
      while (!bound[r.front[walk].pts[anchor]]) ++anchor;
      r.plan.push_back({StepKind::Face, static_cast<std::uint8_t>(walk), anchor, 0});
      for (int i = 0; i < dim; ++i) bound[r.front[walk].pts[i]] = true;
      covered[walk] = true;
    } else if (lonely >= 0) {
      // A front element not connected to the bound part: bind one of its
      // points by scanning, then walk from there.
      const int p = r.front[lonely].pts[0];
      r.plan.push_back({StepKind::Point, 0, 0, static_cast<std::uint8_t>(p)});
      bound[p] = true;
    } else {
      break;
    }
  }
  for (int p = 0; p < r.npoints(); ++p)
    if (!bound[p]) r.plan.push_back({StepKind::Point, 0, 0, static_cast<std::uint8_t>(p)});
}

}  // namespace rulec
