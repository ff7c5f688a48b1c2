// aero/aero_model_factory.h SharedAeroModels: aircraft of one type get one
// coefficient model (so the Bullet plugin can batch them), any difference in
// the model's data a model of its own.
#include "aero/aero_model_factory.h"

#include <gtest/gtest.h>

#include "aero/aircraft_loader.h"
#include "test_paths.h"

namespace {

TEST(SharedAeroModels, OneCoefficientModelPerAircraftTypeAndNoneForOtherData) {
  const aero::Aircraft navion = aero::load_aircraft(source_path("worlds/aircraft/navion.yaml"));
  const aero::Aircraft navion_again = aero::load_aircraft(source_path("worlds/aircraft/navion.yaml"));
  aero::Aircraft strong_elevator = navion;
  strong_elevator.coefficients->Cmde *= 1.1;
  aero::Aircraft other_thrust_line = navion;
  other_thrust_line.thrust.Z_per_N = 0.05;
  const aero::Aircraft f4c = aero::load_aircraft(source_path("worlds/aircraft/f4c.yaml"));

  aero::SharedAeroModels models;
  const auto a = models.make(navion, aero::AeroModelKind::Auto, 9.80665);
  EXPECT_EQ(models.make(navion_again, aero::AeroModelKind::Coefficient, 9.80665), a);
  EXPECT_NE(models.make(strong_elevator, aero::AeroModelKind::Auto, 9.80665), a);
  EXPECT_NE(models.make(other_thrust_line, aero::AeroModelKind::Auto, 9.80665), a);
  // The perturbation model (the F-4C's, and the Navion's when asked) is never shared.
  const auto p1 = models.make(f4c, aero::AeroModelKind::Auto, 9.80665);
  EXPECT_NE(models.make(f4c, aero::AeroModelKind::Auto, 9.80665), p1);
  EXPECT_NE(models.make(navion, aero::AeroModelKind::Perturbation, 9.80665), a);
  EXPECT_THROW(models.make(f4c, aero::AeroModelKind::Coefficient, 9.80665), std::invalid_argument);
}

}  // namespace
