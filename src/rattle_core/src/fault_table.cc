#include "rattle_core/fault_table.h"

namespace rattle {
namespace faults {

const char* FaultKey(std::uint32_t id) {
  switch (id) {
    case kEstimatorInitFailed:
    case kControlInitFailed:
    case kLocalPlannerInitFailed:
    case kGlobalPlannerInitFailed:
    case kCoordinatorInitFailed:
    case kHandoverInitFailed:
    case kInverseFamInitFailed:
    case kInertiaRelayInitFailed:
    case kSimInitFailed:
    case kVizInitFailed:
    case kFamStandInInitFailed:
    case kCtlStandInInitFailed:
    case kChoreographerStandInInitFailed:
    case kScriptedWrenchInitFailed:
      return "INITIALIZATION_FAILED";
    case kEstimatorStarved:
      return "ESTIMATOR_STARVED";
    case kControlStarved:
      return "CONTROL_STARVED";
    case kLocalPlannerFailing:
      return "LOCAL_PLANNER_FAILING";
    case kGlobalPlannerFailed:
      return "GLOBAL_PLANNER_FAILED";
    case kCoordinatorFault:
      return "MISSION_FAULT";
    case kEstimateReset:
      return "ESTIMATE_RESET";
    case kHandedBack:
      return "HANDED_BACK_TO_FSW";
    case kInverseFamStarved:
      return "INVERSE_FAM_STARVED";
    default:
      return "UNKNOWN_FAULT_KEY";
  }
}

}  // namespace faults
}  // namespace rattle
