#include "improve/volume_improve_split.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <thread>
#include <utility>

#include "mesh/parallel_for.h"

namespace mg::improve {
namespace {

std::array<Index, 3> sorted3(Index a, Index b, Index c) {
  std::array<Index, 3> k{a, b, c};
  std::sort(k.begin(), k.end());
  return k;
}

// The stars of d's points from its tets (all alive, none free), as add_tet
// would make them: each point's slots in increasing order, each star
// allocated at its size. Side by side over ranges of points.
// Stars d holds already are emptied and their room reused (a merge into
// the arrays of the mesh it replaces frees and allocates none of them).
void build_stars(VolumeData& d, int threads) {
  const size_t np = size_t(d.num_points());
  d.star.resize(np);
  const long long ranges = std::max(1, threads);
  parallel_for(ranges, threads, [&](long long r) {
    const Index lo = Index(np * size_t(r) / size_t(ranges)), hi = Index(np * size_t(r + 1) / size_t(ranges));
    std::vector<Index> deg(size_t(hi - lo), 0);
    for (const TetV& v : d.tet)
      for (Index p : v)
        if (p >= lo && p < hi) ++deg[size_t(p - lo)];
    for (Index p = lo; p < hi; ++p) {
      d.star[size_t(p)].clear();
      d.star[size_t(p)].reserve(size_t(deg[size_t(p - lo)]));
    }
    for (Index t = 0; t < d.num_slots(); ++t)
      for (Index p : d.tet[size_t(t)])
        if (p >= lo && p < hi) d.star[size_t(p)].push_back(t);
  });
}

// Thrown from a part's progress call once the caller's callback has thrown:
// the part gives up (its copy of the data is dropped).
struct PartStopped {};

void add_counts(VolumeImproveStats& to, const VolumeImproveStats& s) {
  to.moves += s.moves, to.swaps23 += s.swaps23, to.swaps32 += s.swaps32;
  to.edge_removals += s.edge_removals, to.splits += s.splits;
  to.sweeps = std::max(to.sweeps, s.sweeps);
}

}  // namespace

// Slot labels 0..k-1: slabs of equal live-tet counts along the longest
// axis of the tets' points, by centroid (ties by slot, so the cut is a pure
// function of the mesh); dead slots -1. The box and the keys are made over
// fixed blocks side by side on `threads` (min and max do not depend on the
// order, the keys are written at their block's place): the same labels.
std::vector<int> slab_labels(const VolumeData& d, int k, int threads) {
  constexpr long long kBlock = 1 << 15;
  const long long pb = num_blocks(d.num_points(), kBlock);
  std::vector<std::array<double, 6>> box(size_t(pb), {1e300, 1e300, 1e300, -1e300, -1e300, -1e300});
  parallel_for(pb, threads, [&](long long b) {
    std::array<double, 6>& x = box[size_t(b)];
    for (Index p = Index(b * kBlock), e = Index(std::min<long long>(d.num_points(), (b + 1) * kBlock)); p < e; ++p) {
      if (d.star[size_t(p)].empty()) continue;
      for (int c = 0; c < 3; ++c)
        x[size_t(c)] = std::min(x[size_t(c)], d.p(p)[c]), x[size_t(c) + 3] = std::max(x[size_t(c) + 3], d.p(p)[c]);
    }
  });
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& x : box)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], x[size_t(c)]), hi[c] = std::max(hi[c], x[size_t(c) + 3]);
  int axis = 0;
  for (int c = 1; c < 3; ++c)
    if (hi[c] - lo[c] > hi[axis] - lo[axis]) axis = c;
  // The live slots' keys in slot order: counted per block, then written.
  const long long tb = num_blocks(d.num_slots(), kBlock);
  std::vector<size_t> before(size_t(tb) + 1, 0);
  parallel_for(tb, threads, [&](long long b) {
    size_t c = 0;
    for (Index t = Index(b * kBlock), e = Index(std::min<long long>(d.num_slots(), (b + 1) * kBlock)); t < e; ++t)
      c += d.alive[size_t(t)] ? 1 : 0;
    before[size_t(b) + 1] = c;
  });
  for (size_t b = 0; b < size_t(tb); ++b) before[b + 1] += before[b];
  // Not zeroed first (its pages are first written side by side).
  struct Key {
    double x;
    Index t;
    bool operator<(const Key& o) const { return x < o.x || (x == o.x && t < o.t); }  // as std::pair's
  };
  const size_t n = before.back();
  const std::unique_ptr<Key[]> key(new Key[n]);
  parallel_for(tb, threads, [&](long long b) {
    size_t at = before[size_t(b)];
    for (Index t = Index(b * kBlock), e = Index(std::min<long long>(d.num_slots(), (b + 1) * kBlock)); t < e; ++t) {
      if (!d.alive[size_t(t)]) continue;
      const TetV& v = d.t(t);
      // Four times the centroid: the order is the same.
      key[at++] = {d.p(v[0])[axis] + d.p(v[1])[axis] + d.p(v[2])[axis] + d.p(v[3])[axis], t};
    }
  });
  // Slab j holds the ranks i with i k / n == j: the ranges between the
  // ranks ceil(j n / k), found by selection (the keys are distinct, so the
  // ranges are those of a full sort).
  std::vector<int> label(size_t(d.num_slots()), -1);
  size_t from = 0;
  for (int j = 0; j < k; ++j) {
    const size_t to = j + 1 == k ? n : (size_t(j + 1) * n + size_t(k) - 1) / size_t(k);
    if (to < n) std::nth_element(key.get() + from, key.get() + to, key.get() + n);
    for (size_t i = from; i < to; ++i) label[size_t(key[i].t)] = j;
    from = to;
  }
  return label;
}

std::vector<char> frozen_points(const VolumeData& whole, const std::vector<int>& label, int threads) {
  std::vector<char> frozen(size_t(whole.num_points()), 0);
  constexpr long long kBlock = 1 << 14;
  parallel_for(num_blocks(whole.num_points(), kBlock), threads, [&](long long b) {
    for (Index p = Index(b * kBlock), e = Index(std::min<long long>(whole.num_points(), (b + 1) * kBlock)); p < e;
         ++p) {
      const auto& s = whole.star[size_t(p)];
      for (size_t i = 1; i < s.size(); ++i)
        if (label[size_t(s[i])] != label[size_t(s[0])]) { frozen[size_t(p)] = 1; break; }
    }
  });
  return frozen;
}

std::vector<char> frozen_points_by_tets(const VolumeData& whole, const std::vector<int>& label, int threads) {
  // Two scans of fixed blocks of tets side by side: each point keeps the
  // label of one of its live tets (whichever thread stores last), then a
  // point is frozen when a live tet of it has another label. Which label a
  // point kept depends on the timing; whether its labels differ does not.
  constexpr int kNone = std::numeric_limits<int>::min();
  const size_t np = size_t(whole.num_points());
  std::vector<int> some(np, kNone);
  std::vector<char> frozen(np, 0);
  constexpr long long kBlock = 1 << 15;
  const long long nb = num_blocks(whole.num_slots(), kBlock);
  auto over_tets = [&](auto&& visit) {
    parallel_for(nb, threads, [&](long long b) {
      for (Index t = Index(b * kBlock), e = Index(std::min<long long>(whole.num_slots(), (b + 1) * kBlock)); t < e;
           ++t)
        if (whole.alive[size_t(t)]) visit(label[size_t(t)], whole.t(t));
    });
  };
  over_tets([&](int l, const TetV& v) {
    for (Index p : v) std::atomic_ref<int>(some[size_t(p)]).store(l, std::memory_order_relaxed);
  });
  over_tets([&](int l, const TetV& v) {
    for (Index p : v)
      if (some[size_t(p)] != l) std::atomic_ref<char>(frozen[size_t(p)]).store(1, std::memory_order_relaxed);
  });
  return frozen;
}

VolumeData volume_data(const Mesh& m, int threads) {
  if (threads <= 1) return volume_data(m);
  // What volume_data(m) makes (its add_tet per tet: the tets in order, each
  // star its slots in increasing order), the stars built side by side.
  VolumeData d;
  const size_t np = size_t(m.num_points()), nt = size_t(m.num_tets());
  d.xyz.resize(3 * np);
  for (size_t i = 0; i < np; ++i)
    for (int k = 0; k < 3; ++k) d.xyz[3 * i + size_t(k)] = m.points()[i][size_t(k)];
  d.tet.resize(nt);
  d.domain.resize(nt);
  constexpr long long kBlock = 1 << 15;
  parallel_for(num_blocks(static_cast<long long>(nt), kBlock), threads, [&](long long b) {
    for (size_t t = size_t(b * kBlock), e = std::min(nt, size_t((b + 1) * kBlock)); t < e; ++t)
      d.tet[t] = m.tet(Index(t)).v, d.domain[t] = m.tet(Index(t)).domain;
  });
  d.alive.assign(nt, 1);
  build_stars(d, threads);
  d.fixed.assign(np, 0);
  protect_surface(m, d);
  return d;
}

VolumePart extract_part(const VolumeData& whole, const std::vector<int>& label, int part,
                        const std::vector<char>& frozen, int threads) {
  VolumePart out;
  VolumeData& d = out.d;
  // The part's slots in increasing order, found over fixed blocks side by
  // side (a seam is a small part of a large mesh: the scans below then go
  // over its own tets only).
  std::vector<Index> slots;
  {
    constexpr long long kBlock = 1 << 15;
    const long long nb = num_blocks(whole.num_slots(), kBlock);
    std::vector<std::vector<Index>> in_block(static_cast<size_t>(nb));
    parallel_for(nb, threads, [&](long long b) {
      for (Index t = Index(b * kBlock), e = Index(std::min<long long>(whole.num_slots(), (b + 1) * kBlock)); t < e;
           ++t)
        if (whole.alive[size_t(t)] && label[size_t(t)] == part) in_block[size_t(b)].push_back(t);
    });
    size_t n = 0;
    for (const auto& v : in_block) n += v.size();
    slots.reserve(n);
    for (const auto& v : in_block) slots.insert(slots.end(), v.begin(), v.end());
  }
  // Local points in the order of the whole mesh's: Gauss-Seidel visits
  // them in the same order as the unsplit pass would.
  std::vector<Index> local(size_t(whole.num_points()), -1);
  for (Index t : slots)
    for (Index g : whole.t(t)) local[size_t(g)] = 0;
  for (Index g = 0; g < whole.num_points(); ++g) {
    if (local[size_t(g)] < 0) continue;
    local[size_t(g)] = Index(out.global.size());
    out.global.push_back(g);
    for (int c = 0; c < 3; ++c) d.xyz.push_back(whole.p(g)[c]);
    d.fixed.push_back(char(whole.fixed[size_t(g)] || frozen[size_t(g)]));
  }
  d.star.resize(out.global.size());
  auto local_of = [&](Index g) { return local[size_t(g)]; };
  {
    std::vector<Index> deg(out.global.size(), 0);  // the stars at their size at once
    for (Index t : slots)
      for (Index g : whole.t(t)) ++deg[size_t(local_of(g))];
    for (size_t p = 0; p < deg.size(); ++p) d.star[p].reserve(size_t(deg[p]));
  }
  static const int face[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (Index t : slots) {
    const TetV& g = whole.t(t);
    const TetV v{local_of(g[0]), local_of(g[1]), local_of(g[2]), local_of(g[3])};
    d.add_tet(v, whole.domain[size_t(t)]);
    // The part's outer faces (their three points are frozen) must stay, as
    // the whole mesh's surface triangles do; faces inside the part with
    // three frozen points are kept too (the seam pass takes them on).
    for (const auto& f : face)
      if (frozen[size_t(g[size_t(f[0])])] && frozen[size_t(g[size_t(f[1])])] && frozen[size_t(g[size_t(f[2])])])
        d.protected_faces.push_back(sorted3(v[size_t(f[0])], v[size_t(f[1])], v[size_t(f[2])]));
  }
  for (const auto& f : whole.protected_faces)
    if (local[size_t(f[0])] >= 0 && local[size_t(f[1])] >= 0 && local[size_t(f[2])] >= 0)
      d.protected_faces.push_back(sorted3(local[size_t(f[0])], local[size_t(f[1])], local[size_t(f[2])]));
  std::sort(d.protected_faces.begin(), d.protected_faces.end());
  d.protected_faces.erase(std::unique(d.protected_faces.begin(), d.protected_faces.end()), d.protected_faces.end());
  return out;
}

VolumeData merge_parts(const VolumeData& whole, const std::vector<int>& label, const std::vector<VolumePart>& parts,
                       int threads, bool stars) {
  VolumeData out;
  merge_parts_into(out, whole, label, parts, threads, stars);
  return out;
}

void merge_parts_into(VolumeData& out, const VolumeData& whole, const std::vector<int>& label,
                      const std::vector<VolumePart>& parts, int threads, bool stars) {
  // Every array below is assigned or resized and then written in full: old
  // contents of out's arrays only lend their room (no new pages are first
  // touched on this thread).
  out.xyz = whole.xyz;
  out.fixed = whole.fixed;
  std::vector<std::vector<Index>> to_global(parts.size());
  for (size_t r = 0; r < parts.size(); ++r) {
    const VolumePart& pt = parts[r];
    std::vector<Index>& map = to_global[r];
    map = pt.global;
    // Frozen and fixed points did not move: writing them back is a no-op.
    // (A part's points are distinct: blocks of them side by side.)
    constexpr long long kPointBlock = 1 << 14;
    const long long n = static_cast<long long>(pt.global.size());
    parallel_for(num_blocks(n, kPointBlock), threads, [&](long long b) {
      for (long long i = b * kPointBlock, e = std::min(n, (b + 1) * kPointBlock); i < e; ++i)
        for (int c = 0; c < 3; ++c) out.xyz[3 * size_t(pt.global[size_t(i)]) + size_t(c)] = pt.d.p(Index(i))[c];
    });
    for (Index i = Index(pt.global.size()); i < pt.d.num_points(); ++i) {
      map.push_back(Index(out.xyz.size() / 3));
      for (int c = 0; c < 3; ++c) out.xyz.push_back(pt.d.p(i)[c]);
      out.fixed.push_back(pt.d.fixed[size_t(i)]);
    }
  }
  // The tets in the order add_tet would give them slots (the tets of no
  // part, then each part's), then every star as add_tet would have grown
  // it: its slots in increasing order. The stars are built side by side,
  // each thread for its own range of points, scanning all tets (a star's
  // contents do not depend on the ranges).
  // Filled side by side: fixed blocks of each source's slots, counted
  // first, each block written at its place (block order = slot order).
  constexpr long long kBlock = 1 << 15;
  struct Source {
    const VolumeData* d;
    const std::vector<Index>* map;  // nullptr: the whole mesh's tets of no part
  };
  std::vector<Source> sources{{&whole, nullptr}};
  for (size_t r = 0; r < parts.size(); ++r) sources.push_back({&parts[r].d, &to_global[r]});
  std::vector<std::pair<size_t, long long>> blocks;  // (source, block)
  for (size_t s = 0; s < sources.size(); ++s)
    for (long long b = 0; b < num_blocks(sources[s].d->num_slots(), kBlock); ++b) blocks.push_back({s, b});
  auto taken = [&](const Source& src, Index t) {
    return src.d->alive[size_t(t)] && (src.map || label[size_t(t)] < 0);
  };
  auto block_range = [&](size_t i) {
    const VolumeData& sd = *sources[blocks[i].first].d;
    const Index lo = Index(blocks[i].second * kBlock);
    return std::pair<Index, Index>(lo, Index(std::min<long long>(sd.num_slots(), lo + kBlock)));
  };
  std::vector<size_t> before(blocks.size() + 1, 0);
  parallel_for(static_cast<long long>(blocks.size()), threads, [&](long long i) {
    const Source& src = sources[blocks[size_t(i)].first];
    const auto [lo, hi] = block_range(size_t(i));
    size_t c = 0;
    for (Index t = lo; t < hi; ++t) c += taken(src, t);
    before[size_t(i) + 1] = c;
  });
  for (size_t i = 0; i < blocks.size(); ++i) before[i + 1] += before[i];
  out.tet.resize(before.back());
  out.domain.resize(before.back());
  parallel_for(static_cast<long long>(blocks.size()), threads, [&](long long i) {
    const Source& src = sources[blocks[size_t(i)].first];
    const auto [lo, hi] = block_range(size_t(i));
    size_t at = before[size_t(i)];
    for (Index t = lo; t < hi; ++t) {
      if (!taken(src, t)) continue;
      const TetV& v = src.d->t(t);
      if (src.map) {
        const std::vector<Index>& map = *src.map;
        out.tet[at] = {map[size_t(v[0])], map[size_t(v[1])], map[size_t(v[2])], map[size_t(v[3])]};
      } else {
        out.tet[at] = v;
      }
      out.domain[at++] = src.d->domain[size_t(t)];
    }
  });
  out.alive.assign(out.tet.size(), 1);
  if (stars) build_stars(out, threads);
  else out.star.clear();
  out.protected_faces = whole.protected_faces;
}

void improve_data_split(VolumeData& d, const SizeAt& h, const VolumeImproveOptions& o, VolumeImproveStats& st,
                        const std::function<void()>& beside_seam) {
  const int k = std::max(1, o.regions);
  VolumeImproveOptions one = o;
  one.regions = 1;
  // Splits only once the seams are done: a slab would split the edges of
  // tets that only wait for their frozen points to move.
  one.split = false;
  const std::vector<int> label = slab_labels(d, k, o.threads);
  const std::vector<char> frozen = frozen_points(d, label, o.threads);
  std::vector<VolumePart> parts(static_cast<size_t>(k));
  std::vector<VolumeImproveStats> stats(static_cast<size_t>(k));
  // o.progress is the caller's (it may throw, e.g. to cancel): it is called
  // on this thread only. The parts report their sweeps to `swept`; `stop`
  // makes every part give up at its next pass once the callback has thrown.
  std::atomic<int> swept{0};
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  const std::thread::id caller = std::this_thread::get_id();
  auto report = [&] {
    if (failure || !o.progress) return;
    try {
      o.progress(swept.load());
    } catch (...) {
      failure = std::current_exception();
      stop = true;
    }
  };
  if (o.progress)
    one.progress = [&](int sweeps) {
      for (int was = swept.load(); sweeps > was && !swept.compare_exchange_weak(was, sweeps);) {
      }
      if (std::this_thread::get_id() == caller) report();
      if (stop) throw PartStopped{};
    };
  std::atomic<int> next{0}, finished{0};
  auto worker = [&] {
    try {
      for (int r; (r = next.fetch_add(1)) < k; ++finished) {
        parts[size_t(r)] = extract_part(d, label, r, frozen);
        improve_data(parts[size_t(r)].d, h, one, stats[size_t(r)]);
      }
    } catch (const PartStopped&) {
    }
    // What is left of the work is abandoned: the others may stop waiting.
    if (stop) finished = k;
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(o.threads, k); ++t) pool.emplace_back(worker);
  worker();
  // Parts still running on other threads: keep the caller informed (and
  // able to cancel) until they are done.
  while (o.progress && finished.load() < k && !stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    report();
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);  // d is untouched: the parts were copies
  for (const VolumeImproveStats& s : stats) add_counts(st, s);
  // No stars: the seam is extracted from it and merged into it, nothing
  // else reads it.
  VolumeData merged = merge_parts(d, label, parts, o.threads, false);
  parallel_for(k, o.threads, [&](long long r) { parts[size_t(r)] = VolumePart(); });  // freed side by side
  parts.clear();

  // The seam: the tets within two layers of a point the slabs had frozen
  // (old points keep their numbers in `merged`). One layer would leave the
  // seam's points free but all their neighbours frozen, which smooths them
  // worse than the whole mesh's pass would.
  // (Each layer's two scans over fixed blocks of tets side by side: the
  // first only reads `near`, the second only sets entries of it to 1.)
  std::vector<char> near(frozen);
  near.resize(size_t(merged.num_points()), 0);
  std::vector<int> zone(size_t(merged.num_slots()), -1);
  constexpr long long kBlock = 1 << 15;
  const long long tb = num_blocks(merged.num_slots(), kBlock);
  auto block_end = [&](long long b) { return Index(std::min<long long>(merged.num_slots(), (b + 1) * kBlock)); };
  for (int layer = 0; layer < 2; ++layer) {
    parallel_for(tb, o.threads, [&](long long b) {
      for (Index t = Index(b * kBlock), e = block_end(b); t < e; ++t) {
        if (!merged.alive[size_t(t)]) continue;
        const TetV& v = merged.t(t);
        if (near[size_t(v[0])] || near[size_t(v[1])] || near[size_t(v[2])] || near[size_t(v[3])]) zone[size_t(t)] = 0;
      }
    });
    parallel_for(tb, o.threads, [&](long long b) {
      for (Index t = Index(b * kBlock), e = block_end(b); t < e; ++t)
        if (zone[size_t(t)] == 0)
          for (Index p : merged.t(t)) std::atomic_ref<char>(near[size_t(p)]).store(1, std::memory_order_relaxed);
    });
  }
  std::vector<VolumePart> seam(1);
  seam[0] = extract_part(merged, zone, 0, frozen_points_by_tets(merged, zone, o.threads), o.threads);
  // The seam is one thread's work: the caller's job beside it on another.
  std::exception_ptr beside_failed;
  std::thread beside;
  if (beside_seam)
    beside = std::thread([&] {
      try {
        beside_seam();
      } catch (...) {
        beside_failed = std::current_exception();
      }
    });
  struct Join {
    std::thread& t;
    ~Join() {
      if (t.joinable()) t.join();
    }
  } join_beside{beside};
  VolumeImproveStats ss;
  try {
    improve_data(seam[0].d, h, one, ss);
  } catch (const PartStopped&) {
  }
  if (beside.joinable()) beside.join();
  if (failure) std::rethrow_exception(failure);
  if (beside_failed) std::rethrow_exception(beside_failed);
  add_counts(st, ss);
  {
    // Into the room of d's arrays (d is no longer read: the parts were
    // copies); the rest of `out` is fresh.
    VolumeData out;
    out.xyz = std::move(d.xyz), out.tet = std::move(d.tet), out.domain = std::move(d.domain);
    out.alive = std::move(d.alive), out.fixed = std::move(d.fixed), out.star = std::move(d.star);
    merge_parts_into(out, merged, zone, seam, o.threads);
    d = std::move(out);
  }
  if (o.sequence.empty() && o.split && o.sweeps > 0) {
    // improve_splits starts by measuring every tet (split_worst): the
    // measures side by side into the cache it tracks with (exact: the
    // values it would find).
    d.track(o.measure);
    constexpr long long kBlock = 1 << 15;
    parallel_for(num_blocks(d.num_slots(), kBlock), o.threads, [&](long long b) {
      for (Index t = Index(b * kBlock), e = Index(std::min<long long>(d.num_slots(), (b + 1) * kBlock)); t < e; ++t)
        if (d.alive[size_t(t)]) d.measure(t, o.measure);
    });
  }
  improve_splits(d, o, st);
}

}  // namespace mg::improve
