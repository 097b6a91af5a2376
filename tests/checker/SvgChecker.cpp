#include "SvgChecker.h"

#include <Eigen/Dense>
#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

namespace origamic::checker {

const char* toString(Orientation orientation) {
  switch (orientation) {
    case Orientation::Vertical: return "vertical";
    case Orientation::Horizontal: return "horizontal";
    case Orientation::Unknown: break;
  }
  return "unknown";
}

const char* toString(FoldKind kind) { return kind == FoldKind::Mountain ? "mountain" : "valley"; }

namespace {

struct Pt {
  double x = 0.0, y = 0.0;
};

using Polyline = std::vector<Pt>;

// 2D affine map x' = a x + c y + e, y' = b x + d y + f, as SVG's matrix(a b c d e f).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Pt apply(Pt p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  // this ∘ o: apply o first, as nested transforms do.
  Affine then(const Affine& o) const {
    return {a * o.a + c * o.b, b * o.a + d * o.b, a * o.c + c * o.d, b * o.c + d * o.d,
            a * o.e + c * o.f + e, b * o.e + d * o.f + f};
  }
};

std::string fmt(double value, int decimals = 2) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(value) < 0.5e-9 ? 0.0 : value);
  return buffer;
}

// Reads SVG numbers (path data, points, transform arguments) where separators are optional.
class NumberScanner {
 public:
  explicit NumberScanner(std::string_view text) : text_(text) {}

  void skipSeparators() {
    while (pos_ < text_.size() && (std::isspace(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == ','))
      ++pos_;
  }
  bool atEnd() {
    skipSeparators();
    return pos_ >= text_.size();
  }
  char peek() {
    skipSeparators();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }
  char take() { return pos_ < text_.size() ? text_[pos_++] : '\0'; }
  bool atNumber() {
    const char ch = peek();
    return (ch >= '0' && ch <= '9') || ch == '-' || ch == '+' || ch == '.';
  }
  bool number(double& out) {
    if (!atNumber()) return false;
    std::size_t start = pos_;
    if (text_[start] == '+') ++start;  // from_chars rejects a leading '+'
    const auto result = std::from_chars(text_.data() + start, text_.data() + text_.size(), out);
    if (result.ec != std::errc()) return false;
    pos_ = static_cast<std::size_t>(result.ptr - text_.data());
    return true;
  }
  // Arc flags may be packed without separators ("a5 5 0 1010 10"), so read one character.
  bool flag(bool& out) {
    const char ch = peek();
    if (ch != '0' && ch != '1') return false;
    out = ch == '1';
    ++pos_;
    return true;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

// Parses an SVG transform list; unknown functions leave the identity and are reported.
Affine parseTransform(const std::string& text, std::vector<std::string>& warnings) {
  Affine total;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t open = text.find('(', pos);
    if (open == std::string::npos) break;
    const std::size_t close = text.find(')', open);
    if (close == std::string::npos) break;
    std::string name = text.substr(pos, open - pos);
    name.erase(std::remove_if(name.begin(), name.end(),
                              [](char ch) { return std::isspace(static_cast<unsigned char>(ch)) || ch == ','; }),
               name.end());
    NumberScanner scanner(std::string_view(text).substr(open + 1, close - open - 1));
    std::vector<double> args;
    double value = 0.0;
    while (scanner.number(value)) args.push_back(value);
    Affine m;
    if (name == "matrix" && args.size() == 6) {
      m = {args[0], args[1], args[2], args[3], args[4], args[5]};
    } else if (name == "translate" && !args.empty()) {
      m.e = args[0];
      m.f = args.size() > 1 ? args[1] : 0.0;
    } else if (name == "scale" && !args.empty()) {
      m.a = args[0];
      m.d = args.size() > 1 ? args[1] : args[0];
    } else if (name == "rotate" && !args.empty()) {
      const double r = args[0] * std::numbers::pi / 180.0;
      const double cx = args.size() > 2 ? args[1] : 0.0, cy = args.size() > 2 ? args[2] : 0.0;
      const Affine rot{std::cos(r), std::sin(r), -std::sin(r), std::cos(r), 0, 0};
      m = Affine{1, 0, 0, 1, cx, cy}.then(rot).then(Affine{1, 0, 0, 1, -cx, -cy});
    } else {
      warnings.push_back("ignored unsupported transform '" + name + "'");
    }
    total = total.then(m);
    pos = close + 1;
  }
  return total;
}

double chordLength(std::initializer_list<Pt> pts) {
  double length = 0.0;
  const Pt* prev = nullptr;
  for (const Pt& p : pts) {
    if (prev) length += std::hypot(p.x - prev->x, p.y - prev->y);
    prev = &p;
  }
  return length;
}

int segmentCount(double length, double step) {
  // Clamped as a double: a curve 1e55 mm long (or NaN) overflowed the int (fuzz_svg_checker).
  const double n = std::ceil(length / step);
  return n >= 1 ? static_cast<int>(std::min(n, 100000.0)) : 1;
}

// Flattens path data into polylines in document coordinates (transform applied).
class PathFlattener {
 public:
  PathFlattener(const Affine& toDoc, double step, std::vector<Polyline>& out)
      : toDoc_(toDoc), step_(step), out_(out) {}

  bool run(std::string_view d, std::string& error) {
    NumberScanner s(d);
    char command = '\0';
    while (!s.atEnd()) {
      if (!s.atNumber()) {
        command = s.take();
      } else if (command == '\0') {
        error = "path data starts with a number";
        return false;
      } else if (command == 'Z' || command == 'z') {
        error = "numbers after a closepath";
        return false;
      } else if (command == 'M') {
        command = 'L';  // numbers after a moveto are implicit linetos
      } else if (command == 'm') {
        command = 'l';
      }
      if (!step(s, command, error)) return false;
    }
    flush();
    return true;
  }

 private:
  bool step(NumberScanner& s, char command, std::string& error) {
    const bool rel = std::islower(static_cast<unsigned char>(command)) != 0;
    const Pt base = rel ? cur_ : Pt{};
    double n[7] = {};
    auto read = [&](int count) {
      for (int i = 0; i < count; ++i)
        if (!s.number(n[i])) return false;
      return true;
    };
    const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(command)));
    switch (upper) {
      case 'M':
        if (!read(2)) break;
        flush();
        cur_ = start_ = {base.x + n[0], base.y + n[1]};
        current_.push_back(toDoc_.apply(cur_));
        lastCtrl_ = cur_;
        prevCommandFamily_ = 'M';
        return true;
      case 'L':
        if (!read(2)) break;
        lineTo({base.x + n[0], base.y + n[1]});
        return true;
      case 'H':
        if (!read(1)) break;
        lineTo({base.x + n[0], cur_.y});
        return true;
      case 'V':
        if (!read(1)) break;
        lineTo({cur_.x, (rel ? cur_.y : 0.0) + n[0]});
        return true;
      case 'Z':
        if (!current_.empty()) {
          lineTo(start_);
          flush();
        }
        cur_ = lastCtrl_ = start_;
        return true;
      case 'C':
        if (!read(6)) break;
        cubic({base.x + n[0], base.y + n[1]}, {base.x + n[2], base.y + n[3]}, {base.x + n[4], base.y + n[5]});
        return true;
      case 'S': {
        if (!read(4)) break;
        const Pt c1 = smoothCtrl("CcSs");
        cubic(c1, {base.x + n[0], base.y + n[1]}, {base.x + n[2], base.y + n[3]});
        return true;
      }
      case 'Q':
        if (!read(4)) break;
        quadratic({base.x + n[0], base.y + n[1]}, {base.x + n[2], base.y + n[3]});
        return true;
      case 'T': {
        if (!read(2)) break;
        const Pt c = smoothCtrl("QqTt");
        quadratic(c, {base.x + n[0], base.y + n[1]});
        return true;
      }
      case 'A': {
        bool large = false, sweep = false;
        if (!s.number(n[0]) || !s.number(n[1]) || !s.number(n[2]) || !s.flag(large) || !s.flag(sweep) ||
            !s.number(n[3]) || !s.number(n[4]))
          break;
        arc(n[0], n[1], n[2], large, sweep, {base.x + n[3], base.y + n[4]});
        return true;
      }
      default:
        error = std::string("unsupported path command '") + command + "'";
        return false;
    }
    error = std::string("malformed arguments for path command '") + command + "'";
    return false;
  }

  // S and T reflect the previous control point only when they follow their own curve family.
  Pt smoothCtrl(const char* family) const {
    if (std::strchr(family, prevCommandFamily_) != nullptr)
      return {2 * cur_.x - lastCtrl_.x, 2 * cur_.y - lastCtrl_.y};
    return cur_;
  }

  void ensureStarted() {
    if (current_.empty()) current_.push_back(toDoc_.apply(cur_));
  }

  void lineTo(Pt p) {
    ensureStarted();
    current_.push_back(toDoc_.apply(p));
    cur_ = lastCtrl_ = p;
    prevCommandFamily_ = 'L';
  }

  void cubic(Pt c1, Pt c2, Pt p) {
    ensureStarted();
    const Pt p0 = toDoc_.apply(cur_), d1 = toDoc_.apply(c1), d2 = toDoc_.apply(c2), d3 = toDoc_.apply(p);
    const int count = segmentCount(chordLength({p0, d1, d2, d3}), step_);
    for (int i = 1; i <= count; ++i) {
      const double t = static_cast<double>(i) / count, u = 1.0 - t;
      const double w0 = u * u * u, w1 = 3 * u * u * t, w2 = 3 * u * t * t, w3 = t * t * t;
      current_.push_back({w0 * p0.x + w1 * d1.x + w2 * d2.x + w3 * d3.x, w0 * p0.y + w1 * d1.y + w2 * d2.y + w3 * d3.y});
    }
    lastCtrl_ = c2;
    cur_ = p;
    prevCommandFamily_ = 'C';
  }

  void quadratic(Pt c, Pt p) {
    ensureStarted();
    const Pt p0 = toDoc_.apply(cur_), d1 = toDoc_.apply(c), d2 = toDoc_.apply(p);
    const int count = segmentCount(chordLength({p0, d1, d2}), step_);
    for (int i = 1; i <= count; ++i) {
      const double t = static_cast<double>(i) / count, u = 1.0 - t;
      current_.push_back({u * u * p0.x + 2 * u * t * d1.x + t * t * d2.x, u * u * p0.y + 2 * u * t * d1.y + t * t * d2.y});
    }
    lastCtrl_ = c;
    cur_ = p;
    prevCommandFamily_ = 'Q';
  }

  // Endpoint-to-centre conversion of the SVG elliptical arc, then uniform sampling in angle.
  void arc(double rx, double ry, double phiDeg, bool large, bool sweep, Pt p) {
    rx = std::abs(rx);
    ry = std::abs(ry);
    if (rx < 1e-12 || ry < 1e-12) {
      lineTo(p);
      return;
    }
    ensureStarted();
    const double phi = phiDeg * std::numbers::pi / 180.0, cs = std::cos(phi), sn = std::sin(phi);
    const double hx = (cur_.x - p.x) / 2, hy = (cur_.y - p.y) / 2;
    const double x1 = cs * hx + sn * hy, y1 = -sn * hx + cs * hy;
    const double lambda = x1 * x1 / (rx * rx) + y1 * y1 / (ry * ry);
    if (lambda > 1) {
      rx *= std::sqrt(lambda);
      ry *= std::sqrt(lambda);
    }
    const double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
    const double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
    double coef = den > 0 ? std::sqrt(std::max(0.0, num / den)) : 0.0;
    if (large == sweep) coef = -coef;
    const double cxp = coef * rx * y1 / ry, cyp = -coef * ry * x1 / rx;
    const double cx = cs * cxp - sn * cyp + (cur_.x + p.x) / 2, cy = sn * cxp + cs * cyp + (cur_.y + p.y) / 2;
    const double theta1 = std::atan2((y1 - cyp) / ry, (x1 - cxp) / rx);
    double delta = std::atan2((-y1 - cyp) / ry, (-x1 - cxp) / rx) - theta1;
    if (!sweep && delta > 0) delta -= 2 * std::numbers::pi;
    if (sweep && delta < 0) delta += 2 * std::numbers::pi;
    const double scale = std::sqrt(std::abs(toDoc_.a * toDoc_.d - toDoc_.b * toDoc_.c));
    const int count = segmentCount(std::max(rx, ry) * std::abs(delta) * scale, step_);
    for (int i = 1; i <= count; ++i) {
      const double th = theta1 + delta * i / count;
      const Pt local = i == count ? p
                                  : Pt{cx + rx * cs * std::cos(th) - ry * sn * std::sin(th),
                                       cy + rx * sn * std::cos(th) + ry * cs * std::sin(th)};
      current_.push_back(toDoc_.apply(local));
    }
    cur_ = lastCtrl_ = p;
    prevCommandFamily_ = 'A';
  }

  void flush() {
    if (current_.size() >= 2) out_.push_back(current_);
    current_.clear();
  }

  Affine toDoc_;
  double step_;
  std::vector<Polyline>& out_;
  Polyline current_;
  Pt cur_, start_, lastCtrl_;
  char prevCommandFamily_ = 'M';
};

enum class Role { None, Cut, Mountain, Valley, Outline };

Role roleFromWord(std::string_view word) {
  if (word == "cut") return Role::Cut;
  if (word == "mountain") return Role::Mountain;
  if (word == "valley") return Role::Valley;
  if (word == "outline") return Role::Outline;
  return Role::None;
}

Role roleFromClass(const char* cls) {
  std::istringstream tokens(cls);
  std::string token;
  while (tokens >> token)
    if (Role r = roleFromWord(token); r != Role::None) return r;
  return Role::None;
}

struct DrawnLine {
  Role role = Role::None;
  Polyline points;
  std::string elementId;
};

struct Drawing {
  double vbX = 0, vbY = 0, width = 0, height = 0;
  std::vector<DrawnLine> lines;
};

bool localName(const pugi::xml_node& node, const char* name) {
  const char* full = node.name();
  const char* colon = std::strrchr(full, ':');
  return std::strcmp(colon ? colon + 1 : full, name) == 0;
}

double attr(const pugi::xml_node& node, const char* name, double fallback = 0.0) {
  const pugi::xml_attribute a = node.attribute(name);
  if (!a) return fallback;
  double value = fallback;
  NumberScanner s(a.value());
  return s.number(value) ? value : fallback;
}

std::vector<Pt> parsePoints(const char* text) {
  NumberScanner s(text);
  std::vector<Pt> pts;
  double x = 0, y = 0;
  while (s.number(x) && s.number(y)) pts.push_back({x, y});
  return pts;
}

// Converts one geometric element to polylines in document coordinates; false when not geometry.
bool elementGeometry(const pugi::xml_node& node, const Affine& m, double step, std::vector<Polyline>& out,
                     std::string& error) {
  auto mapped = [&](std::vector<Pt> pts, bool closed) {
    if (closed && !pts.empty()) pts.push_back(pts.front());
    for (Pt& p : pts) p = m.apply(p);
    if (pts.size() >= 2) out.push_back(std::move(pts));
  };
  if (localName(node, "path")) {
    PathFlattener flattener(m, step, out);
    return flattener.run(node.attribute("d").value(), error);
  }
  if (localName(node, "line")) {
    mapped({{attr(node, "x1"), attr(node, "y1")}, {attr(node, "x2"), attr(node, "y2")}}, false);
  } else if (localName(node, "polyline") || localName(node, "polygon")) {
    mapped(parsePoints(node.attribute("points").value()), localName(node, "polygon"));
  } else if (localName(node, "rect")) {
    const double x = attr(node, "x"), y = attr(node, "y"), w = attr(node, "width"), h = attr(node, "height");
    mapped({{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}, true);
  } else if (localName(node, "circle") || localName(node, "ellipse")) {
    const double cx = attr(node, "cx"), cy = attr(node, "cy");
    const double rx = localName(node, "circle") ? attr(node, "r") : attr(node, "rx");
    const double ry = localName(node, "circle") ? rx : attr(node, "ry");
    const int count = std::max(8, segmentCount(2 * std::numbers::pi * std::max(rx, ry), step));
    std::vector<Pt> pts;
    for (int i = 0; i < count; ++i) {
      const double t = 2 * std::numbers::pi * i / count;
      pts.push_back({cx + rx * std::cos(t), cy + ry * std::sin(t)});
    }
    mapped(std::move(pts), true);
  } else {
    return false;
  }
  return true;
}

const char* const kSkippedContainers[] = {"defs", "symbol", "clipPath", "mask", "marker", "pattern", "metadata",
                                          "title", "desc", "style", "text"};

// Walks the tree; an element's role is its own class, else the nearest classed or id-named group.
void collect(const pugi::xml_node& node, const Affine& parent, Role inherited, double step, Drawing& drawing,
             std::vector<std::string>& errors, std::vector<std::string>& warnings) {
  for (const pugi::xml_node& child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    bool skip = false;
    for (const char* name : kSkippedContainers) skip = skip || localName(child, name);
    if (skip) continue;
    Affine m = parent;
    if (const pugi::xml_attribute t = child.attribute("transform")) m = parent.then(parseTransform(t.value(), warnings));
    Role role = roleFromClass(child.attribute("class").value());
    if (role == Role::None && localName(child, "g")) role = roleFromWord(child.attribute("id").value());
    if (role == Role::None) role = inherited;
    if (localName(child, "g") || localName(child, "svg") || localName(child, "a")) {
      collect(child, m, role, step, drawing, errors, warnings);
      continue;
    }
    if (role == Role::None) continue;
    std::vector<Polyline> polylines;
    std::string error;
    if (!elementGeometry(child, m, step, polylines, error)) {
      if (!error.empty()) {
        const std::string id = child.attribute("id").value();
        errors.push_back(std::string("cannot read <") + child.name() + ">" + (id.empty() ? "" : " id='" + id + "'") +
                         ": " + error);
      }
      continue;
    }
    for (Polyline& p : polylines) drawing.lines.push_back({role, std::move(p), child.attribute("id").value()});
  }
}

constexpr int kBarrier = -1;

struct Grid {
  int w = 0, h = 0;
  double x0 = 0, y0 = 0, res = 8;
  std::vector<int> label;  // kBarrier, 0 = unfilled, else region number (1-based)

  int& at(int i, int j) { return label[static_cast<std::size_t>(j) * w + i]; }
  int get(int i, int j) const { return (i < 0 || j < 0 || i >= w || j >= h) ? kBarrier - 1 : label[static_cast<std::size_t>(j) * w + i]; }
  double px(double x) const { return (x - x0) * res; }
  double py(double y) const { return (y - y0) * res; }

  void mark(int i, int j) {
    if (i >= 0 && j >= 0 && i < w && j < h) at(i, j) = kBarrier;
  }

  // Marks every pixel the segment passes through (a 4-connected supercover), so 4-connected
  // fills can never leak through a line or where two lines cross.
  void drawSegment(Pt a, Pt b) {
    double ax = px(a.x), ay = py(a.y), bx = px(b.x), by = py(b.y);
    // Only the part over the grid is walked: a point far outside it overflowed the int walk below.
    if (!clipToGrid(ax, ay, bx, by)) return;
    int i = static_cast<int>(std::floor(ax)), j = static_cast<int>(std::floor(ay));
    const int ei = static_cast<int>(std::floor(bx)), ej = static_cast<int>(std::floor(by));
    const double dx = bx - ax, dy = by - ay;
    const int si = dx > 0 ? 1 : -1, sj = dy > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    double tMaxX = dx != 0 ? (si > 0 ? (i + 1 - ax) : (ax - i)) / std::abs(dx) : inf;
    double tMaxY = dy != 0 ? (sj > 0 ? (j + 1 - ay) : (ay - j)) / std::abs(dy) : inf;
    const double tDx = dx != 0 ? 1.0 / std::abs(dx) : inf, tDy = dy != 0 ? 1.0 / std::abs(dy) : inf;
    mark(i, j);
    const long steps = std::labs(static_cast<long>(ei) - i) + std::labs(static_cast<long>(ej) - j);
    for (long k = 0; k < steps; ++k) {
      // Forcing the remaining axis keeps rounding from overshooting the end pixel.
      const bool stepX = (j == ej) || (i != ei && tMaxX < tMaxY);
      if (stepX) {
        i += si;
        tMaxX += tDx;
      } else {
        j += sj;
        tMaxY += tDy;
      }
      mark(i, j);
    }
  }

  // Clips the pixel-space segment to the grid and a pixel around it (Liang-Barsky); false when nothing is left.
  bool clipToGrid(double& ax, double& ay, double& bx, double& by) const {
    const double dx = bx - ax, dy = by - ay;
    if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(dx) || !std::isfinite(dy)) return false;
    const double p[4] = {-dx, dx, -dy, dy};
    const double q[4] = {ax + 1, w + 1 - ax, ay + 1, h + 1 - ay};
    double t0 = 0, t1 = 1;
    for (int k = 0; k < 4; ++k) {
      if (p[k] == 0) {
        if (q[k] < 0) return false;
        continue;
      }
      const double r = q[k] / p[k];
      if (p[k] < 0) t0 = std::max(t0, r);
      else t1 = std::min(t1, r);
    }
    if (t0 > t1) return false;
    const double x0 = ax + t0 * dx, y0 = ay + t0 * dy;
    bx = ax + t1 * dx;
    by = ay + t1 * dy;
    ax = x0;
    ay = y0;
    return true;
  }
};

struct Region {
  long area = 0;
  int minI = 0, maxI = 0, minJ = 0, maxJ = 0;
  bool touchesBorder = false;
};

std::vector<Region> floodFill(Grid& g) {
  std::vector<Region> regions(1);  // index 0 unused so labels can be region numbers
  std::vector<std::size_t> stack;
  for (int j = 0; j < g.h; ++j) {
    for (int i = 0; i < g.w; ++i) {
      if (g.at(i, j) != 0) continue;
      const int id = static_cast<int>(regions.size());
      Region r{0, i, i, j, j, false};
      g.at(i, j) = id;
      stack.push_back(static_cast<std::size_t>(j) * g.w + i);
      while (!stack.empty()) {
        const std::size_t index = stack.back();
        stack.pop_back();
        const int ci = static_cast<int>(index % g.w), cj = static_cast<int>(index / g.w);
        ++r.area;
        r.minI = std::min(r.minI, ci);
        r.maxI = std::max(r.maxI, ci);
        r.minJ = std::min(r.minJ, cj);
        r.maxJ = std::max(r.maxJ, cj);
        if (ci == 0 || cj == 0 || ci == g.w - 1 || cj == g.h - 1) r.touchesBorder = true;
        const int ni[4] = {ci - 1, ci + 1, ci, ci};
        const int nj[4] = {cj, cj, cj - 1, cj + 1};
        for (int k = 0; k < 4; ++k) {
          if (g.get(ni[k], nj[k]) != 0) continue;
          g.at(ni[k], nj[k]) = id;
          stack.push_back(static_cast<std::size_t>(nj[k]) * g.w + ni[k]);
        }
      }
      regions.push_back(r);
    }
  }
  return regions;
}

struct FoldSegment {
  int line = 0;
  std::string elementId;
  FoldKind kind = FoldKind::Valley;
  Pt a, b;
};

class Checker {
 public:
  Checker(const CheckOptions& options, CheckResult& result) : opt_(options), r_(result) {}

  void run(const std::string& svgText) {
    if (!parse(svgText)) return;
    r_.readable = true;
    if (!buildFaces()) return finish();
    assignFoldsToFaces();
    if (!findGroundAndBackdrop()) return finish();
    derivePositions();
    checkFoldTypes();
    checkPositions();
    countCutOuts();
    computeRigidity();
    finish();
  }

 private:
  // ---- parsing -------------------------------------------------------------------------------
  bool parse(const std::string& svgText) {
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_string(svgText.c_str());
    if (!parsed) {
      r_.errors.push_back(std::string("unreadable XML: ") + parsed.description() + " at offset " +
                          std::to_string(parsed.offset));
      return false;
    }
    const pugi::xml_node root = doc.document_element();
    if (!localName(root, "svg")) {
      r_.errors.push_back(std::string("root element is <") + root.name() + ">, not <svg>");
      return false;
    }
    const std::vector<Pt> viewBox = parsePoints(root.attribute("viewBox").value());
    if (viewBox.size() == 2) {
      drawing_.vbX = viewBox[0].x;
      drawing_.vbY = viewBox[0].y;
      drawing_.width = viewBox[1].x;
      drawing_.height = viewBox[1].y;
      const double w = attr(root, "width", drawing_.width), h = attr(root, "height", drawing_.height);
      if (std::abs(w - drawing_.width) > 1e-6 || std::abs(h - drawing_.height) > 1e-6)
        r_.warnings.push_back("width/height (" + fmt(w) + " x " + fmt(h) + ") differ from the viewBox (" +
                              fmt(drawing_.width) + " x " + fmt(drawing_.height) + "): 1 unit is not 1 mm");
    } else {
      drawing_.width = attr(root, "width");
      drawing_.height = attr(root, "height");
    }
    if (!(drawing_.width > 0) || !(drawing_.height > 0)) {
      r_.errors.push_back("the <svg> element has no usable viewBox or width/height");
      return false;
    }
    r_.sheetWidth = drawing_.width;
    r_.sheetHeight = drawing_.height;
    collect(root, Affine{}, Role::None, opt_.curveStepMm, drawing_, r_.errors, r_.warnings);
    for (const DrawnLine& line : drawing_.lines) {
      if (line.role == Role::Cut) ++r_.cutLines;
      if (line.role != Role::Mountain && line.role != Role::Valley) continue;
      for (std::size_t k = 0; k + 1 < line.points.size(); ++k) {
        const Pt a = line.points[k], b = line.points[k + 1];
        if (std::hypot(b.x - a.x, b.y - a.y) < 1e-9) continue;
        folds_.push_back({static_cast<int>(folds_.size()) + 1, line.elementId,
                          line.role == Role::Mountain ? FoldKind::Mountain : FoldKind::Valley, a, b});
      }
    }
    r_.foldLines = static_cast<int>(folds_.size());
    return true;
  }

  double cardX(double svgX) const { return svgX - (drawing_.vbX + drawing_.width / 2); }
  double sheetV(double svgY) const { return (drawing_.vbY + drawing_.height / 2) - svgY; }

  std::string describeLine(const FoldSegment& s) const {
    std::string text = "fold #" + std::to_string(s.line);
    if (!s.elementId.empty()) text += " '" + s.elementId + "'";
    text += std::string(" (") + toString(s.kind) + ", v=" + fmt(sheetV((s.a.y + s.b.y) / 2)) + " mm, x=" +
            fmt(cardX(std::min(s.a.x, s.b.x))) + ".." + fmt(cardX(std::max(s.a.x, s.b.x))) + " mm)";
    return text;
  }

  std::string describePiece(const FoldInfo& f) const {
    std::string text = "fold #" + std::to_string(f.line);
    if (!f.elementId.empty()) text += " '" + f.elementId + "'";
    return text + " (" + toString(f.kind) + ", v=" + fmt(f.v) + " mm, x=" + fmt(f.xMin) + ".." + fmt(f.xMax) +
           " mm)";
  }

  std::string describeFace(int id) const {
    const FaceInfo& f = r_.faces[static_cast<std::size_t>(id)];
    std::string text = "face " + std::to_string(id);
    if (f.isGround) text += " (ground)";
    if (f.isBackdrop) text += " (backdrop)";
    if (f.orientation == Orientation::Vertical) text += " [vertical, d=" + fmt(f.value) + "]";
    if (f.orientation == Orientation::Horizontal) text += " [horizontal, h=" + fmt(f.value) + "]";
    return text;
  }

  // ---- faces -------------------------------------------------------------------------------------
  bool buildFaces() {
    double minX = drawing_.vbX, maxX = drawing_.vbX + drawing_.width;
    double minY = drawing_.vbY, maxY = drawing_.vbY + drawing_.height;
    bool haveOutline = false;
    for (const DrawnLine& line : drawing_.lines) {
      if (line.role != Role::Outline) continue;
      if (!haveOutline) {
        outMinX_ = outMinY_ = std::numeric_limits<double>::infinity();
        outMaxX_ = outMaxY_ = -std::numeric_limits<double>::infinity();
      }
      haveOutline = true;
      for (const Pt& p : line.points) {
        outMinX_ = std::min(outMinX_, p.x);
        outMaxX_ = std::max(outMaxX_, p.x);
        outMinY_ = std::min(outMinY_, p.y);
        outMaxY_ = std::max(outMaxY_, p.y);
      }
    }
    if (!haveOutline) {
      r_.errors.push_back("no sheet outline (class=\"outline\") found: cannot tell the sheet from the outside");
      return false;
    }
    minX = std::min(minX, outMinX_);
    maxX = std::max(maxX, outMaxX_);
    minY = std::min(minY, outMinY_);
    maxY = std::max(maxY, outMaxY_);
    const double spanX = maxX - minX, spanY = maxY - minY;
    // A sheet without area or larger than any cutter would make a grid whose size does not fit an int.
    if (!(spanX > 0 && spanY > 0 && spanX <= 1e5 && spanY <= 1e5)) {
      char spans[64];
      std::snprintf(spans, sizeof spans, "%g x %g mm", spanX, spanY);
      r_.errors.push_back("the sheet (viewBox and outline) spans " + std::string(spans) +
                          ": not a card (each side must be above 0 and at most 100 m)");
      return false;
    }
    grid_.res = opt_.pixelsPerMm;
    const double area = spanX * spanY;
    if (area * grid_.res * grid_.res > opt_.maxPixels) {
      grid_.res = std::sqrt(opt_.maxPixels / area);
      r_.warnings.push_back("sheet too large for " + fmt(opt_.pixelsPerMm, 1) + " px/mm; rasterised at " +
                            fmt(grid_.res, 2) + " px/mm");
    }
    const double margin = 3.0 / grid_.res;  // keeps the outside connected around the outline
    grid_.x0 = minX - margin;
    grid_.y0 = minY - margin;
    grid_.w = static_cast<int>(std::ceil((maxX - minX + 2 * margin) * grid_.res)) + 1;
    grid_.h = static_cast<int>(std::ceil((maxY - minY + 2 * margin) * grid_.res)) + 1;
    grid_.label.assign(static_cast<std::size_t>(grid_.w) * grid_.h, 0);
    for (const DrawnLine& line : drawing_.lines)
      for (std::size_t k = 0; k + 1 < line.points.size(); ++k) grid_.drawSegment(line.points[k], line.points[k + 1]);

    const std::vector<Region> regions = floodFill(grid_);
    faceOfRegion_.assign(regions.size(), -1);
    const double pixelArea = 1.0 / (grid_.res * grid_.res);
    int slivers = 0;
    for (std::size_t k = 1; k < regions.size(); ++k) {
      const Region& reg = regions[k];
      if (reg.touchesBorder) continue;
      if (reg.area * pixelArea < opt_.minFaceAreaMm2) {
        ++slivers;
        continue;
      }
      FaceInfo f;
      f.id = static_cast<int>(r_.faces.size());
      f.pixelArea = reg.area;
      f.areaMm2 = reg.area * pixelArea;
      f.xMin = cardX(grid_.x0 + reg.minI / grid_.res);
      f.xMax = cardX(grid_.x0 + (reg.maxI + 1) / grid_.res);
      f.vMax = sheetV(grid_.y0 + reg.minJ / grid_.res);
      f.vMin = sheetV(grid_.y0 + (reg.maxJ + 1) / grid_.res);
      faceOfRegion_[k] = f.id;
      r_.faces.push_back(f);
    }
    if (slivers > 0)
      r_.warnings.push_back(std::to_string(slivers) + " sliver region(s) below " + fmt(opt_.minFaceAreaMm2) +
                            " mm² between nearly touching lines were ignored");
    if (r_.faces.empty()) {
      r_.errors.push_back("no faces inside the outline: the outline is probably not closed");
      return false;
    }
    return true;
  }

  int faceAt(int i, int j) const {
    const int lab = grid_.get(i, j);
    return lab > 0 ? faceOfRegion_[static_cast<std::size_t>(lab)] : -1;
  }

  // Nearest face pixel going up (dir = -1) or down (+1) from a fold's row, skipping line pixels.
  int faceBeside(int i, int row, int dir) const {
    for (int k = 1; k <= 4; ++k) {
      const int lab = grid_.get(i, row + dir * k);
      if (lab == kBarrier) continue;
      return lab > 0 ? faceOfRegion_[static_cast<std::size_t>(lab)] : -1;
    }
    return -1;
  }

  void assignFoldsToFaces() {
    for (const FoldSegment& s : folds_) {
      const bool horizontal = std::abs(s.b.y - s.a.y) < 1e-6;
      if (!horizontal)
        r_.errors.push_back(describeLine(s) + " is not horizontal: its ends differ by " +
                            fmt(std::abs(s.b.y - s.a.y), 3) + " mm in v; folding it would stretch the paper");
      const bool steep = std::abs(s.b.x - s.a.x) < std::abs(s.b.y - s.a.y);
      if (steep) continue;  // no meaningful above/below; already reported
      const Pt left = s.a.x <= s.b.x ? s.a : s.b, right = s.a.x <= s.b.x ? s.b : s.a;
      const double v = sheetV((s.a.y + s.b.y) / 2);
      struct Sample {
        int column, above, below;
      };
      std::vector<Sample> samples;
      // Only the columns and rows over the grid: a fold running far off the sheet overflowed the int (and
      // would have walked billions of columns).
      const auto onGrid = [](double pixel, int size) { return static_cast<int>(std::clamp(std::floor(pixel), -1.0, double(size))); };
      const double c0 = grid_.px(left.x), c1 = grid_.px(right.x);
      if (!std::isfinite(c0) || !std::isfinite(c1) || !std::isfinite(left.y) || !std::isfinite(right.y)) continue;
      const int i0 = onGrid(c0, grid_.w), i1 = onGrid(c1, grid_.w);
      for (int i = i0; i <= i1; ++i) {
        const double x = std::clamp(grid_.x0 + (i + 0.5) / grid_.res, left.x, right.x);
        const double t = right.x > left.x ? (x - left.x) / (right.x - left.x) : 0.0;
        const double rowPixel = grid_.py(left.y + t * (right.y - left.y));
        if (!std::isfinite(rowPixel)) continue;
        const int row = onGrid(rowPixel, grid_.h);
        const int above = faceBeside(i, row, -1), below = faceBeside(i, row, +1);
        if (above >= 0 && below >= 0) samples.push_back({i, above, below});
      }
      // Runs of one face pair become pieces; short runs are raster noise where lines meet.
      std::vector<std::pair<std::size_t, std::size_t>> runs;
      for (std::size_t k = 0; k < samples.size(); ++k) {
        if (k == 0 || samples[k].above != samples[k - 1].above || samples[k].below != samples[k - 1].below)
          runs.push_back({k, k});
        runs.back().second = k;
      }
      std::vector<std::pair<std::size_t, std::size_t>> kept;
      for (const auto& run : runs)
        if (static_cast<int>(run.second - run.first + 1) >= opt_.minPieceSamples) kept.push_back(run);
      if (kept.empty()) {
        r_.errors.push_back(describeLine(s) + " separates no two faces (it lies on a cut or outside the sheet)");
        continue;
      }
      for (std::size_t k = 0; k < kept.size(); ++k) {
        const Sample& first = samples[kept[k].first];
        const Sample& last = samples[kept[k].second];
        FoldInfo f;
        f.id = static_cast<int>(r_.folds.size());
        f.line = s.line;
        f.elementId = s.elementId;
        f.kind = s.kind;
        f.v = v;
        f.svgY = (s.a.y + s.b.y) / 2;
        f.horizontal = horizontal;
        f.xMin = k == 0 ? cardX(left.x) : cardX(grid_.x0 + first.column / grid_.res);
        f.xMax = k + 1 == kept.size() ? cardX(right.x) : cardX(grid_.x0 + (last.column + 1) / grid_.res);
        f.faceAbove = first.above;
        f.faceBelow = first.below;
        r_.folds.push_back(f);
        if (f.faceAbove == f.faceBelow)
          r_.errors.push_back(describePiece(f) + " has face " + std::to_string(f.faceAbove) +
                              " on both sides: it ends inside the paper instead of at a cut or another fold");
      }
    }
  }

  // The face with most pixels in the first face row inside the outline's bottom (or top) edge.
  int faceAlongEdge(bool bottom) const {
    const int edgeRow = static_cast<int>(std::floor(grid_.py(bottom ? outMaxY_ : outMinY_)));
    const int iMin = static_cast<int>(std::floor(grid_.px(outMinX_))), iMax = static_cast<int>(std::floor(grid_.px(outMaxX_)));
    for (int k = 1; k <= 8; ++k) {
      const int row = edgeRow + (bottom ? -k : k);
      std::map<int, int> counts;
      for (int i = iMin; i <= iMax; ++i)
        if (const int f = faceAt(i, row); f >= 0) ++counts[f];
      if (counts.empty()) continue;
      return std::max_element(counts.begin(), counts.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
    }
    return -1;
  }

  bool findGroundAndBackdrop() {
    r_.groundFace = faceAlongEdge(true);
    r_.backdropFace = faceAlongEdge(false);
    if (r_.groundFace < 0 || r_.backdropFace < 0) {
      r_.errors.push_back("cannot find the ground (bottom edge) or the backdrop (top edge) face");
      return false;
    }
    if (r_.groundFace == r_.backdropFace) {
      r_.errors.push_back("ground and backdrop are the same face " + std::to_string(r_.groundFace) +
                          ": the central fold does not separate the sheet");
      return false;
    }
    FaceInfo& ground = r_.faces[static_cast<std::size_t>(r_.groundFace)];
    FaceInfo& backdrop = r_.faces[static_cast<std::size_t>(r_.backdropFace)];
    ground.isGround = backdrop.isBackdrop = true;
    ground.orientation = Orientation::Horizontal;
    backdrop.orientation = Orientation::Vertical;
    ground.value = backdrop.value = 0.0;
    ground.reached = backdrop.reached = true;
    return true;
  }

  // ---- positions ---------------------------------------------------------------------------------
  void derivePositions() {
    const std::size_t n = r_.faces.size();
    std::vector<std::vector<int>> adjacency(n);
    for (const FoldInfo& f : r_.folds) {
      if (f.faceAbove == f.faceBelow) continue;
      adjacency[static_cast<std::size_t>(f.faceAbove)].push_back(f.id);
      adjacency[static_cast<std::size_t>(f.faceBelow)].push_back(f.id);
    }
    adjacency_ = adjacency;
    assignedBy_.assign(n, -1);
    std::vector<bool> processed(r_.folds.size(), false);
    std::deque<int> queue{r_.groundFace, r_.backdropFace};
    bool centralFold = false;
    while (!queue.empty()) {
      const int fid = queue.front();
      queue.pop_front();
      const FaceInfo from = r_.faces[static_cast<std::size_t>(fid)];
      for (const int pid : adjacency[static_cast<std::size_t>(fid)]) {
        if (processed[static_cast<std::size_t>(pid)]) continue;
        processed[static_cast<std::size_t>(pid)] = true;
        const FoldInfo& fold = r_.folds[static_cast<std::size_t>(pid)];
        const int gid = fold.faceAbove == fid ? fold.faceBelow : fold.faceAbove;
        FaceInfo& to = r_.faces[static_cast<std::size_t>(gid)];
        if ((fid == r_.groundFace && gid == r_.backdropFace) || (gid == r_.groundFace && fid == r_.backdropFace))
          centralFold = true;
        // v = h − d on every fold: a vertical face at d gives h = v + d, a horizontal at h gives d = h − v.
        const Orientation expected =
            from.orientation == Orientation::Vertical ? Orientation::Horizontal : Orientation::Vertical;
        const double value = from.orientation == Orientation::Vertical ? fold.v + from.value : from.value - fold.v;
        if (!to.reached) {
          to.reached = true;
          to.orientation = expected;
          to.value = value;
          assignedBy_[static_cast<std::size_t>(gid)] = pid;
          queue.push_back(gid);
          continue;
        }
        if (to.orientation != expected) {
          r_.errors.push_back(describePiece(fold) + " joins two " + toString(from.orientation) + " faces, " +
                              describeFace(fid) + " and " + describeFace(gid) + " (" + origin(gid) +
                              "): a fold must join one vertical and one horizontal face");
        } else if (std::abs(to.value - value) > opt_.toleranceMm) {
          const char* sym = to.orientation == Orientation::Vertical ? "d" : "h";
          r_.errors.push_back("inconsistent position of face " + std::to_string(gid) + ": " + sym + "=" +
                              fmt(to.value) + " mm (" + origin(gid) + "), but " + describePiece(fold) + " from " +
                              describeFace(fid) + " puts it at " + sym + "=" + fmt(value) +
                              " mm; the fold sits at the wrong v or the paper would stretch");
        }
      }
    }
    if (!centralFold)
      r_.warnings.push_back("no fold joins the ground and the backdrop directly (no central fold found)");
  }

  // How a face got its orientation and position, so a conflict names both folds involved.
  std::string origin(int face) const {
    const int by = assignedBy_[static_cast<std::size_t>(face)];
    if (by < 0) return "face " + std::to_string(face) + " is the ground or backdrop";
    const FoldInfo& first = r_.folds[static_cast<std::size_t>(by)];
    const int other = first.faceAbove == face ? first.faceBelow : first.faceAbove;
    return "face " + std::to_string(face) + " was derived through " + describePiece(first) + " from face " +
           std::to_string(other);
  }

  void checkFoldTypes() {
    for (const FoldInfo& f : r_.folds) {
      if (f.faceAbove == f.faceBelow) continue;
      const FaceInfo& above = r_.faces[static_cast<std::size_t>(f.faceAbove)];
      const FaceInfo& below = r_.faces[static_cast<std::size_t>(f.faceBelow)];
      if (!above.reached || !below.reached || above.orientation == below.orientation) continue;
      const bool verticalAbove = above.orientation == Orientation::Vertical;
      const FoldKind expected = verticalAbove ? FoldKind::Valley : FoldKind::Mountain;
      if (f.kind != expected)
        r_.errors.push_back(describePiece(f) + " must be a " + toString(expected) + ": the vertical " +
                            describeFace(verticalAbove ? f.faceAbove : f.faceBelow) + " lies " +
                            (verticalAbove ? "above" : "below") + " it on the sheet");
    }
  }

  void checkPositions() {
    const double tol = opt_.toleranceMm;
    for (const FaceInfo& f : r_.faces) {
      if (!f.reached) continue;
      if (f.orientation == Orientation::Vertical) {
        if (f.value < -tol)
          r_.errors.push_back(describeFace(f.id) + " stands behind the backdrop (d < 0)");
        if (f.vMin < -f.value - tol)
          r_.errors.push_back(describeFace(f.id) + " reaches v=" + fmt(f.vMin) + " mm, below the ground (y=" +
                              fmt(f.vMin + f.value) + " mm < 0)");
      } else {
        if (f.value < -tol)
          r_.errors.push_back(describeFace(f.id) + " lies below the ground (h < 0)");
        if (f.vMax > f.value + tol)
          r_.errors.push_back(describeFace(f.id) + " reaches v=" + fmt(f.vMax) + " mm, behind the backdrop (z=" +
                              fmt(f.value - f.vMax) + " mm < 0)");
      }
    }
  }

  void countCutOuts() {
    std::vector<bool> seen(r_.faces.size(), false);
    for (const FaceInfo& f : r_.faces) {
      if (f.reached || seen[static_cast<std::size_t>(f.id)]) continue;
      ++r_.cutOutPieces;
      std::vector<int> stack{f.id};
      seen[static_cast<std::size_t>(f.id)] = true;
      while (!stack.empty()) {
        const int id = stack.back();
        stack.pop_back();
        for (const int pid : adjacency_[static_cast<std::size_t>(id)]) {
          const FoldInfo& fold = r_.folds[static_cast<std::size_t>(pid)];
          const int other = fold.faceAbove == id ? fold.faceBelow : fold.faceAbove;
          if (!seen[static_cast<std::size_t>(other)]) {
            seen[static_cast<std::size_t>(other)] = true;
            stack.push_back(other);
          }
        }
      }
    }
  }

  // ---- rigidity ----------------------------------------------------------------------------------
  void computeRigidity() {
    std::vector<int> column(r_.faces.size(), -1);
    std::vector<int> bodies;
    for (const FaceInfo& f : r_.faces) {
      if (!f.reached || f.isGround || f.isBackdrop) continue;
      column[static_cast<std::size_t>(f.id)] = static_cast<int>(bodies.size()) * 3;
      bodies.push_back(f.id);
    }
    if (bodies.empty()) {
      r_.dof = 0;
      return;
    }
    // One hinge per face pair: a vertical and a horizontal face meet at a single side-view point.
    std::set<std::pair<int, int>> hinges;
    for (const FoldInfo& f : r_.folds) {
      if (f.faceAbove == f.faceBelow) continue;
      const FaceInfo& a = r_.faces[static_cast<std::size_t>(f.faceAbove)];
      const FaceInfo& b = r_.faces[static_cast<std::size_t>(f.faceBelow)];
      if (!a.reached || !b.reached || a.orientation == b.orientation) continue;
      if (column[static_cast<std::size_t>(a.id)] < 0 && column[static_cast<std::size_t>(b.id)] < 0) continue;
      hinges.insert({std::min(a.id, b.id), std::max(a.id, b.id)});
    }
    const double length = std::max(r_.sheetWidth, r_.sheetHeight);  // scales ω so all columns are in mm
    const Eigen::Index cols = static_cast<Eigen::Index>(bodies.size()) * 3;
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(hinges.size()) * 2, cols);
    Eigen::Index row = 0;
    for (const auto& [ia, ib] : hinges) {
      const FaceInfo& a = r_.faces[static_cast<std::size_t>(ia)];
      const FaceInfo& b = r_.faces[static_cast<std::size_t>(ib)];
      const double z = a.orientation == Orientation::Vertical ? a.value : b.value;
      const double y = a.orientation == Orientation::Horizontal ? a.value : b.value;
      // Velocity of the hinge point seen from each body, (u − ω·y, w + ω·z), must agree.
      for (const auto& [id, sign] : {std::pair{ia, 1.0}, std::pair{ib, -1.0}}) {
        const int c = column[static_cast<std::size_t>(id)];
        if (c < 0) continue;
        m(row, c) += sign;
        m(row, c + 2) += -sign * y / length;
        m(row + 1, c + 1) += sign;
        m(row + 1, c + 2) += sign * z / length;
      }
      row += 2;
    }
    Eigen::Index rank = 0;
    Eigen::MatrixXd nullBasis;
    if (m.rows() == 0) {
      nullBasis = Eigen::MatrixXd::Identity(cols, cols);
    } else {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullV);
      const Eigen::VectorXd& sigma = svd.singularValues();
      const double threshold = std::max(1e-12, sigma.size() > 0 ? sigma(0) * 1e-9 : 0.0);
      for (Eigen::Index k = 0; k < sigma.size(); ++k) rank += sigma(k) > threshold ? 1 : 0;
      nullBasis = svd.matrixV().rightCols(cols - rank);
    }
    r_.dof = static_cast<int>(cols - rank);
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const Eigen::Index c = static_cast<Eigen::Index>(k) * 3;
      if (nullBasis.cols() > 0 && nullBasis.middleRows(c, 3).cwiseAbs().maxCoeff() > 1e-6) {
        r_.faces[static_cast<std::size_t>(bodies[k])].moving = true;
        r_.movingFaces.push_back(bodies[k]);
      }
    }
  }

  void finish() {
    r_.valid = r_.readable && r_.errors.empty();
    r_.rigid = r_.readable && r_.groundFace >= 0 && r_.dof == 0;
  }

  const CheckOptions& opt_;
  CheckResult& r_;
  Drawing drawing_;
  std::vector<FoldSegment> folds_;
  Grid grid_;
  std::vector<int> faceOfRegion_;
  std::vector<std::vector<int>> adjacency_;
  std::vector<int> assignedBy_;
  double outMinX_ = 0, outMaxX_ = 0, outMinY_ = 0, outMaxY_ = 0;
};

}  // namespace

CheckResult checkCardSvg(const std::string& svgText, const CheckOptions& options) {
  CheckResult result;
  Checker(options, result).run(svgText);
  return result;
}

CheckResult checkCardSvgFile(const std::string& path, const CheckOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    CheckResult result;
    result.errors.push_back("cannot open '" + path + "'");
    return result;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return checkCardSvg(text.str(), options);
}

std::string formatReport(const CheckResult& r) {
  std::ostringstream out;
  if (!r.readable) {
    out << "UNREADABLE\n";
    for (const std::string& e : r.errors) out << "  error: " << e << "\n";
    return out.str();
  }
  out << "Sheet " << fmt(r.sheetWidth) << " x " << fmt(r.sheetHeight) << " mm: " << r.cutLines << " cut line(s), "
      << r.foldLines << " fold segment(s), " << r.faces.size() << " face(s), " << r.folds.size()
      << " fold piece(s)\n";
  out << "Faces (x and v in mm, card coordinates):\n";
  for (const FaceInfo& f : r.faces) {
    out << "  " << f.id << ": ";
    if (f.isGround) out << "ground ";
    if (f.isBackdrop) out << "backdrop ";
    if (!f.reached) {
      out << "cut-out";
    } else {
      out << toString(f.orientation) << (f.orientation == Orientation::Vertical ? " d=" : " h=") << fmt(f.value);
    }
    out << "  area " << fmt(f.areaMm2, 1) << " mm² (" << f.pixelArea << " px)  x " << fmt(f.xMin) << ".."
        << fmt(f.xMax) << "  v " << fmt(f.vMin) << ".." << fmt(f.vMax) << (f.moving ? "  MOVES" : "") << "\n";
  }
  out << "Folds:\n";
  for (const FoldInfo& f : r.folds)
    out << "  #" << f.line << (f.elementId.empty() ? "" : " '" + f.elementId + "'") << " " << toString(f.kind)
        << " v=" << fmt(f.v) << " x " << fmt(f.xMin) << ".." << fmt(f.xMax) << ": face " << f.faceAbove
        << " above, face " << f.faceBelow << " below" << (f.horizontal ? "" : " (NOT HORIZONTAL)") << "\n";
  out << "Cut-out pieces: " << r.cutOutPieces << "\n";
  out << "Degrees of freedom: " << r.dof;
  if (!r.movingFaces.empty()) {
    out << "  (moving faces:";
    for (const int id : r.movingFaces) out << " " << id;
    out << ")";
  }
  out << "\n";
  for (const std::string& w : r.warnings) out << "  warning: " << w << "\n";
  for (const std::string& e : r.errors) out << "  error: " << e << "\n";
  out << (r.valid ? "VALID" : "INVALID") << ", " << (r.rigid ? "RIGID" : "NOT RIGID") << "\n";
  return out.str();
}

}  // namespace origamic::checker
