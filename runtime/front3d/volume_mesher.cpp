#include "front3d/volume_mesher.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <unordered_map>

#include "front3d/domain_mesher.h"
#include "front3d/domain_split.h"
#include "front3d/lattice_core.h"
#include "geom/predicates.h"

namespace mg::front3d {
namespace {

// One domain's run: its own copy of the surface points (new points are
// appended to it), its counters, and on success its tets.
struct DomainRun {
  int domain = 0;
  Mesh work{3};
  Index n0 = 0;
  VolumeStats stats;
  bool ok = false;
  std::string error;
  Vec3 where{0, 0, 0};
  std::vector<std::array<Index, 4>> tets;
  std::vector<char> alive;
};

// Only the first nsurf points of m (the surface's) are copied: a domain's
// run never sees another's points, whatever the order domains finish in.
void run_domain(const Mesh& m, Index nsurf, const SizeField3& h, const VolumeOptions& opt_in,
                int threads, DomainRun& r) {
  VolumeOptions opt = opt_in;  // depth_first is set below, once the core is known
  r.work = Mesh{3};  // (a second run after a dropped core starts afresh)
  r.work.reserve_points(nsurf);
  for (Index i = 0; i < nsurf; ++i) r.work.add_point(m.point(i));
  r.n0 = r.work.num_points();
  std::vector<std::array<Index, 3>> faces, sheet;
  for (const Triangle& t : m.triangles()) {
    const FaceDescriptor& fd = m.face_descriptor(t.face);
    if (fd.domain_in == fd.domain_out) {
      // A sheet inside the domain (a surface tlo): both sides are its inside.
      if (fd.domain_in == r.domain) sheet.push_back({t.v[0], t.v[1], t.v[2]});
      continue;
    }
    if (fd.domain_out == r.domain) faces.push_back({t.v[0], t.v[1], t.v[2]});
    if (fd.domain_in == r.domain) faces.push_back({t.v[0], t.v[2], t.v[1]});
  }
  const double expected = expected_tets(r.work, faces, h);
  // A lattice core of the interior (lattice_core.h): its points join the
  // domain's, its tets are made, its boundary joins the front.
  std::vector<std::array<Index, 4>> core_tets;
  // The lattice core and the split into cells do not know sheets yet: a
  // domain holding one runs whole.
  if (sheet.empty() && opt.lattice.min_expected > 0 && expected >= opt.lattice.min_expected) {
    LatticeOptions lopt = opt.lattice;
    lopt.room_for = expected;
    LatticeCore core = lattice_core(r.work, faces, h, lopt, threads);
    for (const Vec3& x : core.points) r.work.add_point(x);
    faces.insert(faces.end(), core.front.begin(), core.front.end());
    r.stats.core_tets = static_cast<long long>(core.tets.size());
    r.stats.core_cubes = core.cubes;
    core_tets = std::move(core.tets);
  }
  opt.depth_first = opt.depth_first_in_shell && !core_tets.empty();
  if (opt.skip_blocked_in_shell && !core_tets.empty())
    opt.step.skip_blocked_below = std::max(opt.step.skip_blocked_below, opt.max_class);
  const int regions = !sheet.empty() ? 1 : opt.regions > 0 ? opt.regions : expected >= 150000 ? 2 : 1;
  bool budget_spent = false;
  if (regions > 1) {
    const long long max_steps =
        opt.max_steps > 0 ? opt.max_steps : default_max_steps(expected, static_cast<long long>(faces.size()));
    r.stats.tets += static_cast<long long>(core_tets.size());
    SplitRun s = mesh_split_domain(r.work, r.domain, faces, h, opt, regions, threads, max_steps, r.stats,
                                   std::move(core_tets));
    r.ok = s.ok;
    r.error = std::move(s.error);
    r.where = s.where;
    r.tets = std::move(s.tets);
    r.alive = std::move(s.alive);
    budget_spent = s.budget_spent;
  } else {
    DomainMesher dm(r.work, r.domain, h, opt, r.stats);
    if (!core_tets.empty()) {
      dm.set_repair_budget(opt.lattice.max_shell_repairs);
      dm.set_poor_fill_budget(opt.lattice.max_shell_poor_fills);
    }
    for (const auto& t : core_tets) dm.add_existing_tet(t);
    for (const auto& f : faces) dm.add_boundary(f[0], f[1], f[2]);
    for (const auto& f : sheet) dm.add_sheet(f[0], f[1], f[2]);
    r.ok = dm.run(r.error, r.where);
    budget_spent = !r.ok && dm.repair_budget_spent();
    if (r.ok) {
      r.tets = dm.take_tets();
      r.alive = dm.take_alive();
    }
  }
  if (budget_spent) {
    // The shell is in trouble (LatticeOptions::max_shell_repairs): the
    // domain again, by the front alone.
    const long long dropped = r.stats.cores_dropped + 1;
    VolumeOptions alone = opt_in;
    alone.lattice.min_expected = 0;
    r.stats = VolumeStats();
    r.error.clear();
    run_domain(m, nsurf, h, alone, threads, r);
    r.stats.cores_dropped = dropped;
  }
}

// Appends domain run r's new points (those its live tets use, in the order
// of first use) and live tets to m.
void append_domain(Mesh& m, const DomainRun& r, VolumeResult& res) {
  std::vector<Index> renum(static_cast<size_t>(r.work.num_points() - r.n0), -1);
  // Exact sizes (no doubling: the tets are most of the mesh's memory).
  long long live = 0;
  for (char a : r.alive) live += a;
  m.reserve_tets(m.num_tets() + static_cast<Index>(live));
  m.reserve_points(m.num_points() + (r.work.num_points() - r.n0));
  long long count = 0;
  for (size_t t = 0; t < r.tets.size(); ++t) {
    if (!r.alive[t]) continue;
    Tet tet;
    tet.domain = r.domain;
    for (int i = 0; i < 4; ++i) {
      Index v = r.tets[t][i];
      if (v >= r.n0) {
        Index& n = renum[v - r.n0];
        if (n < 0) n = m.add_point(r.work.point(v)), ++res.stats.points;
        v = n;
      }
      tet.v[i] = v;
    }
    m.add_tet(tet);
    ++count;
  }
  res.domains.push_back(r.domain);
  res.tets_per_domain.push_back(count);
}

}  // namespace

VolumeResult mesh_volumes(Mesh& m, const SizeField3& h, const VolumeOptions& opt_in) {
  VolumeResult res;
  VolumeOptions opt = opt_in;
  if (opt.surface_points < 0) opt.surface_points = m.num_points();
  opt.step.interpret = opt.interpret;
  opt.step.reach = opt.reach;
  std::set<int> domains;
  for (const Triangle& t : m.triangles()) {
    if (t.face < 0 || t.face >= m.num_face_descriptors()) {
      res.error = "surface triangle without a face descriptor";
      return res;
    }
    const FaceDescriptor& fd = m.face_descriptor(t.face);
    if (fd.domain_in > 0) domains.insert(fd.domain_in);
    if (fd.domain_out > 0) domains.insert(fd.domain_out);
  }
  // Domains are independent (each has its own copy of the surface points),
  // so with threads > 1 they run side by side; the results are then taken
  // in domain order, exactly as one thread makes them: the mesh does not
  // depend on the thread count. A failure ends the run at that domain, as
  // it does with one thread (later domains' results are dropped).
  const std::vector<int> order(domains.begin(), domains.end());
  const Index nsurf = m.num_points();
  const int nd = static_cast<int>(order.size());
  const int threads = std::max(1, std::min(opt.threads, nd));
  std::vector<DomainRun> runs(static_cast<size_t>(nd));
  for (int i = 0; i < nd; ++i) runs[i].domain = order[i];
  // Progress counts the tets of all domains: those finished before (one
  // thread) or all running ones (several), each reported every ~1000 tets.
  std::vector<long long> shown(static_cast<size_t>(nd), 0);
  std::mutex progress_mu;
  auto options_for = [&](int i) {
    VolumeOptions o = opt;
    if (opt.progress)
      o.progress = [&, i](long long n) {
        std::lock_guard<std::mutex> lock(progress_mu);
        shown[i] = n;
        long long total = 0;
        for (long long v : shown) total += v;
        opt.progress(total);
      };
    return o;
  };
  auto finish = [&](int i) {  // takes run i into the result; false ends
    DomainRun& r = runs[i];
    VolumeStats st = r.stats;
    if (!r.ok) {
      st.tets = 0;  // the failed domain leaves no tets
      accumulate(res.stats, st);
      res.error = r.error;
      res.where = r.where;
      res.domain = r.domain;
      return false;
    }
    st.points = 0;  // counted by append_domain
    accumulate(res.stats, st);
    append_domain(m, r, res);
    r = DomainRun{};  // its memory goes back now
    return true;
  };
  if (threads == 1) {
    for (int i = 0; i < nd; ++i) {
      run_domain(m, nsurf, h, options_for(i), nd == 1 ? opt.threads : 1, runs[i]);
      if (!finish(i)) return res;
    }
  } else {
    if (m.num_points() > 0) h(m.point(0));  // a lazily built size field builds here, on one thread
    std::atomic<int> next{0}, first_failed{nd};
    auto worker = [&] {
      for (int i; (i = next.fetch_add(1)) < nd;) {
        if (i > first_failed.load()) continue;  // one thread would not get here
        run_domain(m, nsurf, h, options_for(i), nd == 1 ? opt.threads : 1, runs[i]);
        if (!runs[i].ok) {
          int f = first_failed.load();
          while (i < f && !first_failed.compare_exchange_weak(f, i)) {
          }
        }
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    for (int i = 0; i < nd; ++i)
      if (!finish(i)) return res;
  }
  res.ok = true;
  return res;
}

}  // namespace mg::front3d

