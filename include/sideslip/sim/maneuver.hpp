#pragma once
// A maneuver: what the driver does (follow a path, or an open-loop steering-wheel input), the course
// geometry and timing, and the longitudinal task. Geometry and timing come from configs/maneuvers/*.json
// (keys documented in configs/maneuvers/README.md, read by config/maneuver_json.hpp); nothing of a
// course is written in code.
#include <string>
#include <vector>

#include "sideslip/sim/driver.hpp"
#include "sideslip/sim/reference_path.hpp"
#include "sideslip/sim/replay_profile.hpp"

namespace sideslip::sim {

// kReplay: a measured drive (replay_profile.hpp) steers and sets the target speed; duration_s is its length.
enum class SteeringMode { kPathFollowing, kOpenLoop, kReplay };
enum class OpenLoopSteerKind { kConstant, kSine, kChirp };
enum class LongitudinalMode {
  kHoldSpeed,  // PI speed controller holds the entry speed throughout
  kCoast,      // from start_s: no drive, no brake
  kBrake,      // from start_s: total brake torque torque_nm
  kDrive,      // from start_s: total drive torque torque_nm
};

struct OpenLoopSteer {
  OpenLoopSteerKind kind = OpenLoopSteerKind::kConstant;
  double start_s = 0.0;
  double amplitude_rad = 0.0;     // steering-wheel angle
  double ramp_rate_rad_s = 0.0;   // constant steer: ramp rate to the amplitude
  double frequency_hz = 0.0;      // sine steer; chirp: the frequency at start_s
  double frequency_end_hz = 0.0;  // chirp: the frequency at the end of the sweep
  double cycles = 1.0;            // sine, chirp: number of periods, then the wheel returns to zero
  // Chirp: a linear frequency sweep from frequency_hz to frequency_end_hz whose amplitude grows linearly
  // from 0 to amplitude_rad over the sweep, which lasts T = 2 cycles / (f0 + f1) so that it ends after
  // exactly `cycles` periods (at a zero of the wheel angle when cycles is an integer).
  double chirp_duration_s() const;
  // The steering-wheel angle at time t (s).
  double angle_at(double time_s) const;
};

struct LongitudinalTask {
  LongitudinalMode mode = LongitudinalMode::kHoldSpeed;
  double start_s = 0.0;    // before start_s the entry speed is held
  double torque_nm = 0.0;  // total, for kBrake / kDrive
};

// A banked road section (all off when angle_rad = 0): along the station s (distance travelled by the CG,
// the Station column) the bank angle rises from 0 at start_station_m to angle_rad at start + ramp_m,
// holds, and returns to 0 from end_station_m − ramp_m to end_station_m, each ramp a half cosine (no kink
// in the bank rate). Sign as ISO 8855 roll: angle > 0 is the road's left side up, so gravity pulls the
// vehicle to the right (vehicle_model.hpp).
struct BankSection {
  double start_station_m = 0.0;
  double end_station_m = 0.0;
  double angle_rad = 0.0;
  double ramp_m = 0.0;
  // Bank angle (rad) at station s (m).
  double angle_at(double station_m) const;
};

struct ManeuverSpec {
  std::string name;
  SteeringMode steering = SteeringMode::kPathFollowing;
  double run_up_m = 0.0;           // straight before the course: the vehicle starts at X = −run_up_m
  double end_x_m = 0.0;            // path following: the run ends when the CG passes X = end_x_m
  double duration_s = 0.0;         // open loop: the run length; path following: a time limit
  ReferencePath path;              // straight Y = 0 for open-loop maneuvers
  std::vector<LaneSection> lanes;  // cones, for the lane-margin check (may be empty)
  PreviewDriverParams driver;
  SpeedControllerParams speed_control;
  OpenLoopSteer open_loop;
  LongitudinalTask longitudinal;
  BankSection bank;      // no bank unless the config has one
  ReplayProfile replay;  // steering kReplay only
};

}  // namespace sideslip::sim
