#include "sideslip/config/sim_vehicle_json.hpp"

#include <fmt/format.h>

#include <string>
#include <string_view>

#include "sideslip/config/physical_range.hpp"
#include "sideslip/error.hpp"
#include "sideslip/formats/json_reader.hpp"
#include "sideslip/sim/simulation_bounds.hpp"
#include "sideslip/units.hpp"

namespace sideslip::sim {
namespace {

// Physically possible values of the simulator's data for a road vehicle, the same span as the top
// level (config/vehicle_json.cpp: a 50 kg microcar to a 100 t road train), far wider than any real
// car, so that they reject only typos and overflows (1e300, 1e-300) before they reach the model as
// an infinite load or a division by almost zero. configs/vehicles/README.md lists them.
using V = SimVehicle;
// The body (keys directly below "simulation").
constexpr PhysicalKey<V> kBodyKeys[] = {
    // A microcar's body about its own CG (≈ 50 kg × (1 m² + 1 m²)/12 ≈ 8) to a loaded road train.
    {"roll_inertia_kgm2", &V::roll_inertia_kgm2, {1.0, 2.0e6, "kg m2"}},
    {"pitch_inertia_kgm2", &V::pitch_inertia_kgm2, {1.0, 5.0e6, "kg m2"}},
    // One wheel with tire, disc and driveline share: a 3 kg microcar wheel (≈ 0.05) to a truck's
    // twin wheels with its axle share (< 100).
    {"wheel_spin_inertia_kgm2", &V::wheel_spin_inertia_kgm2, {0.01, 200.0, "kg m2"}},
    // The body outline: at least a track's width, at most 4 m (road limits are 2.55 m); the body
    // ends at most 30 m before or behind the CG (a road train is 53 m long).
    {"width_m", &V::width_m, {0.3, 4.0, "m"}},
    {"body_front_from_cg_m", &V::body_front_from_cg_m, {0.05, 30.0, "m"}},
    {"body_rear_from_cg_m", &V::body_rear_from_cg_m, {0.05, 30.0, "m"}},
};
constexpr PhysicalKey<V> kSuspensionKeys[] = {
    // Roll centres from the ground (0, the usual floor of a swing axle) to the top of a 5 m body;
    // a pitch centre may be virtual, below the ground, as far as the body is high.
    {"roll_centre_height_front_m", &V::roll_centre_height_front_m, {0.0, 5.0, "m"}},
    {"roll_centre_height_rear_m", &V::roll_centre_height_rear_m, {0.0, 5.0, "m"}},
    // Per axle, a microcar's soft springs (≈ 1 kN m/rad) to a heavy truck's (≈ 10 MN m/rad), with a
    // decade of margin each way; dampings from almost none to a truck's.
    {"roll_stiffness_front_nm_per_rad", &V::roll_stiffness_front_nm_per_rad, {100.0, 1.0e8, "N m/rad"}},
    {"roll_stiffness_rear_nm_per_rad", &V::roll_stiffness_rear_nm_per_rad, {100.0, 1.0e8, "N m/rad"}},
    {"roll_damping_front_nms_per_rad", &V::roll_damping_front_nms_per_rad, {1.0, 1.0e7, "N m s/rad"}},
    {"roll_damping_rear_nms_per_rad", &V::roll_damping_rear_nms_per_rad, {1.0, 1.0e7, "N m s/rad"}},
    {"pitch_centre_height_m", &V::pitch_centre_height_m, {-5.0, 5.0, "m"}},
    {"pitch_stiffness_nm_per_rad", &V::pitch_stiffness_nm_per_rad, {100.0, 1.0e8, "N m/rad"}},
    {"pitch_damping_nms_per_rad", &V::pitch_damping_nms_per_rad, {1.0, 1.0e7, "N m s/rad"}},
    // The lag divides the load-transfer states' derivatives: below 1 ms it is faster than the
    // coarsest integration step resolves (RK4 needs step/lag < 2.78), above 1 s slower than any
    // tire or suspension response.
    {"load_transfer_lag_s", &V::load_transfer_lag_s, {0.001, 1.0, "s"}},
};
// Tires (Pacejka 2006, ch. 4): Kκ/Fz is 12-20 for car tires; E < 1 keeps a peak (checked below)
// and no published set goes below -10; Fz0 of a small to a truck tire; the load degression pD of
// real tires is -0.3 to 0 (the peak force is floored at 10 % of µ Fz).
constexpr PhysicalKey<TireParams> kTireKeys[] = {
    {"slip_stiffness_per_load", &TireParams::slip_stiffness_per_load, {1.0, 100.0, ""}},
    {"curvature_lateral", &TireParams::curvature_lateral, {-10.0, 1.0, ""}},
    {"curvature_longitudinal", &TireParams::curvature_longitudinal, {-10.0, 1.0, ""}},
    {"nominal_load_n", &TireParams::nominal_load_n, {100.0, 2.0e5, "N"}},
    {"friction_load_sensitivity", &TireParams::friction_load_sensitivity, {-1.0, 1.0, ""}},
};
// Optional tire keys (c2: kPeakLoadRange, sim_vehicle_json.hpp).
constexpr PhysicalRange kStiffnessFrictionExponentRange{sim::kStiffnessFrictionExponentBounds.min,
                                                        sim::kStiffnessFrictionExponentBounds.max, ""};
// At the wheels: a 1 kW quadricycle to a 10 MW mining haul truck; torques up to 1 MN m (a truck
// in its lowest gear is ≈ 100 kN m).
constexpr PhysicalKey<V> kDrivetrainKeys[] = {
    {"max_drive_torque_nm", &V::max_drive_torque_nm, {10.0, 1.0e6, "N m"}},
    {"max_drive_power_w", &V::max_drive_power_w, {1000.0, 1.0e7, "W"}},
    {"max_brake_torque_nm", &V::max_brake_torque_nm, {10.0, 1.0e6, "N m"}},
    {"brake_share_front", &V::brake_share_front, {0.0, 1.0, ""}},
};
// Cd·A of nothing (0: no drag) to a truck with trailer (≈ 10 m²); air from 5 km altitude
// (0.74) to -40 °C at sea level (1.51), with margin; rolling resistance up to loose sand.
constexpr PhysicalKey<V> kResistanceKeys[] = {
    {"drag_area_m2", &V::drag_area_m2, {0.0, 20.0, "m2"}},
    {"air_density_kg_m3", &V::air_density_kg_m3, {0.3, 2.0, "kg/m3"}},
    {"rolling_resistance_coefficient", &V::rolling_resistance_coefficient, {0.0, 0.5, ""}},
};

// The checks that join several keys. The sprung-mass CG height follows from m h = ms hs + mu rw
// (sim_vehicle.hpp) and must lie where the top-level cg_height_m may. The body must stand on its
// springs: linearised about upright, Iφ φ'' = −(Kφ − ms g h') φ − cφ φ' (vehicle_model.cpp; the
// roll gradient ms g h' / (Kφ − ms g h'), Milliken & Milliken 1995, ch. 18), so a total roll
// stiffness not above ms g h' (h' the arm above the roll axis) tips the body over at rest; the same
// holds for pitch about the pitch centre.
void check_body_geometry(const SimVehicle& v, const std::string& source) {
  const auto fail = [&](std::string_view key, const std::string& what) {
    throw InputError(fmt::format("{}: key 'simulation.{}': {}", source, key, what));
  };
  const double hs = v.sprung_cg_height_m();
  if (!(hs >= 0.05 && hs <= 5.0)) {
    fail("sprung_mass_kg", fmt::format("puts the sprung-mass CG at {:.3g} m (m h = ms hs + mu rw with "
                                       "cg_height_m, wheel_radius_m), outside 0.05 to 5 m",
                                       hs));
  }
  if (!(hs > v.pitch_centre_height_m)) {
    fail("suspension.pitch_centre_height_m", fmt::format("must be below the sprung-mass CG ({:.3f} m)", hs));
  }
  const double roll_axis_m = v.roll_axis_height_m();
  const double weight_n = v.sprung_mass_kg * units::kStandardGravity_mps2;
  const double roll_needed = weight_n * (hs - roll_axis_m);
  if (!(v.roll_stiffness_front_nm_per_rad + v.roll_stiffness_rear_nm_per_rad > roll_needed)) {
    fail("suspension.roll_stiffness_rear_nm_per_rad",
         fmt::format("front + rear roll stiffness {} N m/rad does not hold the body up: it must exceed "
                     "ms g h' = {:.0f} N m/rad (sprung CG {:.3f} m above the roll axis)",
                     v.roll_stiffness_front_nm_per_rad + v.roll_stiffness_rear_nm_per_rad, roll_needed,
                     hs - roll_axis_m));
  }
  const double pitch_needed = weight_n * (hs - v.pitch_centre_height_m);
  if (!(v.pitch_stiffness_nm_per_rad > pitch_needed)) {
    fail("suspension.pitch_stiffness_nm_per_rad",
         fmt::format("{} N m/rad does not hold the body up: it must exceed ms g h' = {:.0f} N m/rad "
                     "(sprung CG {:.3f} m above the pitch centre)",
                     v.pitch_stiffness_nm_per_rad, pitch_needed, hs - v.pitch_centre_height_m));
  }
}

}  // namespace

SimVehicle sim_vehicle_from_file(const VehicleFile& file, const std::string& source) {
  SimVehicle v;
  v.nominal = file.params;
  if (file.simulation.is_null()) throw InputError(fmt::format("{}: key 'simulation': missing", source));
  JsonObjectReader r(file.simulation, source, "simulation");

  // The sprung mass is the body, engine and payload: at least 30 % of the whole (a truck's axles
  // and wheels are at most about a quarter of it), less than all of it (the wheels weigh something).
  v.sprung_mass_kg = r.number("sprung_mass_kg");
  const double min_sprung_kg = 0.3 * v.nominal.mass_kg;
  if (!(v.sprung_mass_kg >= min_sprung_kg && v.sprung_mass_kg < v.nominal.mass_kg)) {
    r.fail("sprung_mass_kg",
           fmt::format("{} is outside the physical range, 0.3 x mass_kg = {} kg to less than mass_kg = {} kg",
                       v.sprung_mass_kg, min_sprung_kg, v.nominal.mass_kg));
  }
  read_physical_keys<V>(r, kBodyKeys, v);

  {
    auto s = r.object("suspension");
    if (!s) r.fail("suspension", "missing");
    read_physical_keys<V>(*s, kSuspensionKeys, v);
    s->finish();
  }
  {
    auto t = r.object("tire");
    if (!t) r.fail("tire", "missing");
    read_physical_keys<TireParams>(*t, kTireKeys, v.tire);
    v.tire.shape_lateral = t->number("shape_lateral");
    v.tire.shape_longitudinal = t->number("shape_longitudinal");
    // Optional: friction dependence of the slip stiffnesses (tire.hpp), default off.
    v.tire.stiffness_friction_exponent = within_physical_range(
        *t, "stiffness_friction_exponent", t->number_or("stiffness_friction_exponent", 0.0),
        kStiffnessFrictionExponentRange);
    v.tire.reference_friction = t->number_or("reference_friction", 0.85);
    if (const std::string why = out_of_bounds(v.tire.reference_friction, sim::kFrictionBounds); !why.empty())
      t->fail("reference_friction", why);
    // Magic Formula shape factors (Pacejka 2006, §4.3.2): C in (1, 2) gives a curve with one peak
    // that falls towards an asymptote (C = 2 would make the sliding force zero).
    if (!(v.tire.shape_lateral > 1.0 && v.tire.shape_lateral < 2.0))
      t->fail("shape_lateral", "must be in (1, 2)");
    if (!(v.tire.shape_longitudinal > 1.0 && v.tire.shape_longitudinal < 2.0)) {
      t->fail("shape_longitudinal", "must be in (1, 2)");
    }
    // E = 1 turns the formula into D sin(C atan(atan(B x))), which for C < 1.56 never reaches its peak
    // (the peak slip would be infinite); any E < 1 has one.
    if (!(v.tire.curvature_lateral < 1.0)) t->fail("curvature_lateral", "must be < 1 (E = 1 has no peak)");
    if (!(v.tire.curvature_longitudinal < 1.0))
      t->fail("curvature_longitudinal", "must be < 1 (E = 1 has no peak)");
    // Optional: a rear axle on other tires (sim_vehicle.hpp, RearTire). c2 given: each axle's stiffness
    // curve passes through its own static point; the rear's lateral shape and curvature default to the
    // front's.
    if (t->has("cornering_stiffness_peak_load_n")) {
      v.rear_tire.separate = true;
      v.tire.cornering_stiffness_c2_n = within_physical_range(
          *t, "cornering_stiffness_peak_load_n", t->number("cornering_stiffness_peak_load_n"), kPeakLoadRange);
      v.rear_tire.shape_lateral = t->number_or("rear_shape_lateral", v.tire.shape_lateral);
      if (!(v.rear_tire.shape_lateral > 1.0 && v.rear_tire.shape_lateral < 2.0))
        t->fail("rear_shape_lateral", "must be in (1, 2)");
      v.rear_tire.curvature_lateral = t->number_or("rear_curvature_lateral", v.tire.curvature_lateral);
      if (!(v.rear_tire.curvature_lateral < 1.0 && v.rear_tire.curvature_lateral >= -10.0))
        t->fail("rear_curvature_lateral", "must be in [-10, 1) (E = 1 has no peak)");
      const auto fitted = [&](const char* key) {
        return t->has(key) ? within_physical_range(*t, key, t->number(key), kAxleCorneringStiffnessRange) : 0.0;
      };
      v.rear_tire.axle_stiffness_front_n_per_rad = fitted("axle_cornering_stiffness_front_n_per_rad");
      v.rear_tire.axle_stiffness_rear_n_per_rad = fitted("axle_cornering_stiffness_rear_n_per_rad");
    } else {
      for (const char* rear_key :
           {"rear_shape_lateral", "rear_curvature_lateral", "axle_cornering_stiffness_front_n_per_rad",
            "axle_cornering_stiffness_rear_n_per_rad"}) {
        if (t->has(rear_key))
          t->fail(rear_key, "needs cornering_stiffness_peak_load_n (a rear axle on other tires)");
      }
    }
    t->finish();
  }
  {
    auto d = r.object("drivetrain");
    if (!d) r.fail("drivetrain", "missing");
    const std::string axle = d->string("driven_axle");
    if (axle == "front") {
      v.driven_axle = DrivenAxle::kFront;
    } else if (axle == "rear") {
      v.driven_axle = DrivenAxle::kRear;
    } else if (axle == "all") {
      v.driven_axle = DrivenAxle::kAll;
    } else {
      d->fail("driven_axle", fmt::format("'{}' is not one of front, rear, all", axle));
    }
    read_physical_keys<V>(*d, kDrivetrainKeys, v);
    d->finish();
  }
  {
    auto a = r.object("resistance");
    if (!a) r.fail("resistance", "missing");
    read_physical_keys<V>(*a, kResistanceKeys, v);
    a->finish();
  }
  r.finish();
  check_body_geometry(v, source);
  fit_cornering_stiffness(v, source);
  return v;
}

SimVehiclePhysicalKeys sim_vehicle_physical_keys() {
  return {kBodyKeys, kSuspensionKeys, kTireKeys, kDrivetrainKeys, kResistanceKeys};
}

SimVehicle load_sim_vehicle(const std::string& path) {
  return sim_vehicle_from_file(load_vehicle_file(path), path);
}

}  // namespace sideslip::sim
