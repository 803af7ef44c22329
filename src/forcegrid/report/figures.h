#pragma once
// The pictures of a run (PNG): the grid in plan, elevation and 3D; E(T) as colour; the rod-length
// histogram with its admissible band; the trajectories over the principal-force field; and, when
// the frame ran, rods coloured by axial force, by utilisation and by section.
#include <array>
#include <string>
#include <vector>

#include "forcegrid/core/grid.h"

namespace forcegrid {

struct FigureData {
  Grid grid;
  double h = 2, h_min = 1.5, h_max = 3;
  std::vector<double> triangle_et;  //!< #triangles E(T) (or empty)
  // The shell analysis (or empty): FE mesh and the larger principal force magnitude at its nodes.
  std::vector<Vec3> fe_xyz;
  std::vector<std::array<int, 3>> fe_triangles;
  std::vector<double> fe_force;  //!< #FE nodes max(|N1|, |N2|) [kN/m]
  std::vector<std::vector<Vec3>> trajectories;
  // The frame (or empty): per rod of grid.
  std::vector<double> rod_axial_kn, rod_utilisation;
  std::vector<int> rod_section;
  std::vector<std::string> section_names;
};

struct Figure {
  std::string file, title;
};

//! Writes the pictures the data allows into dir; returns them in reading order.
std::vector<Figure> write_figures(const FigureData& data, const std::string& dir);

}  // namespace forcegrid
