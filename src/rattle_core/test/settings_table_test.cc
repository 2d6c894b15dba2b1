// The settings table: every bad key or value is an error naming its key path.
#include "rattle_core/settings_table.h"

#include <gtest/gtest.h>

#include "rattle_core/info_weight_settings.h"

namespace {

struct Demo {
  double dt = 0.3;
  int nodes = 40;
  bool flag = false;
  std::string mode = "monotone";
  Eigen::Vector3d limits = Eigen::Vector3d(1, 2, 3);
  std::vector<Eigen::Vector3d> forces;
  std::size_t buffer = 256;
};

rattle::SettingsTable DemoTable(Demo* d, const std::string& prefix = "") {
  rattle::SettingsTable t(prefix);
  t.Add("dt", &d->dt, rattle::Range::Positive());
  t.Add("nodes", &d->nodes, rattle::Range::AtLeast(2));
  t.Add("flag", &d->flag);
  t.Add("mode", &d->mode, {"monotone", "adaptive"});
  t.Add("limits", &d->limits, rattle::Range::NonNegative());
  t.Add("forces", &d->forces);
  t.Add("buffer", &d->buffer, rattle::Range::AtLeast(8));
  return t;
}

// The key path of the error `yaml` raises, or "" when it loads.
std::string ErrorKey(const std::string& yaml, const std::string& prefix = "") {
  Demo d;
  try {
    DemoTable(&d, prefix).Load(YAML::Load(yaml));
  } catch (const rattle::SettingsError& e) {
    return e.key();
  }
  return "";
}

TEST(SettingsTable, DefaultsStayWhenKeysAreAbsent) {
  Demo d;
  DemoTable(&d).Load(YAML::Load("{}"));
  EXPECT_DOUBLE_EQ(d.dt, 0.3);
  EXPECT_EQ(d.nodes, 40);
  DemoTable(&d).Load(YAML::Node());
  EXPECT_EQ(d.mode, "monotone");
}

TEST(SettingsTable, ReadsEveryType) {
  Demo d;
  DemoTable(&d).Load(
      YAML::Load("{dt: 0.5, nodes: 7, flag: true, mode: adaptive, limits: [0, 1, 2], forces: [[1, 0, 0], [0, -1, 0]], "
                 "buffer: 9}"));
  EXPECT_DOUBLE_EQ(d.dt, 0.5);
  EXPECT_EQ(d.nodes, 7);
  EXPECT_TRUE(d.flag);
  EXPECT_EQ(d.mode, "adaptive");
  EXPECT_DOUBLE_EQ(d.limits(2), 2.0);
  ASSERT_EQ(d.forces.size(), 2u);
  EXPECT_DOUBLE_EQ(d.forces[1].y(), -1.0);
  EXPECT_EQ(d.buffer, 9u);
}

TEST(SettingsTable, AnIntegerIsANumber) {
  Demo d;
  DemoTable(&d).Load(YAML::Load("{dt: 1}"));
  EXPECT_DOUBLE_EQ(d.dt, 1.0);
}

TEST(SettingsTable, ErrorsNameTheKey) {
  EXPECT_EQ(ErrorKey("{measurment_rate: 1.0}"), "measurment_rate");  // misspelt
  EXPECT_EQ(ErrorKey("{dt: fast}"), "dt");                           // not a number
  EXPECT_EQ(ErrorKey("{dt: '0.3'}"), "dt");                          // a quoted number is a string
  EXPECT_EQ(ErrorKey("{dt: -1}"), "dt");                             // out of range
  EXPECT_EQ(ErrorKey("{dt: .nan}"), "dt");
  EXPECT_EQ(ErrorKey("{nodes: 2.5}"), "nodes");  // not an integer
  EXPECT_EQ(ErrorKey("{nodes: 1}"), "nodes");
  EXPECT_EQ(ErrorKey("{flag: 3}"), "flag");
  EXPECT_EQ(ErrorKey("{mode: fastest}"), "mode");     // not one of the choices
  EXPECT_EQ(ErrorKey("{limits: [1, 2]}"), "limits");  // wrong length
  EXPECT_EQ(ErrorKey("{limits: [1, -2, 3]}"), "limits[1]");
  EXPECT_EQ(ErrorKey("{forces: [[1, 0]]}"), "forces[0]");
  EXPECT_EQ(ErrorKey("{buffer: -3}"), "buffer");
  EXPECT_EQ(ErrorKey("{buffer: 4}"), "buffer");
  EXPECT_EQ(ErrorKey("{dt: }"), "dt");                        // no value
  EXPECT_EQ(ErrorKey("[1, 2]"), "<root>");                    // not a mapping
  EXPECT_EQ(ErrorKey("{dt: 0.5, nodes: 7, dt: 0.6}"), "dt");  // given twice: neither is silently kept
  EXPECT_EQ(ErrorKey("{dtt: 1}", "/queen/local_planner/"), "/queen/local_planner/dtt");
}

TEST(SettingsTable, MessagesSayWhatIsWrong) {
  Demo d;
  try {
    DemoTable(&d).Load(YAML::Load("{measurment_rate: 1.0}"));
    FAIL() << "no error";
  } catch (const rattle::SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("dt"), std::string::npos) << "lists the known keys: " << e.what();
  }
  try {
    DemoTable(&d).Load(YAML::Load("{dt: -1}"));
    FAIL() << "no error";
  } catch (const rattle::SettingsError& e) {
    EXPECT_EQ(e.problem(), "must be > 0, got -1");
  }
}

TEST(SettingsTable, ValidateChecksTheValuesInForce) {
  Demo d;
  d.dt = 0.0;  // a bad default or a bad value set in code is caught too
  EXPECT_THROW(DemoTable(&d).Validate(), rattle::SettingsError);
}

TEST(SettingsTable, AKeyDeclaredTwiceIsAProgrammingError) {
  Demo d;
  rattle::SettingsTable t;
  t.Add("dt", &d.dt);
  EXPECT_THROW(t.Add("dt", &d.dt), rattle::SettingsError);
}

TEST(SettingsTable, InfoWeightDefaultsAreValid) {
  rattle::InfoWeightSettings w;
  rattle::SettingsTable t;
  rattle::DescribeInfoWeights(&w, &t);
  EXPECT_NO_THROW(t.Validate());
  EXPECT_EQ(t.Keys().size(), 4u);
  EXPECT_THROW(t.Load(YAML::Load("{alpha: 0}")), rattle::SettingsError);
}

}  // namespace
