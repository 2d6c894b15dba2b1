#include "rattle_core/info_weight_settings.h"

namespace rattle {

void DescribeInfoWeights(InfoWeightSettings* s, SettingsTable* table) {
  table->Add("gamma0", &s->gamma0, Range::NonNegative());
  table->Add("alpha", &s->alpha, Range::Positive());
  table->Add("beta", &s->beta, Range::NonNegative());
  table->Add("sigma_floor", &s->sigma_floor, Range::Positive());
}

}  // namespace rattle
