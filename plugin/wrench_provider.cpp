#include "plugin/wrench_provider.h"

#include <stdexcept>

namespace plugin {

// A provider without a batch key is never asked for these (AeroWorld calls wrench_B).
void WrenchProvider::begin_batched(double, double, const BodyState&, aero::WrenchBatch&, int) {
  throw std::logic_error("WrenchProvider::begin_batched: this provider has no batch key");
}
void WrenchProvider::evaluate_batch(aero::WrenchBatch&) const {
  throw std::logic_error("WrenchProvider::evaluate_batch: this provider has no batch key");
}
Wrench WrenchProvider::finish_batched(const aero::WrenchBatch&, int, const BodyState&) {
  throw std::logic_error("WrenchProvider::finish_batched: this provider has no batch key");
}

}  // namespace plugin
