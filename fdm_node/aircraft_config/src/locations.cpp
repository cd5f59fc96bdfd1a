// Location chains: <location name transformation_type unit ref_frame> with <x> <y> <z>, resolved to
// frames in the body frame B (params.hpp Frame: v_B = R_BF v_F, origin p_BF_B).
//   translation:              p_F = p_P + R_BP d, R_BF = R_BP        (d = x y z in the ref frame's axes)
//   rotation / orientation:   p_F = p_P,          R_BF = R_BP Rz(z) Ry(y) Rx(x)
// where P is the ref_frame. Example (Puma shaft): Ry(-5 deg) tilts the shaft forward, the thrust axis
// -z_H gets a +x component.
#include "readers.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>

namespace helix::config::detail {
namespace {

using units::Kind;

// The names of the frames visible so far, for an "unknown ref_frame" message.
std::string known_names(const std::vector<NamedFrame>& chain, bool rotor_scope) {
  std::string out = "body_fixed";
  if (rotor_scope && !chain.empty()) out += ", rotor_origin";
  for (const NamedFrame& f : chain) out += ", " + f.name;
  return out;
}

// The frame called `name` in this component's scope, or null.
const model::Frame* lookup(const std::vector<NamedFrame>& chain, const std::string& name, bool rotor_scope) {
  static const model::Frame kBody;
  if (name == "body_fixed") return &kBody;
  if (rotor_scope && name == "rotor_origin" && !chain.empty()) return &chain.front().frame;
  for (const NamedFrame& f : chain) {
    if (f.name == name) return &f.frame;
  }
  return nullptr;
}

// The x y z children of a location, in SI (factor applied), each within `limit`.
model::Vec3 xyz(const Ctx& ctx, const xmlNode* location, double factor, Limit limit) {
  model::Vec3 v;
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const xmlNode* n = child(location, axes[i]);
    if (n == nullptr) {
      ctx.error(location, std::string("missing <") + axes[i] + ">");
      v[i] = std::numeric_limits<double>::quiet_NaN();
    } else {
      v[i] = number(ctx, n, text(n)) * factor;
      if (!check_limit(ctx, n, axes[i], v[i], limit)) v[i] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  return v;
}

// A chain of translations, each within the limit, can still end far away: the resolved origin must lie
// within the position limit's distance of the reference point too.
void check_distance(const Ctx& ctx, const xmlNode* location, const NamedFrame& f) {
  const double limit_m = spec(Limit::Position).max;
  const double distance = f.frame.p_BF_B.norm();
  if (distance > limit_m) {
    ctx.error(location, "location '" + f.name + "' lies " + show(distance, Kind::Length) +
                            " from the reference point; positions must lie within " + show(limit_m, Kind::Length));
  }
}

}  // namespace

model::Mat3 rotation_zyx(const model::Vec3& a) {
  using Eigen::AngleAxisd;
  return (AngleAxisd(a.z(), model::Vec3::UnitZ()) * AngleAxisd(a.y(), model::Vec3::UnitY()) *
          AngleAxisd(a.x(), model::Vec3::UnitX()))
      .toRotationMatrix();
}

std::vector<NamedFrame> read_locations(const Ctx& ctx, const xmlNode* component) {
  const std::string kind = name_of(component);
  const bool rotor_scope = kind == "rotor" || kind == "tail_rotor";
  std::vector<NamedFrame> chain;
  for (const xmlNode* loc : children(component, "location")) {
    NamedFrame out{attr(loc, "name"), {}, loc};
    // Reserved and duplicate names.
    if (out.name == "body_fixed" || out.name == "rotor_origin") {
      ctx.error(loc, "location name '" + out.name + "' is reserved");
    } else if (std::any_of(chain.begin(), chain.end(), [&](const NamedFrame& f) { return f.name == out.name; })) {
      ctx.error(loc, "duplicate location name '" + out.name + "' in this " + kind);
    }
    const std::string ref = attr(loc, "ref_frame");
    const model::Frame* parent = lookup(chain, ref, rotor_scope);
    if (parent == nullptr) {
      ctx.error(loc, "unknown ref_frame '" + ref + "' (known here: " + known_names(chain, rotor_scope) + ")");
    }
    const model::Frame P = parent ? *parent : model::Frame{};
    // Translation in the parent's axes, or rotation relative to the parent.
    const std::string type = attr(loc, "transformation_type");
    if (type == "translation") {
      const model::Vec3 d = xyz(ctx, loc, unit_factor(ctx, loc, Kind::Length), Limit::Position);
      out.frame.R_BF = P.R_BF;
      out.frame.p_BF_B = P.p_BF_B + P.R_BF * d;
      check_distance(ctx, loc, out);
    } else if (type == "rotation" || type == "orientation") {
      const model::Vec3 angles = xyz(ctx, loc, unit_factor(ctx, loc, Kind::Angle), Limit::FrameAngle);
      out.frame.R_BF = P.R_BF * rotation_zyx(angles);
      out.frame.p_BF_B = P.p_BF_B;
    } else {
      ctx.error(loc, "unknown transformation_type '" + type + "' (expected translation, rotation, orientation)");
    }
    chain.push_back(out);
  }
  return chain;
}

model::Frame chain_end(const Ctx& ctx, const xmlNode* component, const std::vector<NamedFrame>& chain) {
  if (chain.empty()) {
    ctx.error(component, "missing <location>");
    return {};
  }
  return chain.back().frame;
}

}  // namespace helix::config::detail
