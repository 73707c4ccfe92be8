// The typed schema: each enumerated key is parsed once into its enum through one name table,
// and the reference types and sequence steps are variants whose alternatives name themselves.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "wheeltwin/scenario/scenario.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace {

namespace fs = std::filesystem;
namespace input = wheeltwin::input;
namespace scenario = wheeltwin::scenario;
namespace control = wheeltwin::control;

// every name of E parses to a value whose name it is; case matters and strangers are refused
template <class E>
void names_round_trip(const std::vector<std::string>& expected) {
  EXPECT_EQ(input::names<E>(), expected);
  for (const std::string& n : expected) {
    const std::optional<E> v = input::parse<E>(n);
    ASSERT_TRUE(v.has_value()) << n;
    EXPECT_EQ(input::to_string(*v), n);
  }
  EXPECT_FALSE(input::parse<E>("").has_value());
  EXPECT_FALSE(input::parse<E>("no-such-" + expected.front()).has_value());
}

TEST(SchemaTypes, EveryEnumeratedKeyRoundTripsThroughItsOneNameTable) {
  names_round_trip<scenario::DeployMode>({"none", "sil", "hil"});
  names_round_trip<scenario::DeployCommand>({"trajectory", "velocity"});
  names_round_trip<scenario::ContactKind>({"mujoco", "lugre", "relaxation"});
  names_round_trip<scenario::Integrator>({"Euler", "implicit"});
  names_round_trip<scenario::SensorModel>({"chair", "ideal"});
  names_round_trip<control::StateSource>({"estimated", "oracle"});
  names_round_trip<control::EstimatorKind>({"chain", "ekf"});
  EXPECT_FALSE(input::parse<scenario::Integrator>("euler").has_value());
}

constexpr const char* kHeader =
    "name: typed\nduration_s: 2\ninitial_pose: {x_m: 0, y_m: 0, heading_deg: 0}\n";

scenario::Scenario parse(const std::string& rest) {
  return scenario::parse_scenario(kHeader + rest, "typed.yaml", fs::current_path());
}

TEST(SchemaTypes, LoaderCarriesTheEnumeratedKeysAsTheirEnums) {
  const scenario::Scenario s = parse(
      "reference: {type: constant, v_mps: 0.2}\n"
      "physics: {integrator: implicit}\n"
      "road: {contact: relaxation}\n"
      "sensors: {model: ideal}\n"
      "controller: {type: kanayama, state_source: estimated, estimator: ekf}\n"
      "deploy: {mode: sil, command: velocity}\n");
  EXPECT_EQ(s.physics.integrator, scenario::Integrator::kImplicit);
  EXPECT_EQ(s.road.contact, scenario::ContactKind::kRelaxation);
  EXPECT_EQ(s.sensors.model, scenario::SensorModel::kIdeal);
  EXPECT_EQ(s.controller.state_source, control::StateSource::kEstimated);
  EXPECT_EQ(s.controller.estimator, control::EstimatorKind::kEkf);
  EXPECT_EQ(s.deploy.mode, scenario::DeployMode::kSil);
  EXPECT_EQ(s.deploy.command, scenario::DeployCommand::kVelocity);
  // absent keys: the defaults, and no command at all
  const scenario::Scenario d = parse("reference: {type: constant, v_mps: 0.2}\n");
  EXPECT_EQ(d.deploy.mode, scenario::DeployMode::kNone);
  EXPECT_FALSE(d.deploy.command.has_value());
  EXPECT_EQ(d.sensors.model, scenario::kDefaultSensorModel);
}

TEST(SchemaTypes, ReferenceTypesAndStepsAreVariantsNamedAsInTheFile) {
  EXPECT_EQ(scenario::kind_names<scenario::ReferenceKind>(),
            (std::vector<std::string>{"constant", "circle", "lissajous", "hold", "straight", "turn",
                                      "path", "bezier", "sequence"}));
  EXPECT_EQ(
      scenario::kind_names<scenario::StepKind>(),
      (std::vector<std::string>{"straight", "turn", "hold", "constant", "speed", "chirp", "path"}));
  EXPECT_FALSE(scenario::make_kind<scenario::ReferenceKind>("spiral").has_value());

  const scenario::Scenario s = parse(
      "reference:\n  type: sequence\n  steps:\n    - straight: {distance_m: 0.5}\n"
      "    - turn: {angle_deg: 90}\n    - hold: {duration_s: 0.3}\n");
  ASSERT_TRUE(std::holds_alternative<scenario::SequenceReference>(s.reference.kind));
  EXPECT_STREQ(scenario::type_name(s.reference), "sequence");
  const auto& seq = std::get<scenario::SequenceReference>(s.reference.kind);
  ASSERT_EQ(seq.steps.size(), 3u);
  ASSERT_TRUE(std::holds_alternative<scenario::StraightStep>(seq.steps[0].kind));
  EXPECT_EQ(std::get<scenario::StraightStep>(seq.steps[0].kind).distance_m, 0.5);
  EXPECT_STREQ(scenario::kind_name(seq.steps[1].kind), "turn");
  EXPECT_EQ(seq.steps[2].line, 9);

  const scenario::Scenario c = parse("reference: {type: circle, radius_m: 2, v_mps: 0.4}\n");
  const auto& circle = std::get<scenario::CircleReference>(c.reference.kind);
  EXPECT_EQ(circle.radius_m, 2.0);
  EXPECT_EQ(circle.v_mps, 0.4);
}

}  // namespace
