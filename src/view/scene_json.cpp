// The scene data of the page: the KDL tree and chain as KDL stores them, the URDF's geometry and
// inertials, the OPW constants of Status, the path and the findings (docs/view.md).
#include <kuka_kdl/view/cell_view.hpp>

#include "viewer_assets.hpp"

#include <kuka_kdl/core/conversions.hpp>
#include <kuka_kdl/ik/opw_model.hpp>
#include <kuka_kdl/task/weld_job.hpp>

#include <kdl/joint.hpp>
#include <kdl/segment.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kuka_kdl::view {

namespace {

using Json = nlohmann::ordered_json;

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json();  // ±inf: null (no limit)
}

Json vec(const KDL::Vector& v) {
  return Json::array({v.x(), v.y(), v.z()});
}

// Row-major 3x4: R00 R01 R02 px R10 ... pz.
Json frame(const KDL::Frame& f) {
  Json a = Json::array();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a.push_back(f.M(r, c));
    a.push_back(f.p(r));
  }
  return a;
}

const char* jointType(const KDL::Joint& j) {
  switch (j.getType()) {
    case KDL::Joint::RotAxis:
      return "rot";
    case KDL::Joint::TransAxis:
      return "trans";
    case KDL::Joint::Fixed:
      return "none";
    default:
      return "other";  // RotX.. TransZ: never made by the URDF loader
  }
}

// A KDL joint as KDL stores it: type, origin, unit axis, and its scale and offset measured from pose()
// (KDL::Joint has no getters for them), so that pose(q) = Frame(Rot2(axis, scale·q + offset), origin)
// or Frame(origin + (scale·q + offset)·axis).
Json jointJson(const KDL::Joint& j) {
  Json o;
  o["name"] = j.getName();
  o["type"] = jointType(j);
  o["origin"] = vec(j.JointOrigin());
  o["axis"] = vec(j.JointAxis());
  double offset = 0, scale = 1;
  if (j.getType() == KDL::Joint::RotAxis) {
    const KDL::Vector axis = j.JointAxis();
    const auto angle = [&](double q) {
      const KDL::Rotation r = j.pose(q).M;
      KDL::Vector w;
      const double a = r.GetRotAngle(w);
      return KDL::dot(w, axis) < 0 ? -a : a;
    };
    offset = angle(0);
    scale = std::remainder(angle(1) - offset, 2 * M_PI);
  } else if (j.getType() == KDL::Joint::TransAxis) {
    offset = KDL::dot(j.pose(0).p - j.JointOrigin(), j.JointAxis());
    scale = KDL::dot(j.pose(1).p - j.pose(0).p, j.JointAxis());
  }
  o["scale"] = scale;
  o["offset"] = offset;
  return o;
}

// A segment: its joint and the f_tip that KDL::Segment::pose(q) = joint.pose(q) * f_tip uses (KDL keeps
// joint.pose(0)^-1 * the frame given to the constructor).
Json segmentJson(const KDL::Segment& s) {
  Json o;
  o["name"] = s.getName();
  o["joint"] = jointJson(s.getJoint());
  o["f_tip"] = frame(s.getJoint().pose(0).Inverse() * s.getFrameToTip());
  return o;
}

Json treeJson(const model::RobotModel& m) {
  Json a = Json::array();
  for (const model::LinkInfo& link : m.links()) {
    if (link.name == m.rootLink()) continue;
    const auto it = m.tree().getSegment(link.name);
    if (it == m.tree().getSegments().end()) continue;
    Json o = segmentJson(it->second.segment);
    o["parent"] = it->second.parent->first;
    a.push_back(std::move(o));
  }
  return a;
}

Json chainJson(const model::KinematicChain& kc) {
  Json a = Json::array();
  for (unsigned i = 0; i < kc.chain.getNrOfSegments(); ++i) a.push_back(segmentJson(kc.chain.getSegment(i)));
  return a;
}

Json jointsJson(const model::KinematicChain& kc, const std::vector<double>& q0) {
  Json a = Json::array();
  for (std::size_t i = 0; i < kc.joints.size(); ++i) {
    const model::JointInfo& j = kc.joints[i];
    a.push_back({{"name", j.name},
                 {"type", model::toString(j.type)},
                 {"lower", number(j.limits.lower)},
                 {"upper", number(j.limits.upper)},
                 {"velocity", number(j.limits.velocity)},
                 {"effort", number(j.limits.effort)},
                 {"q0", q0.empty() ? 0.0 : q0[i]}});
  }
  return a;
}

Json shapeJson(const model::CollisionShape& s) {
  static const char* const kinds[] = {"box", "cylinder", "sphere", "mesh"};
  Json o;
  o["kind"] = kinds[static_cast<int>(s.kind)];
  o["origin"] = frame(s.origin);
  o["size"] = vec(s.size);
  o["radius"] = s.radius;
  o["length"] = s.length;
  if (s.kind == model::CollisionShape::Kind::mesh) {
    o["mesh"] = s.mesh_filename;
    o["scale"] = vec(s.mesh_scale);
  }
  return o;
}

Json linkJson(const model::LinkInfo& link) {
  Json o;
  o["name"] = link.name;
  o["parent_joint"] = link.parent_joint;
  Json visuals = Json::array(), collisions = Json::array();
  for (const model::VisualShape& v : link.visuals) {
    Json s = shapeJson(v.geometry);
    s["material"] = v.material;
    s["rgba"] = v.has_color ? Json::array({v.rgba[0], v.rgba[1], v.rgba[2], v.rgba[3]}) : Json();
    visuals.push_back(std::move(s));
  }
  for (const model::CollisionShape& c : link.collisions) collisions.push_back(shapeJson(c));
  o["visuals"] = std::move(visuals);
  o["collisions"] = std::move(collisions);
  if (link.inertial)
    o["inertial"] = {{"mass", link.inertial->mass}, {"com", vec(link.inertial->origin.p)}};
  else
    o["inertial"] = nullptr;
  return o;
}

// What Status needs (conventions/status_turn.hpp): θ = sign·q + offset, the wrist centre's x in the A1
// frame a1 + c2·cos θ2 + c3·cos(θ2+θ3) − a2·sin(θ2+θ3) (the OPW model's W without Rz(θ1)), and A3's
// stretched angle. null when the chain is not of the OPW class.
Json opwJson(const model::KinematicChain& kc) {
  if (kc.dof() != 6) return nullptr;
  const ik::OpwExtraction x = ik::extractOpwModel(kc.chain);
  if (!x.ok) return nullptr;
  const ik::OpwModel& m = x.model;
  return {{"a1", m.g.a1}, {"a2", m.g.a2}, {"b", m.g.b},     {"c1", m.g.c1},       {"c2", m.g.c2},
          {"c3", m.g.c3}, {"c4", m.g.c4}, {"sign", m.sign}, {"offset", m.offset}, {"q3_stretched", m.q3Stretched()}};
}

Json contactJson(const std::optional<ContactView>& c) {
  if (!c) return nullptr;
  return {{"sample", c->sample}, {"t", c->t}, {"a", c->group_a}, {"b", c->group_b}, {"distance", number(c->distance)}};
}

Json pairsJson(const std::vector<std::pair<std::string, std::string>>& pairs) {
  Json a = Json::array();
  for (const auto& [x, y] : pairs) a.push_back({x, y});
  return a;
}

// Per sample its clearance (null: +inf, no pair checked) and the index of its pair in collision (-1: none).
Json collisionsJson(const PathCollisionsView& c) {
  if (!c.checked) return nullptr;
  Json clearance = Json::array();
  for (double d : c.clearance) clearance.push_back(number(d));
  return {{"clearance", std::move(clearance)},
          {"pair", c.collision},
          {"pairs", pairsJson(c.pairs)},
          {"first", contactJson(c.first)},
          {"least", contactJson(c.least)}};
}

Json shapesJson(const std::vector<ShapeView>& shapes) {
  Json a = Json::array();
  for (const ShapeView& s : shapes)
    a.push_back(
        {{"name", s.name}, {"shape", s.shape}, {"size", s.size}, {"mesh", s.mesh_file}, {"pose", frame(s.pose)}});
  return a;
}

Json stateCollisionsJson(const StateCollisionsView& s) {
  return {{"q", s.q}, {"pairs", pairsJson(s.pairs)}, {"least", contactJson(s.least)}, {"checked", s.checked}};
}

Json pathJson(const PathView& p) {
  Json o;
  o["kind"] = p.kind;
  o["label"] = p.label;
  Json t = Json::array(), xyz = Json::array(), q = Json::array(), motion = Json::array(), seg = Json::array();
  for (const PathSample& s : p.samples) {
    t.push_back(s.t);
    xyz.push_back(vec(s.tcp));
    q.push_back(s.q);
    motion.push_back(s.motion);
    seg.push_back(s.segment);
  }
  o["t"] = std::move(t);
  o["xyz"] = std::move(xyz);
  o["q"] = std::move(q);
  o["motion"] = std::move(motion);
  o["segment"] = std::move(seg);
  Json points = Json::array();
  for (const PathPoint& pt : p.points)
    points.push_back({{"index", pt.index},
                      {"motion", pt.motion},
                      {"description", pt.description},
                      {"errata", pt.errata},
                      {"target", frame(pt.target)},
                      {"q", pt.q},
                      {"status", pt.status},
                      {"turn", pt.turn}});
  o["points"] = std::move(points);
  o["workpiece"] = p.workpiece ? frame(*p.workpiece) : Json();
  o["tool"] = p.tool ? frame(*p.tool) : Json();
  o["payload"] = p.payload ? number(*p.payload) : Json();
  // The torch of task::defaultWeldCell is ASSUMED (a typical bent-neck MIG torch; kuka-kdl weld --tool and
  // --payload give the real one): the page marks a tool and payload equal to it (to the files' 9 digits).
  const task::WeldCell assumed = task::defaultWeldCell();
  o["tool_assumed"] = p.tool && KDL::Equal(*p.tool, assumed.tool, 1e-7);
  o["payload_assumed"] = p.payload && std::abs(*p.payload - assumed.payload) <= 1e-9 * assumed.payload;
  o["collisions"] = collisionsJson(p.collisions);
  o["objects"] = shapesJson(p.objects);
  o["tool_shapes"] = shapesJson(p.tool_shapes);
  return o;
}

Json findingsJson(const validation::Report& r) {
  Json a = Json::array();
  for (const validation::Finding& f : r.findings)
    a.push_back({{"severity", validation::toString(f.severity)},
                 {"code", f.code},
                 {"element", f.element},
                 {"message", f.message},
                 {"line", f.line}});
  return a;
}

// Per mesh name: its format, the embedded file's size, why it is not drawn (the caller's note, else the
// structural check's), and the real path of a file embedded from outside the model's folders.
Json meshesJson(const PageInputs& in) {
  Json o = Json::object();
  for (const auto& [name, file] : in.meshes) {
    const MeshFile* embedded = detail::embeddedFile(in, name);
    std::string note = file.note;
    if (note.empty() && embedded == nullptr && !file.bytes.empty()) note = meshProblem(file.format, file.bytes);
    if (note.empty() && embedded == nullptr && !file.same_as.empty() && in.meshes.count(file.same_as))
      note = in.meshes.at(file.same_as).note;
    o[name] = {{"format", file.format},
               {"size", embedded ? embedded->bytes.size() : 0},
               {"note", note},
               {"outside", embedded ? embedded->outside : std::string()}};
  }
  return o;
}

Json assumedJson(const std::vector<model::AssumedValue>& assumed) {
  Json a = Json::array();
  for (const model::AssumedValue& v : assumed)
    a.push_back({{"joint", v.joint}, {"quantity", v.quantity}, {"text", v.text}});
  return a;
}

}  // namespace

std::vector<std::string> meshFilenames(const model::RobotModel& model) {
  std::vector<std::string> names;
  for (const model::LinkInfo& link : model.links())
    for (const model::VisualShape& v : link.visuals) {
      const std::string& f = v.geometry.mesh_filename;
      if (v.geometry.kind != model::CollisionShape::Kind::mesh || f.empty()) continue;
      bool seen = false;
      for (const std::string& n : names) seen = seen || n == f;
      if (!seen) names.push_back(f);
    }
  return names;
}

std::string sceneJson(const PageInputs& in) {
  if (in.model == nullptr || in.chain == nullptr)
    throw std::invalid_argument("view: the page needs a model and a chain");
  const model::KinematicChain& kc = *in.chain;
  if (!in.joints.empty() && in.joints.size() != kc.dof())
    throw std::invalid_argument("view: " + std::to_string(in.joints.size()) + " initial joint values for a chain of " +
                                std::to_string(kc.dof()) + " joints");
  Json j;
  j["robot"] = in.model->name();
  j["source"] = in.model->source();
  j["root"] = in.model->rootLink();
  j["base"] = kc.base;
  j["tip"] = kc.tip;
  j["tree"] = treeJson(*in.model);
  j["chain"] = chainJson(kc);
  j["joints"] = jointsJson(kc, in.joints);
  Json links = Json::array();
  for (const model::LinkInfo& link : in.model->links()) links.push_back(linkJson(link));
  j["links"] = std::move(links);
  j["meshes"] = meshesJson(in);
  j["opw"] = opwJson(kc);
  j["path"] = in.path ? pathJson(*in.path) : Json();
  j["state_collisions"] = in.state_collisions ? stateCollisionsJson(*in.state_collisions) : Json();
  j["findings"] = in.report ? findingsJson(*in.report) : Json();
  j["valid"] = in.report ? Json(in.report->valid()) : Json();
  j["assumed"] = assumedJson(in.assumed);
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace kuka_kdl::view
