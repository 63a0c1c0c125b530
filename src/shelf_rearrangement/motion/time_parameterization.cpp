#include "shelf_rearrangement/motion/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace shelf {
namespace {

// Waypoints closer than this (max-norm) are one point: consecutive segments share their ends.
constexpr double kSamePoint = 1e-12;
// Sample times closer than this are one sample: no interval of a nearly zero duration.
constexpr double kMinSampleGap = 1e-6;

// One straight piece of the path, between two consecutive distinct waypoints.
struct Piece {
  JointVector from, to, dir;  // dir: unit direction (Euclidean in joint space)
  double length = 0.0;
  bool holding = false;
  int motion = 0, segment = 0;
};

// The time-optimal rest-to-rest profile of a path parameter s over [0, length] with speed at
// most `speed` and acceleration at most `accel`: accelerate, cruise, decelerate (no cruise when
// the speed is not reached).
struct Profile {
  double length, accel, peak, t_acc, t_cruise;
  Profile(double l, double speed, double a)
      : length(l),
        accel(a),
        peak(std::min(speed, std::sqrt(l * a))),
        t_acc(peak / a),
        t_cruise(std::max(0.0, (l - peak * t_acc) / peak)) {}
  double duration() const { return 2.0 * t_acc + t_cruise; }
  double ramp() const { return 0.5 * peak * t_acc; }  // distance covered accelerating
  // s, ds/dt and d²s/dt² at time t; the acceleration is the one of the phase beginning at t.
  void at(double t, double& s, double& sd, double& sdd) const {
    const double end = duration();
    if (t < t_acc) {
      s = 0.5 * accel * t * t, sd = accel * t, sdd = accel;
    } else if (t < t_acc + t_cruise) {
      s = ramp() + peak * (t - t_acc), sd = peak, sdd = 0.0;
    } else if (t < end) {
      const double r = end - t;
      s = length - 0.5 * accel * r * r, sd = accel * r, sdd = -accel;
    } else {
      s = length, sd = 0.0, sdd = 0.0;
    }
  }
  double timeAt(double s) const {
    if (s <= ramp()) return std::sqrt(2.0 * s / accel);
    if (s <= length - ramp()) return t_acc + (s - ramp()) / peak;
    return duration() - std::sqrt(2.0 * std::max(0.0, length - s) / accel);
  }
};

TrajectorySample sampleOf(const Piece& p, const JointVector& q, double t, double sd, double sdd) {
  TrajectorySample x;
  x.q = q;
  x.qd = p.dir * sd;
  x.qdd = p.dir * sdd;
  x.t = t;
  x.holding = p.holding;
  x.motion = p.motion;
  x.segment = p.segment;
  return x;
}

// Appends the samples of pieces [begin, end), one straight stretch from rest to rest, starting at
// time t0, all but the one at its end (the next stretch's first). Returns the stretch's duration.
double timeStretch(const std::vector<Piece>& pieces, std::size_t begin, std::size_t end, double t0,
                   const TimingLimits& limits, std::vector<TrajectorySample>& out) {
  // The path speed and acceleration that keep every joint within its limits on every piece.
  JointVector reach = JointVector::Zero(pieces[begin].dir.size());
  std::vector<double> start_s;
  double length = 0.0;
  for (std::size_t k = begin; k < end; ++k) {
    reach = reach.cwiseMax(pieces[k].dir.cwiseAbs());
    start_s.push_back(length);
    length += pieces[k].length;
  }
  double speed = std::numeric_limits<double>::infinity(), accel = speed;
  for (int j = 0; j < reach.size(); ++j)
    if (reach[j] > 0.0) {
      speed = std::min(speed, limits.velocity[j] / reach[j]);
      accel = std::min(accel, limits.acceleration[j] / reach[j]);
    }
  const Profile profile(length, speed, accel);
  const double duration = profile.duration();

  // Times that must be samples: the start, the profile's breakpoints, every waypoint (with the
  // piece that begins there, -1 for a breakpoint), so the straight chords between samples lie on
  // the path's pieces.
  struct Mark {
    double t;
    int piece;
  };
  std::vector<Mark> marks{{profile.t_acc, -1}, {profile.t_acc + profile.t_cruise, -1}};
  for (std::size_t k = begin + 1; k < end; ++k) marks.push_back({profile.timeAt(start_s[k - begin]), int(k)});
  std::sort(marks.begin(), marks.end(), [](const Mark& a, const Mark& b) { return a.t < b.t; });
  std::vector<Mark> kept{{0.0, int(begin)}};
  for (const Mark& m : marks) {
    if (m.t > duration - kMinSampleGap) break;
    if (m.t >= kept.back().t + kMinSampleGap)
      kept.push_back(m);
    else if (m.piece >= 0 && kept.back().piece < 0 && kept.size() > 1)
      kept.back() = m;  // a waypoint rather than a breakpoint a moment before it
  }
  kept.push_back({duration, -1});

  std::size_t k = begin;  // the piece holding the current sample
  for (std::size_t i = 0; i + 1 < kept.size(); ++i) {
    const double a = kept[i].t, b = kept[i + 1].t;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a) / limits.sample_period - 1e-9)));
    for (int step = 0; step < n; ++step) {
      const double t = a + (b - a) * step / n;
      double s, sd, sdd;
      profile.at(t, s, sd, sdd);
      if (step == 0 && kept[i].piece >= 0) {  // on a waypoint: exactly there
        k = static_cast<std::size_t>(kept[i].piece);
        out.push_back(sampleOf(pieces[k], pieces[k].from, t0 + t, sd, sdd));
        continue;
      }
      while (k + 1 < end && s >= start_s[k + 1 - begin]) ++k;
      const double along = std::clamp(s - start_s[k - begin], 0.0, pieces[k].length);
      out.push_back(sampleOf(pieces[k], pieces[k].from + pieces[k].dir * along, t0 + t, sd, sdd));
    }
  }
  return duration;
}

std::vector<TrajectorySample> timePieces(const std::vector<Piece>& pieces, const TimingLimits& limits) {
  std::vector<TrajectorySample> out;
  double t = 0.0;
  for (std::size_t begin = 0; begin < pieces.size();) {
    // A stretch ends at a corner or where the gripper takes or releases the object.
    std::size_t end = begin + 1;
    while (end < pieces.size() && pieces[end].holding == pieces[begin].holding &&
           (pieces[end].dir - pieces[begin].dir).norm() <= kCollinearTolerance)
      ++end;
    t += timeStretch(pieces, begin, end, t, limits, out);
    begin = end;
  }
  const Piece& last = pieces.back();
  out.push_back(sampleOf(last, last.to, t, 0.0, 0.0));
  return out;
}

// Appends the piece from `last` to q unless q is the same point; `last` becomes q.
void addPiece(std::vector<Piece>& pieces, JointVector& last, const JointVector& q, bool holding, int motion,
              int segment) {
  const JointVector d = q - last;
  if (d.cwiseAbs().maxCoeff() < kSamePoint) return;
  Piece p;
  p.from = last;
  p.to = q;
  p.length = d.norm();
  p.dir = d / p.length;
  p.holding = holding;
  p.motion = motion;
  p.segment = segment;
  pieces.push_back(p);
  last = q;
}

std::vector<TrajectorySample> restAt(const JointVector& q, bool holding, int motion, int segment) {
  TrajectorySample x;
  x.q = q;
  x.qd = x.qdd = JointVector::Zero(q.size());
  x.holding = holding;
  x.motion = motion;
  x.segment = segment;
  return {x};
}

}  // namespace

TimingLimits timingLimits(const MotionSettings& motion, const RobotModel& robot) {
  TimingLimits l;
  l.velocity = robot.maxVelocity() * motion.velocity_scale;
  l.acceleration = robot.maxAcceleration();
  l.sample_period = 1.0 / motion.trajectory_rate;
  return l;
}

std::vector<TrajectorySample> timeParameterize(const Solution& solution, const TimingLimits& limits) {
  std::vector<Piece> pieces;
  bool started = false, first_holding = false;
  JointVector last;
  for (int m = 0; m < static_cast<int>(solution.motions.size()); ++m)
    for (int s = 0; s < static_cast<int>(solution.motions[m].segments.size()); ++s) {
      const TrajectorySegment& seg = solution.motions[m].segments[s];
      for (const JointVector& q : seg.waypoints) {
        if (started) {
          addPiece(pieces, last, q, seg.holding, m, s);
        } else {
          started = true;
          first_holding = seg.holding;
          last = q;
        }
      }
    }
  if (!started) return {};
  if (pieces.empty()) return restAt(last, first_holding, 0, 0);
  return timePieces(pieces, limits);
}

std::vector<TrajectorySample> timeParameterize(const std::vector<JointVector>& path, const TimingLimits& limits) {
  if (path.empty()) return {};
  std::vector<Piece> pieces;
  JointVector last = path.front();
  for (std::size_t i = 1; i < path.size(); ++i) addPiece(pieces, last, path[i], false, 0, 0);
  if (pieces.empty()) return restAt(last, false, 0, 0);
  return timePieces(pieces, limits);
}

}  // namespace shelf
