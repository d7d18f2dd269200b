// The one place that maps an acceleration kind to its class.
#include <cmath>
#include <limits>

#include "core/util/WordTable.hpp"
#include "coupling/acceleration/Acceleration.hpp"
#include "coupling/acceleration/AitkenRelaxation.hpp"
#include "coupling/acceleration/ConstantRelaxation.hpp"
#include "coupling/acceleration/IqnIls.hpp"
#include "coupling/acceleration/IqnImvj.hpp"

namespace fsci::coupling {

double Acceleration::relaxation() const {
  return std::numeric_limits<double>::quiet_NaN();
}

std::unique_ptr<Acceleration> make_acceleration(const AccelerationParams& p) {
  switch (p.kind) {
    case AccelerationKind::none:
      return std::make_unique<ConstantRelaxation>(1.0, "none");
    case AccelerationKind::constant:
      return std::make_unique<ConstantRelaxation>(p.relaxation, "constant");
    case AccelerationKind::aitken:
      return std::make_unique<AitkenRelaxation>(p);
    case AccelerationKind::iqn_ils:
      return std::make_unique<IqnIls>(p);
    case AccelerationKind::iqn_imvj:
      return std::make_unique<IqnImvj>(p);
  }
  return nullptr;
}

namespace {
constexpr std::pair<AccelerationKind, const char*> kWords[] = {
    {AccelerationKind::none, "none"},
    {AccelerationKind::constant, "constant"},
    {AccelerationKind::aitken, "aitken"},
    {AccelerationKind::iqn_ils, "iqn-ils"},
    {AccelerationKind::iqn_imvj, "iqn-imvj"}};
}

const char* acceleration_word(AccelerationKind kind) {
  return core::word_of(kWords, kind);
}

bool acceleration_from_word(const std::string& word, AccelerationKind& out) {
  return core::kind_of(kWords, word, out);
}

}  // namespace fsci::coupling
