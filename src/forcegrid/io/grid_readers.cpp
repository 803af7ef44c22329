#include "forcegrid/io/grid_readers.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "forcegrid/core/errors.h"
#include "forcegrid/io/line_reader.h"

namespace forcegrid {
namespace {

template <class T>
T parse(std::istringstream& s, Lines& lines, const char* what) {
  T value;
  if (!(s >> value)) lines.fail(std::string("expected ") + what);
  if constexpr (std::is_floating_point_v<T>)
    if (!std::isfinite(value)) lines.fail(std::string(what) + " is not finite");
  return value;
}

constexpr long kMaxItems = 50'000'000;  // refuse absurd counts instead of exhausting memory

long parse_count(std::istringstream& s, Lines& lines, const char* what) {
  long n = parse<long>(s, lines, what);
  if (n < 0 || n > kMaxItems) lines.fail(std::string(what) + " out of range");
  return n;
}

//! Keeps the nodes the panels use, in order of first appearance index, and renumbers.
Grid compact(std::vector<Vec3> xyz, std::vector<std::array<int, 3>> triangles,
             std::vector<std::vector<int>> polygons = {}) {
  std::vector<int> index(xyz.size(), -1);
  Grid g;
  std::vector<int> used(xyz.size(), 0);
  for (const auto& t : triangles)
    for (int v : t) used[v] = 1;
  for (const auto& p : polygons)
    for (int v : p) used[v] = 1;
  for (size_t i = 0; i < xyz.size(); ++i)
    if (used[i]) {
      index[i] = g.node_count();
      g.xyz.push_back(xyz[i]);
    }
  for (auto& t : triangles) {
    for (int& v : t) v = index[v];
    g.triangles.push_back(t);
  }
  for (auto& p : polygons) {
    for (int& v : p) v = index[v];
    g.polygons.push_back(std::move(p));
  }
  rebuild_rods(g);
  return g;
}

Grid read_obj(const std::string& path) {
  Lines lines(path);
  std::vector<Vec3> xyz;
  std::vector<std::array<int, 3>> tris;
  std::vector<std::vector<int>> polygons;
  std::vector<std::array<int, 2>> rods;
  std::string line;
  auto index = [&](const std::string& token) {
    std::string head = token.substr(0, token.find('/'));
    long v = 0;
    size_t used = 0;
    try {
      v = std::stol(head, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != head.size() || head.empty()) lines.fail("bad vertex index '" + token + "'");
    long n = static_cast<long>(xyz.size());
    long i = v > 0 ? v - 1 : n + v;
    if (v == 0 || i < 0 || i >= n) lines.fail("vertex index " + head + " out of range");
    return static_cast<int>(i);
  };
  while (lines.next(line)) {
    std::istringstream s(line);
    std::string key;
    if (!(s >> key) || key[0] == '#') continue;
    if (key == "v") {
      double x = parse<double>(s, lines, "x"), y = parse<double>(s, lines, "y"), z = parse<double>(s, lines, "z");
      if (static_cast<long>(xyz.size()) >= kMaxItems) lines.fail("too many vertices");
      xyz.emplace_back(x, y, z);
    } else if (key == "f" || key == "l") {
      std::vector<int> ids;
      std::string token;
      while (s >> token) ids.push_back(index(token));
      if (key == "f") {
        if (ids.size() < 3) lines.fail("a face needs at least 3 vertices");
        std::vector<int> sorted = ids;
        std::sort(sorted.begin(), sorted.end());
        if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) lines.fail("a face repeats a vertex");
        if (ids.size() == 3)
          tris.push_back({ids[0], ids[1], ids[2]});
        else
          polygons.push_back(std::move(ids));
      } else {
        if (ids.size() < 2) lines.fail("a line needs at least 2 vertices");
        for (size_t k = 0; k + 1 < ids.size(); ++k)
          if (ids[k] != ids[k + 1]) rods.push_back({std::min(ids[k], ids[k + 1]), std::max(ids[k], ids[k + 1])});
      }
    }
  }
  if (!tris.empty() || !polygons.empty()) return compact(std::move(xyz), std::move(tris), std::move(polygons));
  if (rods.empty()) throw InvalidInput(path + ": no faces or lines: not a grid");
  Grid g;
  g.xyz = std::move(xyz);
  std::sort(rods.begin(), rods.end());
  rods.erase(std::unique(rods.begin(), rods.end()), rods.end());
  g.rods = std::move(rods);
  g.rod_tags.assign(g.rods.size(), RodTag::interior);
  return g;
}

//! Gmsh's MSH 2.2 and 4.1 (ASCII): the $Nodes and the triangles and quadrangles of $Elements.
class MshReader {
 public:
  explicit MshReader(const std::string& path) : path_(path), lines_(path) {}

  Grid read() {
    std::string line;
    while (lines_.next(line)) {
      if (line == "$MeshFormat") format();
      if (line == "$Nodes") nodes();
      if (line == "$Elements") elements();
    }
    if (tris_.empty() && polygons_.empty()) throw InvalidInput(path_ + ": no triangles or quadrangles: not a grid");
    return compact(std::move(xyz_), std::move(tris_), std::move(polygons_));
  }

 private:
  std::string path_;
  Lines lines_;
  double version_ = 0;
  std::unordered_map<long, int> node_index_;
  std::vector<Vec3> xyz_;
  std::vector<std::array<int, 3>> tris_;
  std::vector<std::vector<int>> polygons_;

  void format() {
    std::istringstream s(lines_.next_required("the format line"));
    version_ = parse<double>(s, lines_, "version");
    int binary = parse<int>(s, lines_, "file type");
    if (binary != 0) lines_.fail("binary MSH is not supported: save as ASCII");
    if (!(version_ >= 2.0 && version_ < 3.0) && !(version_ >= 4.0 && version_ < 5.0))
      lines_.fail("MSH version " + std::to_string(version_) + " is not supported (2.2 or 4.1)");
  }

  void add_node(long tag, std::istringstream& s) {
    double x = parse<double>(s, lines_, "x"), y = parse<double>(s, lines_, "y"), z = parse<double>(s, lines_, "z");
    if (!node_index_.emplace(tag, static_cast<int>(xyz_.size())).second)
      lines_.fail("node " + std::to_string(tag) + " defined twice");
    xyz_.emplace_back(x, y, z);
  }

  void nodes() {
    if (version_ == 0) lines_.fail("$Nodes before $MeshFormat");
    std::istringstream head(lines_.next_required("the node count"));
    if (version_ < 3) {
      long n = parse_count(head, lines_, "node count");
      for (long i = 0; i < n; ++i) {
        std::istringstream s(lines_.next_required("a node"));
        long tag = parse<long>(s, lines_, "node tag");
        add_node(tag, s);
      }
      return;
    }
    long blocks = parse_count(head, lines_, "block count");
    for (long b = 0; b < blocks; ++b) {
      std::istringstream bh(lines_.next_required("a node block"));
      parse<int>(bh, lines_, "entity dimension");
      parse<int>(bh, lines_, "entity tag");
      parse<int>(bh, lines_, "parametric flag");
      long n = parse_count(bh, lines_, "nodes in block");
      std::vector<long> tags(n);
      for (long i = 0; i < n; ++i) {
        std::istringstream s(lines_.next_required("a node tag"));
        tags[i] = parse<long>(s, lines_, "node tag");
      }
      for (long i = 0; i < n; ++i) {
        std::istringstream s(lines_.next_required("node coordinates"));
        add_node(tags[i], s);
      }
    }
  }

  int node_of(long tag) {
    auto it = node_index_.find(tag);
    if (it == node_index_.end()) lines_.fail("element refers to unknown node " + std::to_string(tag));
    return it->second;
  }

  //! An element's nodes (type 2: triangle, 3: quadrangle; other types are skipped).
  void add_element(int type, std::istringstream& s) {
    if (type == 2) {
      std::array<int, 3> t;
      for (int& v : t) v = node_of(parse<long>(s, lines_, "node tag"));
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) lines_.fail("a triangle repeats a node");
      tris_.push_back(t);
    } else if (type == 3) {
      std::vector<int> q(4);
      for (int& v : q) v = node_of(parse<long>(s, lines_, "node tag"));
      std::vector<int> sorted = q;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) lines_.fail("a quadrangle repeats a node");
      polygons_.push_back(std::move(q));
    }
  }

  void elements() {
    if (version_ == 0) lines_.fail("$Elements before $MeshFormat");
    std::istringstream head(lines_.next_required("the element count"));
    if (version_ < 3) {
      long n = parse_count(head, lines_, "element count");
      for (long i = 0; i < n; ++i) {
        std::istringstream s(lines_.next_required("an element"));
        parse<long>(s, lines_, "element tag");
        int type = parse<int>(s, lines_, "element type");
        int ntags = parse<int>(s, lines_, "tag count");
        if (ntags < 0 || ntags > 64) lines_.fail("tag count out of range");
        for (int k = 0; k < ntags; ++k) parse<long>(s, lines_, "tag");
        add_element(type, s);
      }
      return;
    }
    long blocks = parse_count(head, lines_, "block count");
    for (long b = 0; b < blocks; ++b) {
      std::istringstream bh(lines_.next_required("an element block"));
      parse<int>(bh, lines_, "entity dimension");
      parse<int>(bh, lines_, "entity tag");
      int type = parse<int>(bh, lines_, "element type");
      long n = parse_count(bh, lines_, "elements in block");
      for (long i = 0; i < n; ++i) {
        std::istringstream s(lines_.next_required("an element"));
        parse<long>(s, lines_, "element tag");
        add_element(type, s);
      }
    }
  }
};

Grid read_msh(const std::string& path) { return MshReader(path).read(); }

}  // namespace

Grid read_grid(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InvalidInput("cannot read '" + path + "': no such file");
  if (ext == ".obj") return read_obj(path);
  if (ext == ".msh") return read_msh(path);
  throw InvalidInput("'" + path + "': unknown grid file type '" + ext + "' (use .obj or .msh)");
}

}  // namespace forcegrid
