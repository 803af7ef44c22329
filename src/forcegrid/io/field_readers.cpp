#include "forcegrid/io/field_readers.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "forcegrid/io/line_reader.h"

namespace forcegrid {

PrincipalDirections read_principal_directions(const std::string& path) {
  Lines lines(path);
  std::vector<std::string> header = csv_cells(lines.next_required("the header line"));
  std::map<std::string, size_t> column;
  for (size_t i = 0; i < header.size(); ++i) column.emplace(header[i], i);
  const char* needed[] = {"x", "y", "z", "d1x", "d1y", "d1z", "d2x", "d2y", "d2z"};
  size_t at[9];
  for (int k = 0; k < 9; ++k) {
    auto it = column.find(needed[k]);
    if (it == column.end())
      lines.fail(std::string("no column '") + needed[k] + "' (needs x,y,z,d1x,d1y,d1z,d2x,d2y,d2z)");
    at[k] = it->second;
  }
  auto iso = column.find("isotropic");
  constexpr size_t kMaxRows = 50'000'000;
  PrincipalDirections f;
  std::string line;
  while (lines.next(line)) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (f.xyz.size() >= kMaxRows) lines.fail("more than 50 million rows");
    std::vector<std::string> cells = csv_cells(line);
    double v[9];
    for (int k = 0; k < 9; ++k) {
      if (at[k] >= cells.size()) lines.fail(std::string("row has no value for '") + needed[k] + "'");
      const std::string& c = cells[at[k]];
      char* end = nullptr;
      errno = 0;
      v[k] = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v[k]))
        lines.fail(std::string("'") + needed[k] + "' = '" + c + "' is not a finite number");
    }
    Vec3 d1(v[3], v[4], v[5]), d2(v[6], v[7], v[8]);
    bool isotropic = d1.norm() == 0 || d2.norm() == 0;
    if (iso != column.end() && iso->second < cells.size()) {
      const std::string& c = cells[iso->second];
      if (c != "0" && c != "1") lines.fail("'isotropic' = '" + c + "' must be 0 or 1");
      isotropic = isotropic || c == "1";
    }
    f.xyz.emplace_back(v[0], v[1], v[2]);
    f.d1.push_back(isotropic ? Vec3::Zero() : Vec3(d1.normalized()));
    f.d2.push_back(isotropic ? Vec3::Zero() : Vec3(d2.normalized()));
    f.isotropic.push_back(isotropic);
  }
  if (f.xyz.empty()) lines.fail("no rows after the header");
  return f;
}

}  // namespace forcegrid
