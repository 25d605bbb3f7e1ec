// What a reader makes of a mesh file's groups (issue 20, "Names reach the
// files"): cells counted per number (domain, bc, surface, entity) and the
// names it found, for our own reader and for meshio, Gmsh (its Python API)
// and Netgen, so that a test can compare them with what the mesh has.
//
// A Groups holds counts["CELLTYPE KEY"][number] = cells, CELLTYPE one of
// tetra, triangle, line, and KEY the tool's name for the number (meshio:
// the cell-data array, e.g. "gmsh:physical"; Gmsh: "physical" or
// "entity"; Netgen and our reader: "domain", "bc", "surface" (1-based) and
// "entity" (the face descriptor, 1-based)), and names[(dim, number)].
#pragma once

#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "mesh/mesh.h"
#include "peer_tools.h"

namespace peer {

struct Groups {
  bool ok = false;
  std::string error;
  std::map<std::string, std::map<long long, long long>> counts;
  std::map<std::pair<int, int>, std::string> names;
};

// The groups of a mesh we hold (read by our own reader, or made in the test).
inline Groups groups_of(const mg::Mesh& m) {
  Groups g;
  g.ok = true;
  if (m.dim() == 3) {
    for (const mg::Tet& t : m.tets()) ++g.counts["tetra domain"][t.domain];
    for (const mg::Triangle& t : m.triangles()) {
      const mg::FaceDescriptor fd = t.face >= 0 ? m.face_descriptor(t.face) : mg::FaceDescriptor{};
      ++g.counts["triangle bc"][fd.bc];
      ++g.counts["triangle surface"][fd.surface + 1];
      ++g.counts["triangle entity"][t.face + 1];
    }
  } else {
    for (const mg::Triangle& t : m.triangles()) ++g.counts["triangle domain"][t.domain];
    for (const mg::Segment& s : m.segments()) ++g.counts["line bc"][s.index];
  }
  for (const auto& [k, name] : m.domain_names) g.names[{m.dim(), k}] = name;
  for (const auto& [k, name] : m.bc_names) g.names[{m.dim() - 1, k}] = name;
  return g;
}

// Each script prints, per file: "FILE", then "C CELLTYPE KEY NUMBER COUNT"
// and "N DIM NUMBER NAME" lines, then "END"; or "FAILED message".
inline const char* kMeshioGroupsScript = R"PY(
import sys, meshio, numpy as np
for path in sys.argv[1:]:
  try:
    m = meshio.read(path)
  except Exception as e:
    print('FAILED', repr(e).replace('\n', ' '), flush=True); continue
  print('FILE')
  for key, blocks in m.cell_data.items():
    for c, data in zip(m.cells, blocks):
      if c.type not in ('tetra', 'triangle', 'line'): continue
      v, n = np.unique(np.asarray(data).astype(np.int64).ravel(), return_counts=True)
      for a, b in zip(v, n): print('C', c.type, key, int(a), int(b))
  for name, val in m.field_data.items():
    val = np.asarray(val).astype(np.int64).ravel()
    for i in range(0, len(val) - 1, 2): print('N', int(val[i + 1]), int(val[i]), name)
  print('END', flush=True)
)PY";

inline const char* kGmshGroupsScript = R"PY(
import sys, gmsh
gmsh.initialize(['gmsh', '-nopopup'])
gmsh.option.setNumber('General.Terminal', 0)
kinds = {4: 'tetra', 2: 'triangle', 1: 'line'}
for path in sys.argv[1:]:
  try:
    gmsh.clear()
    gmsh.logger.start()
    gmsh.merge(path)
    bad = [l for l in gmsh.logger.get() if l.startswith('Error') or l.startswith('Warning')]
    gmsh.logger.stop()
    if bad: raise RuntimeError(' | '.join(bad))
  except Exception as e:
    print('FAILED', repr(e).replace('\n', ' '), flush=True); continue
  print('FILE')
  for dim, tag in gmsh.model.getEntities():
    types, tags, _ = gmsh.model.mesh.getElements(dim, tag)
    phys = gmsh.model.getPhysicalGroupsForEntity(dim, tag)
    for t, e in zip(types, tags):
      if t not in kinds or len(e) == 0: continue
      print('C', kinds[t], 'entity', tag, len(e))
      if len(phys): print('C', kinds[t], 'physical', phys[0], len(e))
  for dim, tag in gmsh.model.getPhysicalGroups():
    print('N', dim, tag, gmsh.model.getPhysicalName(dim, tag))
  print('END', flush=True)
gmsh.finalize()
)PY";

// Netgen numbers face descriptors from 1 (el.index) and surfaces from 0
// (fd.surfnr); "default" is its word for no name.
inline const char* kNetgenGroupsScript = R"PY(
import sys
from collections import Counter
from netgen.meshing import Mesh
for path in sys.argv[1:]:
  try:
    m = Mesh(); m.Load(path)
  except Exception as e:
    print('FAILED', repr(e).replace('\n', ' '), flush=True); continue
  print('FILE')
  c = Counter()
  if m.dim == 3:
    for el in m.Elements3D(): c['tetra domain', el.index] += 1
    for el in m.Elements2D():
      fd = m.FaceDescriptor(el.index)
      c['triangle entity', el.index] += 1
      c['triangle bc', fd.bc] += 1
      c['triangle surface', fd.surfnr + 1] += 1
    for i in range(1, m.GetNFaceDescriptors() + 1):
      fd = m.FaceDescriptor(i)
      if fd.bcname != 'default': print('N', 2, fd.bc, fd.bcname)
    doms = sorted({el.index for el in m.Elements3D()})
  else:
    for el in m.Elements2D(): c['triangle domain', el.index] += 1
    for el in m.Elements1D(): c['line bc', el.index] += 1
    for b in sorted({el.index for el in m.Elements1D()}):
      try: n = m.GetBCName(b - 1)
      except Exception as e: n = 'MISSING(%s)' % e  # a bc past Netgen's list
      if n != 'default': print('N', 1, b, n)
    doms = sorted({el.index for el in m.Elements2D()})
  for d in doms:
    n = m.GetMaterial(d)
    if n and n != 'default': print('N', m.dim, d, n)
  for (k, v), n in sorted(c.items()): print('C', k, v, n)
  print('END', flush=True)
)PY";

inline std::vector<Groups> parse_groups(const std::string& log) {
  std::vector<Groups> out;
  std::istringstream in(log);
  Groups cur;
  bool open = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "FILE") {
      cur = Groups{};
      open = true;
    } else if (line == "END" && open) {
      cur.ok = true;
      out.push_back(cur);
      open = false;
    } else if (line.rfind("FAILED ", 0) == 0) {
      Groups g;
      g.error = line.substr(7);
      out.push_back(g);
    } else if (open && line.rfind("C ", 0) == 0) {
      std::istringstream r(line.substr(2));
      std::string type, key;
      long long number = 0, count = 0;
      if (r >> type >> key >> number >> count) cur.counts[type + " " + key][number] += count;
    } else if (open && line.rfind("N ", 0) == 0) {
      std::istringstream r(line.substr(2));
      int dim = 0, number = 0;
      std::string name;
      if (r >> dim >> number && std::getline(r >> std::ws, name)) cur.names[{dim, number}] = name;
    }
  }
  return out;
}

// Whether the tool's groups reader is installed (Gmsh: its Python API).
inline bool groups_available(Tool t, std::string& why) {
  if (t != Tool::Gmsh) return available(t, why);
  why = "python3-gmsh not installed (apt-get install python3-gmsh)";
  return std::system("/usr/bin/python3 -c 'import gmsh' >/dev/null 2>&1") == 0;
}

// One Groups per file (fewer: the script died, see log).
inline std::vector<Groups> load_groups(Tool t, const std::vector<std::string>& files,
                                       const std::filesystem::path& work, std::string& log) {
  const char* script = t == Tool::Meshio ? kMeshioGroupsScript : t == Tool::Gmsh ? kGmshGroupsScript
                                                                                 : kNetgenGroupsScript;
  const std::filesystem::path py = work / (std::string("groups_") + name(t) + ".py");
  { std::ofstream(py) << script; }
  std::string cmd = "/usr/bin/python3 " + py.string();
  for (const std::string& f : files) cmd += " '" + f + "'";
  log = run_command(cmd + " 2>&1");
  return parse_groups(log);
}

}  // namespace peer
