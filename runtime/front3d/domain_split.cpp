#include "front3d/domain_split.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "front3d/domain_mesher.h"

namespace mg::front3d {
namespace {

struct Face {
  std::array<Index, 3> v;
  int cls = 1;
};

// One cell's run of one phase: its own copy of the points so far, its new
// points appended after them, its tets and what is left of its front.
struct CellRun {
  Cell cell;
  Mesh work{3};
  VolumeStats stats;
  bool ok = false;
  std::string error;
  Vec3 where{0, 0, 0};
  std::vector<std::array<Index, 4>> tets;
  std::vector<char> alive;
  std::vector<Face> left;  // its front's faces strictly inside the cell
};

bool strictly_inside(const Mesh& m, const Cell& c, const std::array<Index, 3>& v) {
  for (Index p : v)
    for (int k = 0; k < 3; ++k)
      if (!(m.point(p)[k] > c.lo[k] && m.point(p)[k] < c.hi[k])) return false;
  return true;
}

bool meets(const Mesh& m, const Cell& c, const std::array<Index, 3>& v) {
  for (int k = 0; k < 3; ++k) {
    double lo = 1e300, hi = -1e300;
    for (Index p : v) lo = std::min(lo, m.point(p)[k]), hi = std::max(hi, m.point(p)[k]);
    if (hi < c.lo[k] || lo > c.hi[k]) return false;
  }
  return true;
}

void run_cell(const Mesh& work, int domain, const std::vector<Face>& front, const SizeField3& h,
              const VolumeOptions& opt, CellRun& r) {
  const Index n0 = work.num_points();
  r.work.reserve_points(n0);
  for (Index i = 0; i < n0; ++i) r.work.add_point(work.point(i));
  DomainMesher dm(r.work, domain, h, opt, r.stats);
  dm.set_cell(&r.cell);
  // A face meeting the closed cell may be in the environment of a step
  // inside it; no other can be (reach cubes lie in the open cell).
  for (const Face& f : front)
    if (meets(work, r.cell, f.v)) dm.add_boundary(f.v[0], f.v[1], f.v[2], f.cls);
  r.ok = dm.run(r.error, r.where);
  if (!r.ok) return;
  dm.for_front_faces([&](const std::array<Index, 3>& v, int cls) {
    if (strictly_inside(r.work, r.cell, v)) r.left.push_back({v, cls});
  });
  r.tets = dm.take_tets();
  r.alive = dm.take_alive();
}

}  // namespace

SplitRun mesh_split_domain(Mesh& work, int domain, const std::vector<std::array<Index, 3>>& faces,
                           const SizeField3& h, const VolumeOptions& opt_in, int regions, int threads,
                           long long max_steps, VolumeStats& stats,
                           std::vector<std::array<Index, 4>> core) {
  SplitRun out;
  const bool with_core = !core.empty();
  VolumeOptions opt = opt_in;
  opt.max_steps = max_steps;
  std::vector<Face> front;
  front.reserve(faces.size());
  for (const auto& v : faces) front.push_back({v, 1});
  // The domain's box (of its surface) and its axes, longest first.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const Face& f : front)
    for (Index p : f.v)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], work.point(p)[k]), hi[k] = std::max(hi[k], work.point(p)[k]);
  int axes[3] = {0, 1, 2};
  std::stable_sort(axes, axes + 3, [&](int a, int b) { return hi[a] - lo[a] > hi[b] - lo[b]; });
  std::vector<std::array<Index, 4>> tets = std::move(core);
  std::mutex progress_mu;
  for (int phase = 0; phase < 2 && regions > 1; ++phase) {
    const int axis = axes[phase];
    std::vector<CellRun> runs(static_cast<size_t>(regions));
    for (int r = 0; r < regions; ++r) {
      Cell& c = runs[r].cell;
      for (int k = 0; k < 3; ++k) c.lo[k] = -1e300, c.hi[k] = 1e300;
      // Cuts at fixed fractions of the box: the same for any thread count.
      if (r > 0) c.lo[axis] = lo[axis] + (hi[axis] - lo[axis]) * r / regions;
      if (r + 1 < regions) c.hi[axis] = lo[axis] + (hi[axis] - lo[axis]) * (r + 1) / regions;
    }
    if (threads > 1 && work.num_points() > 0) h(work.point(0));  // a lazy size field builds here
    // Progress: the tets taken so far and those of every running cell.
    std::vector<long long> shown(static_cast<size_t>(regions), 0);
    std::vector<VolumeOptions> copt(static_cast<size_t>(regions), opt);
    for (int r = 0; r < regions; ++r)
      if (opt.progress)
        copt[r].progress = [&, r](long long n) {
          std::lock_guard<std::mutex> lock(progress_mu);
          shown[r] = n;
          long long total = static_cast<long long>(tets.size());
          for (long long v : shown) total += v;
          opt.progress(total);
        };
    std::atomic<int> next{0};
    auto worker = [&] {
      for (int r; (r = next.fetch_add(1)) < regions;) run_cell(work, domain, front, h, copt[r], runs[r]);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min(threads, regions); ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    // Take the cells in order: their points after the ones so far, their
    // tets, and the front: faces no cell holds strictly (no cell touched
    // them) as they were, then each cell's own faces.
    const Index n0 = work.num_points();
    std::vector<Face> next_front;
    for (const Face& f : front) {
      bool owned = false;
      for (const CellRun& r : runs) owned |= strictly_inside(work, r.cell, f.v);
      if (!owned) next_front.push_back(f);
    }
    size_t taken = tets.size();  // room for them all at once (the core's tets may fill their vector)
    for (const CellRun& r : runs) taken += static_cast<size_t>(std::count(r.alive.begin(), r.alive.end(), 1));
    tets.reserve(taken);
    for (CellRun& r : runs) {
      if (!r.ok) {
        out.error = r.error;
        out.where = r.where;
        accumulate(stats, r.stats);
        return out;
      }
      const Index base = work.num_points();
      for (Index i = n0; i < r.work.num_points(); ++i) work.add_point(r.work.point(i));
      auto map = [&](Index v) { return v < n0 ? v : base + (v - n0); };
      for (size_t t = 0; t < r.tets.size(); ++t)
        if (r.alive[t]) tets.push_back({map(r.tets[t][0]), map(r.tets[t][1]), map(r.tets[t][2]), map(r.tets[t][3])});
      for (const Face& f : r.left) next_front.push_back({{map(f.v[0]), map(f.v[1]), map(f.v[2])}, f.cls});
      stats.cell_steps.push_back(r.stats.steps);
      accumulate(stats, r.stats);
      r = CellRun{};  // its memory goes back now
    }
    front = std::move(next_front);
  }
  // Phase 3: the whole domain's run on what is left, with every tet so far.
  VolumeStats last;
  VolumeOptions lopt = opt;  // the mesher keeps a reference: progress is set once the old tets are in
  lopt.progress = nullptr;
  const long long before = static_cast<long long>(tets.size());
  DomainMesher dm(work, domain, h, lopt, last);
  dm.add_existing_tets(std::move(tets), threads);  // the mesher holds them now
  last.tets = 0;  // add_existing_tet counted them; stats already has them
  if (opt.progress) lopt.progress = [&](long long n) { opt.progress(before + n); };
  // (The cells set their hardest faces aside: the repairs are this phase's.)
  if (with_core) {
    dm.set_repair_budget(opt.lattice.max_shell_repairs);
    dm.set_poor_fill_budget(opt.lattice.max_shell_poor_fills);
  }
  for (const Face& f : front) dm.add_boundary(f.v[0], f.v[1], f.v[2], f.cls);
  out.ok = dm.run(out.error, out.where);
  out.budget_spent = !out.ok && dm.repair_budget_spent();
  stats.serial_steps += last.steps;
  accumulate(stats, last);
  if (out.ok) {
    out.tets = dm.take_tets();
    out.alive = dm.take_alive();
  }
  return out;
}

}  // namespace mg::front3d
