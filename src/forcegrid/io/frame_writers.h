#pragma once
// The sized frame: members.csv with the section and forces of every member, frame.vtu (rods as VTK
// lines with N, moments, utilisation and section as cell data; displacements as point data).
#include <filesystem>

#include "forcegrid/core/grid.h"
#include "forcegrid/frame/sizing.h"

namespace forcegrid {

//! members.csv: id,node_a,node_b,length_m,tag,section,N_kn,My_knm,Mz_knm,T_knm,utilisation,governing,
//! combination: the forces of the combination that governs the member (forces), u, u's largest term
//! (frame/sizing.h) and that combination's name. The model's members are grid's rods in order.
void write_frame_members_csv(const Grid& grid, const FrameModel& model, const std::vector<MemberForces>& forces,
                             const std::vector<double>& utilisation, const std::vector<std::string>& governing,
                             const std::vector<std::string>& combination, const std::filesystem::path& path);
void write_frame_vtu(const FrameModel& model, const SizingResult& sizing, const std::filesystem::path& path);

}  // namespace forcegrid
