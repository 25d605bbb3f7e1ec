#include "surface/face_jobs.h"

#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <mutex>
#include <numeric>

#include "mesh/parallel_for.h"

namespace mg::surface {
namespace {

// One face on its own point list.
struct Job {
  bool prepared = false, ran = false;
  FaceInfo face;            // boundary and apexes in local numbers
  std::vector<int> global;  // local number -> global one, for the points read (increasing)
  std::vector<Vec3> points;
  std::vector<char> kind;
  FaceMeshResult r;
};

void prepare(const FaceSet& fs, int fi, Job& j) {
  const FaceInfo& f = fs.faces[size_t(fi)];
  for (const auto& s : f.boundary) j.global.insert(j.global.end(), {s[0], s[1]});
  for (const FaceInfo::ApexStart& a : f.apexes) j.global.push_back(a.point);
  std::sort(j.global.begin(), j.global.end());
  j.global.erase(std::unique(j.global.begin(), j.global.end()), j.global.end());
  auto local = [&](int p) {
    return static_cast<int>(std::lower_bound(j.global.begin(), j.global.end(), p) - j.global.begin());
  };
  j.face = f;
  for (auto& s : j.face.boundary) s = {local(s[0]), local(s[1])};
  for (FaceInfo::ApexStart& a : j.face.apexes) a.point = local(a.point);
  j.points.reserve(j.global.size());
  j.kind.reserve(j.global.size());
  for (int p : j.global) {
    j.points.push_back(fs.points[size_t(p)]);
    j.kind.push_back(fs.kind[size_t(p)]);
  }
  j.prepared = true;
}

void run(const csg::Geometry& g, const FaceSet& fs, const size3d::SizeField3d& field, int fi,
         const FaceMeshOptions& o, Job& j) {
  if (!j.prepared) prepare(fs, fi, j);
  j.points.resize(j.global.size());  // a second run starts from the points read
  j.kind.resize(j.global.size());
  const FaceInfo& f = j.face;
  const SizeAt h = [&](const Vec3& x) { return field.h_on_face(x, f.surface, f.domain_in, f.domain_out); };
  j.r = mesh_face(g.surface(f.surface), f, fi, h, j.points, j.kind, o);
  j.ran = true;
}

}  // namespace

FaceJobsResult mesh_faces(const csg::Geometry& g, FaceSet& fs, const std::vector<int>& todo,
                          const size3d::SizeField3d& field, const FaceMeshOptions& fo, int threads,
                          std::vector<std::vector<std::array<int, 3>>>& tris, SurfaceStats* stats) {
  FaceJobsResult out;
  if (todo.empty()) return out;
  // The size field builds its source trees at the first query: here, on
  // one thread, not by the faces at once.
  (void)field.h_near_faces(fs.points.empty() ? Vec3::Zero() : fs.points.front());

  // Progress: the triangles made so far over all faces, shown increasing.
  std::atomic<long long> made{0};
  std::mutex progress_mutex;
  long long shown = 0;
  auto show = [&](long long total) {
    const std::lock_guard<std::mutex> lock(progress_mutex);
    if (total > shown) fo.progress(shown = total);
  };

  std::vector<Job> jobs(todo.size());
  // Started largest first (a closed surface without edges, a long
  // boundary), so that a big face does not start last and run alone; the
  // order of the starts changes nothing else.
  std::vector<size_t> order(todo.size());
  std::iota(order.begin(), order.end(), size_t(0));
  auto work = [&](size_t k) {
    const FaceInfo& f = fs.faces[size_t(todo[k])];
    return f.seeds.empty() ? static_cast<double>(f.boundary.size()) : INFINITY;
  };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return work(a) > work(b); });
  std::atomic<long long> first_failed{LLONG_MAX};  // position in todo
  parallel_for(static_cast<long long>(todo.size()), threads, [&](long long i) {
    const long long k = static_cast<long long>(order[size_t(i)]);
    if (k > first_failed.load()) return;  // dropped by the merge anyway
    FaceMeshOptions o = fo;
    o.progress_offset = 0;  // against the limit alone; the merge knows the offset
    if (fo.progress)
      o.progress = [&, last = 0LL](long long n) mutable {
        const long long add = n - last;
        last = n;
        show(made.fetch_add(add) + add);
      };
    Job& j = jobs[size_t(k)];
    run(g, fs, field, todo[size_t(k)], o, j);
    if (!j.r.ok)
      for (long long cur = first_failed.load(); k < cur && !first_failed.compare_exchange_weak(cur, k);) {
      }
  });

  // The merge, in face order: the serial loop's numbering, limit and stop.
  for (size_t k = 0; k < todo.size(); ++k) {
    const int fi = todo[k];
    Job& j = jobs[k];
    if (!j.ran || (fo.max_triangles > 0 && out.triangles > 0 && out.triangles + j.r.made > fo.max_triangles)) {
      FaceMeshOptions o = fo;
      o.progress_offset = out.triangles;
      if (fo.progress) o.progress = show;
      run(g, fs, field, fi, o, j);
    }
    const FaceMeshStats& fst = j.r.stats;
    stats->steps += fst.steps;
    stats->applied += fst.applied;
    stats->class_raises += fst.class_raises;
    stats->repairs += fst.repairs;
    stats->last_resort += fst.last_resort;
    stats->tree_visits += fst.tree_visits;
    stats->gathered += fst.gathered;
    stats->highest_class = std::max(stats->highest_class, fst.highest_class);
    out.triangles += static_cast<long long>(j.r.triangles.size());
    // Local numbers to global ones: the points read keep theirs, the new
    // ones follow all points so far.
    const int nread = static_cast<int>(j.global.size());
    const int base = static_cast<int>(fs.points.size());
    fs.points.insert(fs.points.end(), j.points.begin() + nread, j.points.end());
    fs.kind.insert(fs.kind.end(), j.kind.begin() + nread, j.kind.end());
    for (auto& t : j.r.triangles)
      for (int& v : t) v = v < nread ? j.global[size_t(v)] : base + (v - nread);
    tris[size_t(fi)] = std::move(j.r.triangles);
    if (!j.r.ok) {
      out.failed = fi;
      out.failure = std::move(j.r);
      break;
    }
    j = Job();  // its memory back
  }
  return out;
}

}  // namespace mg::surface
