#pragma once
// FSW's PMC simulator's area -> plenum pressure coefficient table (fsw_blower_tables.cc has the source).

namespace astrobee_sim_lite {
namespace fsw_blower {

constexpr int kLookupRows = 334;
extern const double kAreaLookup[kLookupRows];  // total open area [m^2], increasing
extern const double kCdpLookup[kLookupRows];   // plenum pressure coefficient

}  // namespace fsw_blower
}  // namespace astrobee_sim_lite
