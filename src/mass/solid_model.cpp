#include <kuka_kdl/mass/solid_model.hpp>

#include <kuka_kdl/core/read_file.hpp>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

namespace kuka_kdl::mass {

namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw SolidModelError(source_ + ": " + where + ": " + what, source_ + ": " + where);
  }

  const json& member(const json& obj, const char* key, const std::string& where) const {
    if (!obj.is_object()) fail(where, "expected an object");
    const auto it = obj.find(key);
    if (it == obj.end()) fail(where, std::string("missing \"") + key + "\"");
    return *it;
  }

  double number(const json& obj, const char* key, const std::string& where) const {
    const json& v = member(obj, key, where);
    if (!v.is_number()) fail(where + "." + key, "expected a number");
    return v.get<double>();
  }

  double numberOr(const json& obj, const char* key, double fallback, const std::string& where) const {
    return obj.contains(key) ? number(obj, key, where) : fallback;
  }

  std::string text(const json& obj, const char* key, const std::string& where) const {
    const json& v = member(obj, key, where);
    if (!v.is_string()) fail(where + "." + key, "expected a string");
    return v.get<std::string>();
  }

  std::string textOr(const json& obj, const char* key, const std::string& where) const {
    return obj.contains(key) ? text(obj, key, where) : std::string();
  }

  Eigen::Vector3d vec3(const json& obj, const char* key, const std::string& where) const {
    const json& v = member(obj, key, where);
    if (!v.is_array() || v.size() != 3) fail(where + "." + key, "expected an array of 3 numbers");
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) {
      if (!v[i].is_number()) fail(where + "." + key, "expected an array of 3 numbers");
      out(i) = v[i].get<double>();
    }
    return out;
  }

  Eigen::Vector3d vec3Or(const json& obj, const char* key, const std::string& where) const {
    return obj.contains(key) ? vec3(obj, key, where) : Eigen::Vector3d::Zero();
  }

  Solid solid(const json& j, const std::string& where) const {
    Solid s;
    const std::string shape = text(j, "shape", where);
    if (shape == "box") {
      s.shape = Solid::Shape::box;
      s.size = vec3(j, "size", where);
    } else if (shape == "cylinder") {
      s.shape = Solid::Shape::cylinder;
      s.radius = number(j, "radius", where);
      s.length = number(j, "length", where);
    } else if (shape == "tube") {
      s.shape = Solid::Shape::tube;
      s.radius = number(j, "outer_radius", where);
      s.inner_radius = number(j, "inner_radius", where);
      s.length = number(j, "length", where);
    } else if (shape == "sphere") {
      s.shape = Solid::Shape::sphere;
      s.radius = number(j, "radius", where);
    } else {
      fail(where + ".shape", "unknown shape \"" + shape + "\" (box, cylinder, tube, sphere)");
    }
    s.xyz = vec3Or(j, "xyz", where);
    s.rpy = vec3Or(j, "rpy", where);
    const double sign = numberOr(j, "sign", 1, where);
    if (sign != 1 && sign != -1) fail(where + ".sign", "must be 1 or -1");
    s.sign = static_cast<int>(sign);
    s.relative_density = numberOr(j, "relative_density", 1, where);
    s.note = textOr(j, "note", where);
    const std::string defect = solidDefect(s);
    if (!defect.empty()) fail(where, defect);
    return s;
  }

  CadMassReport cad(const json& j, const std::string& where) const {
    CadMassReport c;
    c.mass = number(j, "mass", where);
    c.moments = vec3(j, "moments_about_origin", where);
    c.products = vec3(j, "products_about_origin", where);
    const std::string conv = text(j, "product_convention", where);
    if (conv == "integral")
      c.convention = CadMassReport::ProductConvention::integral;
    else if (conv == "tensor")
      c.convention = CadMassReport::ProductConvention::tensor;
    else
      fail(where + ".product_convention", "must be \"integral\" or \"tensor\"");
    c.centroid = vec3(j, "centroid", where);
    c.link_origin = vec3(j, "link_origin", where);
    const json& rows = member(j, "link_from_cad", where);
    if (!rows.is_array() || rows.size() != 3) fail(where + ".link_from_cad", "expected 3 rows of 3 numbers");
    for (int r = 0; r < 3; ++r) {
      if (!rows[r].is_array() || rows[r].size() != 3) fail(where + ".link_from_cad", "expected 3 rows of 3 numbers");
      for (int k = 0; k < 3; ++k) {
        if (!rows[r][k].is_number()) fail(where + ".link_from_cad", "expected numbers");
        c.link_from_cad(r, k) = rows[r][k].get<double>();
      }
    }
    const Eigen::Matrix3d& rot = c.link_from_cad;
    if ((rot * rot.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
        std::abs(rot.determinant() - 1) > 1e-9)
      fail(where + ".link_from_cad", "is not a proper rotation (orthonormal, det +1)");
    if (!(c.mass > 0)) fail(where + ".mass", "must be > 0");
    return c;
  }

 private:
  std::string source_;
};

}  // namespace

MassProperties LinkSolids::massProperties() const {
  if (cad) return cad->inLinkFrame();
  return compose(solids, mass);
}

SolidModel SolidModel::fromString(const std::string& text, const std::string& source) {
  const Reader rd(source);
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw SolidModelError(source + ": not valid JSON: " + e.what(), source);
  }
  SolidModel m;
  m.source = source;
  m.model = rd.text(root, "model", "(top)");
  m.urdf = rd.text(root, "urdf", "(top)");
  const json& total = rd.member(root, "total_mass", "(top)");
  m.total_mass = rd.number(total, "value", "total_mass");
  m.total_mass_source = rd.textOr(total, "source", "total_mass");
  const json& links = rd.member(root, "links", "(top)");
  if (!links.is_array() || links.empty()) rd.fail("links", "expected a non-empty array");
  for (std::size_t i = 0; i < links.size(); ++i) {
    std::string where = "links[" + std::to_string(i) + "]";
    LinkSolids l;
    l.name = rd.text(links[i], "name", where);
    where += " '" + l.name + "'";
    if (m.findLink(l.name)) rd.fail(where, "link listed twice");
    l.mass = rd.number(links[i], "mass", where);
    l.mass_note = rd.textOr(links[i], "mass_note", where);
    if (links[i].contains("material")) l.material = rd.text(links[i], "material", where);
    const json& solids = rd.member(links[i], "solids", where);
    if (!solids.is_array() || solids.empty()) rd.fail(where + ".solids", "expected a non-empty array");
    for (std::size_t k = 0; k < solids.size(); ++k)
      l.solids.push_back(rd.solid(solids[k], where + ".solids[" + std::to_string(k) + "]"));
    if (links[i].contains("cad")) {
      l.cad = rd.cad(links[i]["cad"], where + ".cad");
      l.cad_note = rd.textOr(links[i]["cad"], "note", where + ".cad");
      if (std::abs(l.cad->mass - l.mass) > 1e-12 * l.mass)
        rd.fail(where + ".cad.mass", "differs from the link's \"mass\"");
    }
    try {
      (void)l.massProperties();
    } catch (const std::invalid_argument& e) {
      rd.fail(where, e.what());
    }
    m.links.push_back(std::move(l));
  }
  return m;
}

SolidModel SolidModel::fromFile(const std::string& path) {
  std::string text;
  const core::Result read = core::readFile(path, text, core::kSolidsCap, "solid model");
  if (!read) throw SolidModelError(read.message, path);
  return fromString(text, path);
}

double SolidModel::sumOfLinkMasses() const {
  double s = 0;
  for (const auto& l : links) s += l.mass;
  return s;
}

const LinkSolids* SolidModel::findLink(const std::string& name) const noexcept {
  for (const auto& l : links)
    if (l.name == name) return &l;
  return nullptr;
}

}  // namespace kuka_kdl::mass
