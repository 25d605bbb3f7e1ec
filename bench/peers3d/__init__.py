"""The pieces of bench/compare_peers_3d.py (volume meshing: ours against
Netgen, Gmsh and TetGen), one module per concern; --self-test checks
that bench/'s import graph has no cycle.

cases       inputs, h per row, closed-form volumes, tools and labels
quality     tet_stats: dihedral angles, radius ratio, volume (numpy)
geo         the .geo reader; the file as Netgen reads it
occ         the .geo rebuilt with OpenCASCADE for Gmsh; Gmsh's sizes
measure     a process's wall, CPU and peak RSS, with a timeout
meshfiles   .smesh out, a mesh file's tets in
worker      Netgen and Gmsh inside a fresh process (--worker)
runners     one run of each tool, from the parent process
runcsv      a run's CSV, written and read
table       the markdown table, written and read back
goals       issue 8's goals judged from the rows
runloop     one row: the tools' runs interleaved, medians, deadline
join        several runs' tables joined into one (--join)
calibrate   equal-count mode: the search for h at a target tet count, its cache
equal       equal-count mode: the rows, their table, agreement and issue 18's goals
imports     bench/'s import graph and its cycles
selftest    --self-test
"""
