#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

#include "sim/scenario.hpp"

// CppUTest last: its leak detector redefines operator new.
#include <CppUTest/TestHarness.h>

using namespace mdptrack::sim;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

double ChordSpeed(const Scenario& s, size_t k) {
  return Norm(s.track[k + 1].position_m - s.track[k].position_m);
}

double HeadingDeg(Vec2 v) {
  double d = std::atan2(v.y, v.x) * kRadToDeg;
  if (d < 0.0) d += 360.0;
  return d;
}

std::filesystem::path WriteTemp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("mdptrack_sim_test_" + name);
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST_GROUP(Scenario){};

TEST(Scenario, StraightTargetsHaveTheirSpeed) {
  for (const double v : {1.3, 4.0, 11.0}) {
    const Scenario s = StraightScenario(v, 300);
    LONGS_EQUAL(300, s.track.size());
    for (size_t k = 0; k + 1 < s.track.size(); ++k) {
      // 1e-9 m/s: only rounding of k * v is involved.
      DOUBLES_EQUAL(v, ChordSpeed(s, k), 1e-9);
      DOUBLES_EQUAL(0.0, s.track[k].position_m.y, 0.0);
    }
  }
  const CsvTrackResult named = MakeScenario("straight4.0");
  CHECK(named.scenario.has_value());
  DOUBLES_EQUAL(4.0, ChordSpeed(*named.scenario, 10), 1e-9);  // as above
}

TEST(Scenario, CycloidSpeedRangeAndReversal) {
  const Scenario s = CycloidScenario();
  double vmax = 0.0;
  for (const auto& p : s.track) vmax = std::max(vmax, Norm(p.velocity_m_s));
  // The peak falls on a sample (t = 60 s), so it is 11 m/s up to rounding.
  DOUBLES_EQUAL(11.0, vmax, 1e-9);
  for (const size_t cusp : {size_t{0}, size_t{120}, size_t{240}}) {
    DOUBLES_EQUAL(0.0, Norm(s.track[cusp].velocity_m_s), 1e-9);  // rounding only
  }
  for (const size_t cusp : {size_t{120}, size_t{240}}) {
    const Vec2 before = s.track[cusp - 1].velocity_m_s;
    const Vec2 after = s.track[cusp + 1].velocity_m_s;
    const double cos_turn = Dot(before, after) / (Norm(before) * Norm(after));
    // Direction reverses at the cusp: one second either side the velocities are within
    // 7 deg of antiparallel (the tangent turns by phi/2 = 3 deg per second near the cusp).
    CHECK(cos_turn < std::cos((180.0 - 7.0) / kRadToDeg));
  }
  // Chord speeds agree with the analytic speed bound.
  for (size_t k = 0; k + 1 < s.track.size(); ++k) CHECK(ChordSpeed(s, k) <= 11.0 + 1e-9);
}

TEST(Scenario, ArrowheadSpeedsAndTurns) {
  const Scenario s = ArrowheadScenario();
  CHECK(s.track.size() > 200 && s.track.size() < 700);
  double vmin = 1e9, vmax = 0.0;
  std::set<long> headings;
  for (const auto& p : s.track) {
    const double v = Norm(p.velocity_m_s);
    vmin = std::min(vmin, v);
    vmax = std::max(vmax, v);
    headings.insert(std::lround(HeadingDeg(p.velocity_m_s)) % 360);
  }
  // Speeds 1.1 .. 13 m/s: the extremes are reached within 0.3 m/s at the 1 Hz samples.
  CHECK(vmin >= 1.1 - 1e-9);
  CHECK(vmin <= 1.4);
  CHECK(vmax <= 13.0 + 1e-9);
  CHECK(vmax >= 12.7);
  // Leg headings 0, 150, 270, 30, 45 deg: three sharp turns (150, 120, 120) and a slight one
  // (15), and no other heading.
  const std::set<long> expected = {0, 150, 270, 30, 45};
  CHECK(headings == expected);
  for (size_t k = 0; k + 1 < s.track.size(); ++k) CHECK(ChordSpeed(s, k) <= 13.0 + 1e-9);
  DOUBLES_EQUAL(0.0, Norm(s.track.front().position_m), 0.0);
}

TEST(Scenario, ZigzagConstantSpeedAndRightAngles) {
  const Scenario s = ZigzagScenario();
  LONGS_EQUAL(360, s.track.size());
  size_t straight = 0;
  for (size_t k = 0; k + 1 < s.track.size(); ++k) {
    const Vec2 a = s.track[k].velocity_m_s;
    const Vec2 b = s.track[k + 1].velocity_m_s;
    DOUBLES_EQUAL(10.5, Norm(a), 1e-9);  // rounding only
    if (Dot(a, b) > 0.99 * Norm(a) * Norm(b)) {
      // Same leg: the 1 Hz chord is exactly one second of travel (sub-step integration of
      // a constant speed; 1e-6 m covers the accumulated rounding).
      DOUBLES_EQUAL(10.5, ChordSpeed(s, k), 1e-6);
      ++straight;
    } else {
      // A corner: exactly 90 degrees between legs (1e-9 rad of rounding).
      DOUBLES_EQUAL(0.0, Dot(a, b), 1e-9);
    }
    const double h = HeadingDeg(a);
    CHECK(std::abs(h - 45.0) < 1e-6 || std::abs(h - 315.0) < 1e-6);
  }
  CHECK(straight >= 350);
}

TEST_GROUP(HeldoutScenario){};

namespace {

Scenario Heldout(const std::string& name) {
  const CsvTrackResult r = MakeScenario(name);
  if (!r.scenario) FAIL(("held-out scenario " + name + ": " + r.error).c_str());
  return *r.scenario;
}

double MaxSpeed(const Scenario& s) {
  double v = 0.0;
  for (const auto& k : s.track) v = std::max(v, Norm(k.velocity_m_s));
  return v;
}

double MinSpeed(const Scenario& s) {
  double v = 1e9;
  for (const auto& k : s.track) v = std::min(v, Norm(k.velocity_m_s));
  return v;
}

}  // namespace

// Every name of the set is a scenario of its own: none is a paper scenario, none repeats, each
// starts the UAV 150 m south of the target heading +x, and each is the same on every call.
TEST(HeldoutScenario, EveryNameResolvesDeterministicallyAndDiffersFromThePaper) {
  const std::vector<std::string>& names = HeldoutScenarioNames();
  LONGS_EQUAL(7, names.size());
  const std::set<std::string> paper = {"straight1.3", "straight4.0", "straight11.0",
                                       "cycloid",     "arrowhead",   "zigzag"};
  std::set<std::string> seen;
  for (const auto& name : names) {
    CHECK_FALSE(paper.count(name) > 0);
    CHECK_TRUE(seen.insert(name).second);
    const Scenario a = Heldout(name);
    const Scenario b = Heldout(name);
    STRCMP_EQUAL(name.c_str(), a.name.c_str());
    CHECK(a.track.size() >= 300);
    LONGS_EQUAL(a.track.size(), b.track.size());
    for (size_t k = 0; k < a.track.size(); ++k) {
      DOUBLES_EQUAL(static_cast<double>(k), a.track[k].t_s, 0.0);
      DOUBLES_EQUAL(a.track[k].position_m.x, b.track[k].position_m.x, 0.0);
      DOUBLES_EQUAL(a.track[k].position_m.y, b.track[k].position_m.y, 0.0);
    }
    DOUBLES_EQUAL(a.track.front().position_m.x, a.uav_start.position_m.x, 0.0);
    DOUBLES_EQUAL(a.track.front().position_m.y - 150.0, a.uav_start.position_m.y, 0.0);
    DOUBLES_EQUAL(0.0, a.uav_start.heading_rad, 0.0);
  }
  CHECK_FALSE(HeldoutScenario("zigzag").has_value());
  // Apart from the tuning seeds (1-20, and any --seeds <= 1000 from seed 1).
  CHECK(kHeldoutFirstSeed > 1000);
}

TEST(HeldoutScenario, SpeedsAndShapesAreAsDocumented) {
  const Scenario parked = Heldout("parked");
  DOUBLES_EQUAL(0.0, MaxSpeed(parked), 0.0);
  DOUBLES_EQUAL(0.0, Norm(parked.track.back().position_m), 0.0);

  // The walker: 0.5-1 m/s, and it turns (its heading spans more than a quarter turn).
  const Scenario walker = Heldout("walker");
  CHECK(MinSpeed(walker) >= 0.5 - 1e-9);
  CHECK(MaxSpeed(walker) <= 1.0 + 1e-9);
  double min_h = 1e9;
  double max_h = -1e9;
  for (const auto& k : walker.track) {
    const double h = std::atan2(k.velocity_m_s.y, k.velocity_m_s.x);
    min_h = std::min(min_h, h);
    max_h = std::max(max_h, h);
  }
  CHECK(max_h - min_h > std::numbers::pi / 2.0);

  // Stop-and-go: standing still and at 9 m/s, never faster; along +x only.
  const Scenario stopgo = Heldout("stopgo");
  DOUBLES_EQUAL(9.0, MaxSpeed(stopgo), 1e-9);
  size_t standing = 0;
  for (const auto& k : stopgo.track) {
    DOUBLES_EQUAL(0.0, k.position_m.y, 0.0);
    if (Norm(k.velocity_m_s) == 0.0) ++standing;
  }
  CHECK(standing >= 100);  // 20 s of every 50.5 s cycle, over 400 s

  // The circle: 8 m/s at 150 m from its centre (0, 150). The 10 ms midpoint steps fly arcs of
  // 8 cm as chords of the same length: a polygon whose radius is 150 (w h)^2 / 24 = 1.8e-6 m
  // larger (w = 8 / 150 rad/s, h = 10 ms), hence 1e-5 m.
  const Scenario circle = Heldout("circle");
  for (const auto& k : circle.track) {
    DOUBLES_EQUAL(150.0, Norm(k.position_m - Vec2{0.0, 150.0}), 1e-5);
    DOUBLES_EQUAL(8.0, Norm(k.velocity_m_s), 1e-9);
  }

  // The S-curve: 9 m/s, heading within +-70 deg of +x.
  const Scenario scurve = Heldout("scurve");
  for (const auto& k : scurve.track) {
    DOUBLES_EQUAL(9.0, Norm(k.velocity_m_s), 1e-9);
    CHECK(std::abs(std::atan2(k.velocity_m_s.y, k.velocity_m_s.x)) <= 70.0 / kRadToDeg + 1e-9);
  }

  // turn90: 11 m/s, +x then -y, one corner.
  const Scenario turn = Heldout("turn90");
  LONGS_EQUAL(300, turn.track.size());
  size_t corners = 0;
  for (size_t k = 0; k + 1 < turn.track.size(); ++k) {
    DOUBLES_EQUAL(11.0, Norm(turn.track[k].velocity_m_s), 1e-9);
    if (Dot(turn.track[k].velocity_m_s, turn.track[k + 1].velocity_m_s) < 1.0) ++corners;
  }
  LONGS_EQUAL(1, corners);
  DOUBLES_EQUAL(-11.0, turn.track.back().velocity_m_s.y, 1e-9);

  // wander: 2-9 m/s by construction (5.5 +- 3.5).
  const Scenario wander = Heldout("wander");
  CHECK(MinSpeed(wander) >= 2.0 - 1e-9);
  CHECK(MaxSpeed(wander) <= 9.0 + 1e-9);
}

TEST(Scenario, UnknownNameIsAnError) {
  const CsvTrackResult r = MakeScenario("spiral");
  CHECK_FALSE(r.scenario.has_value());
  CHECK(r.error.find("unknown scenario") != std::string::npos);
}

TEST_GROUP(CsvTrack){};

TEST(CsvTrack, ReadsHeaderCommentsAndRows) {
  const auto p = WriteTemp("good.csv", "t,x,y\n# comment\n10,0,0\n11,3,4\r\n\n12, 6 ,8\n");
  const CsvTrackResult r = ReadCsvTrack(p);
  CHECK_TEXT(r.scenario.has_value(), r.error.c_str());
  LONGS_EQUAL(3, r.scenario->track.size());
  DOUBLES_EQUAL(0.0, r.scenario->track[0].t_s, 0.0);  // re-based to 0
  DOUBLES_EQUAL(2.0, r.scenario->track[2].t_s, 0.0);
  DOUBLES_EQUAL(5.0, Norm(r.scenario->track[1].velocity_m_s), 1e-12);  // central difference
}

TEST(CsvTrack, MalformedInputNamesTheLine) {
  struct Case {
    const char* text;
    const char* needle;
  };
  const Case cases[] = {
      {"0,0,0\n1,1\n", "line 2: expected 3 fields"},
      {"0,0,0\n1,1,1,1\n", "line 2: expected 3 fields"},
      {"0,0,0\n1,abc,1\n", "line 2: not a number"},
      {"0,0,0\n1,nan,1\n", "line 2"},
      {"0,0,0\n1,inf,1\n", "line 2"},
      {"0,0,0\n1,1e8,1\n", "line 2: value out of range"},
      {"0,0,0\n2,1,1\n", "line 2: t must advance"},
      {"0,0,0\n0,1,1\n", "line 2: t must advance"},
      {"t,x,y\n0,0,0\n", "need at least 2 samples"},
      {"", "need at least 2 samples"},
      {"0,0,0\nt,x,y\n", "line 2: not a number"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const auto p = WriteTemp("bad" + std::to_string(i++) + ".csv", c.text);
    const CsvTrackResult r = ReadCsvTrack(p);
    CHECK_FALSE(r.scenario.has_value());
    CHECK_TEXT(r.error.find(c.needle) != std::string::npos, (c.text + (" -> " + r.error)).c_str());
  }
  const CsvTrackResult missing = ReadCsvTrack("/nonexistent/track.csv");
  CHECK(missing.error.find("cannot open") != std::string::npos);
}

TEST_GROUP(Observation){};

TEST(Observation, ReproducibleNoiseWithTheRightVariance) {
  const Scenario s = StraightScenario(4.0, 20000);
  const ObservationModel m{5.0, 0.0, 1};
  const auto a = Observe(s.track, m, 7);
  const auto b = Observe(s.track, m, 7);
  const auto c = Observe(s.track, m, 8);
  double sum_sq = 0.0;
  bool differ = false;
  for (size_t k = 0; k < s.track.size(); ++k) {
    CHECK(a[k].has_value());
    DOUBLES_EQUAL(a[k]->x, b[k]->x, 0.0);
    differ = differ || a[k]->x != c[k]->x;
    const Vec2 e = *a[k] - s.track[k].position_m;
    sum_sq += e.x * e.x + e.y * e.y;
  }
  CHECK(differ);
  // Per-axis variance from 40000 draws: standard error 5 * sqrt(2 / 40000) = 0.035 m^2;
  // 0.2 m^2 is over 5 standard errors.
  DOUBLES_EQUAL(5.0, sum_sq / (2.0 * static_cast<double>(s.track.size())), 0.2);
}

TEST(Observation, DropoutsComeInBurstsAndKeepTheNoiseStream) {
  const Scenario s = StraightScenario(4.0, 5000);
  const auto clean = Observe(s.track, {5.0, 0.0, 1}, 3);
  const auto dropped = Observe(s.track, {5.0, 0.05, 4}, 3);
  CHECK(dropped.front().has_value());
  size_t missing = 0;
  size_t run = 0;
  for (size_t k = 0; k < s.track.size(); ++k) {
    CHECK(clean[k].has_value());
    if (!dropped[k]) {
      ++missing;
      ++run;
      continue;
    }
    // A run of dropouts is a whole number of bursts (bursts may follow each other).
    LONGS_EQUAL(0, run % 4);
    run = 0;
    DOUBLES_EQUAL(clean[k]->x, dropped[k]->x, 0.0);
  }
  // Expected dropped fraction 4p / (1 + 3p) = 0.174 at p = 0.05 (a burst starts with
  // probability p on each step outside a burst); +-0.03 is over 3 sigma for ~250 bursts.
  DOUBLES_EQUAL(0.174, static_cast<double>(missing) / 5000.0, 0.03);
}
