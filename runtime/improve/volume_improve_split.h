// 3D mesh improvement on several threads (issue 18, "threads inside one
// domain"; section 7's steps, unchanged, on parts of the mesh).
//
// The tets are cut into o.regions slabs of equal tet counts along the
// mesh's longest axis (by centroid). Each slab becomes a mesh of its own in
// which every point that also lies in another slab's tet is frozen (fixed),
// and every face of three frozen points is protected, so nothing a slab
// does can reach another: its outer faces and the points on them stay where
// they are. The slabs are improved side by side, with every step of
// improve_data, and taken back in slab order. Then the seam: the tets that
// touch a frozen point are improved once more as one part (now those points
// are free), everything around it frozen the same way.
//
// The result depends on o.regions and never on o.threads: each part is
// improved from its own copy of the data, by the same serial code, and the
// parts are merged in a fixed order.
#pragma once

#include <functional>
#include <vector>

#include "improve/volume_improve.h"

namespace mg::improve {

// A part of a VolumeData as one of its own: `global` maps its points to the
// whole mesh's (points added by edge splits come after and have none).
struct VolumePart {
  VolumeData d;
  std::vector<Index> global;
};

// Slot labels 0..k-1: k slabs of equal live-tet counts along the longest
// axis of the tets' points, by centroid, ties by slot; dead slots -1. The
// same for any `threads` (fixed blocks side by side).
std::vector<int> slab_labels(const VolumeData& d, int k, int threads = 1);
// The tets of slot label `label` (labels per slot of `whole`, -1 for none)
// as a part. frozen[p]: p has tets of more than one label (see frozen_points).
// `threads`: the part's tets are found over blocks side by side (the same
// part for any count).
VolumePart extract_part(const VolumeData& whole, const std::vector<int>& label, int part,
                        const std::vector<char>& frozen, int threads = 1);
// Per point of `whole`: whether its live tets carry more than one label
// (blocks of points side by side on `threads`).
std::vector<char> frozen_points(const VolumeData& whole, const std::vector<int>& label, int threads = 1);
// The same from scans of the tets: for a `whole` without stars (blocks of
// tets side by side on `threads`; the same points for any count).
std::vector<char> frozen_points_by_tets(const VolumeData& whole, const std::vector<int>& label, int threads = 1);
// volume_data(m) with its stars built side by side on `threads` (the same
// data).
VolumeData volume_data(const Mesh& m, int threads);
// The whole mesh again: the tets of no part as they were (slot order), then
// each part's live tets in part order; moved points written back, points a
// part added appended (free) in part order.
// `threads`: the stars are built side by side (the same data for any count).
// stars false: none are built (a mesh only read by extract_part,
// frozen_points_by_tets and merge_parts, as the slabs' merge before the
// seam: its stars were a third of that merge).
VolumeData merge_parts(const VolumeData& whole, const std::vector<int>& label, const std::vector<VolumePart>& parts,
                       int threads = 1, bool stars = true);
// The same into `out`, a VolumeData made fresh but for its arrays xyz, tet,
// domain, alive, fixed and star, which may hold anything (another mesh's:
// their room is reused, their contents replaced). out must not be whole.
void merge_parts_into(VolumeData& out, const VolumeData& whole, const std::vector<int>& label,
                      const std::vector<VolumePart>& parts, int threads = 1, bool stars = true);

// improve_data over o.regions slabs (o.threads side by side), then the seam.
// beside_seam (if set) runs on a thread of its own while the seam (one
// thread's work) is improved; its exception is rethrown here.
void improve_data_split(VolumeData& d, const SizeAt& h, const VolumeImproveOptions& o, VolumeImproveStats& st,
                        const std::function<void()>& beside_seam = {});

}  // namespace mg::improve
