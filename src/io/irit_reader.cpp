#include "io/irit_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "core/error.hpp"
#include "io/irit_lexer.hpp"
#include "io/irit_mesh.hpp"
#include "io/irit_nets.hpp"
#include "io/raw_polygons.hpp"
#include "io/text_file.hpp"
#include "io/trim_orientation.hpp"
#include "nurbs/knots.hpp"
#include "nurbs/surface.hpp"

namespace silimp {
namespace {

using Kind = IritToken::Kind;

constexpr int kMaxNesting = 64;
constexpr int kMaxOrder = kMaxDegree + 1;

// At most 40 characters of a word for a message, control characters as '?'
// (messages are one line).
std::string printable(std::string_view w) {
  std::string s(w.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return s;
}

bool sameWord(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::toupper(static_cast<unsigned char>(x)) == std::toupper(static_cast<unsigned char>(y));
         });
}

// Objects that hold no surface or polygon: read past, counted in a warning.
// MATRIX (the view matrices every IRIT file carries) is read past silently.
bool isOtherObject(std::string_view kw) {
  for (const char* k : {"CURVE", "POLYLINE", "POINTLIST", "POINT", "VECTOR", "PLANE", "CTLPT", "NUMBER", "STRING",
                        "INSTANCE", "TRIVAR", "TRISRF", "MULTIVAR", "MODEL"})
    if (sameWord(kw, k)) return true;
  return false;
}

// What an object hands down to the objects and surfaces inside it.
struct Context {
  std::string name;
  std::optional<Vec3> color;
};

class Parser {
 public:
  Parser(std::string_view text, std::string path) : lex_(text), path_(std::move(path)) {}

  IritModel run() {
    Context root;
    for (IritToken t = lex_.next(); t.kind != Kind::End; t = lex_.next()) {
      if (t.kind == Kind::Close) fail(t.line, "']' without a matching '['");
      if (t.kind == Kind::Open) item(root, 0, t.line);  // free text between objects is not data
    }
    finish();
    return std::move(model_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(path_ + ": line " + std::to_string(line) + ": " + what);
  }

  // The next token, which must not be the end of the file.
  IritToken take(const std::string& expected) {
    IritToken t = lex_.next();
    if (t.kind == Kind::End) {
      const std::string inside = open_.empty() ? std::string()
                                               : " inside " + open_.back().first + " (started at line " +
                                                     std::to_string(open_.back().second) + ")";
      fail(t.line, "the file ends" + inside + " where " + expected + " should follow");
    }
    return t;
  }
  std::string_view word(const std::string& expected) {
    const IritToken t = take(expected);
    if (t.kind != Kind::Word) fail(t.line, "expected " + expected + ", found " + describe(t));
    return t.text;
  }
  void close(const std::string& what) {
    const IritToken t = take("']' closing " + what);
    if (t.kind != Kind::Close) fail(t.line, "expected ']' closing " + what + ", found " + describe(t));
  }
  static std::string describe(const IritToken& t) {
    switch (t.kind) {
      case Kind::Open:
        return "'['";
      case Kind::Close:
        return "']'";
      case Kind::String:
        return "a string";
      case Kind::Word:
        return "'" + printable(t.text) + "'";
      case Kind::End:
        break;
    }
    return "the end of the file";
  }

  double number(const std::string& what) {
    const IritToken t = take(what);
    if (t.kind != Kind::Word) fail(t.line, "expected " + what + " (a number), found " + describe(t));
    std::string_view s = t.text;
    if (s.size() > 1 && s[0] == '+') s.remove_prefix(1);
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ptr != s.data() + s.size() || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range))
      fail(t.line, what + ": " + describe(t) + " is not a number");
    if (r.ec == std::errc::result_out_of_range || !std::isfinite(v))
      fail(t.line, what + ": " + describe(t) + " is not a finite number");
    return v;
  }
  long long integer(const std::string& what) {
    const IritToken t = take(what);
    long long v = 0;
    const auto r = t.kind == Kind::Word ? std::from_chars(t.text.data(), t.text.data() + t.text.size(), v)
                                        : std::from_chars_result{t.text.data(), std::errc::invalid_argument};
    if (r.ec != std::errc() || r.ptr != t.text.data() + t.text.size())
      fail(t.line, "expected " + what + " (an integer), found " + describe(t));
    return v;
  }
  int count(const std::string& what, long long lo, long long hi) {
    const int line = lex_.peek().line;
    const long long v = integer(what);
    if (v < lo || v > hi)
      fail(line, what + " " + std::to_string(v) + " outside " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(v);
  }
  // Refuses `items` of at least `minBytes` each when the rest of the file is
  // shorter, before anything that size is allocated.
  void fits(int line, long long items, int minBytes, const std::string& what) const {
    if (items > static_cast<long long>(lex_.remaining() / static_cast<std::size_t>(minBytes)))
      fail(line, what + ": " + std::to_string(items) + " claimed, more than the rest of the file (" +
                     std::to_string(lex_.remaining()) + " bytes) can hold");
  }

  // Reads to the ']' matching a '[' already taken, whatever lies between.
  void skipRest() {
    for (int depth = 1; depth > 0;) {
      const IritToken t = take("']'");
      depth += t.kind == Kind::Open ? 1 : t.kind == Kind::Close ? -1 : 0;
    }
  }

  // An item, its '[' taken at `line`: dispatches on its keyword.
  void item(Context& ctx, int depth, int line) {
    const std::string_view kw = word("a keyword after '['");
    if (sameWord(kw, "OBJECT")) {
      if (depth >= kMaxNesting) fail(line, "objects nested deeper than " + std::to_string(kMaxNesting) + " levels");
      object(ctx, depth + 1, line);
    } else if (sameWord(kw, "SURFACE")) {
      Scope scope(*this, "SURFACE", line);
      surface(ctx, line);
    } else if (sameWord(kw, "TRIMSRF")) {
      Scope scope(*this, "TRIMSRF", line);
      trimmedSurface(ctx, line);
    } else if (sameWord(kw, "POLYGON")) {
      Scope scope(*this, "POLYGON", line);
      polygon(line);
    } else if (sameWord(kw, "MATRIX")) {
      Scope scope(*this, "MATRIX", line);
      for (int k = 0; k < 16; ++k) number("matrix entry " + std::to_string(k + 1));
      close("MATRIX");
    } else if (sameWord(kw, "CURVE")) {
      Scope scope(*this, "CURVE", line);
      if (net(1, line, "CURVE")) ++ignored_["CURVE"];  // checked like a trimming curve, then dropped
    } else if (isOtherObject(kw)) {
      Scope scope(*this, std::string(kw), line);
      skipRest();
      ++ignored_[std::string(kw)];
    } else {
      attribute(kw, ctx, line);
    }
  }

  // [key value...]: RGB sets the colour ("r,g,b" in 0..255, quoted or not);
  // the others do not change a drawing.
  void attribute(std::string_view key, Context& ctx, int line) {
    Scope scope(*this, "attribute " + printable(key), line);
    if (!sameWord(key, "RGB")) return skipRest();
    std::string text;
    for (IritToken t = take("the RGB value"); t.kind != Kind::Close; t = take("']' closing RGB")) {
      if (t.kind == Kind::Open) fail(t.line, "RGB: expected \"r,g,b\", found '['");
      text += t.text;
    }
    Vec3 c;
    std::string_view s = text;
    for (int k = 0; k < 3; ++k) {
      int v = -1;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      s.remove_prefix(static_cast<std::size_t>(r.ptr - s.data()));
      const bool separated = k == 2 ? s.empty() : !s.empty() && s[0] == ',';
      if (r.ec != std::errc() || v < 0 || v > 255 || !separated)
        fail(line, "RGB \"" + printable(text) + "\" is not r,g,b with each in 0..255");
      if (k < 2) s.remove_prefix(1);
      c[k] = v / 255.0;
    }
    ctx.color = c;
  }

  void object(const Context& outer, int depth, int line) {
    Scope scope(*this, "OBJECT", line);
    Context ctx = outer;
    bool named = false;
    for (;;) {
      const IritToken t = take("the rest of the OBJECT");
      if (t.kind == Kind::Close) return;
      if (t.kind == Kind::Open) {
        item(ctx, depth, t.line);
      } else if (t.kind == Kind::Word && !named) {
        named = true;
        if (t.text != "_") ctx.name = std::string(t.text);  // "_": no name of its own
      } else {
        fail(t.line, "unexpected " + describe(t) + " in OBJECT " + ctx.name);
      }
    }
  }

  IritPointType pointType(const std::string& what) {
    const int line = lex_.peek().line;
    const std::string_view w = word("the point type of the " + what);
    IritPointType p;
    if (w.size() == 2 && (w[0] == 'E' || w[0] == 'P' || w[0] == 'e' || w[0] == 'p') && w[1] >= '1' && w[1] <= '9') {
      p.rational = w[0] == 'P' || w[0] == 'p';
      p.dims = w[1] - '0';
    } else {
      fail(line, "'" + printable(w) + "' is not a point type (E1..E9, P1..P9)");
    }
    if (p.dims > 3) fail(line, "point type " + std::string(w) + ": only up to 3 coordinates are supported");
    return p;
  }

  // [KV ...] or [KVP ...] for `n` points of `order`.
  std::vector<double> knotVector(IritNet& net, int d, const std::string& what) {
    const IritToken open = take("a knot vector");
    if (open.kind != Kind::Open)
      fail(open.line, "expected the " + what + " knot vector [KV ...], found " + describe(open));
    const std::string_view kw = word("KV or KVP");
    if (sameWord(kw, "KVP")) {
      net.periodic[d] = true;
    } else if (!sameWord(kw, "KV")) {
      fail(open.line, "expected KV or KVP, found '" + printable(kw) + "'");
    }
    Scope scope(*this, std::string(kw), open.line);
    const std::size_t want = static_cast<std::size_t>(net.poles(d) + net.order[d]);
    std::vector<double> knots;
    knots.reserve(want);
    while (lex_.peek().kind != Kind::Close) {
      if (knots.size() == want)
        fail(lex_.peek().line,
             what + " knot vector: more than the " + std::to_string(want) + " knots " + sizeRule(net, d));
      knots.push_back(number(what + " knot " + std::to_string(knots.size() + 1)));
    }
    lex_.next();
    if (knots.size() != want)
      fail(open.line, what + " knot vector has " + std::to_string(knots.size()) + " knots, expected " +
                          std::to_string(want) + " " + sizeRule(net, d));
    try {
      validateKnots(knots, net.degree(d), net.poles(d), what + " knot vector");
    } catch (const InputError& e) {
      fail(open.line, e.what());
    }
    return knots;
  }
  static std::string sizeRule(const IritNet& net, int d) {
    const std::string n = std::to_string(net.count[d]), o = std::to_string(net.order[d]);
    return net.periodic[d] ? "(KVP: " + n + " points + 2 x order " + o + " - 1)"
                           : "(" + n + " points + order " + o + ")";
  }

  // After "[SURFACE" or "[CURVE": the rest of it, up to and with its ']'.
  // nullopt for the power basis, which is read past.
  std::optional<IritNet> net(int directions, int line, const std::string& what) {
    IritNet net;
    net.line = line;
    const std::string_view type = word("BSPLINE or BEZIER after " + what);
    const bool bezier = sameWord(type, "BEZIER");
    if (sameWord(type, "POWER")) {
      skipRest();
      return std::nullopt;
    }
    if (!bezier && !sameWord(type, "BSPLINE"))
      fail(line, what + " type '" + printable(type) + "' is not BSPLINE, BEZIER or POWER");
    const char* dir[2] = {directions == 2 ? "u " : "", "v "};
    for (int d = 0; d < directions; ++d) net.count[d] = count(std::string(dir[d]) + "point count", 1, 1 << 30);
    for (int d = 0; d < directions; ++d) {
      net.order[d] = bezier ? net.count[d] : count(std::string(dir[d]) + "order", 2, kMaxOrder);
      if (bezier && (net.order[d] < 2 || net.order[d] > kMaxOrder))
        fail(line, "Bezier " + std::string(dir[d]) + "point count " + std::to_string(net.count[d]) + " outside 2.." +
                       std::to_string(kMaxOrder) + " (its order)");
    }
    net.type = pointType(what);
    if (directions == 2 && net.type.dims < 2) fail(line, "a surface needs points with 2 or 3 coordinates");
    for (int d = 0; d < directions; ++d)
      if (net.count[d] < net.order[d])
        fail(line, std::string(dir[d]) + "point count " + std::to_string(net.count[d]) + " is less than the order " +
                       std::to_string(net.order[d]));
    const long long points = static_cast<long long>(net.count[0]) * net.count[1];
    fits(line, points, 2 * net.type.numbers() + 1, "control points");
    if (!bezier)
      for (int d = 0; d < directions; ++d)
        net.knots[d] = knotVector(net, d, directions == 2 ? dir[d] + std::string("direction") : "curve");
    net.numbers.reserve(static_cast<std::size_t>(points * net.type.numbers()));
    for (long long k = 0; k < points; ++k) controlPoint(net, k);
    close(what);
    return net;
  }

  void controlPoint(IritNet& net, long long k) {
    const std::string which = "control point " + std::to_string(k + 1);
    const IritToken open = take(which);
    if (open.kind != Kind::Open) fail(open.line, "expected " + which + " '[', found " + describe(open));
    for (int c = 0; c < net.type.numbers(); ++c) {
      if (lex_.peek().kind == Kind::Close)
        fail(open.line, which + " has " + std::to_string(c) + " numbers, its point type needs " +
                            std::to_string(net.type.numbers()));
      net.numbers.push_back(number(which));
    }
    if (net.type.rational && !(net.numbers[net.numbers.size() - net.type.numbers()] > 0.0))
      fail(open.line, which + ": weight " + num(net.numbers[net.numbers.size() - net.type.numbers()]) + " <= 0");
    close(which + " (it has more numbers than its point type " + std::string(net.type.rational ? "P" : "E") +
          std::to_string(net.type.dims) + " allows)");
  }
  static std::string num(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
  }

  std::shared_ptr<NurbsSurface> surfaceOf(const IritNet& net) const {
    try {
      return std::make_shared<NurbsSurface>(buildSurface(net));
    } catch (const InputError& e) {
      fail(net.line, e.what());
    }
  }
  NurbsCurve2 curveOf(const IritNet& net) const {
    try {
      return buildCurve(net);
    } catch (const InputError& e) {
      fail(net.line, e.what());
    }
  }

  // After "[SURFACE".
  void surface(const Context& ctx, int line) {
    const int index = model_.surfaceCount++;
    const std::optional<IritNet> n = net(2, line, "SURFACE");
    if (!n) {
      skipped_.push_back("surface " + std::to_string(index) + faceName(ctx) + " (line " + std::to_string(line) +
                         "): power-basis surfaces are not supported");
      return;
    }
    model_.faces.push_back(makeFace(ctx, index, surfaceOf(*n)));
  }

  Face makeFace(const Context& ctx, int index, std::shared_ptr<NurbsSurface> s) const {
    Face f;
    f.surface = std::move(s);
    f.name = ctx.name;
    f.color = ctx.color;
    f.sourceIndex = index;
    return f;
  }
  static std::string faceName(const Context& ctx) { return ctx.name.empty() ? "" : " (" + ctx.name + ")"; }

  // The items of `what` up to its ']': onItem(keyword, line) after each
  // '[' and its keyword.
  template <class OnItem>
  void items(const std::string& what, OnItem onItem) {
    for (;;) {
      const IritToken t = take("the rest of the " + what);
      if (t.kind == Kind::Close) return;
      if (t.kind != Kind::Open) fail(t.line, "unexpected " + describe(t) + " in " + what);
      onItem(word("a keyword after '['"), t.line);
    }
  }

  // After "[TRIMSRF": one SURFACE and its TRIMCRV loops in its (u, v).
  void trimmedSurface(const Context& outer, int line) {
    Context ctx = outer;
    std::shared_ptr<NurbsSurface> surf;
    int index = -1;
    std::vector<std::vector<TrimCurve>> loops;
    std::vector<int> loopLines;
    items("TRIMSRF", [&](std::string_view kw, int at) {
      if (sameWord(kw, "SURFACE")) {
        if (surf) fail(at, "a second SURFACE in one TRIMSRF");
        Scope scope(*this, "SURFACE", at);
        index = model_.surfaceCount++;
        const std::optional<IritNet> n = net(2, at, "SURFACE");
        if (!n) fail(at, "power-basis surfaces are not supported");
        surf = surfaceOf(*n);
      } else if (sameWord(kw, "TRIMCRV")) {
        Scope scope(*this, "TRIMCRV", at);
        loops.push_back(trimLoop(at));
        loopLines.push_back(at);
      } else {
        attribute(kw, ctx, at);
      }
    });
    if (!surf) fail(line, "TRIMSRF without a SURFACE");
    if (loops.empty()) fail(line, "TRIMSRF without a TRIMCRV");
    Face f = makeFace(ctx, index, surf);
    f.trim = makeTrim(*surf, std::move(loops), loopLines);
    model_.faces.push_back(std::move(f));
  }

  // After "[TRIMCRV": its TRIMCRVSEG pieces, each one (u, v) curve (a
  // second, 3-D curve in a piece is read and not used).
  std::vector<TrimCurve> trimLoop(int line) {
    std::vector<TrimCurve> curves;
    Context unused;
    items("TRIMCRV", [&](std::string_view kw, int at) {
      if (!sameWord(kw, "TRIMCRVSEG")) return attribute(kw, unused, at);
      Scope scope(*this, "TRIMCRVSEG", at);
      bool have = false;
      items("TRIMCRVSEG", [&](std::string_view ckw, int cat) {
        if (!sameWord(ckw, "CURVE")) return attribute(ckw, unused, cat);
        Scope curveScope(*this, "CURVE", cat);
        const std::optional<IritNet> n = net(1, cat, "CURVE");
        if (!n) fail(cat, "power-basis trimming curves are not supported");
        if (n->type.dims < 2) fail(cat, "a trimming curve needs (u, v) points (E2/P2 or more)");
        if (!have) curves.push_back(TrimCurve{curveOf(*n)});
        have = true;
      });
      if (!have) fail(at, "TRIMCRVSEG without a CURVE");
    });
    if (curves.empty()) fail(line, "TRIMCRV without a TRIMCRVSEG");
    return curves;
  }

  // Loops inside an even number of others are outer (counter-clockwise),
  // the others holes (clockwise); the file does not say which is which.
  std::shared_ptr<Trim> makeTrim(const NurbsSurface& s, std::vector<std::vector<TrimCurve>> curves,
                                 const std::vector<int>& lines) {
    const double tol = 1e-4 * std::max(s.bounds().diagonal(), 1e-12);
    const Domain dom = s.domain();
    const double gapTol = 1e-6 * std::hypot(dom.width(), dom.height());
    std::vector<TrimLoop> loops(curves.size());
    for (std::size_t l = 0; l < curves.size(); ++l) {
      for (std::size_t k = 0; k < curves[l].size(); ++k) {
        const NurbsCurve2& a = curves[l][k].curve;
        const NurbsCurve2& b = curves[l][(k + 1) % curves[l].size()].curve;
        const double gap = (a.point(a.domain().second) - b.point(b.domain().first)).norm();
        if (gap > gapTol)
          fail(lines[l], "trimming loop " + std::to_string(l + 1) + " is not closed: " +
                             (curves[l].size() == 1 ? "its curve ends " + num(gap) + " away from its start"
                                                    : "piece " + std::to_string(k + 1) + " ends " + num(gap) +
                                                          " away from where the next one starts"));
      }
      loops[l].curves = std::move(curves[l]);
      loops[l].polyline = loopPolyline(loops[l].curves, s, tol);
    }
    std::vector<bool> outer(loops.size());
    for (std::size_t l = 0; l < loops.size(); ++l) {
      int around = 0;
      for (std::size_t m = 0; m < loops.size(); ++m)
        if (m != l && Trim({loops[m]}, tol).inside(loops[l].polyline.front())) ++around;
      outer[l] = around % 2 == 0;
    }
    for (std::size_t l = 0; l < loops.size(); ++l) orientLoop(loops[l], outer[l]);
    return std::make_shared<Trim>(std::move(loops), tol);
  }

  // After "[POLYGON": attributes, the vertex count, then [attributes* x y z]
  // per vertex.
  void polygon(int line) {
    while (lex_.peek().kind == Kind::Open) {
      const int at = lex_.next().line;
      Context unused;
      attribute(word("an attribute name"), unused, at);
    }
    const int n = count("polygon vertex count", 3, 1 << 30);
    fits(line, n, 7, "polygon vertices");
    const int base = static_cast<int>(polys_.positions.size());
    for (int k = 0; k < n; ++k) {
      const std::string which = "polygon vertex " + std::to_string(k + 1);
      const IritToken open = take(which);
      if (open.kind != Kind::Open) fail(open.line, "expected " + which + " '[', found " + describe(open));
      while (lex_.peek().kind == Kind::Open) {
        const int at = lex_.next().line;
        Context unused;
        attribute(word("an attribute name"), unused, at);  // NORMAL and the like
      }
      Vec3 p;
      for (int c = 0; c < 3; ++c) p[c] = number(which);
      close(which);
      polys_.positions.push_back(p);
      polys_.faceIndices.push_back(base + k);
    }
    polys_.faceSizes.push_back(n);
    close("POLYGON (more vertices than its count " + std::to_string(n) + ")");
  }

  void finish() {
    for (const std::string& s : skipped_) model_.warnings.push_back("skipped " + s);
    for (const auto& [kw, n] : ignored_)
      model_.warnings.push_back("ignored " + std::to_string(n) + " " + kw +
                                " object(s): " + (kw == "CURVE" ? "curves are not faces" : "not a surface or polygon"));
    if (!polys_.faceSizes.empty()) {
      try {
        TriMesh mesh = polygonsToMesh(std::move(polys_), model_.warnings);
        if (mesh.triangleCount() > 0) model_.mesh = std::make_shared<TriMesh>(std::move(mesh));
      } catch (const InputError& e) {
        throw InputError(path_ + ": polygons: " + e.what());
      }
    }
    if (model_.faces.empty() && !model_.mesh)
      throw InputError(path_ + ": no surface or polygon to draw" +
                       (model_.warnings.empty() ? std::string() : " (" + model_.warnings.front() + ")"));
  }

  // What the file is inside of, for "the file ends inside ..." messages.
  struct Scope {
    Scope(Parser& p, std::string what, int line) : p_(p) { p_.open_.emplace_back(std::move(what), line); }
    ~Scope() { p_.open_.pop_back(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    Parser& p_;
  };

  IritLexer lex_;
  std::string path_;
  IritModel model_;
  RawPolygons polys_;
  std::vector<std::pair<std::string, int>> open_;
  std::map<std::string, int> ignored_;
  std::vector<std::string> skipped_;
};

}  // namespace

IritModel parseIrit(std::string_view text, const std::string& path) {
  try {
    return Parser(text, path).run();
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(path + ": ", 0) == 0) throw;
    rethrowWithFile(path, e);  // the lexer's own messages
  }
}

IritModel readIrit(const std::string& path) {
  const std::string text = readTextFile(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path + ": empty file");
  return parseIrit(text, path);
}

bool looksLikeIrit(const std::string& head) {
  IritLexer lex(head);
  try {
    for (IritToken t = lex.next(); t.kind != Kind::End; t = lex.next()) {
      if (t.kind == Kind::Close) return false;
      if (t.kind == Kind::Open) {
        const IritToken kw = lex.next();
        return kw.kind == Kind::Word && sameWord(kw.text, "OBJECT");
      }
    }
  } catch (const InputError&) {
    // A string running past the head: not decided by it.
  }
  return false;
}

}  // namespace silimp
