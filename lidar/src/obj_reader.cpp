#include "skydome/lidar/obj_reader.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mesh_builder.hpp"
#include "skydome/core/error.hpp"

namespace skydome {
namespace {

class ObjParser {
 public:
  explicit ObjParser(std::string path) : path_(std::move(path)) {
    current_object_ = std::filesystem::path(path_).stem().string();
  }

  TriangleMesh Parse() {
    std::ifstream in(path_);
    if (!in) throw InputError("OBJ file '" + path_ + "': cannot be opened");
    std::string line;
    while (std::getline(in, line)) {
      ++line_number_;
      ParseLine(line);
    }
    return builder_.Take();
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError("OBJ file '" + path_ + "' line " + std::to_string(line_number_) + ": " + what);
  }

  void ParseLine(const std::string& line) {
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword) || keyword[0] == '#') return;
    if (keyword == "v") {
      ParseVertex(words);
    } else if (keyword == "f") {
      ParseFace(words);
    } else if (keyword == "o" || keyword == "g") {
      std::string name;
      std::getline(words >> std::ws, name);
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
      if (!name.empty()) current_object_ = name;
    }
  }

  double ParseNumber(const std::string& word) const {
    double value = 0;
    const char* begin = word.data() + (word.size() > 1 && word[0] == '+' ? 1 : 0);
    const char* end = word.data() + word.size();
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr != end) Fail("'" + word + "' is not a number");
    if (!std::isfinite(value)) Fail("coordinate '" + word + "' is not finite");
    return value;
  }

  void ParseVertex(std::istringstream& words) {
    Eigen::Vector3d v;
    for (int a = 0; a < 3; ++a) {
      std::string word;
      if (!(words >> word)) Fail("a vertex needs 3 coordinates");
      v[a] = ParseNumber(word);
    }
    builder_.AddVertex(v);
  }

  std::uint32_t ParseIndex(const std::string& word) const {
    // Only the vertex index matters: the part before the first '/'.
    const std::string head = word.substr(0, word.find('/'));
    long long index = 0;
    const char* begin = head.data() + (head.size() > 1 && head[0] == '+' ? 1 : 0);
    const char* end = head.data() + head.size();
    const auto [ptr, ec] = std::from_chars(begin, end, index);
    if (ec != std::errc() || ptr != end || head.empty()) Fail("face index '" + word + "' is not an integer");
    const long long count = static_cast<long long>(builder_.vertex_count());
    const long long resolved = index < 0 ? count + index : index - 1;
    if (index == 0 || resolved < 0 || resolved >= count) {
      Fail("face index " + std::to_string(index) + " is out of range (" + std::to_string(count) +
           " vertices so far; indices are 1-based, negative ones count back)");
    }
    return static_cast<std::uint32_t>(resolved);
  }

  void ParseFace(std::istringstream& words) {
    std::vector<std::uint32_t> polygon;
    std::string word;
    while (words >> word) polygon.push_back(ParseIndex(word));
    builder_.AddPolygon(polygon, builder_.Object(current_object_), SurfaceKind::kUnknown, GeometryClass::kUnknown);
  }

  std::string path_;
  std::size_t line_number_ = 0;
  std::string current_object_;
  MeshBuilder builder_;
};

}  // namespace

TriangleMesh ReadObj(const std::string& path) { return ObjParser(path).Parse(); }

}  // namespace skydome
