// FSW's nozzle trims (pmc_actuator_nodelet.cc Trim(), astrobee/config/robots/queen.config's values) and the
// reader of FSW's robot config files.
#include "rattle_core/nozzle_trims.h"

#include <gtest/gtest.h>

#include "rattle_core/settings_error.h"

namespace rattle {
namespace fam {
namespace {

// queen.config's calibration (nasa/astrobee astrobee/config/robots/queen.config).
constexpr char kQueen[] = R"(
robot_pmc_i2c_addrs = {0x21, 0x20}
-- Nozzle calibration: low, then high trims
robot_stbd_nozzle_calibration = {{0,0,0,0,0,0},{0,5,0,5,0,0}}
robot_port_nozzle_calibration = {{0, 0, 0, 0, 0, 0}, {0, 10, 5, 5, 0, 0}}
)";

TEST(NozzleTrims, FswFormula) {
  EXPECT_EQ(TrimPosition(255, 0, 10), 245);
  EXPECT_EQ(TrimPosition(0, 3, 10), 3);
  EXPECT_EQ(TrimPosition(128, 0, 5), 125);  // 128 * 250 / 255 = 125.49, integer division
  EXPECT_EQ(TrimPosition(200, 0, 0), 200);
}

TEST(NozzleTrims, ReadsQueen) {
  const NozzleTrims t = ParseFswNozzleTrims(kQueen, "queen.config");
  EXPECT_FALSE(t.Empty());
  EXPECT_EQ(t.high[1], 5);
  EXPECT_EQ(t.high[3], 5);
  EXPECT_EQ(t.high[7], 10);
  EXPECT_EQ(t.high[8], 5);
  EXPECT_EQ(t.low[7], 0);
  NozzleVector x = NozzleVector::Constant(255.0);
  const NozzleVector trimmed = TrimPositions(x, t);
  EXPECT_EQ(trimmed(0), 255.0);
  EXPECT_EQ(trimmed(7), 245.0);
  EXPECT_TRUE(NozzleTrims().Empty());
}

TEST(NozzleTrims, BadFilesNameTheKey) {
  try {
    ParseFswNozzleTrims("robot_stbd_nozzle_calibration = {{0,0,0,0,0,0},{0,5,0,5,0,0}}", "x.config");
    FAIL();
  } catch (const SettingsError& e) {
    EXPECT_NE(std::string(e.what()).find("robot_port_nozzle_calibration"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseFswNozzleTrims("robot_stbd_nozzle_calibration = {{0,0,0,0,0},{0,5,0,5,0,0}}\n"
                                   "robot_port_nozzle_calibration = {{0,0,0,0,0,0},{0,5,0,5,0,0}}",
                                   "x"),
               SettingsError);
  EXPECT_THROW(ParseFswNozzleTrims("robot_stbd_nozzle_calibration = {{0,0,0,0,0,0},{0,65,0,5,0,0}}\n"
                                   "robot_port_nozzle_calibration = {{0,0,0,0,0,0},{0,5,0,5,0,0}}",
                                   "x"),
               SettingsError);
  EXPECT_THROW(ReadFswNozzleTrims("/no/such/robot.config"), SettingsError);
}

}  // namespace
}  // namespace fam
}  // namespace rattle
