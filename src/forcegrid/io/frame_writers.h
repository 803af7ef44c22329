#pragma once
// The sized frame: members.csv with the section and forces of every member, frame.vtu (rods as VTK
// lines with N, moments, utilisation and section as cell data; displacements as point data).
#include <filesystem>

#include "forcegrid/core/grid.h"
#include "forcegrid/frame/sizing.h"

namespace forcegrid {

//! A sized frame's results per member, as the writers take them.
struct MemberResults {
  Eigen::VectorXd displacement;             //!< 6 #nodes: of the combination the figures are for
  std::vector<MemberForces> forces;         //!< #members: of each member's governing combination
  std::vector<double> utilisation;          //!< #members: the largest over the ultimate combinations
  std::vector<std::string> governing_term;  //!< #members: u's largest term (frame/sizing.h)
  std::vector<std::string> combination;     //!< #members: the governing combination's name
  //! Each ultimate combination's name and u of every member under it.
  std::vector<std::pair<std::string, std::vector<double>>> by_combination;
};

//! members.csv: id,node_a,node_b,length_m,tag,section,N_kn,My_knm,Mz_knm,T_knm,utilisation,governing,
//! combination: the forces of the combination that governs the member, u, u's largest term and that
//! combination's name. The model's members are grid's rods in order.
void write_frame_members_csv(const Grid& grid, const FrameModel& model, const MemberResults& results,
                             const std::filesystem::path& path);
//! frame.vtu: the rods as VTK lines; point data the displacement, cell data u, the governing
//! combination's N and moments, its index (among by_combination), u under each ultimate combination
//! ("u NAME") and the section's width and height.
void write_frame_vtu(const FrameModel& model, const MemberResults& results, const std::filesystem::path& path);

}  // namespace forcegrid
