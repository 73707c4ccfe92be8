// The chair runtime's platform numbers (chair/config/chair.yaml and the runtime's built-in
// defaults) against the platform the twin derives from models/wheelchair.xml.
#include <gtest/gtest.h>

#include "wheeltwin/model/chair_model.hpp"
#include "wheeltwin/runtime/runtime_config.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace {

using wheeltwin::testing::absolute;
using wheeltwin::testing::Tolerance;

// chair/config/chair.yaml rounds to 3-4 significant digits: 0.3 % of each value, and 0.5 mm
// on the lengths (r and d are sub-millimetre quantities of the loaded model)
const Tolerance kRounding{0.0, 3e-3};

TEST(PlatformAgreement, ChairYamlMatchesThePlatformDerivedFromTheModel) {
  const auto chair =
      wheeltwin::model::load_chair_model(WHEELTWIN_SOURCE_DIR "/models/wheelchair.xml");
  const wheeltwin::control::PlatformParams& model = chair.platform;
  const wheeltwin::control::PlatformParams file =
      wheeltwin::runtime::load_config(WHEELTWIN_SOURCE_DIR "/chair/config/chair.yaml")
          .loop.platform;
  EXPECT_WITHIN(file.m_kg, model.m_kg, kRounding);
  EXPECT_WITHIN(file.m_w_kg, model.m_w_kg, kRounding);
  EXPECT_WITHIN(file.I_kgm2, model.I_kgm2, kRounding);
  EXPECT_WITHIN(file.I_w_kgm2, model.I_w_kgm2, kRounding);
  EXPECT_WITHIN(file.R_m, model.R_m, Tolerance{5e-4, 0.0});
  EXPECT_WITHIN(file.r_m, model.r_m, Tolerance{5e-4, 0.0});
  EXPECT_WITHIN(file.d_m, model.d_m, Tolerance{5e-4, 0.0});
  EXPECT_WITHIN(file.g_mps2, model.g_mps2, absolute(1e-12));
}

TEST(PlatformAgreement, RuntimeDefaultsAreTheNumbersOfChairYaml) {
  const auto d = wheeltwin::runtime::parse_config("", "(defaults)").loop.platform;
  const auto f = wheeltwin::runtime::load_config(WHEELTWIN_SOURCE_DIR "/chair/config/chair.yaml")
                     .loop.platform;
  EXPECT_WITHIN(d.m_kg, f.m_kg, absolute(0.0));
  EXPECT_WITHIN(d.m_w_kg, f.m_w_kg, absolute(0.0));
  EXPECT_WITHIN(d.I_kgm2, f.I_kgm2, absolute(0.0));
  EXPECT_WITHIN(d.I_w_kgm2, f.I_w_kgm2, absolute(0.0));
  EXPECT_WITHIN(d.R_m, f.R_m, absolute(0.0));
  EXPECT_WITHIN(d.r_m, f.r_m, absolute(0.0));
  EXPECT_WITHIN(d.d_m, f.d_m, absolute(0.0));
}

}  // namespace
