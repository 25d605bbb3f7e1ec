// Loading mesh files with the real programs people use (issue 7, "Formats"):
// meshio (every format), Netgen 6.2 (python3-netgen: .vol) and Gmsh 4.8
// (.msh 4.1/2.2, .mesh, .stl). Each tool reports, per file, what it read:
// points, tets, triangles, line elements, the signed tet volume and the
// triangle area, so a test can compare them with our own figures.
//
//   std::string why;
//   if (!peer::available(peer::Tool::Gmsh, why)) GTEST_SKIP() << why;
//   std::vector<peer::Loaded> got = peer::load(peer::Tool::Gmsh, {"a.msh", "a.stl"});
//
// One tool process for all files where the tool allows it (meshio's and
// Netgen's imports dominate their time); Gmsh merges each file and saves
// everything it read as .msh 2.2 (Mesh.SaveAll), and the saved file is
// counted by a small independent parser here, so what is tested is Gmsh's
// reading.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace peer {

enum class Tool { Meshio, Netgen, Gmsh };

inline const char* name(Tool t) {
  switch (t) {
    case Tool::Meshio: return "meshio";
    case Tool::Netgen: return "netgen";
    case Tool::Gmsh: return "gmsh";
  }
  return "?";
}

struct Counts {
  long long points = -1, tets = -1, triangles = -1, lines = -1;
  double volume = 0;  // sum of signed tet volumes (positive: orientation kept)
  double area = 0;    // sum of triangle areas
};

struct Loaded {
  bool ok = false;
  Counts counts;
  std::string error;  // the tool's output when it did not read the file
};

inline std::string run_command(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out;
}

// Whether the tool is installed; `why` says what to install when not.
inline bool available(Tool t, std::string& why) {
  switch (t) {
    case Tool::Meshio:
      why = "python3-meshio not installed (apt-get install python3-meshio)";
      return std::system("/usr/bin/python3 -c 'import meshio' >/dev/null 2>&1") == 0;
    case Tool::Netgen:
      why = "python3-netgen not installed (apt-get install python3-netgen)";
      return std::system("/usr/bin/python3 -c 'import netgen.meshing' >/dev/null 2>&1") == 0;
    case Tool::Gmsh:
      why = "gmsh not installed (apt-get install gmsh)";
      return std::system("command -v gmsh >/dev/null 2>&1") == 0;
  }
  return false;
}

inline bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

// The formats each tool reads.
inline bool reads(Tool t, const std::string& path) {
  switch (t) {
    case Tool::Meshio: return true;
    case Tool::Netgen: return ends_with(path, ".vol");
    case Tool::Gmsh: return ends_with(path, ".msh") || ends_with(path, ".mesh") || ends_with(path, ".stl");
  }
  return false;
}

// Each script prints "RESULT points tets triangles lines volume area" or
// "FAILED message" per file, in order.
inline const char* kMeshioScript = R"PY(
import sys, meshio, numpy as np
for path in sys.argv[1:]:
  try:
    m = meshio.read(path)
  except Exception as e:
    print('FAILED', repr(e).replace('\n', ' '), flush=True); continue
  P = np.asarray(m.points, dtype=float)
  if P.shape[1] == 2: P = np.hstack([P, np.zeros((len(P), 1))])
  n = {'tetra': 0, 'triangle': 0, 'line': 0}
  vol = 0.0; area = 0.0
  for c in m.cells:
    if c.type in n: n[c.type] += len(c.data)
    if c.type == 'tetra':
      a, b, cc, d = (P[c.data[:, i]] for i in range(4))
      vol += np.einsum('ij,ij->i', np.cross(b - a, cc - a), d - a).sum() / 6
    if c.type == 'triangle':
      a, b, cc = (P[c.data[:, i]] for i in range(3))
      area += np.linalg.norm(np.cross(b - a, cc - a), axis=1).sum() / 2
  print('RESULT', len(P), n['tetra'], n['triangle'], n['line'], repr(vol), repr(area), flush=True)
)PY";

// Netgen numbers points from 1 and orients tets the other way round
// (volume = -det / 6 is positive for our positive tets).
inline const char* kNetgenScript = R"PY(
import sys
from netgen.meshing import Mesh
def sub(a, b): return [a[i] - b[i] for i in range(3)]
def cross(u, v): return [u[1]*v[2]-u[2]*v[1], u[2]*v[0]-u[0]*v[2], u[0]*v[1]-u[1]*v[0]]
for path in sys.argv[1:]:
  try:
    m = Mesh(); m.Load(path)
  except Exception as e:
    print('FAILED', repr(e).replace('\n', ' '), flush=True); continue
  P = [tuple(p.p) + (0.0,) * (3 - len(tuple(p.p))) for p in m.Points()]
  vol = 0.0; area = 0.0
  for el in m.Elements3D():
    a, b, c, d = (P[v.nr - 1] for v in el.vertices)
    w = sub(d, a); x = cross(sub(b, a), sub(c, a))
    vol -= sum(x[i] * w[i] for i in range(3)) / 6
  for el in m.Elements2D():
    a, b, c = (P[v.nr - 1] for v in el.vertices)
    x = cross(sub(b, a), sub(c, a))
    area += sum(t * t for t in x) ** 0.5 / 2
  print('RESULT', len(P), len(m.Elements3D()), len(m.Elements2D()), len(m.Elements1D()), repr(vol), repr(area), flush=True)
)PY";

// Counts a Gmsh 2.2 ASCII file as Gmsh saved it (element types 4 tet,
// 2 triangle, 1 line).
inline const char* kMsh22Script = R"PY(
import sys
def sub(a, b): return [a[i] - b[i] for i in range(3)]
def cross(u, v): return [u[1]*v[2]-u[2]*v[1], u[2]*v[0]-u[0]*v[2], u[0]*v[1]-u[1]*v[0]]
for path in sys.argv[1:]:
  try:
    lines = iter(open(path).read().split('\n'))
    P = {}; n = {4: 0, 2: 0, 1: 0}; vol = 0.0; area = 0.0; seen = False
    for line in lines:
      if line.strip() == '$Nodes':
        for _ in range(int(next(lines))):
          t = next(lines).split(); P[int(t[0])] = tuple(map(float, t[1:4]))
      elif line.strip() == '$Elements':
        seen = True
        for _ in range(int(next(lines))):
          t = list(map(int, next(lines).split())); typ = t[1]; X = [P[i] for i in t[3 + t[2]:]]
          if typ not in n: continue
          n[typ] += 1
          if typ == 4:
            x = cross(sub(X[1], X[0]), sub(X[2], X[0])); w = sub(X[3], X[0])
            vol += sum(x[i] * w[i] for i in range(3)) / 6
          if typ == 2:
            x = cross(sub(X[1], X[0]), sub(X[2], X[0])); area += sum(t * t for t in x) ** 0.5 / 2
    if not seen: raise ValueError('gmsh wrote no elements')
    print('RESULT', len(P), n[4], n[2], n[1], repr(vol), repr(area), flush=True)
  except Exception as e:
    print('FAILED', repr(e).replace('\n', ' '), flush=True)
)PY";

// Runs `script` over `files`; one Loaded per file. `work` holds the script.
inline std::vector<Loaded> run_script(const char* script, const std::vector<std::string>& files,
                                      const std::filesystem::path& work, std::string& log) {
  const std::filesystem::path py = work / "peer_tool.py";
  { std::ofstream(py) << script; }
  std::string cmd = "/usr/bin/python3 " + py.string();
  for (const std::string& f : files) cmd += " '" + f + "'";
  log = run_command(cmd + " 2>&1");
  std::vector<Loaded> out;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    Loaded l;
    if (line.rfind("RESULT ", 0) == 0) {
      std::istringstream r(line.substr(7));
      r >> l.counts.points >> l.counts.tets >> l.counts.triangles >> l.counts.lines >> l.counts.volume >>
          l.counts.area;
      l.ok = static_cast<bool>(r);
      if (!l.ok) l.error = "unreadable line: " + line;
    } else if (line.rfind("FAILED ", 0) == 0) {
      l.error = line.substr(7);
    } else {
      continue;  // the tool's own chatter
    }
    out.push_back(l);
  }
  return out;  // fewer than files.size() entries: the script died (see log)
}

// Loads each file with the tool (files it does not read are the caller's
// business: see reads()). `work` is a scratch folder.
inline std::vector<Loaded> load(Tool t, const std::vector<std::string>& files, const std::filesystem::path& work,
                                std::string& log) {
  if (t == Tool::Meshio) return run_script(kMeshioScript, files, work, log);
  if (t == Tool::Netgen) return run_script(kNetgenScript, files, work, log);
  // Gmsh: one run of a .geo script that merges each file, saves it as 2.2
  // ASCII and deletes the model (Gmsh's start-up costs ~0.3 s), then count
  // what it saved. Printf marks where each file's messages begin.
  std::vector<std::string> saved;
  const std::filesystem::path geo = work / "peer_gmsh.geo";
  {
    std::ofstream g(geo);
    g << "Mesh.SaveAll = 1;\nMesh.MshFileVersion = 2.2;\n";
    for (size_t i = 0; i < files.size(); ++i) {
      const std::string out = (work / ("gmsh_" + std::to_string(i) + ".msh")).string();
      std::filesystem::remove(out);
      g << "Printf(\"PEER_FILE %g\", " << i << ");\nMerge \"" << files[i] << "\";\nSave \"" << out
        << "\";\nDelete Model;\n";
      saved.push_back(out);
    }
  }
  const std::string said = run_command("gmsh -nopopup '" + geo.string() + "' -parse_and_exit 2>&1");
  std::vector<Loaded> res = run_script(kMsh22Script, saved, work, log);
  // An error or warning of Gmsh's reader fails the file even if it saved
  // something.
  for (size_t i = 0; i < res.size(); ++i) {
    const size_t from = said.find("PEER_FILE " + std::to_string(i) + "\n");
    const size_t to = said.find("PEER_FILE " + std::to_string(i + 1) + "\n");
    const std::string mine = from == std::string::npos ? said : said.substr(from, to == std::string::npos ? std::string::npos : to - from);
    if (mine.find("Error") != std::string::npos || mine.find("Warning") != std::string::npos) {
      res[i].ok = false;
      res[i].error = "gmsh: " + mine;
    }
  }
  log = said + log;
  return res;
}

}  // namespace peer
