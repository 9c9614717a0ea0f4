// Triangle meshes from STL (binary and ASCII) and COLLADA files (collision/geometry.hpp).
#include <kuka_kdl/collision/geometry.hpp>
#include <kuka_kdl/core/constants.hpp>
#include <kuka_kdl/core/format.hpp>
#include <kuka_kdl/core/read_file.hpp>

#include <tinyxml2.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>

namespace kuka_kdl::collision {

namespace {

constexpr std::size_t kMeshCap = 64 * core::kMiB;  // one mesh file (the 3-D page's cap too)

[[noreturn]] void fail(const std::string& source, const std::string& detail) {
  throw CollisionError(source + ": " + detail, source);
}

float floatAt(const std::string& bytes, std::size_t at) {
  float f = 0;
  std::memcpy(&f, bytes.data() + at, sizeof f);
  return f;
}

bool isBinaryStl(const std::string& bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, bytes.data() + 80, sizeof n);
  return bytes.size() == 84 + 50 * static_cast<std::uint64_t>(n);
}

TriangleMesh binaryStl(const std::string& bytes, const std::string& source) {
  TriangleMesh m;
  const std::size_t n = (bytes.size() - 84) / 50;
  m.vertices.reserve(3 * n);
  m.triangles.reserve(n);
  for (std::size_t t = 0; t < n; ++t) {
    const std::size_t at = 84 + 50 * t + 12;  // after the facet normal
    for (std::size_t v = 0; v < 3; ++v) {
      const std::size_t p = at + 12 * v;
      const KDL::Vector x(floatAt(bytes, p), floatAt(bytes, p + 4), floatAt(bytes, p + 8));
      if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !std::isfinite(x.z()))
        fail(source, "triangle " + std::to_string(t + 1) + " has a coordinate that is not finite");
      m.vertices.push_back(x);
    }
    m.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  return m;
}

// ASCII STL: "solid", then per facet "facet normal … outer loop vertex x y z (×3) endloop endfacet".
TriangleMesh asciiStl(const std::string& bytes, const std::string& source) {
  TriangleMesh m;
  std::istringstream in(bytes);
  std::string word;
  std::size_t in_facet = 0, facets = 0;
  while (in >> word) {
    if (word == "facet") {
      in_facet = 0;
      ++facets;
    } else if (word == "vertex") {
      double x[3];
      for (double& c : x) {
        std::string text, problem;
        in >> text;
        const std::optional<double> v = core::finiteNumber(text, problem);
        if (!v) fail(source, "facet " + std::to_string(facets) + ": vertex: " + problem);
        c = *v;
      }
      m.vertices.emplace_back(x[0], x[1], x[2]);
      ++in_facet;
    } else if (word == "endfacet") {
      if (in_facet != 3)
        fail(source, "facet " + std::to_string(facets) + " has " + std::to_string(in_facet) + " vertices, not 3");
      const std::size_t b = m.vertices.size() - 3;
      m.triangles.push_back({b, b + 1, b + 2});
    }
  }
  return m;
}

// ---------------------------------------------------------------- COLLADA
using tinyxml2::XMLElement;

std::vector<double> numbers(const XMLElement* e, const std::string& source, const std::string& what) {
  std::vector<double> out;
  if (e == nullptr || e->GetText() == nullptr) return out;
  std::istringstream in(e->GetText());
  std::string text;
  while (in >> text) {
    std::string problem;
    const std::optional<double> v = core::finiteNumber(text, problem);
    if (!v) fail(source, what + " (line " + std::to_string(e->GetLineNum()) + "): " + problem);
    out.push_back(*v);
  }
  return out;
}

std::string idOf(const char* url) {
  return url != nullptr && url[0] == '#' ? std::string(url + 1) : std::string(url == nullptr ? "" : url);
}

std::string at(const XMLElement* e) {
  return "<" + std::string(e->Name()) + "> (line " + std::to_string(e->GetLineNum()) + ")";
}

// The positions of one <mesh>: the <vertices> input POSITION's <source> float array, 3 per point.
std::map<std::string, std::vector<KDL::Vector>> meshPositions(const XMLElement* mesh, const std::string& source) {
  std::map<std::string, std::vector<double>> arrays;  // source id -> its floats
  for (const XMLElement* s = mesh->FirstChildElement("source"); s; s = s->NextSiblingElement("source"))
    if (const char* id = s->Attribute("id")) arrays[id] = numbers(s->FirstChildElement("float_array"), source, at(s));
  std::map<std::string, std::vector<KDL::Vector>> out;  // <vertices> id -> points
  for (const XMLElement* v = mesh->FirstChildElement("vertices"); v; v = v->NextSiblingElement("vertices")) {
    for (const XMLElement* i = v->FirstChildElement("input"); i; i = i->NextSiblingElement("input")) {
      if (i->Attribute("semantic", "POSITION") == nullptr) continue;
      const auto a = arrays.find(idOf(i->Attribute("source")));
      if (a == arrays.end()) fail(source, at(i) + ": no <source> '" + idOf(i->Attribute("source")) + "'");
      if (a->second.size() % 3 != 0) fail(source, at(i) + ": the positions are not triples");
      std::vector<KDL::Vector>& points = out[v->Attribute("id") ? v->Attribute("id") : ""];
      for (std::size_t k = 0; k + 2 < a->second.size(); k += 3)
        points.emplace_back(a->second[k], a->second[k + 1], a->second[k + 2]);
    }
  }
  return out;
}

// The vertex index offset and the stride of a primitive's <p>, and its positions.
struct PrimitiveLayout {
  std::size_t offset = 0, stride = 1;
  const std::vector<KDL::Vector>* points = nullptr;
};

PrimitiveLayout layout(const XMLElement* prim, const std::map<std::string, std::vector<KDL::Vector>>& positions,
                       const std::string& source) {
  PrimitiveLayout l;
  for (const XMLElement* i = prim->FirstChildElement("input"); i; i = i->NextSiblingElement("input")) {
    const unsigned offset = i->UnsignedAttribute("offset", 0);
    l.stride = std::max<std::size_t>(l.stride, offset + 1);
    if (i->Attribute("semantic", "VERTEX") == nullptr) continue;
    const auto p = positions.find(idOf(i->Attribute("source")));
    if (p == positions.end()) fail(source, at(i) + ": no <vertices> '" + idOf(i->Attribute("source")) + "'");
    l.offset = offset;
    l.points = &p->second;
  }
  if (l.points == nullptr) fail(source, at(prim) + ": no VERTEX input");
  return l;
}

// Polygon fans of one primitive (<triangles>: 3 a polygon, <polylist>: <vcount>, <polygons>: one <p> each).
void addPrimitive(const XMLElement* prim, const std::map<std::string, std::vector<KDL::Vector>>& positions,
                  const KDL::Frame& pose, const std::string& source, TriangleMesh& m) {
  const PrimitiveLayout l = layout(prim, positions, source);
  const std::string kind = prim->Name();
  std::vector<double> counts =
      kind == "polylist" ? numbers(prim->FirstChildElement("vcount"), source, at(prim)) : std::vector<double>{};
  for (const XMLElement* p = prim->FirstChildElement("p"); p; p = p->NextSiblingElement("p")) {
    const std::vector<double> idx = numbers(p, source, at(p));
    if (kind == "polygons") counts = {static_cast<double>(idx.size() / l.stride)};
    if (kind == "triangles") counts.assign(idx.size() / l.stride / 3, 3.0);
    std::size_t k = 0;
    for (const double c : counts) {
      const std::size_t n = static_cast<std::size_t>(c);
      if (n < 3 || (k + n) * l.stride > idx.size())
        fail(source, at(p) + ": the indices do not match the polygon counts");
      std::vector<std::size_t> polygon;
      for (std::size_t v = 0; v < n; ++v, ++k) {
        const double i = idx[k * l.stride + l.offset];
        if (i < 0 || i >= static_cast<double>(l.points->size()) || i != std::floor(i))
          fail(source, at(p) + ": vertex index " + core::general(i) + " is out of range");
        polygon.push_back(m.vertices.size());
        m.vertices.push_back(pose * (*l.points)[static_cast<std::size_t>(i)]);
      }
      for (std::size_t v = 1; v + 1 < n; ++v) m.triangles.push_back({polygon[0], polygon[v], polygon[v + 1]});
    }
  }
}

struct Collada {
  const XMLElement* root = nullptr;
  std::string source;
  std::map<std::string, const XMLElement*> geometries, nodes;  // by id
  TriangleMesh mesh;
};

void addGeometry(Collada& c, const std::string& id, const KDL::Frame& pose, const XMLElement* ref) {
  const auto g = c.geometries.find(id);
  if (g == c.geometries.end()) fail(c.source, at(ref) + ": no <geometry> '" + id + "'");
  const XMLElement* mesh = g->second->FirstChildElement("mesh");
  if (mesh == nullptr) return;  // a spline or a convex_mesh: nothing to triangulate
  const auto positions = meshPositions(mesh, c.source);
  for (const XMLElement* p = mesh->FirstChildElement(); p; p = p->NextSiblingElement()) {
    const std::string name = p->Name();
    if (name == "triangles" || name == "polylist" || name == "polygons")
      addPrimitive(p, positions, pose, c.source, c.mesh);
  }
}

// A node's own transform: its <matrix>, <translate>, <rotate> and <scale> children in order. A scale is
// applied to the points of this node's geometries only (KDL frames hold no scale): enough for the uniform,
// leaf-level scales that exporters write.
KDL::Frame nodeTransform(const XMLElement* node, const std::string& source, KDL::Vector& scale) {
  KDL::Frame t;
  for (const XMLElement* e = node->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name != "matrix" && name != "translate" && name != "rotate" && name != "scale") continue;
    const std::vector<double> v = numbers(e, source, at(e));
    const std::size_t want = name == "matrix" ? 16 : name == "rotate" ? 4 : 3;
    if (v.size() != want) fail(source, at(e) + ": " + std::to_string(want) + " numbers expected");
    if (name == "matrix")
      t = t * KDL::Frame(KDL::Rotation(v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10]),
                         KDL::Vector(v[3], v[7], v[11]));
    else if (name == "translate")
      t = t * KDL::Frame(KDL::Vector(v[0], v[1], v[2]));
    else if (name == "rotate")
      t = t * KDL::Frame(KDL::Rotation::Rot(KDL::Vector(v[0], v[1], v[2]), v[3] * core::kDeg));
    else
      scale = KDL::Vector(scale.x() * v[0], scale.y() * v[1], scale.z() * v[2]);
  }
  return t;
}

void addNode(Collada& c, const XMLElement* node, const KDL::Frame& parent, KDL::Vector scale, int depth) {
  if (depth > 64) fail(c.source, at(node) + ": nodes nested more than 64 deep");
  const KDL::Frame pose = parent * nodeTransform(node, c.source, scale);
  for (const XMLElement* e = node->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name == "instance_geometry") {
      const std::size_t first = c.mesh.vertices.size();
      addGeometry(c, idOf(e->Attribute("url")), KDL::Frame::Identity(), e);
      for (std::size_t i = first; i < c.mesh.vertices.size(); ++i) {
        const KDL::Vector& v = c.mesh.vertices[i];
        c.mesh.vertices[i] = pose * KDL::Vector(v.x() * scale.x(), v.y() * scale.y(), v.z() * scale.z());
      }
    } else if (name == "node") {
      addNode(c, e, pose, scale, depth + 1);
    } else if (name == "instance_node") {
      const auto n = c.nodes.find(idOf(e->Attribute("url")));
      if (n == c.nodes.end()) fail(c.source, at(e) + ": no <node> '" + idOf(e->Attribute("url")) + "'");
      addNode(c, n->second, pose, scale, depth + 1);
    }
  }
}

void indexIds(Collada& c, const XMLElement* e, int depth) {
  for (const XMLElement* k = e->FirstChildElement(); k; k = k->NextSiblingElement()) {
    const char* id = k->Attribute("id");
    if (id != nullptr && std::strcmp(k->Name(), "geometry") == 0) c.geometries[id] = k;
    if (id != nullptr && std::strcmp(k->Name(), "node") == 0) c.nodes[id] = k;
    if (depth < 64) indexIds(c, k, depth + 1);
  }
}

// The visual scene <scene><instance_visual_scene url> names, else the first one.
const XMLElement* visualScene(const Collada& c) {
  const XMLElement* lib = c.root->FirstChildElement("library_visual_scenes");
  if (lib == nullptr) return nullptr;
  const XMLElement* scene = c.root->FirstChildElement("scene");
  const XMLElement* inst = scene ? scene->FirstChildElement("instance_visual_scene") : nullptr;
  const std::string want = inst ? idOf(inst->Attribute("url")) : "";
  for (const XMLElement* v = lib->FirstChildElement("visual_scene"); v; v = v->NextSiblingElement("visual_scene"))
    if (want.empty() || (v->Attribute("id") && want == v->Attribute("id"))) return v;
  return lib->FirstChildElement("visual_scene");
}

// <asset>: <unit meter> and <up_axis> as a frame that takes the file's points into metres, Z up.
KDL::Frame assetFrame(const Collada& c, double& meter) {
  meter = 1;
  const XMLElement* asset = c.root->FirstChildElement("asset");
  const XMLElement* unit = asset ? asset->FirstChildElement("unit") : nullptr;
  if (unit != nullptr) meter = unit->DoubleAttribute("meter", 1.0);
  if (!(meter > 0) || !std::isfinite(meter)) fail(c.source, at(unit) + ": meter must be a positive number");
  const XMLElement* up = asset ? asset->FirstChildElement("up_axis") : nullptr;
  const std::string axis = up && up->GetText() ? up->GetText() : "Y_UP";
  if (axis == "Y_UP") return KDL::Frame(KDL::Rotation::RotX(core::kPi / 2));
  if (axis == "X_UP") return KDL::Frame(KDL::Rotation::RotY(-core::kPi / 2));
  return KDL::Frame::Identity();
}

}  // namespace

TriangleMesh parseStl(const std::string& bytes, const std::string& source) {
  TriangleMesh m;
  if (isBinaryStl(bytes))
    m = binaryStl(bytes, source);
  else if (bytes.compare(0, 5, "solid") == 0)
    m = asciiStl(bytes, source);
  else
    fail(source, "is not an STL file (neither a binary STL of the size its triangle count gives nor an ASCII STL)");
  if (m.triangles.empty()) fail(source, "the STL file has no triangle");
  return m;
}

TriangleMesh parseDae(const std::string& text, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    fail(source, "is not well-formed XML (line " + std::to_string(doc.ErrorLineNum()) + ": " + doc.ErrorName() + ")");
  Collada c;
  c.root = doc.RootElement();
  c.source = source;
  if (c.root == nullptr || std::strcmp(c.root->Name(), "COLLADA") != 0)
    fail(source, "the root element is not <COLLADA>");
  indexIds(c, c.root, 0);
  double meter = 1;
  const KDL::Frame up = assetFrame(c, meter);
  if (const XMLElement* scene = visualScene(c)) {
    for (const XMLElement* n = scene->FirstChildElement("node"); n; n = n->NextSiblingElement("node"))
      addNode(c, n, KDL::Frame::Identity(), KDL::Vector(1, 1, 1), 0);
  } else {
    for (const auto& [id, g] : c.geometries) addGeometry(c, id, KDL::Frame::Identity(), g);
  }
  for (KDL::Vector& v : c.mesh.vertices) v = up * (v * meter);
  if (c.mesh.triangles.empty()) fail(source, "the COLLADA file has no triangle");
  return std::move(c.mesh);
}

TriangleMesh readMesh(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != "stl" && ext != "dae")
    fail(path, "is a " + (ext.empty() ? std::string("file without extension") : "." + ext + " file") +
                   ": only STL and DAE meshes are read");
  std::string bytes;
  const core::Result r = core::readFile(path, bytes, kMeshCap, "");
  if (!r) fail(path, r.message);
  return ext == "stl" ? parseStl(bytes, path) : parseDae(bytes, path);
}

}  // namespace kuka_kdl::collision
