#pragma once
// A text file opened for writing that closes itself; writers format with printf (locale-free) and
// numbers with Num. Internal to io/.
#include <charconv>
#include <cstdio>
#include <filesystem>

#include "forcegrid/core/errors.h"
#include "forcegrid/core/types.h"

namespace forcegrid {

struct TextFile {
  std::FILE* f;
  explicit TextFile(const std::filesystem::path& p) : f(std::fopen(p.c_str(), "w")) {
    if (!f) throw InvalidInput("cannot write '" + p.string() + "'");
  }
  ~TextFile() { std::fclose(f); }
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;
};

//! x as printf's "%.{digits}g" writes it, character for character (the C++ standard defines
//! std::to_chars's general format so), for "%s" in a format: glibc's printf of a double works in
//! multiple precision and took most of the second that writing a 60 000-triangle grid's files took.
class Num {
 public:
  Num(double x, int digits) {
    // 17 significant digits, a sign, a point and an exponent of three digits fit in 24 characters.
    *std::to_chars(text_, text_ + sizeof text_ - 1, x, std::chars_format::general, digits).ptr = '\0';
  }
  const char* c() const { return text_; }

 private:
  char text_[32];
};

//! One line "x y z" of v's coordinates to `digits` significant digits, after prefix.
inline void write_xyz(std::FILE* f, const char* prefix, const Vec3& v, int digits) {
  std::fprintf(f, "%s%s %s %s\n", prefix, Num(v.x(), digits).c(), Num(v.y(), digits).c(), Num(v.z(), digits).c());
}

//! A VTK XML UnstructuredGrid file (ParaView's .vtu, ASCII) up to its points' coordinates: the
//! header, the piece's counts and the opening of the points' array.
inline void begin_vtu(std::FILE* f, size_t points, size_t cells) {
  std::fprintf(
      f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
  std::fprintf(f, "<UnstructuredGrid>\n<Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n", points, cells);
  std::fprintf(f, "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
}

//! After the points: closes their array and opens the cells' connectivity.
inline void begin_vtu_cells(std::FILE* f) {
  std::fprintf(f,
               "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n");
}

}  // namespace forcegrid
