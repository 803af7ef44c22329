#include "forcegrid/io/catalogue_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "forcegrid/io/line_reader.h"

namespace forcegrid {

std::vector<Section> read_catalogue(const std::string& path) {
  Lines lines(path);
  std::vector<std::string> header = csv_cells(lines.next_required("the header line"));
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < header.size(); ++i) col.emplace(header[i], i);
  for (const char* need : {"type", "b_mm"})
    if (!col.count(need)) lines.fail(std::string("no column '") + need + "' (needs name,type,b_mm,h_mm,t_mm)");
  std::vector<Section> out;
  std::string line;
  while (lines.next(line)) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (out.size() >= 100000) lines.fail("more than 100000 sections");
    std::vector<std::string> cells = csv_cells(line);
    auto cell = [&](const char* key) -> std::string {
      auto it = col.find(key);
      return it != col.end() && it->second < cells.size() ? cells[it->second] : "";
    };
    auto mm = [&](const char* key) {
      std::string c = cell(key);
      char* end = nullptr;
      errno = 0;
      double v = std::strtod(c.c_str(), &end);
      if (c.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || v <= 0)
        lines.fail(std::string("'") + key + "' = '" + c + "' must be a positive number of millimetres");
      return v * 1e-3;
    };
    const std::string type = cell("type");
    Section s;
    try {
      if (type == "rhs")
        s = rhs(mm("b_mm"), mm("h_mm"), mm("t_mm"));
      else if (type == "chs")
        s = chs(mm("b_mm"), mm("t_mm"));
      else if (type == "rect")
        s = solid_rectangle(mm("b_mm"), mm("h_mm"));
      else if (type == "round")
        s = solid_round(mm("b_mm"));
      else
        lines.fail("'type' = '" + type + "' must be rhs, chs, rect or round");
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      if (what.rfind(path, 0) == 0) throw;
      lines.fail(what);
    }
    if (!cell("name").empty()) s.name = cell("name");
    out.push_back(s);
  }
  if (out.empty()) lines.fail("no sections after the header");
  sort_by_mass(out);
  return out;
}

}  // namespace forcegrid
