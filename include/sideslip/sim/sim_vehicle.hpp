#pragma once
// The simulator's vehicle: the estimators' nominal parameters (VehicleParams) plus the data only the
// reference simulator needs (tires, suspension, drivetrain, inertias, body size); the "simulation"
// section of a vehicle JSON fills it (config/sim_vehicle_json.hpp; configs/vehicles/README.md).
#include <string>

#include "sideslip/sim/tire.hpp"
#include "sideslip/vehicle.hpp"

namespace sideslip::sim {

enum class DrivenAxle { kFront, kRear, kAll };

struct SimVehicle {
  VehicleParams nominal;  // m, Iz, a, b, axle stiffnesses at static load, track, h_cg, wheel radius, ratio

  // Masses and inertias.
  double sprung_mass_kg = 0.0;
  double roll_inertia_kgm2 = 0.0;        // sprung mass about its own CG, x axis
  double pitch_inertia_kgm2 = 0.0;       // sprung mass about its own CG, y axis
  double wheel_spin_inertia_kgm2 = 0.0;  // one wheel with tire, brake disc and driveline share

  // Suspension: roll and pitch of the sprung mass about axes fixed to the unsprung masses.
  double roll_centre_height_front_m = 0.0;
  double roll_centre_height_rear_m = 0.0;
  double roll_stiffness_front_nm_per_rad = 0.0;
  double roll_stiffness_rear_nm_per_rad = 0.0;
  double roll_damping_front_nms_per_rad = 0.0;
  double roll_damping_rear_nms_per_rad = 0.0;
  double pitch_centre_height_m = 0.0;
  double pitch_stiffness_nm_per_rad = 0.0;
  double pitch_damping_nms_per_rad = 0.0;
  double load_transfer_lag_s = 0.0;  // time constant of the accelerations that drive load transfer

  // Tires: one set of coefficients for all four (the axle stiffnesses come from the load), unless the
  // rear axle runs other tires (rear_tire).
  TireParams tire;
  // A rear axle on other tires (wider ones, as on many sports and racing cars): its own cornering-stiffness
  // curve c1 sin(2 atan(Fz/c2)) with the front's c2, and its own lateral shape C and curvature E; every
  // other coefficient is the front's. The file asks for it by giving tire.cornering_stiffness_peak_load_n
  // (c2): each axle's curve then passes through its own static point.
  // With it the file may also give the axles' own cornering stiffnesses at static load (a tire fit,
  // tire.axle_cornering_stiffness_*_n_per_rad) instead of the estimators' nominal Cf, Cr (0: nominal).
  struct RearTire {
    bool separate = false;
    double axle_stiffness_front_n_per_rad = 0.0;
    double axle_stiffness_rear_n_per_rad = 0.0;
    double cornering_stiffness_c1_n_per_rad = 0.0;
    double shape_lateral = 0.0;
    double curvature_lateral = 0.0;
  } rear_tire;
  // The rear wheels' tire: `tire`, with rear_tire's coefficients when separate.
  TireParams rear_tire_params() const;

  // Drivetrain and brakes (torques at the wheels).
  DrivenAxle driven_axle = DrivenAxle::kRear;
  double max_drive_torque_nm = 0.0;  // total over the driven wheels
  double max_drive_power_w = 0.0;
  double max_brake_torque_nm = 0.0;  // total over four wheels
  double brake_share_front = 0.0;    // fraction of the brake torque on the front axle

  // Resistances.
  double drag_area_m2 = 0.0;  // Cd · A
  double air_density_kg_m3 = 0.0;
  double rolling_resistance_coefficient = 0.0;

  // Body outline for the cone check.
  double width_m = 0.0;
  double body_front_from_cg_m = 0.0;
  double body_rear_from_cg_m = 0.0;

  double wheelbase_m() const { return nominal.cg_to_front_axle_m + nominal.cg_to_rear_axle_m; }
  double unsprung_mass_kg() const { return nominal.mass_kg - sprung_mass_kg; }
  // Height of the sprung-mass CG, from m h = ms hs + mu r_w (unsprung masses at the wheel centres).
  double sprung_cg_height_m() const;
  // Height of the roll axis under the CG: linear between the front and rear roll centres.
  double roll_axis_height_m() const;
  // Static vertical load of one front / rear tire (N).
  double static_load_front_n() const;
  double static_load_rear_n() const;
};

// Calibrates the tire to the nominal axle stiffnesses. With tire.cornering_stiffness_c2_n already set
// (a rear axle on other tires), each axle's c1 = K (1 + q²)/(2q), q = Fz/c2, at its static point K, Fz.
// Otherwise, with one tire on both axles,
// Kα(Fz) = c1 sin(2 atan(Fz/c2)) must pass through both static points (Fz_front, Cf/2) and
// (Fz_rear, Cr/2), which fixes c1 and c2 exactly. A pair of stiffnesses that no such curve fits
// (stiffness growing faster than load) is an InputError naming `source`.
void fit_cornering_stiffness(SimVehicle& v, const std::string& source);

}  // namespace sideslip::sim
