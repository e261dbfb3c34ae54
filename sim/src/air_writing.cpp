#include "sign_hand/sim/air_writing.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace sign_hand::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct P2 {
  double x, y;
};
using Stroke = std::vector<P2>;  // one continuous path in the unit box (no pen lifts in air)

// An arc around (cx, cy) of radii (rx, ry) from angle a0 to a1 (degrees, counter-clockwise
// positive), appended as vertices every 15 degrees.
void arc(Stroke& s, double cx, double cy, double rx, double ry, double a0, double a1) {
  const int n = std::max(2, static_cast<int>(std::abs(a1 - a0) / 15.0) + 1);
  for (int i = 0; i <= n; ++i) {
    const double a = (a0 + (a1 - a0) * i / n) * kPi / 180.0;
    s.push_back({cx + rx * std::cos(a), cy + ry * std::sin(a)});
  }
}

Stroke line(std::initializer_list<P2> points) { return Stroke(points); }

// How most people write each capital in one movement (the transfers between strokes included,
// since the finger never leaves the "paper").
Stroke letterStroke(char c) {
  Stroke s;
  switch (c) {
    case 'A':
      return line({{0, 0}, {0.5, 1}, {1, 0}, {0.75, 0.45}, {0.25, 0.45}});
    case 'B':
      s = line({{0, 0}, {0, 1}, {0.6, 1}});
      arc(s, 0.6, 0.775, 0.3, 0.225, 90, -90);
      s.push_back({0.6, 0.55});
      arc(s, 0.6, 0.275, 0.4, 0.275, 90, -90);
      s.push_back({0, 0});
      return s;
    case 'C':
      arc(s, 0.5, 0.5, 0.5, 0.5, 45, 315);
      return s;
    case 'D':
      s = line({{0, 0}, {0, 1}, {0.4, 1}});
      arc(s, 0.4, 0.5, 0.6, 0.5, 90, -90);
      s.push_back({0, 0});
      return s;
    case 'E':
      return line({{1, 1}, {0, 1}, {0, 0.5}, {0.8, 0.5}, {0, 0.5}, {0, 0}, {1, 0}});
    case 'F':
      return line({{1, 1}, {0, 1}, {0, 0.5}, {0.8, 0.5}, {0, 0.5}, {0, 0}});
    case 'G':
      arc(s, 0.5, 0.5, 0.5, 0.5, 45, 360);
      s.push_back({0.55, 0.5});
      return s;
    case 'H':
      return line({{0, 1}, {0, 0}, {0, 0.5}, {1, 0.5}, {1, 1}, {1, 0}});
    case 'I':
      return line({{0.5, 1}, {0.5, 0}});
    case 'J':
      s = line({{1, 1}, {1, 0.3}});
      arc(s, 0.5, 0.3, 0.5, 0.3, 0, -180);
      return s;
    case 'K':
      return line({{0, 1}, {0, 0}, {0, 0.45}, {1, 1}, {0.15, 0.5}, {1, 0}});
    case 'L':
      return line({{0, 1}, {0, 0}, {1, 0}});
    case 'M':
      return line({{0, 0}, {0, 1}, {0.5, 0.35}, {1, 1}, {1, 0}});
    case 'N':
      return line({{0, 0}, {0, 1}, {1, 0}, {1, 1}});
    case 'O':
      arc(s, 0.5, 0.5, 0.5, 0.5, 90, 450);
      return s;
    case 'P':
      s = line({{0, 0}, {0, 1}, {0.6, 1}});
      arc(s, 0.6, 0.75, 0.4, 0.25, 90, -90);
      s.push_back({0, 0.5});
      return s;
    case 'Q':
      arc(s, 0.5, 0.5, 0.5, 0.5, 90, 450);
      s.push_back({0.6, 0.35});
      s.push_back({1, 0});
      return s;
    case 'R':
      s = line({{0, 0}, {0, 1}, {0.6, 1}});
      arc(s, 0.6, 0.75, 0.4, 0.25, 90, -90);
      s.push_back({0, 0.5});
      s.push_back({1, 0});
      return s;
    case 'S':
      arc(s, 0.5, 0.75, 0.45, 0.25, 20, 270);
      arc(s, 0.5, 0.25, 0.45, 0.25, 90, -160);
      return s;
    case 'T':
      return line({{0, 1}, {1, 1}, {0.5, 1}, {0.5, 0}});
    case 'U':
      s = line({{0, 1}, {0, 0.4}});
      arc(s, 0.5, 0.4, 0.5, 0.4, 180, 360);
      s.push_back({1, 1});
      return s;
    case 'V':
      return line({{0, 1}, {0.5, 0}, {1, 1}});
    case 'W':
      return line({{0, 1}, {0.25, 0}, {0.5, 0.65}, {0.75, 0}, {1, 1}});
    case 'X':
      return line({{0, 1}, {1, 0}, {1, 1}, {0, 0}});
    case 'Y':
      return line({{0, 1}, {0.5, 0.5}, {1, 1}, {0.5, 0.5}, {0.5, 0}});
    case 'Z':
      return line({{0, 1}, {1, 1}, {0, 0}, {1, 0}});
    default:
      throw std::invalid_argument(std::string("air writing: no letter '") + c + "'");
  }
}

// The path at `n` points evenly spaced along its length, its corners rounded by a moving
// average over `smooth` points (a finger in the air does not stop dead at a corner).
Stroke resampleAndRound(const Stroke& s, int n, int smooth) {
  std::vector<double> cum(s.size(), 0.0);
  for (std::size_t i = 1; i < s.size(); ++i)
    cum[i] = cum[i - 1] + std::hypot(s[i].x - s[i - 1].x, s[i].y - s[i - 1].y);
  Stroke even(n);
  std::size_t seg = 1;
  for (int i = 0; i < n; ++i) {
    const double d = cum.back() * i / (n - 1);
    while (seg + 1 < s.size() && cum[seg] < d) ++seg;
    const double len = cum[seg] - cum[seg - 1];
    const double f = len > 0 ? std::clamp((d - cum[seg - 1]) / len, 0.0, 1.0) : 0.0;
    even[i] = {s[seg - 1].x + f * (s[seg].x - s[seg - 1].x),
               s[seg - 1].y + f * (s[seg].y - s[seg - 1].y)};
  }
  Stroke out(n);
  for (int i = 0; i < n; ++i) {
    double x = 0, y = 0;
    int k = 0;
    for (int j = std::max(0, i - smooth / 2); j <= std::min(n - 1, i + smooth / 2); ++j, ++k) {
      x += even[j].x;
      y += even[j].y;
    }
    out[i] = {x / k, y / k};
  }
  return out;
}

// A person's lasting habits; drawn from their index alone, so the same person writes the same
// way in every file and seed.
struct Writer {
  double x0, y0, z0;         // mm, the letter box's centre over the device
  double height, width;      // mm
  double yaw, pitch, slant;  // rad, rad, shear
  double seconds;            // per letter
  std::uint64_t style_seed;
};

Writer drawWriter(int person) {
  std::mt19937_64 rng(0x61697277ULL * 1000003ULL + static_cast<std::uint64_t>(person));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Writer w;
  w.x0 = 80.0 * u(rng);
  w.y0 = 250.0 + 70.0 * u(rng);
  w.z0 = 60.0 * u(rng);
  w.height = std::exp(std::log(60.0) + (u(rng) + 1.0) / 2.0 * (std::log(220.0) - std::log(60.0)));
  w.width = w.height * (1.0 + 0.3 * u(rng));
  w.yaw = 25.0 * kPi / 180.0 * u(rng);
  w.pitch = 25.0 * kPi / 180.0 * u(rng);
  w.slant = 0.3 * u(rng);
  w.seconds = 1.5 + 0.7 * u(rng);
  w.style_seed = rng();
  return w;
}

// Moves every vertex by up to `amount` of the unit box (uniform per axis).
Stroke jitterVertices(Stroke s, double amount, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-amount, amount);
  for (P2& p : s) {
    p.x += u(rng);
    p.y += u(rng);
  }
  return s;
}

}  // namespace

std::vector<std::string> airWritingLetters() {
  std::vector<std::string> out;
  for (char c = 'A'; c <= 'Z'; ++c) out.emplace_back(1, c);
  return out;
}

core::GestureDataset makeAirWriting(const AirWritingOptions& o,
                                    std::vector<std::string>* subjects_out) {
  if (o.subjects < 1 || o.samples_per_subject < 1 || o.first_subject < 0)
    throw std::invalid_argument("air writing: subjects and samples per subject must be >= 1");
  core::GestureDataset data;
  data.feature_name = "fingertip_position_3d";
  data.dimension = 3;
  data.class_names = airWritingLetters();
  if (subjects_out) subjects_out->clear();
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int p = o.first_subject; p < o.first_subject + o.subjects; ++p) {
    const Writer w = drawWriter(p);
    std::mt19937_64 style_rng(w.style_seed);
    std::vector<Stroke> own;  // the person's version of each letter
    for (char c = 'A'; c <= 'Z'; ++c)
      own.push_back(jitterVertices(letterStroke(c), 0.06, style_rng));
    std::mt19937_64 rng(o.seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(p));
    const double cy = std::cos(w.yaw), sy = std::sin(w.yaw);
    const double cp = std::cos(w.pitch), sp = std::sin(w.pitch);
    for (int rep = 0; rep < o.samples_per_subject; ++rep) {
      for (int c = 0; c < 26; ++c) {
        const double rate = 60.0 * (1.0 + 0.1 * (2.0 * unit(rng) - 1.0));
        const double seconds = w.seconds * (1.0 + 0.15 * (2.0 * unit(rng) - 1.0));
        const int moving = std::max(10, static_cast<int>(std::lround(seconds * rate)));
        const Stroke path =
            resampleAndRound(jitterVertices(own[c], 0.03, rng), moving, std::max(3, moving / 12));
        const int before = static_cast<int>(unit(rng) * 13),
                  after = static_cast<int>(unit(rng) * 13);
        const double warp = 0.2 * (2.0 * unit(rng) - 1.0);
        core::TimeSeries ts(before + moving + after, 3);
        for (int t = 0; t < ts.length(); ++t) {
          // Time along the path: still before and after, a monotone warp between.
          const double v = std::clamp(static_cast<double>(t - before) / (moving - 1), 0.0, 1.0);
          const double warped = v + warp * std::sin(kPi * v) / kPi;
          const double at = warped * (moving - 1);
          const int i = std::min(moving - 2, static_cast<int>(at));
          const double f = at - i;
          const double bx = path[i].x + f * (path[i + 1].x - path[i].x) - 0.5;
          const double by = path[i].y + f * (path[i + 1].y - path[i].y) - 0.5;
          // Letter box -> mm in the writing plane (x right, y up), slanted, then turned.
          const double px = (bx + w.slant * by) * w.width, py = by * w.height;
          const double x1 = cy * px, z1 = -sy * px;      // yaw about y
          const double y2 = cp * py, z2 = z1 - sp * py;  // pitch about x
          double* out = ts.frame(t);
          out[0] = w.x0 + x1 + 1.5 * gauss(rng);
          out[1] = w.y0 + y2 + 1.5 * gauss(rng);
          out[2] = w.z0 + z2 + 1.5 * gauss(rng);
        }
        data.add(std::move(ts), c);
        if (subjects_out) subjects_out->push_back("p" + std::to_string(p));
      }
    }
  }
  return data;
}

}  // namespace sign_hand::sim
