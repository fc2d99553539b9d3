// Broken and hostile IRIT (.itd) files, each with a word its one-line error
// must hold: shared by the reader's tests (tests/io) and the CLI's (tests/cli).
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace silimp::test {

struct HostileIrit {
  const char* name;
  std::string text;
  const char* expect;  // part of the message after "FILE: "
};

// A valid biquadratic 3 x 3 patch, [SURFACE ...] alone or in an OBJECT;
// `head` replaces its words from BSPLINE to the point type, `knots` and `pts`
// its knot vectors and points.
inline std::string iritSurface(const std::string& head = "BSPLINE 3 3 3 3 E3",
                               const std::string& knots = "[KV 0 0 0 1 1 1] [KV 0 0 0 1 1 1]",
                               const std::string& pts =
                                   "[0 0 0] [1 0 0] [2 0 0] [0 1 0] [1 1 1] [2 1 0] "
                                   "[0 2 0] [1 2 0] [2 2 0]") {
  return "[SURFACE " + head + "\n\t" + knots + "\n\t" + pts + "\n    ]";
}
inline std::string iritPatch(const std::string& head = "BSPLINE 3 3 3 3 E3",
                             const std::string& knots = "[KV 0 0 0 1 1 1] [KV 0 0 0 1 1 1]",
                             const std::string& pts =
                                 "[0 0 0] [1 0 0] [2 0 0] [0 1 0] [1 1 1] [2 1 0] "
                                 "[0 2 0] [1 2 0] [2 2 0]") {
  return "[OBJECT PATCH\n    " + iritSurface(head, knots, pts) + "\n]\n";
}

inline void PrintTo(const HostileIrit& h, std::ostream* os) { *os << h.name; }

// `first` followed by copies of `fill` up to 9 points.
inline std::string ninePoints(const std::string& first, int given, const std::string& fill) {
  std::string s = first;
  for (int k = given; k < 9; ++k) s += " " + fill;
  return s;
}

inline std::vector<HostileIrit> hostileIritInputs() {
  const std::string ok = iritPatch();
  std::string deepObjects, deepBrackets;
  for (int i = 0; i < 1000000; ++i) deepObjects += "[OBJECT ";
  deepBrackets.assign(1000000, '[');
  std::string noise;
  for (int i = 0; i < 4096; ++i) noise += static_cast<char>((i * 7919 + 13) % 256);
  const std::string kv = "[KV 0 0 0 1 1 1] [KV 0 0 0 1 1 1]";
  const auto e3 = [](const std::string& first, int given) { return ninePoints(first, given, "[0 0 0]"); };
  const auto p3 = [](const std::string& first, int given) { return ninePoints(first, given, "[1 0 0 0]"); };
  return {
      {"empty", "", "empty file"},
      {"blank", "  \n\t\n", "empty file"},
      {"garbage", "this is not\na model at all\n", "no surface or polygon"},
      {"noise", noise, ""},
      {"truncated", ok.substr(0, ok.size() - 24), "the file ends inside SURFACE"},
      {"truncatedearly", ok.substr(0, ok.size() / 2), "more than the rest of the file"},
      {"missingclose", ok.substr(0, ok.rfind(']')), "the file ends inside OBJECT"},
      {"extraclose", ok + "]\n", "']' without a matching '['"},
      {"hugecounts", iritPatch("BSPLINE 10000000000 10000000000 3 3 E3", kv), "u point count 10000000000 outside 1.."},
      {"billionpoints", iritPatch("BSPLINE 1000000000 3 3 3 E3", kv), "more than the rest of the file"},
      {"claimsmore", iritPatch("BSPLINE 3 300000 3 3 E3", kv), "more than the rest of the file"},
      {"order0", iritPatch("BSPLINE 3 3 0 3 E3", kv), "u order 0 outside 2..16"},
      {"order100", iritPatch("BSPLINE 3 3 3 100 E3", kv), "v order 100 outside 2..16"},
      {"negativecount", iritPatch("BSPLINE -3 3 3 3 E3", kv), "u point count -3 outside"},
      {"fewerthanorder", iritPatch("BSPLINE 2 3 3 3 E3", kv), "less than the order"},
      {"shortknots", iritPatch("BSPLINE 3 3 3 3 E3", "[KV 0 0 0 1 1] [KV 0 0 0 1 1 1]"), "has 5 knots, expected 6"},
      {"longknots", iritPatch("BSPLINE 3 3 3 3 E3", "[KV 0 0 0 1 1 1 1] [KV 0 0 0 1 1 1]"), "more than the 6 knots"},
      {"decreasing", iritPatch("BSPLINE 3 3 3 3 E3", "[KV 0 0 0 1 1 1] [KV 0 0 1 0 1 1]"), "knots decrease"},
      {"wordknot", iritPatch("BSPLINE 3 3 3 3 E3", "[KV 0 0 0 one 1 1] [KV 0 0 0 1 1 1]"), "is not a number"},
      {"wordcount", iritPatch("BSPLINE three 3 3 3 E3", kv), "(an integer)"},
      {"wordpoint", iritPatch("BSPLINE 3 3 3 3 E3", kv, e3("[0 0 0] [1 0 zero]", 2)), "is not a number"},
      {"nan", iritPatch("BSPLINE 3 3 3 3 E3", kv, e3("[0 0 0] [1 nan 0]", 2)), "not a finite number"},
      {"inf", iritPatch("BSPLINE 3 3 3 3 E3", kv, e3("[0 0 0] [1 0 -inf]", 2)), "not a finite number"},
      {"overflow", iritPatch("BSPLINE 3 3 3 3 E3", kv, e3("[0 0 1e999]", 1)), "not a finite number"},
      {"weightzero", iritPatch("BSPLINE 3 3 3 3 P3", kv, p3("[1 0 0 0] [0 1 0 0]", 2)), "weight 0 <= 0"},
      {"weightnegative", iritPatch("BSPLINE 3 3 3 3 P3", kv, p3("[-1 0 0 0]", 1)), "weight -1 <= 0"},
      {"shortpoint", iritPatch("BSPLINE 3 3 3 3 P3", kv, p3("[1 0 0]", 1)), "needs 4"},
      {"longpoint", iritPatch("BSPLINE 3 3 3 3 E3", kv, e3("[0 0 0 0]", 1)), "more numbers than its point type E3"},
      {"pointtype", iritPatch("BSPLINE 3 3 3 3 X3", kv), "not a point type"},
      {"pointtype5d", iritPatch("BSPLINE 3 3 3 3 E5", kv), "only up to 3 coordinates"},
      {"surfacetype", iritPatch("NURBS 3 3 3 3 E3", kv), "is not BSPLINE, BEZIER or POWER"},
      {"bezier20", iritPatch("BEZIER 20 2 E3", ""), "outside 2..16"},
      {"deepobjects", deepObjects, "nested deeper than 64"},
      {"deepbrackets", deepBrackets, "expected a keyword after '['"},
      {"unendedstring", "[OBJECT [RGB \"1,2,3] " + ok, "never ends"},
      {"badrgb", "[OBJECT [RGB \"1,2\"] " + iritSurface() + "]", "is not r,g,b"},
      {"polygon2", "[OBJECT P [POLYGON 2 [0 0 0] [1 0 0]]]", "polygon vertex count 2 outside 3.."},
      {"polygonshort", "[OBJECT P [POLYGON 4 [0 0 0] [1 0 0] [1 1 0]] [POLYGON 3 [0 0 0] [1 0 0] [1 1 0]]]",
       "found ']'"},
      {"polygonhuge", "[OBJECT P [POLYGON 100000000 [0 0 0] [1 0 0] [1 1 0]]]", "more than the rest of the file"},
      {"trimopen",
       "[OBJECT T [TRIMSRF " + iritSurface() +
           " [TRIMCRV [TRIMCRVSEG [CURVE BSPLINE 3 2 E2 [KV 0 0 1 2 2] [0 0] [1 0] [1 1]]]]]",
       "is not closed"},
      {"trimnosurface", "[OBJECT T [TRIMSRF [TRIMCRV [TRIMCRVSEG [CURVE BEZIER 2 E2 [0 0] [1 1]]]]]]",
       "TRIMSRF without a SURFACE"},
  };
}

}  // namespace silimp::test
